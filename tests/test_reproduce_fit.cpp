// The arithmetic behind Fig. 6 and the §5.2 convergence tool, checked against data whose answer
// is known exactly; and the shear-regime classifier on synthetic director histories.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "tools/reproduce/reproduce_fit.hpp"
#include "tools/reproduce/reproduce_regime.hpp"
// The command-line tools are an executable, not a library: their pure helpers are compiled into
// this test directly.
#include "tools/reproduce/reproduce_fit.cpp"
#include "tools/reproduce/reproduce_regime.cpp"

using namespace kinsph;
using namespace kinsph::cli;

TEST_CASE("optimal_width recovers the crossing of a linear S(H) exactly") {
  // S(H) = 0.9 − 0.2 (H − 0.61): S = S_exact at H = 0.61; linear interpolation is exact on a line,
  // so only rounding remains (a few ulp of the inputs).
  std::vector<double> H, S;
  for (double h = 0.45; h < 0.78; h += 0.04) {
    H.push_back(h);
    S.push_back(0.9 - 0.2 * (h - 0.61));
  }
  bool root = false;
  CHECK(optimal_width(H, S, 0.9, &root) == doctest::Approx(0.61).epsilon(1e-13));
  CHECK(root);
}

TEST_CASE("optimal_width without a crossing finds the vertex of a parabolic miss") {
  // S − S_exact = 0.01 + 3 (H − 0.637)² never changes sign; the parabola through any three
  // samples of a parabola is the parabola itself, so the vertex 0.637 comes back exactly.
  std::vector<double> H, S;
  for (double h = 0.45; h < 0.78; h += 0.04) {
    H.push_back(h);
    S.push_back(0.8 + 0.01 + 3 * (h - 0.637) * (h - 0.637));
  }
  bool root = true;
  CHECK(optimal_width(H, S, 0.8, &root) == doctest::Approx(0.637).epsilon(1e-10));
  CHECK_FALSE(root);
  // A minimum at the end of the grid is clamped to it.
  std::vector<double> S_edge;
  for (double h : H) S_edge.push_back(0.8 + 0.01 + (h - 0.2));
  CHECK(optimal_width(H, S_edge, 0.8) == H.front());
  CHECK_THROWS_AS(optimal_width(std::vector<double>{0.5}, std::vector<double>{0.8}, 0.8), InvalidArgument);
  CHECK_THROWS_AS(optimal_width(std::vector<double>{0.5, 0.4}, std::vector<double>{0.8, 0.9}, 0.8), InvalidArgument);
}

TEST_CASE("fit_power_law returns k and c of exact power-law data") {
  std::vector<double> N = {129, 289, 513, 801, 1153}, H;
  for (double n : N) H.push_back(0.734 / std::pow(n, 0.022));
  const PowerLaw fit = fit_power_law(N, H);
  // Exact data: the least-squares line through exact points is that line (rounding only).
  CHECK(fit.k == doctest::Approx(0.734).epsilon(1e-12));
  CHECK(fit.c == doctest::Approx(0.022).epsilon(1e-10));
  CHECK_THROWS_AS(fit_power_law(std::vector<double>{100, 100}, std::vector<double>{0.5, 0.6}), InvalidArgument);
  CHECK_THROWS_AS(fit_power_law(std::vector<double>{100, -1}, std::vector<double>{0.5, 0.6}), InvalidArgument);
}

