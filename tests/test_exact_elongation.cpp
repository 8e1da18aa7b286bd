// Watson moments and the exact elongational steady states, against an independent adaptive
// Gauss–Kronrod quadrature written here and the check values of method.md.
#include <doctest/doctest.h>

#include "tests/quadrature_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/exact_elongation.hpp"
#include "kinsph/core/watson.hpp"
#include "tests/invalid_argument_support.hpp"

using namespace kinsph;

namespace {

constexpr double pi = std::numbers::pi;

using kinsph_test::gauss_kronrod;

// ⟨g(t)⟩ under ∝ e^{κt²} on [0, 1]. For κ > 0 in w = 1 − t, integrating e^{−κw(2 − w)} so that
// nothing overflows and the nodes near the peak at t = 1 keep their relative precision; for κ ≤ 0
// e^{κt²} in t. The mass is ≳ min(1, 1/(2|κ|))/2, so 1e-17 of that asks for ~2e-17 relative.
struct QuadratureMoment {
  double log_mass, mean;
};
QuadratureMoment watson_quadrature(double kappa, const std::function<double(double)>& g) {
  const bool in_w = kappa > 0;
  const auto weight = [&](double x) { return in_w ? std::exp(-kappa * x * (2 - x)) : std::exp(kappa * x * x); };
  const auto t_of = [&](double x) { return in_w ? 1 - x : x; };
  const double tol = 1e-17 * std::min(1.0, 0.5 / std::abs(kappa));
  // The mass sits within 1/κ of w = 0 (κ > 0) or 1/√|κ| of t = 0 (κ < 0): break the interval at
  // multiples of that width so that no panel can miss the peak between its nodes.
  std::vector<double> breaks{0.0, 1.0};
  const double width = in_w ? 1.0 / kappa : 1.0 / std::sqrt(std::abs(kappa));
  for (double m : {1.0, 10.0, 100.0})
    if (m * width < 1.0) breaks.push_back(m * width);
  std::sort(breaks.begin(), breaks.end());
  const auto integrate = [&](const std::function<double(double)>& f) {
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) sum += gauss_kronrod(f, breaks[i], breaks[i + 1], tol);
    return sum;
  };
  const double m = integrate(weight);
  const double n = integrate([&](double x) { return g(t_of(x)) * weight(x); });
  return {(in_w ? kappa : 0.0) + std::log(m), n / m};
}
double p2_of(double t) { return 1.5 * t * t - 0.5; }
double p4_of(double t) { return (35 * t * t * t * t - 30 * t * t + 3) / 8; }

// The fold of the rest branch (Pe = 0), from 30-digit arithmetic: below it only s = 0 exists.
constexpr double nematic_spinodal_U = 4.48765759765557100694;

}  // namespace

TEST_CASE("Watson <P2>, <P4>, log Z against quadrature, on both sides of the |kappa| = 50 switch") {
  for (double kappa : {-1e4, -1000.0, -50.001, -50.0, -49.999, -7.0, -1.0, -0.01, 0.01, 1.0, 7.0, 49.999, 50.0,
                       50.001, 1000.0, 1e4}) {
    CAPTURE(kappa);
    const QuadratureMoment p2 = watson_quadrature(kappa, p2_of), p4 = watson_quadrature(kappa, p4_of);
    // Library ≲ 1e-15 (series/asymptotics, measured against 40-digit references), oracle ~1e-16:
    // 1e-13 relative. P₄ crosses zero near κ ≈ −6: there it is held to 1e-13 of its O(1) terms.
    CHECK(std::abs(watson_p2(kappa) - p2.mean) <= 1e-13 * std::abs(p2.mean));
    CHECK(std::abs(watson_p4(kappa) - p4.mean) <= 1e-13 * std::max(std::abs(p4.mean), 0.1));
    CHECK(watson_log_normalisation(kappa) == doctest::Approx(std::log(4 * pi) + p2.log_mass).epsilon(1e-14));
  }
}

TEST_CASE("Watson near kappa = 0 keeps every digit: <P2> = 2k/15 + 4k^2/315 + O(k^3), <P4> = 4k^2/315 (1 + O(k))") {
  for (double kappa : {1e-8, -1e-8, 1e-12, -1e-12}) {
    // Relative remainders: O(κ²) ≤ 1e-16 for P₂, O(κ) ≤ 1e-8 for P₄ (scale 0: relative, since the
    // values are 1e-26 … 1e-9 and Approx's default scale of 1 would make the epsilon absolute).
    CHECK(watson_p2(kappa) == doctest::Approx(2 * kappa / 15 + 4 * kappa * kappa / 315).epsilon(1e-15).scale(0));
    CHECK(watson_p4(kappa) == doctest::Approx(4 * kappa * kappa / 315).epsilon(2e-8).scale(0));
  }
  CHECK(watson_p2(0.0) == 0.0);
  CHECK(watson_p4(0.0) == 0.0);
  CHECK(watson_normalisation(0.0) == doctest::Approx(4 * pi).epsilon(1e-15));
}

