#pragma once
// The cusp kernel of paper Eq. 13, the library's default, in q = θ/h (θ geodesic, support q < 2):
//   K(q) = 1 − (3/2)(q − q²/2 + q³/12) = (1 − q/2)³,   K'(q) = −(3/2)(1 − q/2)².
// Its slope is largest in magnitude at the centre, so the Brownian (−∇ψ/ψ) repulsion does not
// weaken for close pairs (§5.1). K'(0) is defined as 0 (§5.1, method.md): at θ = 0 the direction
// ∇_sθ is undefined, and a particle must exert no force on itself.
//
// Written with the positive part x₊ = (x + |x|)/2 (exact in floating point) instead of branches:
// value() vectorises under the default flags. derivative() needs one select for q = 0, which GCC
// if-converts only with -fno-trapping-math or AVX-512 masks; callers that treat the centre
// themselves can use derivative_off_centre().

namespace kinsph {

struct CuspKernel {
  static constexpr double support = 2.0;

  static constexpr double value(double q) noexcept {
    const double t = positive_part(1.0 - 0.5 * q);
    return t * t * t;
  }
  static constexpr double derivative(double q) noexcept { return q > 0.0 ? derivative_off_centre(q) : 0.0; }
  /// −(3/2)(1 − q/2)₊², the one-sided limit −3/2 at q = 0 (branch-free).
  static constexpr double derivative_off_centre(double q) noexcept {
    const double t = positive_part(1.0 - 0.5 * q);
    return -1.5 * t * t;
  }

 private:
  static constexpr double positive_part(double x) noexcept { return 0.5 * (x + (x < 0.0 ? -x : x)); }
};

}  // namespace kinsph
