#include "kinsph/solvers/accuracy/richardson.hpp"

#include <cmath>
#include <string>

#include "kinsph/core/errors.hpp"

namespace kinsph {

std::vector<Eigen::Matrix3d> richardson_extrapolate(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                                    std::span<const Eigen::Matrix3d> fine, double n_fine, double p) {
  if (coarse.empty() || coarse.size() != fine.size())
    throw_invalid("samples", std::to_string(coarse.size()) + " and " + std::to_string(fine.size()),
                  "two series of the same non-zero length");
  if (!(std::isfinite(n_coarse) && std::isfinite(n_fine) && n_coarse > 0 && n_fine > n_coarse))
    throw_invalid("n", std::to_string(n_coarse) + " and " + std::to_string(n_fine), "0 < n_coarse < n_fine");
  if (!(std::isfinite(p) && p > 0)) throw_invalid("p", p, "a finite number > 0");
  const double w_fine = std::pow(n_fine, p), w_coarse = std::pow(n_coarse, p);
  std::vector<Eigen::Matrix3d> out(fine.size());
  for (std::size_t k = 0; k < fine.size(); ++k) out[k] = (w_fine * fine[k] - w_coarse * coarse[k]) / (w_fine - w_coarse);
  return out;
}

std::vector<Eigen::Matrix3d> richardson_extrapolate_log(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                                        std::span<const Eigen::Matrix3d> medium, double n_medium,
                                                        std::span<const Eigen::Matrix3d> fine, double n_fine) {
  if (coarse.empty() || coarse.size() != medium.size() || coarse.size() != fine.size())
    throw_invalid("samples",
                  std::to_string(coarse.size()) + ", " + std::to_string(medium.size()) + " and " +
                      std::to_string(fine.size()),
                  "three series of the same non-zero length");
  const double n[3] = {n_coarse, n_medium, n_fine};
  if (!(std::isfinite(n_coarse) && std::isfinite(n_fine) && n_coarse > 0 && n_medium > n_coarse && n_fine > n_medium))
    throw_invalid("n", std::to_string(n_coarse) + ", " + std::to_string(n_medium) + " and " + std::to_string(n_fine),
                  "0 < n_coarse < n_medium < n_fine");
  // Rows Σ w = 1, Σ w/n = 0, Σ w ln(n)/n = 0, the last two in x = n₁/n and x·ln(n/n₁) (the same
  // conditions, given the second) so that the entries are O(1) whatever the size of n.
  Eigen::Matrix3d conditions;
  for (int k = 0; k < 3; ++k) {
    const double x = n_coarse / n[k];
    conditions(0, k) = 1;
    conditions(1, k) = x;
    conditions(2, k) = x * std::log(n[k] / n_coarse);
  }
  const Eigen::Vector3d w = conditions.fullPivLu().solve(Eigen::Vector3d(1, 0, 0));
  std::vector<Eigen::Matrix3d> out(fine.size());
  for (std::size_t k = 0; k < fine.size(); ++k) out[k] = w[0] * coarse[k] + w[1] * medium[k] + w[2] * fine[k];
  return out;
}

}  // namespace kinsph
