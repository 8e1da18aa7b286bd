#pragma once
// The cubic spline kernel of paper Eq. 12 in q = θ/h (θ geodesic, support q < 2):
//   K(q) = 1 − (3/2)q² + (3/4)q³   for 0 ≤ q ≤ 1,
//   K(q) = (1/4)(2 − q)³           for 1 ≤ q ≤ 2,   so K(0) = 1, K(1) = 1/4, K, K', K'' continuous.
//   K'(q) = −3q + (9/4)q²  resp.  −(3/4)(2 − q)².
// Its slope vanishes at the centre (the clustering the paper reports in §5.1); kept for comparison.
// Both pieces are evaluated and one selected, so loops over q vectorise.

namespace kinsph {

struct SplineKernel {
  static constexpr double support = 2.0;

  static constexpr double value(double q) noexcept {
    const double inner = 1.0 + q * q * (-1.5 + 0.75 * q);
    const double t = 2.0 - q;
    const double outer = 0.25 * t * t * t;
    return q < 1.0 ? inner : (q < support ? outer : 0.0);
  }
  static constexpr double derivative(double q) noexcept {
    const double inner = q * (-3.0 + 2.25 * q);
    const double t = 2.0 - q;
    const double outer = -0.75 * t * t;
    return q < 1.0 ? inner : (q < support ? outer : 0.0);
  }
};

}  // namespace kinsph
