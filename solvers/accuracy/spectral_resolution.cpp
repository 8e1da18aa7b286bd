#include "kinsph/solvers/accuracy/spectral_resolution.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <map>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"

namespace kinsph {

double spectral_tolerance_for(double target_rms_error) { return std::clamp(target_rms_error / 100, 1e-12, 1e-6); }

SpectralChoice choose_spectral_resolution(const DoiModel& model, double t_end, double target_rms_error,
                                          const PilotProgress& progress) {
  constexpr double min_error = 1e-12, max_error = 0.5;
  if (!(target_rms_error >= min_error && target_rms_error <= max_error))
    throw_invalid("target_rms_error", target_rms_error, "[1e-12, 0.5] for the spectral method");
  if (!(t_end > 0 && t_end <= 1000)) throw_invalid("t_end", t_end, "(0, 1000]");
  const auto start = std::chrono::steady_clock::now();
  const double tol = spectral_tolerance_for(target_rms_error);
  // Each degree is run once; an empty trajectory marks a run that failed (a degree too low for
  // the flow can drive ψ negative and the step size to underflow).
  std::map<int, std::vector<Eigen::Matrix3d>> runs;
  const auto trajectory = [&](int L) -> const std::vector<Eigen::Matrix3d>& {
    auto it = runs.find(L);
    if (it == runs.end()) {
      std::vector<Eigen::Matrix3d> uu;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        SpectralSolver solver(model, SpectralOptions{L, tol, "isotropic", 0.0});
        uu = sample_second_moments(solver, t_end);
      } catch (const RuntimeFailure&) {
      }
      if (progress) {
        char line[80];
        std::snprintf(line, sizeof line, "spectral L = %d%s: %.2f s", L, uu.empty() ? " (failed)" : "",
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        progress(line);
      }
      it = runs.emplace(L, std::move(uu)).first;
    }
    return it->second;
  };
  // d(L), or infinity where a run failed.
  const auto difference = [&](int L) {
    const auto& coarse = trajectory(L);
    const auto& fine = coarse.empty() ? coarse : trajectory(L + 4);
    return fine.empty() ? INFINITY : rms_uu_error(coarse, fine);
  };
  const auto choice = [&](int L, double d) {
    SpectralChoice c;
    c.options = SpectralOptions{L, tol, "isotropic", 0.0};
    c.estimated_rms_error = d;
    c.pilot_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return c;
  };
  // Steps of 4 reuse every run as the next pair's coarse one; at the first L that passes, L − 2
  // (one more pair) is tried, which gives the smallest passing even degree as d falls with L.
  for (int L = 4; L + 4 <= 64; L += 4) {
    const double d = difference(L);
    if (d > target_rms_error / 2) continue;
    if (L > 4) {
      const double below = difference(L - 2);
      if (below <= target_rms_error / 2) return choice(L - 2, below);
    }
    return choice(L, d);
  }
  throw_invalid("target_rms_error", target_rms_error,
                "an error the spectral solver reaches with L <= 60 on this flow (try a larger target)");
}

}  // namespace kinsph