TEST_CASE("Watson density integrates to 1 over the sphere") {
  for (double kappa : {-300.0, -3.0, 0.0, 3.0, 300.0}) {
    const double scale = std::min(1.0, 1.0 / std::sqrt(std::abs(kappa) + 1e-300));
    const double integral = 2 * pi * gauss_kronrod([&](double c) { return watson_density(kappa, c); }, -1, 1, 1e-17 * scale);
    CHECK(integral == doctest::Approx(1.0).epsilon(1e-13));
  }
  CHECK(watson_density(2.0, 1.0 + 1e-14) == watson_density(2.0, 1.0));  // rounding overshoot is clamped
}

TEST_CASE("exact elongation: the check values of method.md to 1e-12") {
  CHECK(std::abs(elongation_steady_state(7.5, 2.0).S - 0.877625452621740) <= 1e-12);
  CHECK(std::abs(elongation_steady_state(8.0, 0.0).S - 0.840634306486571) <= 1e-12);
  CHECK(std::abs(elongation_steady_state(8.0, 0.2).S - 0.846912379550300) <= 1e-12);
}

TEST_CASE("every branch is self-consistent by quadrature, none is missed, and psi integrates to 1") {
  struct Case {
    double U, Pe;
    std::size_t branches;
  };
  for (const Case c : {Case{7.5, 2.0, 1}, Case{8.0, 0.0, 3}, Case{8.0, 0.2, 3}, Case{3.0, 0.0, 1}, Case{4.49, 0.0, 3},
                       Case{4.48, 0.0, 1}, Case{4.7, 0.0, 3}, Case{8.0, -1.0, 3}, Case{20.0, 0.5, 3}, Case{100.0, 0.0, 3},
                       Case{0.0, 5.0, 1}, Case{8.0, -10.0, 1}}) {
    CAPTURE(c.U);
    CAPTURE(c.Pe);
    const auto states = elongation_steady_states(c.U, c.Pe);
    CHECK(states.size() == c.branches);
    for (std::size_t i = 0; i < states.size(); ++i) {
      const ElongationSteadyState& st = states[i];
      if (i > 0) CHECK(st.S < states[i - 1].S);
      CHECK(st.watson_kappa == 1.5 * (c.Pe + c.U * st.S));
      // Self-consistency by the independent quadrature: |⟨P₂⟩_k − s| to 1e-13 (both sides ~1e-15).
      CHECK(std::abs(watson_quadrature(st.watson_kappa, p2_of).mean - st.S) <= 1e-13);
      const double norm = 2 * pi * gauss_kronrod([&](double th) { return st.density(th) * std::sin(th); }, 0, pi, 1e-17);
      CHECK(norm == doctest::Approx(1.0).epsilon(1e-13));
    }
    CHECK(elongation_steady_state(c.U, c.Pe).S == states.front().S);
    // No root missed: the residual by quadrature on an independent grid (offset from the library's)
    // changes sign exactly as often as there are simple roots.
    int sign_changes = 0;
    double previous = 0.0;
    for (int i = 0; i <= 997; ++i) {
      const double s = -0.5 + 1.5 * (i + 0.37) / 998.37;
      const double r = watson_quadrature(1.5 * (c.Pe + c.U * s), p2_of).mean - s;
      if (i > 0 && (r > 0) != (previous > 0)) ++sign_changes;
      previous = r;
    }
    CHECK(std::size_t(sign_changes) == c.branches);
  }
}

TEST_CASE("a fold closer than the bracketing grid is still resolved (double-root detection)") {
  // At U* + 1e-7 the two nematic roots are ~3e-4 apart, inside one grid cell (7e-4).
  const auto above = elongation_steady_states(nematic_spinodal_U + 1e-7, 0.0);
  REQUIRE(above.size() == 3);
  CHECK(above[0].S - above[1].S < 7e-4);
  CHECK(above[0].S == doctest::Approx(0.3236).epsilon(1e-2));
  for (const auto& st : above) CHECK(std::abs(watson_quadrature(st.watson_kappa, p2_of).mean - st.S) <= 1e-13);
  CHECK(elongation_steady_states(nematic_spinodal_U - 1e-7, 0.0).size() == 1);
}

TEST_CASE("invalid inputs throw InvalidArgument naming the parameter") {
  using kinsph_test::parameter_of;
  CHECK(parameter_of([] { elongation_steady_states(std::nan(""), 0.0); }) == "U");
  CHECK(parameter_of([] { elongation_steady_state(1.0, INFINITY); }) == "Pe");
  CHECK(parameter_of([] { watson_p2(std::nan("")); }) == "kappa");
  CHECK(parameter_of([] { watson_density(1.0, 1.5); }) == "cos_theta");
}
