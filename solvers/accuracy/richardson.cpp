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

namespace {

// Σ wₖ Xₖ with Σ w = 1, Σ w·x = 0 and Σ w·g(x) = 0, x = n₁/n: the two error terms of a three-run
// model in the variable x (O(1) whatever the size of n), g the second term's shape.
template <class SecondTerm>
std::vector<Eigen::Matrix3d> extrapolate_three(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                               std::span<const Eigen::Matrix3d> medium, double n_medium,
                                               std::span<const Eigen::Matrix3d> fine, double n_fine,
                                               SecondTerm second) {
  if (coarse.empty() || coarse.size() != medium.size() || coarse.size() != fine.size())
    throw_invalid("samples",
                  std::to_string(coarse.size()) + ", " + std::to_string(medium.size()) + " and " +
                      std::to_string(fine.size()),
                  "three series of the same non-zero length");
  if (!(std::isfinite(n_coarse) && std::isfinite(n_fine) && n_coarse > 0 && n_medium > n_coarse && n_fine > n_medium))
    throw_invalid("n", std::to_string(n_coarse) + ", " + std::to_string(n_medium) + " and " + std::to_string(n_fine),
                  "0 < n_coarse < n_medium < n_fine");
  const double n[3] = {n_coarse, n_medium, n_fine};
  Eigen::Matrix3d conditions;
  for (int k = 0; k < 3; ++k) {
    const double x = n_coarse / n[k];
    conditions(0, k) = 1;
    conditions(1, k) = x;
    conditions(2, k) = second(x);
  }
  const Eigen::Vector3d w = conditions.fullPivLu().solve(Eigen::Vector3d(1, 0, 0));
  std::vector<Eigen::Matrix3d> out(fine.size());
  for (std::size_t k = 0; k < fine.size(); ++k) out[k] = w[0] * coarse[k] + w[1] * medium[k] + w[2] * fine[k];
  return out;
}

}  // namespace

std::vector<Eigen::Matrix3d> richardson_extrapolate_log(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                                        std::span<const Eigen::Matrix3d> medium, double n_medium,
                                                        std::span<const Eigen::Matrix3d> fine, double n_fine) {
  // ln(n)/n = x·(ln n₁ − ln x)/n₁: given Σ w·x = 0, the condition is Σ w·x·ln(1/x) = 0.
  return extrapolate_three(coarse, n_coarse, medium, n_medium, fine, n_fine,
                           [](double x) { return -x * std::log(x); });
}

std::vector<Eigen::Matrix3d> richardson_extrapolate_quadratic(std::span<const Eigen::Matrix3d> coarse, double n_coarse,
                                                              std::span<const Eigen::Matrix3d> medium,
                                                              double n_medium, std::span<const Eigen::Matrix3d> fine,
                                                              double n_fine) {
  return extrapolate_three(coarse, n_coarse, medium, n_medium, fine, n_fine, [](double x) { return x * x; });
}

std::vector<Eigen::Matrix3d> extrapolate_runs(std::span<const std::vector<Eigen::Matrix3d>> runs,
                                              std::span<const double> n, ExtrapolationModel model) {
  if (n.size() != runs.size())
    throw_invalid("n", std::to_string(n.size()) + " values", "one per run (" + std::to_string(runs.size()) + " runs)");
  const std::size_t wanted = model == ExtrapolationModel::pair ? 2 : 3;
  if (runs.size() != wanted)
    throw_invalid("runs", std::to_string(runs.size()) + " runs",
                  std::to_string(wanted) + " for the model " + extrapolation_model_names.name(model));
  switch (model) {
    case ExtrapolationModel::pair: return richardson_extrapolate(runs[0], n[0], runs[1], n[1]);
    case ExtrapolationModel::quadratic:
      return richardson_extrapolate_quadratic(runs[0], n[0], runs[1], n[1], runs[2], n[2]);
    case ExtrapolationModel::log: return richardson_extrapolate_log(runs[0], n[0], runs[1], n[1], runs[2], n[2]);
  }
  return {};
}

}  // namespace kinsph
