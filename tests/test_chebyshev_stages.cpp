// The Runge–Kutta–Chebyshev weights (solvers/sph/chebyshev_stages.hpp) on the scalar test
// equation y' = λy, whose one step is y ← P_s(z) y with z = dt λ: the polynomial is second order,
// bounded by 1 on its real interval [−β(s), 0], unbounded just past it, and β(s) grows as s².
#include <doctest/doctest.h>

#include <cmath>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/sph/chebyshev_stages.hpp"
#include "tests/chebyshev_support.hpp"

using namespace kinsph;

using kinsph_test::chebyshev_stage_values;
using kinsph_test::chebyshev_step_factor;

TEST_CASE("the stage polynomial is 1 + z + z^2/2 + O(z^3): a second-order step") {
  for (int s : {2, 3, 5, 10, 40}) {
    const ChebyshevStages k = chebyshev_stages(s);
    // The local error P(z) − e^z is c z³ + O(z⁴): halving z divides it by 8 to O(z).
    const double e1 = chebyshev_step_factor(k, -1e-2) - std::exp(-1e-2), e2 = chebyshev_step_factor(k, -5e-3) - std::exp(-5e-3);
    INFO("s = " << s << ": local errors " << e1 << ", " << e2);
    CHECK(e1 / e2 == doctest::Approx(8.0).epsilon(0.02));
    CHECK(k.stage[k.s].c == doctest::Approx(1.0).epsilon(1e-12));  // the last stage is at t + dt
    for (int j = 2; j <= s; ++j) CHECK(k.stage[j].c > k.stage[j - 1].c);
  }
}

TEST_CASE("each stage is at its own time: stage 1 is 1 + c_1 z, stage 2 is 1 + c_2 z + (c_2 z)^2/2, stage j >= 3 is e^(c_j z) to O(z^3)") {
  // What the stage times c_j are for: a κ(t) evaluated at t + c_{j−1} dt (a wrong c_j passes the
  // autonomous tests above). Stage j's value on y' = λy from 1 is P_j(z) = a_j + b_j T_j(w0 + w1 z).
  for (int s : {2, 3, 6, 20}) {
    const ChebyshevStages k = chebyshev_stages(s);
    const double z = 1e-2;
    const auto a = chebyshev_stage_values(k, z), b = chebyshev_stage_values(k, z / 2);
    CHECK(a[1] == doctest::Approx(1.0 + k.stage[1].c * z).epsilon(1e-15));
    for (int j = 2; j <= s; ++j) {
      const double c = k.stage[j].c;
      const double ea = a[j] - (1 + c * z + c * c * z * z / 2), eb = b[j] - (1 + c * z / 2 + c * c * z * z / 8);
      INFO("s = " << s << ", stage " << j << ": c = " << c << ", remainders " << ea << ", " << eb);
      if (j == 2) CHECK(std::abs(ea) < 1e-14);  // a quadratic in z: the expansion itself
      else CHECK(ea / eb == doctest::Approx(8.0).epsilon(0.05));  // O(z³): 8× per halving
    }
  }
}

TEST_CASE("|P_s| <= 1 on [-beta(s), 0] and not beyond; beta(s) -> 0.6534 s^2") {
  double previous = 0.0;
  for (int s : {2, 3, 4, 6, 10, 25, 100, 400}) {
    const ChebyshevStages k = chebyshev_stages(s);
    double worst = 0.0;
    for (int i = 0; i <= 20000; ++i) worst = std::max(worst, std::abs(chebyshev_step_factor(k, -k.beta * i / 20000.0)));
    INFO("s = " << s << ", beta " << k.beta);
    CHECK(worst <= 1.0 + 1e-12);
    // Past the interval T_s grows like a Chebyshev polynomial outside [−1, 1]: 20 % out, every
    // s here amplifies.
    CHECK(std::abs(chebyshev_step_factor(k, -1.2 * k.beta)) > 1.0);
    CHECK(k.beta > previous);
    previous = k.beta;
  }
  // Two stages: (1 + w0)/w0 at w0 = 1 + (2/13)/4 = 27/26, i.e. 53/27 (real_stability_limit).
  CHECK(chebyshev_stages(2).beta == doctest::Approx(53.0 / 27.0).epsilon(1e-14));
  // As s → ∞ with x = s·acosh(w0) → √(2ε): T_s' ≈ s² sinh x / x, T_s'' ≈ s⁴ (x cosh x − sinh x)/x³,
  // so β(s)/s² → 2 (x cosh x − sinh x)/(x² sinh x) = 0.65338 at ε = 2/13 (2/3 undamped); the
  // remainder is O(1/s²).
  const double x = std::sqrt(2.0 * chebyshev_damping);
  const double limit = 2.0 * (x * std::cosh(x) - std::sinh(x)) / (x * x * std::sinh(x));
  CHECK(chebyshev_stages(400).beta / (400.0 * 400.0) == doctest::Approx(limit).epsilon(1e-4));
}

TEST_CASE("the stage rule takes the fewest stages whose interval holds the reach") {
  for (double reach : {0.0, 1.0, 1.962, 1.97, 5.2, 5.3, 64.0, 1e3, 2.7e4}) {
    const ChebyshevStages k = chebyshev_stages_for(reach);
    INFO("reach " << reach << ": s = " << k.s);
    CHECK(k.beta >= reach);
    if (k.s > 2) CHECK(chebyshev_stages(k.s - 1).beta < reach);
  }
  CHECK_THROWS_AS(chebyshev_stages(1), InvalidArgument);
  CHECK_THROWS_AS(chebyshev_stages_for(1e9, 100), InvalidArgument);
  CHECK_THROWS_AS(chebyshev_stages_for(std::nan("")), InvalidArgument);
}
