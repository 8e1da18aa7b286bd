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

}  // namespace kinsph
