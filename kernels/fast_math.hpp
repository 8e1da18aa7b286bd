#pragma once
// The geodesic distance of a kernel pair from its chord, without a transcendental call that the
// compiler cannot vectorise (libm's asin is opaque, so a loop that calls it stays scalar).
// θ = 2·asin(c/2) with c = |u − v|: unlike acos(u·v) it keeps full relative accuracy as θ → 0.
//
// Method: a kernel of width h ≤ π/4 reaches θ < 2h ≤ π/2, i.e. chords c ≤ √2, and there
//   θ = c·(1 + s·G(s)),   s = c²/4 ∈ [0, 1/2],   G(s) = (asin(√s)/√s − 1)/s,
// with G a polynomial of degree 19: a Chebyshev fit on [0, 1/2] (mpmath, 50 digits) whose error,
// with the coefficients rounded to double, is 5.5e-18 relative in θ (< 0.05 ulp). One polynomial
// over the whole range, with no half-angle branch and no square root before it: s comes from c²,
// so in the vectorised sums G is evaluated while √(c²) is still in flight. The polynomial is
// taken in c² itself, G(c²/4)/4 = Σ a_k (c²)^k / 4^(k+1): scaling by powers of two is exact, and
// it saves a multiplication and lets sin²θ = c² − (c²)²/4 reuse (c²)².
// θ's error is then the rounding of the few operations after G: ≤ 2 ulp over the whole range
// (tests/test_fast_math.cpp measures it against long double).

namespace kinsph {

namespace fast_math_detail {
// Coefficients a_k of G(s), lowest degree first.
inline constexpr double chord_angle_poly[20] = {
    0.16666666666666666,  0.0750000000000028,    0.04464285714211393,  0.03038194452250247,
    0.02237215476552006,  0.017352910485470593,  0.01396156950707128,  0.011603298700993395,
    0.00917160999006769,  0.013442391811587493,  -0.025581324215004246, 0.17101146220020227,
    -0.6297138419141283,  1.8963187485717359,    -4.297586832199172,   7.358619925497615,
    -9.158597380805825,   7.8829450923016555,    -4.201910132386749,   1.0656658840535,
};

/// a_k / 4^(k+1): the coefficient of (c²)^k in G(c²/4)/4.
struct ChordSqAnglePoly {
  double c[20];
};
inline constexpr ChordSqAnglePoly chord_sq_angle_poly = [] {
  ChordSqAnglePoly p{};
  double scale = 0.25;
  for (int k = 0; k < 20; ++k, scale *= 0.25) p.c[k] = chord_angle_poly[k] * scale;
  return p;
}();
}  // namespace fast_math_detail

/// θ = 2·asin(c/2) from a chord c ∈ [0, √2] and its square (θ ≤ π/2): c + (c·c²)·G(c²/4)/4 by
/// Estrin's scheme (a dependency chain of 5 multiply-adds rather than Horner's 20). The
/// vectorised sums (kernels/pair_sums_body.hpp) use the same arithmetic lane by lane.
inline double geodesic_from_short_chord(double chord, double chord_sq) noexcept {
  constexpr const double* a = fast_math_detail::chord_sq_angle_poly.c;
  const double x = chord_sq, x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
  double e[10];
  for (int k = 0; k < 10; ++k) e[k] = a[2 * k] + a[2 * k + 1] * x;
  const double f0 = e[0] + e[1] * x2, f1 = e[2] + e[3] * x2, f2 = e[4] + e[5] * x2, f3 = e[6] + e[7] * x2,
               f4 = e[8] + e[9] * x2;
  const double g = ((f0 + f1 * x4) + (f2 + f3 * x4) * x8) + f4 * x16;
  return chord + (chord * chord_sq) * g;
}

}  // namespace kinsph
