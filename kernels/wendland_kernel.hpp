#pragma once
// Wendland's C2 and C4 kernels (Wendland 1995; Dehnen & Aly 2012). The C2 kernel (compact, positive definite in 2-D) written in the CHORD variable, not θ/h:
//   q = |u − v| / sin h = 2 sin(θ/2) / sin h = sqrt(2 − 2 u·v) / sin h   ∈ [0, 2]  for θ ∈ [0, 2h],
//   K(q) = (1 − q/2)⁴ (1 + 2q),   K'(q) = dK/dq = −5 q (1 − q/2)³.
// Why the chord: q² = (2 − 2u·v)/sin²h needs no transcendental per pair, the support is still
// exactly the geodesic cap θ < 2h (chord 2 sin(θ/2) ≤ 2 sin h ⟺ θ ≤ 2h for 2h ≤ π), and on the
// sphere dA = chord d(chord) dφ, so every integral of this kernel is a polynomial in sin²h.
// For a gradient by θ use the chain rule dq/dθ = cos(θ/2) / sin h = sqrt((1 + u·v)/2) / sin h.
// Written with the positive part x₊ = (x + |x|)/2: no branches, so loops over q vectorise.
//
// The C4 kernel, in the same chord variable and on the same support:
//   K(q) = (1 − q/2)⁶ (1 + 3q + 35q²/12),   K'(q) = −(14/3) q (1 + 5q/2) (1 − q/2)⁵.
// Why a second Wendland kernel: with fixed widths the error left after extrapolating in N at a
// fixed neighbour count is the discrete sum's own (the particles' quasi-lattice against the
// kernel's smoothness); a smoother kernel makes that part fall faster with the neighbour count,
// at the price of a narrower effective width (its ⟨q²⟩ is 14/33 against 5/9: 0.76×, 0.87× in RMS).

namespace kinsph {

namespace wendland_detail {
constexpr double positive_part(double x) noexcept { return 0.5 * (x + (x < 0.0 ? -x : x)); }
}  // namespace wendland_detail

struct WendlandKernel {
  static constexpr double support = 2.0;

  static constexpr double value(double q) noexcept {
    const double t = wendland_detail::positive_part(1.0 - 0.5 * q);
    const double t2 = t * t;
    return t2 * t2 * (1.0 + 2.0 * q);
  }
  static constexpr double derivative(double q) noexcept {
    const double t = wendland_detail::positive_part(1.0 - 0.5 * q);
    return -5.0 * q * t * t * t;
  }
};

struct WendlandC4Kernel {
  static constexpr double support = 2.0;

  static constexpr double value(double q) noexcept {
    const double t = wendland_detail::positive_part(1.0 - 0.5 * q);
    const double t2 = t * t;
    return t2 * t2 * t2 * (1.0 + q * (3.0 + (35.0 / 12.0) * q));
  }
  static constexpr double derivative(double q) noexcept {
    const double t = wendland_detail::positive_part(1.0 - 0.5 * q);
    const double t2 = t * t;
    return -(14.0 / 3.0) * q * (1.0 + 2.5 * q) * t2 * t2 * t;
  }
};

}  // namespace kinsph
