#include "kinsph/solvers/sph/chebyshev_stages.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kinsph/core/errors.hpp"

namespace kinsph {

ChebyshevStages chebyshev_stages(int s, double eps) {
  if (s < 2 || s > 10000) throw_invalid("stages", s, "an integer in [2, 10000]");
  if (!(eps >= 0.0 && eps < 1.0)) throw_invalid("damping", eps, "[0, 1)");
  const double w0 = 1.0 + eps / (static_cast<double>(s) * s);
  // T_j(w0) and its first two derivatives by the three-term recurrence T_j = 2w T_{j−1} − T_{j−2}.
  std::vector<double> t(s + 1), d1(s + 1), d2(s + 1);
  t[0] = 1.0, d1[0] = 0.0, d2[0] = 0.0;
  t[1] = w0, d1[1] = 1.0, d2[1] = 0.0;
  for (int j = 2; j <= s; ++j) {
    t[j] = 2.0 * w0 * t[j - 1] - t[j - 2];
    d1[j] = 2.0 * t[j - 1] + 2.0 * w0 * d1[j - 1] - d1[j - 2];
    d2[j] = 4.0 * d1[j - 1] + 2.0 * w0 * d2[j - 1] - d2[j - 2];
  }
  const double w1 = d1[s] / d2[s];
  // b_j = T_j''/T_j'² makes each stage second order at its own time (b_0 = b_1 = b_2: stages 0
  // and 1 have no second derivative to match), a_j = 1 − b_j T_j.
  std::vector<double> b(s + 1);
  for (int j = 2; j <= s; ++j) b[j] = d2[j] / (d1[j] * d1[j]);
  b[0] = b[1] = b[2];
  auto a = [&](int j) { return 1.0 - b[j] * t[j]; };
  ChebyshevStages out;
  out.s = s;
  out.beta = (1.0 + w0) / w1;
  out.stage.assign(s + 1, {});
  // Stage times c_j = w1 T_j''/T_j' (≈ (j² − 1)/(s² − 1)), c_1 = c_2 / T_2'(w0), c_s = 1.
  auto c = [&](int j) { return j >= 2 ? w1 * d2[j] / d1[j] : w1 * d2[2] / d1[2] / d1[2]; };
  out.stage[1].mu_tilde = b[1] * w1;
  out.stage[1].c = c(1);
  for (int j = 2; j <= s; ++j) {
    ChebyshevStage& g = out.stage[j];
    g.mu = 2.0 * w0 * b[j] / b[j - 1];
    g.nu = -b[j] / b[j - 2];
    g.mu_tilde = 2.0 * w1 * b[j] / b[j - 1];
    g.gamma_tilde = -a(j - 1) * g.mu_tilde;
    g.c = c(j);
  }
  return out;
}

ChebyshevStages chebyshev_stages_for(double reach, int max_stages, double eps) {
  if (!(reach >= 0.0) || !std::isfinite(reach)) throw_invalid("reach", reach, "a finite number >= 0");
  // β(s) ≈ 0.653 s² (ε = 2/13): start just below the root and step up to the first that holds.
  int s = std::max(2, static_cast<int>(std::floor(std::sqrt(reach / 0.66))));
  ChebyshevStages k = chebyshev_stages(std::min(s, max_stages), eps);
  while (k.beta < reach && k.s < max_stages) k = chebyshev_stages(k.s + 1, eps);
  if (k.beta < reach)
    throw_invalid("reach", reach, "at most beta(" + std::to_string(max_stages) + ") = " + std::to_string(k.beta));
  return k;
}

}  // namespace kinsph
