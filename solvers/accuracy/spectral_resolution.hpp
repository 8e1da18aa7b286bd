#pragma once
// The spectral solver's degree for a target accuracy, from a pilot comparison: the Galerkin
// error falls geometrically in L for smooth ψ, so ⟨uu⟩_{L+4} is far closer to the truth than
// ⟨uu⟩_L and d(L) = RMS_t ‖⟨uu⟩_L − ⟨uu⟩_{L+4}‖_F estimates the error of L to a factor
// (1 ± ρ), ρ = error(L+4)/error(L) < 1. L is the smallest even degree ≥ 4 with d(L) ≤ E/2
// (the ½ covers ρ ≤ 1; docs/accuracy.md).
#include "kinsph/solvers/accuracy/pilot_progress.hpp"
#include "kinsph/solvers/solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"

namespace kinsph {

struct SpectralChoice {
  SpectralOptions options;
  double estimated_rms_error = 0;  // d(L) of the pilot
  double pilot_seconds = 0;
};

/// The time tolerance the preset pairs with a target E: clamp(E/100, 1e-12, 1e-6), so that the
/// time error (~ tol, spectral_solver.hpp) stays well below the truncation error budget.
double spectral_tolerance_for(double target_rms_error);

/// Runs the pilot pairs (L, L+4), L = 4, 8, 12, … over [0, t_end] from an isotropic start until
/// d(L) ≤ E/2, then tries L − 2. InvalidArgument("target_rms_error") if E is not finite in [1e-12, 0.5] or no
/// L ≤ 60 reaches it (the solver's degree limit is 64); ("t_end") unless t_end is in (0, 1000].
/// `progress` hears of each pilot run as it ends.
SpectralChoice choose_spectral_resolution(const DoiModel& model, double t_end, double target_rms_error,
                                          const PilotProgress& progress = {});

}  // namespace kinsph
