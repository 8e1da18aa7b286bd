// The Bingham inversion against direct integration on the sphere: the scaled Bessel functions
// against the standard library's, the moments of exp(u·B·u) in rotated frames against a brute
// tensor-product quadrature, and the closure's ⟨uuuu⟩(⟨uu⟩) and recovered B to 1e-10.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/closure/bingham_closure.hpp"
#include "kinsph/solvers/closure/bingham_inversion.hpp"
#include "kinsph/solvers/closure/scaled_bessel.hpp"
#include "kinsph/solvers/spectral/gauss_legendre.hpp"

using namespace kinsph;

namespace {

struct DirectMoments {
  Eigen::Matrix3d uu = Eigen::Matrix3d::Zero();
  FourthMoment uuuu = FourthMoment::Zero();
};

// ∫ f exp(u·B·u) dA by Gauss–Legendre in cosθ and the trapezoid rule in φ (spectrally accurate
// for a periodic analytic integrand): 600 × 600 nodes resolve peaks of width 1/sqrt(2|B|) ≥ 0.06
// rad with more than 10 nodes each way. No frame, no Bessel functions: independent of the code.
DirectMoments direct_moments(const Eigen::Matrix3d& B) {
  constexpr int n = 600;
  const auto rule = spectral::gauss_legendre(n);
  const double top = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(B).eigenvalues().maxCoeff();
  DirectMoments m;
  double z = 0;
  for (int i = 0; i < n; ++i) {
    const double t = rule.x[i], st = std::sqrt(1.0 - t * t);
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / n;
      const Eigen::Vector3d u(st * std::cos(phi), st * std::sin(phi), t);
      const double w = rule.w[i] * std::exp(u.dot(B * u) - top);
      z += w;
      const Eigen::Matrix3d uu = u * u.transpose();
      m.uu += w * uu;
      for (int r = 0; r < 9; ++r)
        for (int c = 0; c < 9; ++c) m.uuuu(r, c) += w * uu(r / 3, r % 3) * uu(c / 3, c % 3);
    }
  }
  m.uu /= z;
  m.uuuu /= z;
  return m;
}

Eigen::Matrix3d rotation(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

TEST_CASE("scaled Bessel functions match the standard library's e^-x I_n(x)") {
  for (double x : {0.0, 1e-3, 0.5, 1.0, 3.0, 7.5, 12.0, 19.9, 20.0, 20.1, 30.0, 55.0, 120.0, 400.0}) {
    CAPTURE(x);
    const ScaledBessel s = scaled_bessel_i012(x);
    const double e = std::exp(-x);
    // Both sides are a few ulp of their own; 1e-13 relative bounds their sum with room. Relative
    // (scale 0): at x = 1e-3, I₂ ≈ x²/8 ≈ 1e-7, where Approx's default scale of 1 would make the
    // epsilon absolute; at x = 0, I₁ = I₂ = 0 exactly, compared with scale 1.
    const double scale = x == 0.0 ? 1.0 : 0.0;
    CHECK(s.i0 == doctest::Approx(std::cyl_bessel_i(0.0, x) * e).epsilon(1e-13).scale(scale));
    CHECK(s.i1 == doctest::Approx(std::cyl_bessel_i(1.0, x) * e).epsilon(1e-13).scale(scale));
    CHECK(s.i2 == doctest::Approx(std::cyl_bessel_i(2.0, x) * e).epsilon(1e-13).scale(scale));
  }
}

TEST_CASE("Bingham moments, the closure and the recovered B agree with direct integration to 1e-10") {
  const std::vector<Eigen::Vector3d> spectra = {
      {0.0, -2.0, -5.0},    // moderately ordered, biaxial
      {0.0, -0.1, -40.0},   // nearly a girdle in one plane
      {0.0, -30.0, -31.0},  // a sharp, nearly uniaxial peak
      {0.0, 0.0, -20.0},    // oblate: two equal eigenvalues
      {0.0, -1e-3, -2e-3},  // next to isotropy
      {0.0, -60.0, -90.0},  // sharp and biaxial
  };
  int c = 0;
  for (const auto& b : spectra) {
    CAPTURE(b.transpose());
    const Eigen::Matrix3d R = rotation(0.3 + c, 1.1 - 0.2 * c, 0.7 * c);
    ++c;
    const Eigen::Matrix3d B = R * b.asDiagonal() * R.transpose();
    const DirectMoments d = direct_moments(B);
    BinghamClosure closure;
    const FourthMoment t = closure.fourth_moment(d.uu);
    CHECK((t - d.uuuu).cwiseAbs().maxCoeff() < 1e-10);
    // B is defined up to a multiple of I; both have largest eigenvalue 0. The map ⟨uu⟩ → B
    // amplifies errors by the inverse Jacobian (~ 1/(⟨x⁴⟩ − ⟨x²⟩²) ~ 2b²), so B is held to
    // 1e-10 relative to 1 + 2|b|².
    CHECK((closure.last_b() - B).cwiseAbs().maxCoeff() < 1e-10 * (1.0 + 2.0 * b.squaredNorm()));
    // Moments in the frame of b directly.
    const BinghamMoments m = bingham_moments(b);
    const Eigen::Matrix3d uu_principal = R.transpose() * d.uu * R;
    for (int a = 0; a < 3; ++a) CHECK(std::abs(m.second(a) - uu_principal(a, a)) < 1e-12);
  }
}

TEST_CASE("the Bingham normalisation is exact at B = 0 and for a Watson distribution") {
  CHECK(bingham_moments(Eigen::Vector3d::Zero()).log_normalisation == doctest::Approx(std::log(4.0 * std::numbers::pi)).epsilon(1e-15));
  // Z(k) = 4π ∫_0^1 e^{k t²} dt: at k = −9 (an oblate Watson) by the erf closed form.
  const double k = 9.0;
  const double z = 4.0 * std::numbers::pi * std::sqrt(std::numbers::pi) * std::erf(std::sqrt(k)) / (2.0 * std::sqrt(k));
  CHECK(bingham_moments(Eigen::Vector3d(0.0, 0.0, -k)).log_normalisation == doctest::Approx(std::log(z)).epsilon(1e-14));
}

TEST_CASE("a warm start converges in fewer Newton steps than a cold one, to the same b") {
  const Eigen::Vector3d lambda(0.05, 0.15, 0.8);
  const BinghamFit cold = bingham_fit(lambda);
  const BinghamFit warm = bingham_fit(lambda + Eigen::Vector3d(1e-6, -1e-6, 0.0), cold.b);
  const BinghamFit again = bingham_fit(lambda + Eigen::Vector3d(1e-6, -1e-6, 0.0));
  CHECK(warm.iterations < cold.iterations);
  CHECK((warm.b - again.b).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("a second moment outside the open set is refused naming uu") {
  CHECK_THROWS_AS(bingham_fit(Eigen::Vector3d(0.0, 0.5, 0.5)), InvalidArgument);
  CHECK_THROWS_AS(bingham_fit(Eigen::Vector3d(0.2, 0.2, 0.2)), InvalidArgument);
  CHECK_THROWS_WITH(bingham_fit(Eigen::Vector3d(-0.1, 0.5, 0.6)), doctest::Contains("uu = "));
}
