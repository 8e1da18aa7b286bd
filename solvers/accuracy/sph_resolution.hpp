#pragma once
// SPH's particle count for a target accuracy, from an a-posteriori pilot on the run's own flow
// and t_end (docs/accuracy.md). One configuration (sph_preset_options): Wendland kernel,
// adaptive widths from the Bingham pilot at a fixed neighbour count K = 2NH², Heun with the step
// following the widths, Fibonacci start; its error is modelled as c·N^(−p) plus a part that
// does not fall with N (the K-dependent floor). The pilot runs N₀, 2N₀, 4N₀, …; the difference
// d_k = RMS_t ‖⟨uu⟩_{N_k} − ⟨uu⟩_{N_{k+1}}‖_F of consecutive runs estimates the error of N_k as
// e_k = d_k/(1 − 2^(−p)) (the tail of the geometric series), with p the rate of the last two
// differences, clamped to [sph_min_rate, 1] (conservative: a smaller p means a larger e_k and a
// larger N). The run is planned for E/s, s = sph_safety.
#include <cstddef>

#include "kinsph/solvers/solver.hpp"
#include "kinsph/solvers/sph/sph_options.hpp"

namespace kinsph {

inline constexpr double sph_preset_neighbours = 100;   // K = 2NH²
inline constexpr std::size_t sph_pilot_start = 250;    // N₀
inline constexpr double sph_min_rate = 0.5;
inline constexpr double sph_safety = 2.0;
/// Below this the part of the error that does not fall with N (docs/accuracy.md) is of the size
/// of the target: no N of the configuration is trusted to reach it.
inline constexpr double sph_min_target = 2e-3;
inline constexpr std::size_t sph_max_particles = 16000;

/// The preset's configuration at N particles (H = min(π/4, sqrt(K/(2N)))).
SphOptions sph_preset_options(std::size_t N);

struct SphChoice {
  SphOptions options;
  double predicted_rms_error = 0;  // e_k (N_k/N)^p at the chosen N (≤ E/s)
  double rate = 0;                 // p
  std::size_t pilot_largest_N = 0; // the finest pilot run
  double pilot_seconds = 0;
};

/// InvalidArgument("target_rms_error") unless E is finite in [sph_min_target, 0.5] and the N it
/// needs is ≤ sph_max_particles; ("t_end") unless t_end is finite in (0, 1000].
SphChoice choose_sph_resolution(const DoiModel& model, double t_end, double target_rms_error);

}  // namespace kinsph
