// fast_asin against long double asinl (64-bit mantissa: its own error is ~2^-11 ulp of a double,
// so it is an exact oracle at the ulp level) over the whole domain, with dense sampling where
// the method changes behaviour: near 0 (relative accuracy), at the branch point 1/2, near 1.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "kernels/fast_math.hpp"

namespace {

// Error in units of the double spacing at the exact value.
double ulp_error(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(e), std::numeric_limits<double>::infinity()) - std::fabs(e);
  if (e == 0.0) return got == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

}  // namespace

// Bound: the polynomial's fit error is 4e-18 relative (< 0.04 ulp); the far branch adds the
// rounding of sqrt (0.5 ulp of t, becoming 0.5 ulp·2t/(π/2−…) ≤ 1 ulp of the result), of the
// Horner tail and of the final subtraction (0.5 ulp each). Three ulp covers the sum.
TEST_CASE("fast_asin is within 3 ulp of asinl over [-1, 1]") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  double worst = 0.0;
  auto check = [&](double x) {
    const double e = ulp_error(kinsph::fast_asin(x), asinl(static_cast<long double>(x)));
    if (e > worst) worst = e;
  };
  for (int k = 0; k < 1'000'000; ++k) check(uni(rng));
  for (int k = 0; k < 200'000; ++k) check(std::ldexp(uni(rng), -static_cast<int>(rng() % 60)));  // tiny |x|
  for (double x = 0.5 - 1e-9; x < 0.5 + 1e-9; x += 1e-13) check(x);                            // branch point
  for (int k = 0; k < 200'000; ++k) check(1.0 - std::ldexp(std::fabs(uni(rng)), -static_cast<int>(rng() % 50)));
  for (double x : {0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 1e-300, 0.7071067811865476}) check(x);
  MESSAGE("worst error " << worst << " ulp");
  CHECK(worst <= 3.0);
  CHECK(kinsph::fast_asin(1.0) == doctest::Approx(std::asin(1.0)).epsilon(1e-16));
  CHECK(std::signbit(kinsph::fast_asin(-0.0)));
  CHECK(std::isnan(kinsph::fast_asin(1.5)));
}

TEST_CASE("fast_asin_nonnegative equals fast_asin on [0, 1]") {
  for (double x = 0.0; x <= 1.0; x += 1.0 / 4097.0) CHECK(kinsph::fast_asin_nonnegative(x) == kinsph::fast_asin(x));
}

// The chord form against atan2(|u×v|, u·v) (method.md's reference formula): both are accurate to
// a few ulp of θ for all θ ∈ [0, π], so their difference is bounded by a few ulp of θ.
TEST_CASE("geodesic_from_chord matches atan2(|u x v|, u.v) to a few ulp of theta") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  double worst = 0.0;
  for (int k = 0; k < 200'000; ++k) {
    double u[3] = {g(rng), g(rng), g(rng)}, v[3];
    const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& c : u) c /= nu;
    const double scale = std::ldexp(1.0, -static_cast<int>(rng() % 30));  // pairs from 1e-9 apart to far
    for (int a = 0; a < 3; ++a) v[a] = u[a] + scale * g(rng);
    const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (double& c : v) c /= nv;
    // u×v written as u×(v−u): v−u is exact for close pairs, so the cross product keeps its
    // relative accuracy as θ → 0 (the naive form loses eps/θ).
    const double w[3] = {v[0] - u[0], v[1] - u[1], v[2] - u[2]};
    const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
    const double theta_ref = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
    const double dx = u[0] - v[0], dy = u[1] - v[1], dz = u[2] - v[2];
    const double theta = kinsph::geodesic_from_chord(std::sqrt(dx * dx + dy * dy + dz * dz));
    // The inputs are unit only to ~1 eps, and chord and cross product see that radial error
    // differently: an absolute 4 eps on θ comes on top of the relative error.
    const double eps = std::numeric_limits<double>::epsilon();
    const double rel = std::fabs(theta - theta_ref) / (theta_ref * eps + 4.0 * eps);
    if (rel > worst) worst = rel;
  }
  MESSAGE("worst relative difference " << worst << " eps");
  // Each side: ~3 roundings in the vector arithmetic (each 0.5 eps relative to θ, the
  // differences being exact to first order) plus the function's own ≤ 3 ulp: 10 eps total.
  CHECK(worst <= 10.0);
}