TEST_CASE("the paper's estimator is exact when the error follows eps = C N^(-2/9)") {
  // ε² = C/N^(4/9) (Eq. 15) means ε ∝ N^(−2/9); with N₂ = 2^(9/4) N₁ exactly, ε₂ = ε₁/√2 and
  // 3.414… (q₁ − q₂) = ε₁ to rounding.
  const double q_true = 0.8468, C = 0.37;
  for (double N1 : {129.0, 289.0, 1000.0}) {
    const double N2 = std::pow(2.0, 9.0 / 4.0) * N1;
    const double q1 = q_true + C * std::pow(N1, -2.0 / 9.0), q2 = q_true + C * std::pow(N2, -2.0 / 9.0);
    CHECK(estimated_error(q1, q2) == doctest::Approx(q1 - q_true).epsilon(1e-12));
  }
  CHECK(kPaperEstimatorFactor == doctest::Approx(1.0 / (1.0 - 1.0 / std::sqrt(2.0))).epsilon(1e-15));
  // Rounding N₂ to a whole count moves the ratio by < 0.5/N₂ relative, so the estimate by
  // a relative ≈ (2/9)·0.5/N₂·factor — under 1e-3 for N₁ ≥ 129.
  const double N1 = 129, N2 = refined_count(N1);
  CHECK(N2 == 614);
  const double q1 = q_true + C * std::pow(N1, -2.0 / 9.0), q2 = q_true + C * std::pow(N2, -2.0 / 9.0);
  CHECK(estimated_error(q1, q2) == doctest::Approx(q1 - q_true).epsilon(1e-3).scale(0));
}

TEST_CASE("refined_width scales h as N^(-1/9)") {
  CHECK(refined_width(0.6, 100, 100 * std::pow(2.0, 9.0 / 4.0)) == doctest::Approx(0.6 / std::pow(2.0, 0.25)).epsilon(1e-14));
  CHECK(refined_width(0.5, 289, 289) == 0.5);
}

TEST_CASE("director_angle_degrees folds n and -n to the same angle in [0, 180)") {
  for (double deg : {-80.0, -30.0, 0.0, 10.0, 45.0, 89.0, 91.0, 179.0}) {
    const double a = deg * std::numbers::pi / 180;
    const Eigen::Vector3d n(std::cos(a), std::sin(a), 0);
    // A uniaxial ⟨uu⟩ with director n: 0.1 I + 0.7 n n (largest eigenvector n).
    const Eigen::Matrix3d uu = 0.1 * Eigen::Matrix3d::Identity() + 0.7 * n * n.transpose();
    CHECK(director_angle_degrees(uu) == doctest::Approx(deg < 0 ? deg + 180 : deg).epsilon(1e-9));
  }
}

TEST_CASE("shear_regime tells tumbling, wagging and aligning directors apart") {
  std::vector<double> t, tumble, wag, align, settle;
  for (int k = 0; k <= 400; ++k) {
    const double s = 0.025 * k;
    t.push_back(s);
    double a = std::fmod(40.0 * s + 90.0, 180.0) - 90.0;  // turning at 40°/unit time, folded
    tumble.push_back(a <= -90 ? a + 180 : a);
    wag.push_back(20 + 15 * std::sin(3 * s));
    align.push_back(12.0);
    settle.push_back(12.0 + 30 * std::exp(-2 * s));  // monotone approach: never reverses
  }
  CHECK(shear_regime(t, tumble, 5) == "tumbling");
  CHECK(shear_regime(t, wag, 5) == "wagging");
  CHECK(shear_regime(t, align, 5) == "aligning");
  CHECK(shear_regime(t, settle, 0) == "aligning");
  CHECK(shear_regime(t, align, 100) == "unknown");
}

TEST_CASE("parabola_vertex is exact for a parabola, even at late, closely spaced times") {
  // y = 2 − 3 (x − 1000.123)² through x = 1000, 1000.1, 1000.2: the vertex comes back to the
  // rounding of the inputs (ulp(1000) ≈ 1.1e-13); x² = 10⁶ would cost six digits here.
  auto y = [](double x) { return 2 - 3 * (x - 1000.123) * (x - 1000.123); };
  const ParabolaVertex v = parabola_vertex(1000.0, y(1000.0), 1000.1, y(1000.1), 1000.2, y(1000.2));
  CHECK(v.x == doctest::Approx(1000.123).epsilon(1e-14));
  CHECK(v.curvature == doctest::Approx(-3).epsilon(1e-9));
}

