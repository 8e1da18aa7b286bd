// Kernel shapes and their exact sphere integrals, checked against an independent adaptive
// Gauss–Kronrod quadrature in θ written here (not the library's closed forms or series).
#include <doctest/doctest.h>

#include "tests/quadrature_support.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/kernels/kernels.hpp"

using namespace kinsph;

namespace {

constexpr double pi = std::numbers::pi;

using kinsph_test::gauss_kronrod;

// ∫_0^{2h} K(q(θ)) g(θ) sinθ dθ, split at θ = h where the spline's third derivative jumps.
double polar_quadrature(KernelKind kind, double h, const std::function<double(double)>& g) {
  const auto k = [&](double theta) {
    switch (kind) {
      case KernelKind::cusp: return CuspKernel::value(theta / h);
      case KernelKind::spline: return SplineKernel::value(theta / h);
      case KernelKind::wendland: return WendlandKernel::value(2 * std::sin(0.5 * theta) / std::sin(h));
      case KernelKind::wendland_c4: return WendlandC4Kernel::value(2 * std::sin(0.5 * theta) / std::sin(h));
    }
    return 0.0;
  };
  const auto integrand = [&](double t) { return k(t) * g(t) * std::sin(t); };
  // The kernel mass is ≈ 0.2–0.3 h²; 1e-16 h² bounds the G7 error estimate at ~5e-16 relative.
  const double tol = 1e-16 * h * h;
  return gauss_kronrod(integrand, 0.0, h, tol) + gauss_kronrod(integrand, h, 2 * h, tol);
}

struct Reference {
  double normalisation, alpha, beta, mu4, a, b, c;
};

Reference reference(KernelKind kind, double h) {
  const double mass = polar_quadrature(kind, h, [](double) { return 1.0; });
  const auto avg = [&](const std::function<double(double)>& g) { return polar_quadrature(kind, h, g) / mass; };
  const auto s2 = [](double t) { return std::sin(t) * std::sin(t); };
  const auto c2 = [](double t) { return std::cos(t) * std::cos(t); };
  return {2 * pi * mass,
          avg(c2),
          0.5 * avg(s2),
          avg([&](double t) { return c2(t) * c2(t); }),
          avg([&](double t) { return (35 * c2(t) * c2(t) - 30 * c2(t) + 3) / 8; }),
          avg([&](double t) { return s2(t) * (4 - 5 * s2(t)) / 8; }),
          avg([&](double t) { return s2(t) * s2(t) / 8; })};
}

const std::vector<double>& widths() {
  static const std::vector<double> h{1e-3, 2e-3, 5e-3, 0.01, 0.03, 0.1, 0.2, 0.35, 0.5, 0.6, 0.7,
                                     std::nextafter(kernel_series_switch_width, 0.0), kernel_series_switch_width,
                                     0.9, 1.0, 1.2, 1.4, 1.5, 0.5 * pi};
  return h;
}

constexpr KernelKind all_kinds[] = {KernelKind::cusp, KernelKind::spline, KernelKind::wendland,
                                    KernelKind::wendland_c4};

double relative(double value, double ref) { return std::abs(value - ref) / std::abs(ref); }

}  // namespace

TEST_CASE("the Gauss-Kronrod oracle integrates what it must exactly") {
  // K15 is exact to degree 22: ∫_0^1 x^22 = 1/23; and a transcendental check, ∫_0^π sin = 2.
  CHECK(gauss_kronrod([](double t) { return std::pow(t, 22); }, 0, 1, 1e-18) ==
        doctest::Approx(1.0 / 23).epsilon(1e-15));
  CHECK(gauss_kronrod([](double t) { return std::sin(t); }, 0, pi, 1e-17) ==
        doctest::Approx(2.0).epsilon(1e-15));
}

TEST_CASE("kernel names parse and print, unknown names throw InvalidArgument(kernel)") {
  for (KernelKind k : all_kinds) CHECK(parse_kernel_kind(to_string(k)) == k);
  try {
    parse_kernel_kind("gauss");
    FAIL("no throw");
  } catch (const InvalidArgument& e) {
    CHECK(e.parameter() == "kernel");
  }
}

