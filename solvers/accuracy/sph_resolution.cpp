#include "kinsph/solvers/accuracy/sph_resolution.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

namespace kinsph {

SphOptions sph_preset_options(std::size_t N) {
  SphOptions o;
  o.N = N;
  o.H = std::min(std::numbers::pi / 4, std::sqrt(sph_preset_neighbours / (2.0 * static_cast<double>(N))));
  o.width = WidthMode::adaptive;
  o.pilot = PilotWidths::bingham;
  o.kernel = KernelKind::wendland;
  o.integrator = IntegratorKind::heun;
  // `kinsph run --dt auto`: the default share of the stable step, before every step. Its
  // O(dt²) error at dt ∝ h² falls with N as the smoothing error does, so the pilot measures it.
  o.auto_step = true;
  o.init = "fibonacci";  // the deterministic isotropic start: no sampling noise in ⟨uu⟩(0)
  return o;
}

SphChoice choose_sph_resolution(const DoiModel& model, double t_end, double target_rms_error) {
  if (!(target_rms_error >= sph_min_target && target_rms_error <= 0.5))
    throw_invalid("target_rms_error", target_rms_error,
                  "[2e-3, 0.5] for the SPH method (below 2e-3 the error part that does not fall with N is "
                  "of the target's size)");
  if (!(t_end > 0 && t_end <= 1000)) throw_invalid("t_end", t_end, "(0, 1000]");
  const auto start = std::chrono::steady_clock::now();
  const double planned = target_rms_error / sph_safety;
  const auto run = [&](std::size_t N) {
    SphSolver solver(model, sph_preset_options(N));
    solver.on_warning = {};
    return sample_second_moments(solver, t_end);
  };
  std::vector<std::vector<Eigen::Matrix3d>> runs;
  std::vector<double> differences;  // d_k between runs k and k + 1
  std::size_t N = sph_pilot_start;
  for (int k = 0; k < 3; ++k, N *= 2) runs.push_back(run(N));
  for (;;) {
    const std::size_t n = runs.size();
    differences.resize(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) differences[k] = rms_uu_error(runs[k], runs[k + 1]);
    const double d = differences[n - 2], d_before = differences[n - 3];
    const double rate = std::clamp(std::log2(d_before / std::max(d, 1e-300)), sph_min_rate, 1.0);
    const std::size_t finest = sph_pilot_start << (n - 1);
    // The finest run's own error: the geometric tail after d, e(finest) = d·2^(−p)/(1 − 2^(−p)).
    const double finest_error = d * std::pow(2.0, -rate) / (1 - std::pow(2.0, -rate));
    const double needed = static_cast<double>(finest) * std::pow(finest_error / planned, 1 / rate);
    if (needed > static_cast<double>(sph_max_particles))
      throw_invalid("target_rms_error", target_rms_error,
                    "an error the SPH preset reaches with N <= " + std::to_string(sph_max_particles) +
                        " on this flow (it estimates N = " + std::to_string(std::lround(needed)) +
                        "; try a larger target)");
    // One doubling past the finest pilot run is extrapolated; beyond that the pilot goes on.
    if (needed <= 2.0 * static_cast<double>(finest)) {
      SphChoice c;
      const auto chosen = std::max(sph_pilot_start, static_cast<std::size_t>(std::ceil(needed)));
      c.options = sph_preset_options(chosen);
      c.rate = rate;
      c.predicted_rms_error = finest_error * std::pow(static_cast<double>(finest) / chosen, rate);
      c.pilot_largest_N = finest;
      c.pilot_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return c;
    }
    runs.push_back(run(2 * finest));
  }
}

}  // namespace kinsph
