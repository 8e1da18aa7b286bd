#pragma once
// SPH's particle count for a target accuracy, from an a-posteriori pilot on the run's own flow
// and t_end (docs/accuracy.md). One configuration (sph_preset_options): Wendland kernel,
// adaptive widths from the Bingham pilot at a fixed neighbour count K = 2NH², RKC2 at a step
// dt ∝ N^(−½) (sph_preset_step), Fibonacci start. Its error is modelled as c·N^(−p) plus a
// part f that does not fall with N. The pilot runs N₀, 2N₀, 4N₀, …; the difference
// d_k = RMS_t ‖⟨uu⟩_{N_k} − ⟨uu⟩_{N_{k+1}}‖_F of consecutive runs sees only the first part, and
// estimates it at the finest run N_{k+1} as d_k·2^(−p)/(1 − 2^(−p)) (the tail of the geometric
// series), with p the smallest rate log₂(d_{j−1}/d_j) of the pilot, clamped to
// [sph_min_rate, 1] (a smaller p gives a larger estimate and a larger N). f is not seen by the
// pilot; sph_floor bounds it from the fit flows. The run is planned for
// (falling part) + sph_floor ≤ E/s, s = sph_safety: within the pilot's range from the bound
// d_j + d_{j+1} + … + e(finest) on run j's error (no rate assumed), beyond it at p, at most one
// doubling past the finest pilot run. Below sph_pair_below the same pilot and plan run on pairs
// (N, 2N) extrapolated in 1/N (ExtrapolatedSphSolver, sph_pair_preset_options), with the pair's
// own floor, down to sph_pair_min_target.
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "kinsph/solvers/accuracy/pilot_progress.hpp"
#include "kinsph/solvers/solver.hpp"
#include "kinsph/solvers/sph/sph_options.hpp"