TEST_CASE("kernel shapes: Eq. 12/13 values, compact support, continuity") {
  CHECK(CuspKernel::value(0.0) == 1.0);
  CHECK(SplineKernel::value(0.0) == 1.0);
  CHECK(SplineKernel::value(1.0) == 0.25);
  CHECK(WendlandKernel::value(0.0) == 1.0);
  // Eq. 13 as printed: 1 − (3/2)(x − x²/2 + x³/12).
  for (double q = 0.0; q <= 2.0; q += 0.125)
    CHECK(CuspKernel::value(q) == doctest::Approx(1 - 1.5 * (q - q * q / 2 + q * q * q / 12)).epsilon(1e-15));
  // Eq. 12 as printed (the library evaluates the equivalent B-spline form), and Wendland's formula.
  for (double q = 0.0; q < 2.0; q += 1.0 / 64) {
    const double eq12 = q <= 1.0 ? 1 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2 - q) * (2 - q) * (2 - q);
    const double eq12_slope = q <= 1.0 ? -3 * q + 2.25 * q * q : -0.75 * (2 - q) * (2 - q);
    CHECK(std::abs(SplineKernel::value(q) - eq12) <= 4e-16);
    CHECK(std::abs(SplineKernel::derivative(q) - eq12_slope) <= 1e-15);
    CHECK(std::abs(WendlandKernel::value(q) - std::pow(1 - q / 2, 4) * (1 + 2 * q)) <= 1e-15);
    CHECK(std::abs(CuspKernel::derivative_off_centre(q) + 1.5 * (1 - q / 2) * (1 - q / 2)) <= 1e-15);
  }
  for (double q : {2.0, 2.5, 10.0}) {
    CHECK(CuspKernel::value(q) == 0.0);
    CHECK(SplineKernel::value(q) == 0.0);
    CHECK(WendlandKernel::value(q) == 0.0);
    CHECK(CuspKernel::derivative(q) == 0.0);
    CHECK(SplineKernel::derivative(q) == 0.0);
    CHECK(WendlandKernel::derivative(q) == 0.0);
    CHECK(WendlandC4Kernel::value(q) == 0.0);
    CHECK(WendlandC4Kernel::derivative(q) == 0.0);
  }
  // Wendland C4 (Wendland 1995, ψ_{3,2}(r) = (1 − r)⁶(35r² + 18r + 3)/3 at r = q/2): the
  // formula, and its slope against a central difference (error ≤ (δ²/6) max|K'''| = 2.1e-8 at
  // δ = 1e-4, max|K'''| ≈ 12.6 on [0, 2]; rounding 1e-16/δ ≈ 1e-12).
  CHECK(WendlandC4Kernel::value(0.0) == 1.0);
  for (double q = 0.0; q < 2.0; q += 1.0 / 64) {
    const double r = q / 2;
    CHECK(std::abs(WendlandC4Kernel::value(q) - std::pow(1 - r, 6) * (35 * r * r + 18 * r + 3) / 3) <= 1e-15);
    const double d = 1e-4;
    const double fd = (WendlandC4Kernel::value(q + d) - WendlandC4Kernel::value(q - d)) / (2 * d);
    if (q > d) CHECK(std::abs(WendlandC4Kernel::derivative(q) - fd) <= 2.2e-8);
  }
  // At the edge K(2 − ε) = (56/3)(ε/2)⁶ (1 + O(ε)) and K'(2 − ε) = −56 (ε/2)⁵ (1 + O(ε)); as ratios,
  // since the values (~1e-19, ~1e-15) are far below Approx's default scale of 1.
  const double eps = 1e-3, e2 = eps / 2;
  CHECK(WendlandC4Kernel::value(2.0 - eps) / (56.0 / 3 * std::pow(e2, 6)) == doctest::Approx(1.0).epsilon(5 * eps));
  CHECK(WendlandC4Kernel::derivative(2.0 - eps) / (-56 * std::pow(e2, 5)) == doctest::Approx(1.0).epsilon(5 * eps));
  // Spline joint: value and slope agree from both sides to rounding.
  const double below = std::nextafter(1.0, 0.0);
  CHECK(SplineKernel::value(below) == doctest::Approx(SplineKernel::value(1.0)).epsilon(1e-15));
  CHECK(SplineKernel::derivative(below) == doctest::Approx(SplineKernel::derivative(1.0)).epsilon(1e-15));
  // §5.1: the cusp kernel's slope at the centre is defined as 0; the spline's vanishes anyway.
  CHECK(CuspKernel::derivative(0.0) == 0.0);
  CHECK(CuspKernel::derivative_off_centre(0.0) == -1.5);
  CHECK(SplineKernel::derivative(0.0) == 0.0);
}

