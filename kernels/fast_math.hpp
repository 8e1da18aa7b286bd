#pragma once
// Branch-free arcsine that the compiler can vectorise inside a kernel loop (libm's asin is an
// opaque call, so a loop that uses it stays scalar). The geodesic distance of a kept pair is
// θ = 2·asin(|u−v|/2): unlike acos(u·v) it keeps full relative accuracy as θ → 0.
//
// Method: for |x| ≤ 1/2, asin(x) = x + x·s·P(s) with s = x²; for |x| > 1/2 the half-angle
// identity asin(x) = π/2 − 2·asin(√((1−|x|)/2)) maps the argument back to [0, 1/2], so one
// polynomial in s ∈ [0, 1/4] serves the whole range. P has degree 12 (a Chebyshev fit of
// (asin(√s)/√s − 1)/s, computed with mpmath at 50 digits; fit error 1.5e-17 in P, i.e. below
// 4e-18 relative in asin), so the error is dominated by rounding: a few ulp over [−1, 1]
// (tests/test_fast_math.cpp measures it against long double over the whole range).
// Both branches are always computed and blended, which is what lets the loop vectorise.
#include <cmath>

namespace kinsph {

namespace fast_math_detail {
// Coefficients of P(s), highest degree first (Horner order).
inline constexpr double asin_poly[13] = {
    0.028757851367421566,  -0.014851887071247204, 0.017400879442694021, 0.0054575067186403581,
    0.010322814350185779,  0.011479177415184906,  0.013971212973552933, 0.017352392720869973,
    0.022372172942149889,  0.030381944138531247,  0.044642857146355429, 0.074999999999984329,
    0.16666666666666669,
};
// π/2 split into a double and its remainder, so π/2 − 2p loses nothing to π/2's rounding.
inline constexpr double half_pi_hi = 1.5707963267948966;
inline constexpr double half_pi_lo = 6.123233995736766e-17;

inline double asin_core_poly(double s) noexcept {
  double p = asin_poly[0];
  for (int k = 1; k < 13; ++k) p = p * s + asin_poly[k];
  return p;
}
}  // namespace fast_math_detail

/// asin(x) for x ∈ [−1, 1], a few ulp, branch-free (NaN outside the domain, like std::asin).
inline double fast_asin(double x) noexcept {
  using namespace fast_math_detail;
  const double a = std::fabs(x);
  const bool far = a > 0.5;
  const double s = far ? 0.5 * (1.0 - a) : a * a;  // 1 − a is exact here (Sterbenz)
  const double t = far ? std::sqrt(s) : a;
  const double p = t + t * (s * asin_core_poly(s));
  const double r = far ? half_pi_hi - (2.0 * p - half_pi_lo) : p;
  return std::copysign(r, x);
}

/// asin(x) for x ∈ [0, 1] (no sign handling): the form the kernel sums use, where the argument
/// is a half chord and so never negative.
inline double fast_asin_nonnegative(double x) noexcept {
  using namespace fast_math_detail;
  const bool far = x > 0.5;
  const double s = far ? 0.5 * (1.0 - x) : x * x;
  const double t = far ? std::sqrt(s) : x;
  const double p = t + t * (s * asin_core_poly(s));
  return far ? half_pi_hi - (2.0 * p - half_pi_lo) : p;
}

/// Geodesic distance between unit vectors from their chord c = |u − v| ∈ [0, 2]: θ = 2·asin(c/2).
inline double geodesic_from_chord(double chord) noexcept { return 2.0 * fast_asin_nonnegative(0.5 * chord); }

}  // namespace kinsph