namespace kinsph {

inline constexpr double sph_preset_neighbours = 100;   // K = 2NH²
inline constexpr std::size_t sph_pilot_start = 250;    // N₀
inline constexpr double sph_min_rate = 0.5;
/// The part of the error that does not fall with N, largest on the fit flows: planar elongation
/// U = 6 (8.7e-4 at N = 8000, the true error less the pilot's estimate; shear U = 4: 4.6e-4).
inline constexpr double sph_floor = 1e-3;
/// On the fit flows (estimate + floor)/true error ≥ 1.11 at every pilot level (docs/accuracy.md);
/// 1.25 also covers a fall of the rate by 0.32 over the one extrapolated doubling (2^0.32 = 1.25).
inline constexpr double sph_safety = 1.25;
/// At 3e-3 the falling part is planned for 1.4e-3 (E/s less the floor), which takes N = 1150–4400
/// on the measured flows; below it the N asked for passes what the fit measured (N = 8000). The
/// single run's model holds from here, and the preset takes it from here (sph_pair_below).
inline constexpr double sph_min_target = 3e-3;
/// The pilot's largest run; the chosen N is at most twice it (the largest N the fit measured).
inline constexpr std::size_t sph_max_pilot = 4000;
inline constexpr std::size_t sph_max_particles = 2 * sph_max_pilot;

/// The error of the finest pilot run from the last difference d at rate p: the geometric tail
/// d·2^(−p)/(1 − 2^(−p)).
double sph_finest_error(double last_difference, double rate);

/// The preset's step: RKC2 at dt ∝ N^(−½), λ·dt·√(N/1000) ≤ θ (λ = sph_step_rate), rounded down
/// to a divisor of 0.1 and at most 0.1 (so constant up to N = 1000·(θ/(0.1·λ))²). RKC2's error
/// is O(dt²), so it then falls as 1/N, as the smoothing bias does, and the pilot's differences
/// see it as part of c·N^(−p). Its constant varies by more than 100× between flows at one λ·dt
/// (the strong mixed κ against uniaxial elongation, docs/accuracy.md), so θ starts at
/// sph_step_scale and the pilot measures the step's error e_t = 2·RMS‖X(dt) − X(dt/2)‖ (a bound
/// for any order ≥ 1) at its first level, then sets θ so that it is sph_step_share of the first
/// difference d₀ (≈ half the first level's error at p = 1), at most sph_step_scale
/// (sph_probed_step_scale); the first two levels run again where their steps change.
inline constexpr double sph_step_scale = 1.2;
inline constexpr double sph_step_share = 0.25;
/// θ after the probe: the probe ran at the effective θ_eff = λ·dt(N₀)·√(N₀/1000) ≤ θ (the step
/// is a divisor of 0.1, at most 0.1), and RKC2's error ∝ θ², so min(θ, θ_eff·√(share·d₀/e_t)),
/// the factor at least 1/8 (a d₀ near 0, two levels that agree by chance, would otherwise ask
/// for any number of steps).
double sph_probed_step_scale(double scale, double effective_scale, double step_error, double first_difference);
/// λ·dt·√(N/1000): the θ a step dt at N runs at.
double sph_effective_step_scale(std::size_t N, double rate, double dt);
/// The probe as the pilot takes it: the first level N₀ at θ (`at`), the same at half its step
/// (`halved`) and the level 2N₀ (`next`), sampled as uu_error.hpp samples; θ after it.
double sph_step_scale_from_probe(std::size_t N0, double rate, double scale, const std::vector<Eigen::Matrix3d>& at,
                                 const std::vector<Eigen::Matrix3d>& halved, const std::vector<Eigen::Matrix3d>& next);
/// λ of the step: 6 + max_t ‖κ‖_F + 2U, the rate scale of the drift that BD's step error is
/// measured in (bd_time_error_rate).
double sph_step_rate(const DoiModel& model, double t_end);
/// The largest step that divides the output interval 0.1 with λ·dt·√(N/1000) ≤ θ.
/// InvalidArgument("rate", "scale") unless each is finite and > 0.
double sph_preset_step(std::size_t N, double rate, double scale = sph_step_scale);

/// The preset's configuration at N particles (H = min(π/4, sqrt(K/(2N)))) for a flow of step rate
/// λ (sph_step_rate): RKC2 at sph_preset_step(N, λ, θ), its stages following the widths' stable
/// step.
SphOptions sph_preset_options(std::size_t N, double rate, double scale = sph_step_scale);

/// The pair preset's configuration at N (the coarse run of a pair at N and 2N,
/// ExtrapolatedSphSolver): the single preset's kernel, adaptive widths, Bingham pilot and start at
/// K = 2NH² = sph_pair_neighbours, Euler with `--dt auto` in equal steps (step_multiple 1; the
/// fine run takes 2), Fibonacci start. Fixed widths leave a part that does not fall with N of
/// 1.4e-3 (elongation) to 3.2e-3 (planar elongation) in the pair (docs/accuracy.md).
SphOptions sph_pair_preset_options(std::size_t N);
inline constexpr double sph_pair_neighbours = 200;
/// The pair preset's part that the pilot's differences do not see, largest on the fit flows:
/// true error less estimate 8.3e-5 (shear U = 4, the pair (4000, 8000); docs/accuracy.md).
inline constexpr double sph_pair_floor = 1e-4;
/// Below sph_pair_below the preset runs pairs, down to this target.
inline constexpr double sph_pair_min_target = 1e-3;
/// Where the pair takes over from the single run: wherever the single run's model holds. `compare
/// --accuracy` end to end on five flows of the grid (docs/accuracy.md, "the presets end to end"):
/// at 3e-3 the single run (RKC2) is cheaper in four (10.0 s against 15.5 s in all; the pair is
/// 2.1× sooner in shear).
inline constexpr double sph_pair_below = sph_min_target;
/// The pair pilot's finest level (its runs go to twice it); the chosen pair is at most twice it.
inline constexpr std::size_t sph_pair_max_pilot = 2000;

enum class SphPresetForm { automatic, single, pair };

struct SphChoice {
  SphOptions options;  // the run's, or with `pair` the coarse run's (ExtrapolatedSphSolver)
  bool pair = false;   // below sph_pair_below: the pair at N and 2N, extrapolated in 1/N
  double predicted_rms_error = 0;  // the falling part's bound or extrapolation + sph_floor (≤ E/s)
  double rate = 0;                 // p, clamped
  double step_scale = sph_step_scale;  // θ of the single run's step (sph_preset_step)
  std::size_t pilot_largest_N = 0; // the finest pilot run
  double pilot_seconds = 0;
};

/// The form of the choice: `automatic`, one run from sph_pair_below up and a pair below it; or the
/// form asked for, where its model holds (one run: E ≥ sph_min_target; a pair: E ≥
/// sph_pair_min_target). InvalidArgument
/// ("target_rms_error") unless E is finite in [sph_pair_min_target, 0.5] and the N it needs is
/// ≤ sph_max_particles (a pair: ≤ 2·sph_pair_max_pilot); ("t_end") unless t_end is finite in (0, 1000]; ("flow") if the
/// configuration's runs fail (RuntimeFailure) at every N ≤ sph_max_pilot/4 (pairs:
/// sph_pair_max_pilot/4), or at a larger N than one that ran (the single run's step probe, N₀ at
/// half its step, and a level rerun at a shrunk step included).
/// `progress` hears of each pilot level (and the step's probe) as it ends.
SphChoice choose_sph_resolution(const DoiModel& model, double t_end, double target_rms_error,
                                const PilotProgress& progress = {}, SphPresetForm form = SphPresetForm::automatic);

/// The solver the choice describes: an SphSolver, or with `pair` an ExtrapolatedSphSolver; its
/// warnings silenced.
std::unique_ptr<Solver> make_sph_solver(const DoiModel& model, const SphChoice& choice);

}  // namespace kinsph
