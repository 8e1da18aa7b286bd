#pragma once
// The cusp kernel of paper Eq. 13, the library's default, in q = θ/h (θ geodesic, support q < 2):
//   K(q) = 1 − (3/2)(q − q²/2 + q³/12) = (1 − q/2)³,   K'(q) = −(3/2)(1 − q/2)².
// Its slope is largest in magnitude at the centre, so the Brownian (−∇ψ/ψ) repulsion does not
// weaken for close pairs (§5.1). K'(0) is defined as 0 (§5.1, method.md): at θ = 0 the direction
// ∇_sθ is undefined, and a particle must exert no force on itself.
// Branch-free (selects only) so that loops over q vectorise.

namespace kinsph {

struct CuspKernel {
  static constexpr double support = 2.0;

  static constexpr double value(double q) noexcept {
    const double t = 1.0 - 0.5 * q;
    return q < support ? t * t * t : 0.0;
  }
  static constexpr double derivative(double q) noexcept {
    const double t = 1.0 - 0.5 * q;
    return (q > 0.0 && q < support) ? -1.5 * t * t : 0.0;
  }
};

}  // namespace kinsph