TEST_CASE("kernel derivatives match central finite differences") {
  // Central difference with step d: truncation d²|K'''|/6 ≤ 1e-10·(3/4·... ≤ 6) ≈ 1e-10, rounding
  // ~eps/d ≈ 2e-11; tolerance 1e-8 absolute. Points avoid q = 0, 1, 2 where K''' jumps.
  const double d = 1e-5;
  for (double q = 0.01; q < 1.99; q += 0.0123) {
    if (std::abs(q - 1.0) < 2 * d) continue;
    const auto fd = [&](auto kernel) { return (kernel.value(q + d) - kernel.value(q - d)) / (2 * d); };
    CHECK(std::abs(CuspKernel::derivative(q) - fd(CuspKernel{})) <= 1e-8);
    CHECK(std::abs(SplineKernel::derivative(q) - fd(SplineKernel{})) <= 1e-8);
    CHECK(std::abs(WendlandKernel::derivative(q) - fd(WendlandKernel{})) <= 1e-8);
  }
}

TEST_CASE("cusp kernel: |K'| grows monotonically toward the centre (paper Fig. 2), spline's does not") {
  double previous = std::abs(CuspKernel::derivative(1.999));
  for (double q = 1.99; q > 0.0; q -= 0.01) {
    const double slope = std::abs(CuspKernel::derivative(q));
    CHECK(slope > previous);
    previous = slope;
  }
  CHECK(std::abs(CuspKernel::derivative(1e-12)) == doctest::Approx(1.5).epsilon(1e-11));
  // The spline's slope peaks at q = 2/3 and falls toward 0 (the cause of clustering, §5.1).
  CHECK(std::abs(SplineKernel::derivative(2.0 / 3.0)) > std::abs(SplineKernel::derivative(0.3)));
}

TEST_CASE("integral of W dA is 1 and the moments match quadrature, on both sides of the series switch") {
  // Tolerances: the oracle is good to ~1e-16 relative (tol 1e-17 of the mass, K15 exact for the
  // near-polynomial integrands), the library to ≲ 5e-15 (measured against 32-digit references),
  // so 1e-12 leaves a margin of 200 (and is the requirement).
  for (KernelKind kind : all_kinds) {
    for (double h : widths()) {
      const std::string name = to_string(kind);
      CAPTURE(name);
      CAPTURE(h);
      const Reference ref = reference(kind, h);
      const KernelMoments m = kernel_moments(kind, h);
      CHECK(std::abs(ref.normalisation / kernel_normalisation(kind, h) - 1.0) <= 1e-12);
      CHECK(m.normalisation == kernel_normalisation(kind, h));
      CHECK(relative(kernel_second_moment(kind, h), ref.alpha) <= 1e-12);
      CHECK(relative(kernel_transverse_second_moment(kind, h), ref.beta) <= 1e-12);
      CHECK(relative(kernel_fourth_moment(kind, h), ref.mu4) <= 1e-12);
      const AxisymmetricFourthMoment f = kernel_fourth_moment_coefficients(kind, h);
      // a = ⟨P₄⟩ changes sign (spline, h ≈ 1.3), so it is measured against μ4 = a + 6b + 3c, the
      // size of the terms it is combined with; b and c are single-signed here and fully relative.
      CHECK(std::abs(f.a - ref.a) <= 1e-12 * std::max(std::abs(ref.a), ref.mu4));
      CHECK(relative(f.b, ref.b) <= 1e-12);
      CHECK(relative(f.c, ref.c) <= 1e-12);
      CHECK(m.alpha + 2 * m.beta == doctest::Approx(1.0).epsilon(1e-15));
      // The α, β-only path (3 of the 7 integrals) against the full evaluation: same sums,
      // truncated independently, so equal to the series' 1e-18 stopping rule plus rounding.
      const SecondMoments sm = kernel_second_moments(kind, h);
      CHECK(relative(sm.alpha, m.alpha) <= 1e-14);
      CHECK(relative(sm.beta, m.beta) <= 1e-14);
    }
  }
}

