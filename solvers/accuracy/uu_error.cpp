#include "kinsph/solvers/accuracy/uu_error.hpp"

#include <algorithm>
#include <cmath>

#include "kinsph/core/errors.hpp"

namespace kinsph {

std::vector<double> sample_times(double t_end, double every) {
  if (!std::isfinite(t_end) || t_end < 0) throw_invalid("t_end", t_end, "finite and >= 0");
  if (!std::isfinite(every) || every <= 0) throw_invalid("every", every, "finite and > 0");
  const long samples = std::lround(t_end / every) + 1;
  std::vector<double> t(static_cast<std::size_t>(samples));
  for (long k = 1; k < samples; ++k)
    t[static_cast<std::size_t>(k)] = k + 1 == samples ? t_end : std::min(t_end, static_cast<double>(k) * every);
  return t;
}

std::vector<Eigen::Matrix3d> sample_second_moments(Solver& solver, double t_end, double every) {
  const std::vector<double> times = sample_times(t_end, every);
  if (solver.time() != 0.0) throw_invalid("time", solver.time(), "0 (a solver at its start)");
  std::vector<Eigen::Matrix3d> uu;
  uu.reserve(times.size());
  uu.push_back(solver.second_moment());
  for (std::size_t k = 1; k < times.size(); ++k) {
    solver.advance_to(times[k]);
    uu.push_back(solver.second_moment());
  }
  return uu;
}

double rms_uu_error(std::span<const Eigen::Matrix3d> a, std::span<const Eigen::Matrix3d> b) {
  if (a.size() != b.size() || a.empty())
    throw_invalid("samples", a.size(), "two equally long, non-empty sample lists (other has " +
                                           std::to_string(b.size()) + ")");
  double sum = 0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace kinsph
