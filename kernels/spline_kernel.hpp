#pragma once
// The cubic spline kernel of paper Eq. 12 in q = θ/h (θ geodesic, support q < 2):
//   K(q) = 1 − (3/2)q² + (3/4)q³   for 0 ≤ q ≤ 1,
//   K(q) = (1/4)(2 − q)³           for 1 ≤ q ≤ 2,   so K(0) = 1, K(1) = 1/4, K, K', K'' continuous.
// Its slope vanishes at the centre (the clustering the paper reports in §5.1); kept for comparison.
// Evaluated in the equivalent B-spline form K = (2 − q)₊³/4 − (1 − q)₊³, K' = −(3/4)(2 − q)₊² + 3(1 − q)₊²
// with x₊ = (x + |x|)/2: no branches, so loops over q vectorise.

namespace kinsph {

struct SplineKernel {
  static constexpr double support = 2.0;

  static constexpr double value(double q) noexcept {
    const double a = positive_part(2.0 - q), b = positive_part(1.0 - q);
    return 0.25 * a * a * a - b * b * b;
  }
  static constexpr double derivative(double q) noexcept {
    const double a = positive_part(2.0 - q), b = positive_part(1.0 - q);
    return 3.0 * b * b - 0.75 * a * a;
  }

 private:
  static constexpr double positive_part(double x) noexcept { return 0.5 * (x + (x < 0.0 ? -x : x)); }
};

}  // namespace kinsph