TEST_CASE("the fourth-moment tensor contracts to the second moment and has the right components") {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  Eigen::Vector3d e1 = n.unitOrthogonal();
  for (KernelKind kind : all_kinds) {
    for (double h : {0.05, 0.6, 1.3}) {
      const KernelMoments m = kernel_moments(kind, h);
      const FourthMoment t = axisymmetric_fourth_moment(m.fourth, n);
      Eigen::Matrix3d contracted = Eigen::Matrix3d::Zero();
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c) contracted(a, b) += t(3 * a + b, 3 * c + c);
      const Eigen::Matrix3d expected =
          m.alpha * n * n.transpose() + m.beta * (Eigen::Matrix3d::Identity() - n * n.transpose());
      CHECK((contracted - expected).cwiseAbs().maxCoeff() <= 1e-15);
      // Components in the frame (n, e1): T(nnnn) = μ4, T(nn e1e1) = (α − μ4)/2 = ⟨cos²sin²⟩/2, T(e1⁴) = 3c.
      const auto component = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
        double s = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c)
              for (int d = 0; d < 3; ++d) s += t(3 * a + b, 3 * c + d) * p[a] * p[b] * q[c] * q[d];
        return s;
      };
      CHECK(component(n, n) == doctest::Approx(m.mu4).epsilon(1e-14));
      CHECK(component(n, e1) == doctest::Approx(0.5 * (m.alpha - m.mu4)).epsilon(1e-12));
      CHECK(component(e1, e1) == doctest::Approx(3 * m.fourth.c).epsilon(1e-12));
      CHECK(t.isApprox(t.transpose(), 1e-15));  // (ab) ↔ (cd) symmetry
    }
  }
}

TEST_CASE("small-h limits: the flat-plane normalisations and α → 1 − h²·const") {
  // As h → 0 the cap is flat: A = 2π h² ∫_0^2 K(q) q dq (1 + O(h²)), so at h = 1e-4 the relative
  // deviation is ~h² = 1e-8. Cusp: ∫_0^2 (1 − q/2)³ q dq = 1/5. Wendland: exactly (4π/7) sin²h.
  const double h = 1e-4;
  // Ratios: doctest::Approx's default scale of 1 would make a relative epsilon absolute here,
  // where the values are ~1e-8.
  CHECK(kernel_normalisation(KernelKind::cusp, h) / (2 * pi / 5 * h * h) == doctest::Approx(1.0).epsilon(1e-8));
  CHECK(kernel_normalisation(KernelKind::wendland, h) / (4 * pi / 7 * std::sin(h) * std::sin(h)) ==
        doctest::Approx(1.0).epsilon(1e-15));
  // C4: ∫_0^2 (1 − q/2)⁶(1 + 3q + 35q²/12) q dq = 1/14 + 2/21 + 1/18 = 2/9 (Beta integrals).
  CHECK(kernel_normalisation(KernelKind::wendland_c4, h) / (4 * pi / 9 * std::sin(h) * std::sin(h)) ==
        doctest::Approx(1.0).epsilon(1e-15));
  // Spline: ∫_0^1 (1 − 1.5q² + .75q³) q + ∫_1^2 (2 − q)³ q/4 = (1/2 − 3/8 + 3/20) + 3/40 = 7/20 → A ≈ 2π·0.35 h².
  CHECK(kernel_normalisation(KernelKind::spline, h) / (2 * pi * 0.35 * h * h) == doctest::Approx(1.0).epsilon(1e-8));
}

TEST_CASE("widths outside (0, pi/2] throw InvalidArgument(h)") {
  for (double h : {0.0, -0.1, 0.5 * pi + 1e-9, 2.0, std::nan("")}) {
    for (KernelKind kind : all_kinds) {
      try {
        kernel_moments(kind, h);
        FAIL("no throw");
      } catch (const InvalidArgument& e) {
        CHECK(e.parameter() == "h");
      }
      CHECK_THROWS_AS(kernel_normalisation(kind, h), InvalidArgument);
    }
  }
}
