#include "tools/reproduce_regime.hpp"

#include <cmath>
#include <numbers>

#include "core/order_parameter.hpp"

namespace kinsph::cli {

double director_angle_degrees(const Eigen::Matrix3d& uu) {
  const Eigen::Vector3d n = director(uu);
  double a = std::atan2(n.y(), n.x()) * 180.0 / std::numbers::pi;
  if (a < 0.0) a += 180.0;
  if (a >= 180.0) a -= 180.0;
  return a;
}

std::string shear_regime(const std::vector<double>& t, const std::vector<double>& angle, double t_from,
                         double wag_degrees) {
  // Unwrap the folded angle (period 180°: n ≡ −n) so that a tumbling director accumulates turns,
  // and count reversals of its direction of motion by more than wag_degrees (hysteresis, so a
  // settling director's round-off does not count): a wagging director keeps reversing.
  double unwrapped = 0, previous = 0, lo = 1e300, hi = -1e300;
  double run_max = -1e300, run_min = 1e300;  // extremes since the last change of direction
  int direction = 0, reversals = 0;
  bool started = false;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t_from) continue;
    if (!started) {
      unwrapped = previous = angle[k];
      started = true;
    } else {
      double step = angle[k] - previous;
      step -= 180.0 * std::round(step / 180.0);
      unwrapped += step;
      previous = angle[k];
    }
    lo = std::min(lo, unwrapped);
    hi = std::max(hi, unwrapped);
    run_max = std::max(run_max, unwrapped);
    run_min = std::min(run_min, unwrapped);
    if (direction >= 0 && unwrapped < run_max - wag_degrees) {
      reversals += direction > 0;
      direction = -1;
      run_min = unwrapped;
    } else if (direction <= 0 && unwrapped > run_min + wag_degrees) {
      reversals += direction < 0;
      direction = 1;
      run_max = unwrapped;
    }
  }
  if (!started) return "unknown";
  if (hi - lo >= 180.0) return "tumbling";
  if (reversals >= 2) return "wagging";
  return "aligning";
}

}  // namespace kinsph::cli