TEST_CASE("interpolated_maxima finds the peaks of parabolic arcs exactly, and only after t_from") {
  // A periodic chain of parabolic arcs, peaks at 0.31 + 0.637 m: the 3-point parabola through any
  // peak sample and its neighbours lies on one arc (spacing 0.05 ≪ half a period), so each peak
  // is exact to rounding, and so is the period.
  const double period = 0.637, phase = 0.31;
  std::vector<double> t, y;
  for (int k = 0; k <= 200; ++k) {
    t.push_back(0.05 * k);
    const double s = std::remainder(t.back() - phase, period);  // offset from the nearest peak
    y.push_back(1 - s * s);
  }
  const std::vector<double> m = interpolated_maxima(t, y, 0.5);
  REQUIRE(m.size() == 15);  // peaks at 0.947 … 9.865; the one at 0.31 lies before t_from
  for (std::size_t i = 0; i < m.size(); ++i) CHECK(m[i] == doctest::Approx(phase + period * (i + 1)).epsilon(1e-13));
  CHECK(mean_period(m) == doctest::Approx(period).epsilon(1e-13));
  CHECK(interpolated_maxima(t, y, 0.0).size() == 16);
  CHECK(mean_period({}) == 0.0);
  CHECK(mean_period({1.5}) == 0.0);
  CHECK_THROWS_AS(interpolated_maxima({0.0, 0.1, 0.1}, {0.0, 1.0, 0.0}, 0.0), InvalidArgument);
  CHECK_THROWS_AS(interpolated_maxima({0.0, 0.1}, {0.0}, 0.0), InvalidArgument);
}

namespace {

// Largest error of the interpolated maxima of y(t) = cos ωt + b cos(2ωt + 0.7) sampled every h
// over 40 time units, against the true maxima (Newton on y' from each estimate), and the
// leading-term bound of the error, |y'''/y''| h²/6 (symmetric peaks, b = 0: ω² h³/12).
struct PeakError {
  double error = 0, bound = 0;
};

PeakError peak_error(double h, double b) {
  const double w = 2 * std::numbers::pi / 0.637;
  auto d1 = [&](double x) { return -w * std::sin(w * x) - 2 * b * w * std::sin(2 * w * x + 0.7); };
  auto d2 = [&](double x) { return -w * w * std::cos(w * x) - 4 * b * w * w * std::cos(2 * w * x + 0.7); };
  auto d3 = [&](double x) { return w * w * w * std::sin(w * x) + 8 * b * w * w * w * std::sin(2 * w * x + 0.7); };
  std::vector<double> t, y;
  for (int k = 0; k * h <= 40; ++k) {
    t.push_back(k * h);
    y.push_back(std::cos(w * t.back()) + b * std::cos(2 * w * t.back() + 0.7));
  }
  PeakError out;
  for (const double m : interpolated_maxima(t, y, 0.0)) {
    double p = m;
    for (int it = 0; it < 30; ++it) p -= d1(p) / d2(p);
    out.error = std::max(out.error, std::abs(m - p));
    out.bound = b == 0 ? w * w * h * h * h / 12 : std::max(out.bound, std::abs(d3(p) / d2(p)) * h * h / 6);
  }
  return out;
}

}  // namespace

TEST_CASE("interpolated_maxima is second order in the spacing, third order for symmetric peaks") {
  // Leading terms (Taylor about the peak, middle sample at offset d, |d| ≤ h/2): the vertex errs
  // by −(y'''/y'')(h²/6 − d²/2) in general and by d (y''''/y'')(d²/3 + h²/12) ≤ ω² h³/12 when
  // y''' = 0 at the peak. The remainder is one order higher: ~1 % of the bound at h = 1/160.
  const PeakError coarse = peak_error(0.0125, 0.3), fine = peak_error(0.00625, 0.3);
  CAPTURE(coarse.error);
  CAPTURE(fine.error);
  CHECK(std::log2(coarse.error / fine.error) == doctest::Approx(2).epsilon(0.1));
  CHECK(fine.error <= 1.05 * fine.bound);
  const PeakError sym_coarse = peak_error(0.0125, 0.0), sym_fine = peak_error(0.00625, 0.0);
  CHECK(std::log2(sym_coarse.error / sym_fine.error) == doctest::Approx(3).epsilon(0.1));
  CHECK(sym_fine.error <= sym_fine.bound);
}
