#pragma once
// The Runge–Kutta–Chebyshev stages (solvers/sph/chebyshev_stages.hpp) on the scalar test equation
// y' = λy from y = 1: stage j's value is its polynomial P_j(z), z = dt λ, and the last is the
// step's P_s(z) (test_chebyshev_stages, test_sph_driver).
#include <vector>

#include "kinsph/solvers/sph/chebyshev_stages.hpp"

namespace kinsph_test {

/// Y_0 … Y_s of one step, by the driver's recurrence.
inline std::vector<double> chebyshev_stage_values(const kinsph::ChebyshevStages& k, double z) {
  std::vector<double> y(static_cast<std::size_t>(k.s) + 1);
  y[0] = 1.0;
  y[1] = 1.0 + k.stage[1].mu_tilde * z;
  for (int j = 2; j <= k.s; ++j) {
    const kinsph::ChebyshevStage& w = k.stage[j];
    y[j] = (1 - w.mu - w.nu) * y[0] + w.mu * y[j - 1] + w.nu * y[j - 2] + w.mu_tilde * z * y[j - 1] + w.gamma_tilde * z * y[0];
  }
  return y;
}

/// P_s(z), one step's factor.
inline double chebyshev_step_factor(const kinsph::ChebyshevStages& k, double z) {
  return chebyshev_stage_values(k, z).back();
}

}  // namespace kinsph_test
