// The adaptive width rule of §5.4 against its defining conditions and the estimator itself.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "kinsph/kernels/adaptive_width.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/kernels/kernel_integrals.hpp"
#include "kinsph/search/cell_list_search.hpp"
#include "test_density_support.hpp"

using namespace kinsph;

TEST_CASE("the rule meets h(psi_iso) = H and h(psi_min) = pi/4 and is monotone") {
  for (KernelKind kind : {KernelKind::cusp, KernelKind::spline, KernelKind::wendland, KernelKind::wendland_c4}) {
    for (double H : {0.15, 0.354, 0.6}) {
      const AdaptiveWidthRule rule(kind, H, 289);
      CHECK(rule.h_max == std::numbers::pi / 4);
      CHECK(rule.psi_iso == doctest::Approx(1.0 / (4.0 * std::numbers::pi)).epsilon(1e-15));
      // Two roundings in C1, C2 and one in the square root: a few ulp.
      CHECK(rule.width(rule.psi_iso) == doctest::Approx(H).epsilon(1e-14));
      CHECK(rule.width(rule.psi_min) == doctest::Approx(rule.h_max).epsilon(1e-14));
      CHECK(rule.width(0.5 * rule.psi_min) == rule.h_max);  // clamped
      CHECK(rule.width(rule.C2 - 1.0) == rule.h_max);       // below the pole of the formula
      CHECK(rule.width(std::nan("")) == rule.h_max);
      double last = rule.h_max;
      for (double psi = rule.psi_min; psi < 100.0; psi *= 1.3) {
        const double h = rule.width(psi);
        CHECK(h <= last);
        CHECK(h > 0.0);
        // The formula itself, away from the clamp.
        if (h < rule.h_max) CHECK(h == doctest::Approx(1.0 / std::sqrt(rule.C1 * (psi - rule.C2))).epsilon(1e-15));
        last = h;
      }
    }
  }
}

TEST_CASE("psi_min is the density a lone particle gives itself at h_max, for N particles") {
  for (KernelKind kind : {KernelKind::cusp, KernelKind::spline, KernelKind::wendland, KernelKind::wendland_c4}) {
    ParticleStore lone(1);
    lone.x[0] = 0.6, lone.y[0] = 0.0, lone.z[0] = 0.8;
    lone.set_uniform_width(std::numbers::pi / 4);
    test::AllPairsSearch search;
    search.build(lone);
    DensityEstimator est(kind);
    est.prepare(lone);
    est.density(search, lone);
    const std::size_t n = 500;
    const AdaptiveWidthRule rule(kind, 0.4, n);
    // The estimate's 1/(2N) for N = 1 vs N = 500: ψ_min scales as 1/N.
    CHECK(rule.psi_min == doctest::Approx(lone.psi[0] / n).epsilon(1e-14));
  }
}

TEST_CASE("invalid parameters are refused") {
  CHECK_THROWS_AS(AdaptiveWidthRule(KernelKind::cusp, 0.0, 100), InvalidArgument);
  CHECK_THROWS_AS(AdaptiveWidthRule(KernelKind::cusp, 0.79, 100), InvalidArgument);
  CHECK_THROWS_AS(AdaptiveWidthRule(KernelKind::cusp, -0.1, 100), InvalidArgument);
  CHECK_THROWS_AS(AdaptiveWidthRule(KernelKind::cusp, 0.3, 0), InvalidArgument);
  CHECK_THROWS_AS(AdaptiveWidthRule(KernelKind::cusp, 0.3, 1), InvalidArgument);  // ψ_min > ψ_iso
  CHECK_NOTHROW(AdaptiveWidthRule(KernelKind::cusp, std::numbers::pi / 4, 100));
  const AdaptiveWidthRule widest(KernelKind::cusp, std::numbers::pi / 4, 100);
  CHECK(widest.width(1.0) == widest.h_max);  // H = h_max: the rule is constant
}

TEST_CASE("apply_adaptive_widths sets h and cos(2h); the fixed mode keeps H") {
  ParticleStore s;
  test::sample_uniform(s, 1000, 3);
  for (std::size_t i = 0; i < s.size(); ++i) s.psi[i] = 0.01 + 0.001 * static_cast<double>(i);
  const AdaptiveWidthRule rule(KernelKind::cusp, 0.3, s.size());
  apply_adaptive_widths(rule, s);
  for (std::size_t i = 0; i < s.size(); ++i) {
    REQUIRE(s.h()[i] == rule.width(s.psi[i]));
    REQUIRE(s.cos_support()[i] == std::cos(2.0 * s.h()[i]));
  }
  apply_adaptive_widths(AdaptiveWidthRule::fixed(KernelKind::cusp, 0.3, s.size()), s);
  for (std::size_t i = 0; i < s.size(); ++i) REQUIRE(s.h()[i] == 0.3);
}

// For a uniform state the pilot density fluctuates about ψ_iso with relative spread
// σ ≈ sqrt(∫W²dA / (2N))/ψ_iso (≈ 0.07 here): the widths settle within a few σ·H/2 of H
// (dh/h = −dψ/(2ψ) near ψ_iso, to first order), and their mean within σ²-order of H.
TEST_CASE("refined adaptive widths of a uniform state stay near H") {
  ParticleStore s;
  test::sample_uniform(s, 20000, 5);
  s.set_uniform_width(0.3);
  const AdaptiveWidthRule rule(KernelKind::cusp, 0.3, s.size());
  CellListSearch search;
  refine_adaptive_widths(rule, DensityEstimator(KernelKind::cusp), search, s, 2);
  double mean = 0.0;
  for (double h : s.h()) mean += h;
  mean /= static_cast<double>(s.size());
  CHECK(mean == doctest::Approx(0.3).epsilon(0.02).scale(0));
  for (double h : s.h()) REQUIRE(std::abs(h - 0.3) < 0.3 * 0.5 * 5 * 0.07);
}
