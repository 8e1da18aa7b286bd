#pragma once
// The --accuracy preset: a method's resolution chosen from its measured error model so that the
// RMS over the run of ‖⟨uu⟩ − ⟨uu⟩_exact‖_F (uu_error.hpp) is at most a target E, from an
// isotropic start. Each method's choice is one function (bd_resolution.hpp,
// spectral_resolution.hpp, sph_resolution.hpp); this header dispatches and describes the choice
// in one line.
#include <memory>
#include <string>

#include "kinsph/core/name_table.hpp"
#include "kinsph/solvers/accuracy/pilot_progress.hpp"
#include "kinsph/solvers/accuracy/sph_resolution.hpp"
#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_options.hpp"

namespace kinsph {

enum class Method { sph, spectral, bd };
inline constexpr NameTable<Method, 3> method_names{
    "method", {{{Method::sph, "sph"}, {Method::spectral, "spectral"}, {Method::bd, "bd"}}}};

struct Resolution {
  Method method = Method::bd;
  BrownianOptions bd;          // set when method == bd
  SpectralOptions spectral;    // set when method == spectral
  SphOptions sph;              // set when method == sph: the run's, or with sph_pair the coarse run's
  bool sph_pair = false;       // SPH at N and 2N extrapolated (ExtrapolatedSphSolver)
  double sph_step_scale = ::kinsph::sph_step_scale;  // θ of the single run's step (sph_preset_step), as its pilot set it
  double predicted_rms_error = 0;
  std::string description;     // one line: the choice, the target and the predicted error
};

/// The method's own InvalidArgument for E and t_end.
/// `progress` hears of each pilot run of the SPH and spectral pilots as it ends (BD's is one
/// short run).
/// `sph_form`: SPH's form (sph_resolution.hpp; one run or a pair where the user says which).
Resolution choose_resolution(Method method, const DoiModel& model, double t_end, double target_rms_error,
                             const PilotProgress& progress = {}, SphPresetForm sph_form = SphPresetForm::automatic);

/// The solver the resolution describes (for SPH below sph_pair_below the pair,
/// ExtrapolatedSphSolver: `sph` alone is its coarse run); SPH's warnings silenced.
std::unique_ptr<Solver> make_solver(const Resolution& resolution, const DoiModel& model);

}  // namespace kinsph
