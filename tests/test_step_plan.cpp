// The SPH driver's automatic steps (SphOptions::auto_step): full steps at the limit and a shortened
// last one (step_multiple 0), or each interval to an advance_to target cut into equal steps, their
// number the fewest multiple of step_multiple within the limit, so that the runs of an
// extrapolation keep their step counts in the ratio of their N.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tests/fixed_wendland_support.hpp"
#include "tests/particle_positions_support.hpp"

using namespace kinsph;
using kinsph_test::max_difference;
using kinsph_test::positions_by_id;

namespace {

// Fixed Wendland widths from the Fibonacci set (kinsph_test::fixed_wendland), Euler, automatic
// steps: at rest the limit is r·H²/c_K at every step (no drift).
SphOptions fixed_width_options(std::size_t N, double H) {
  SphOptions o = kinsph_test::fixed_wendland(N, H, IntegratorKind::euler);
  o.search = SearchKind::brute;
  o.auto_step = true;
  return o;
}

const DoiModel rest{0.0, Flow::rest()};

}  // namespace

TEST_CASE("step_multiple 0: full steps at the limit, the last one shortened to land") {
  const SphOptions o = fixed_width_options(200, 0.3);
  REQUIRE(o.step_multiple == 0);  // the default
  SphSolver probe(rest, o);
  const double limit = o.step_safety * probe.stable_step();
  SphSolver solver(rest, o);
  solver.advance_to(3.7 * limit);
  CHECK(solver.steps() == 4);
  CHECK(solver.time() == 3.7 * limit);
  SphOptions fixed = o;
  fixed.auto_step = false;
  fixed.dt = limit;  // three steps of dt and the remainder: the rule of a fixed step
  SphSolver reference(rest, fixed);
  reference.on_warning = {};
  reference.advance_to(3.7 * limit);
  CHECK(max_difference(positions_by_id(solver.particles()), positions_by_id(reference.particles())) == 0.0);
}

TEST_CASE("step_multiple 1: an interval in the fewest equal steps within the limit, landing on its end") {
  SphOptions o = fixed_width_options(200, 0.3);
  o.step_multiple = 1;
  SphSolver probe(rest, o);
  const double limit = o.step_safety * probe.stable_step();
  const double interval = 3.7 * limit;
  SphSolver solver(rest, o);
  solver.advance_to(interval);
  CHECK(solver.steps() == 4);
  CHECK(solver.time() == interval);
  // The same four steps of interval/4 taken as fixed steps: equal to rounding. Three full steps
  // and a sliver of 0.7 × the limit would differ by a step's O(dt²) (here ≈ 1e-4).
  SphOptions fixed = o;
  fixed.auto_step = false;
  fixed.dt = interval / 4;
  SphSolver reference(rest, fixed);
  reference.on_warning = {};
  reference.advance_to(interval);
  REQUIRE(reference.steps() == 4);
  CHECK(max_difference(positions_by_id(solver.particles()), positions_by_id(reference.particles())) < 1e-13);
  // The default rule's three full steps and a sliver end elsewhere: the check above can fail.
  SphOptions full = o;
  full.step_multiple = 0;
  SphSolver sliver(rest, full);
  sliver.advance_to(interval);
  CHECK(max_difference(positions_by_id(sliver.particles()), positions_by_id(reference.particles())) > 1e-9);
}

TEST_CASE("with step_multiple m the count is the fewest multiple of m within the limit") {
  for (const std::uint32_t m : {1u, 2u, 3u, 5u}) {
    SphOptions o = fixed_width_options(200, 0.3);
    o.step_multiple = m;
    SphSolver probe(rest, o);
    const double limit = o.step_safety * probe.stable_step();
    SphSolver solver(rest, o);
    // Two intervals of 3.7 limits each: ceil(3.7/m)·m steps in each.
    solver.advance_to(3.7 * limit);
    solver.advance_to(7.4 * limit);
    const auto expected = static_cast<std::uint64_t>(2 * m * std::ceil(3.7 / m));
    INFO("m = " << m);
    CHECK(solver.steps() == expected);
    CHECK(solver.time() == 7.4 * limit);
  }
}

TEST_CASE("runs at N and 2N (one neighbour count) with multiples 1 and 2 take exactly 2x the steps") {
  // 2NH² = 120 neighbours: H² halves with N and the Brownian limit with it. The interval 0.1 is
  // 1.33 limits at N = 500 (0.8 × 2H²/c_K, c_K = 2.5445), so the fewest steps are 2 at N and
  // ceil(2.65) = 3 at 2N: only the multiple keeps the ratio. (The default rule takes 1 + 1 and
  // 2 + 1: full steps in the ratio, the shortened ones not.)
  const double K = 120;
  auto steps_at = [&](std::size_t N, std::uint32_t m) {
    SphOptions o = fixed_width_options(N, std::sqrt(K / (2.0 * N)));
    o.search = SearchKind::cells;
    o.step_multiple = m;
    SphSolver solver(rest, o);
    for (int k = 1; k <= 5; ++k) solver.advance_to(0.1 * k);
    return solver.steps();
  };
  const std::uint64_t coarse = steps_at(500, 1);
  CHECK(steps_at(500, 0) == 5 * 2);
  CHECK(steps_at(1000, 0) == 5 * 3);
  CHECK(coarse == 5 * 2);
  CHECK(steps_at(1000, 2) == 2 * coarse);
  CHECK(steps_at(1000, 1) == 5 * 3);
}

TEST_CASE("Euler's error extrapolates at second order when the step counts halve exactly") {
  // Runs at step shares s, s/2, s/4 with multiples 1, 2, 4 take n, 2n, 4n equal steps, so their
  // errors are a·dt + b·dt² + … of one series: the pairs 2X(dt/2) − X(dt) leave −b·dt²/2, and the
  // ratio of the two pairs' differences from a reference is 4 to within a relative O(dt): ±25 %,
  // as for the orders in test_sph_driver.
  const DoiModel shear{4.0, Flow::shear(1.0)};
  // Step shares from 0.4 of the limit (dt·λ_max ≤ 0.8): at 0.8 the stiffest modes, at dt·λ = 1.6,
  // are far from the asymptotic series and the ratio is 6.5.
  constexpr double S0 = 0.4;
  auto run = [&](double safety, std::uint32_t m, IntegratorKind kind, std::uint64_t* steps) {
    SphOptions o = fixed_width_options(60, 0.5);
    o.integrator = kind;
    o.step_safety = safety;
    o.step_multiple = m;
    SphSolver solver(shear, o);
    solver.advance_to(0.4);
    if (steps) *steps = solver.steps();
    return positions_by_id(solver.particles());
  };
  std::uint64_t n1 = 0, n2 = 0, n4 = 0;
  const auto a = run(S0, 1, IntegratorKind::euler, &n1);
  const auto b = run(S0 / 2, 2, IntegratorKind::euler, &n2);
  const auto c = run(S0 / 4, 4, IntegratorKind::euler, &n4);
  REQUIRE(n2 == 2 * n1);
  REQUIRE(n4 == 4 * n1);
  const auto reference = run(S0 / 16, 1, IntegratorKind::rk4, nullptr);
  std::vector<double> ab(a.size()), bc(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) ab[i] = 2 * b[i] - a[i], bc[i] = 2 * c[i] - b[i];
  const double e_ab = max_difference(ab, reference), e_bc = max_difference(bc, reference);
  const double e_b = max_difference(b, reference);
  MESSAGE("steps " << n1 << "/" << n2 << "/" << n4 << "; Euler at s/2 " << e_b << ", pairs " << e_ab << ", " << e_bc);
  CHECK(e_ab < e_b);
  CHECK(e_ab / e_bc > 0.75 * 4);
  CHECK(e_ab / e_bc < 1.25 * 4);
}

TEST_CASE("a remainder of a few ulps is one step, whatever the multiple") {
  SphOptions o = fixed_width_options(50, 0.3);
  o.step_multiple = 4;
  SphSolver solver(rest, o);
  solver.advance_to(1.0);
  const std::uint64_t before = solver.steps();
  solver.advance_to(std::nextafter(std::nextafter(1.0, 2.0), 2.0));
  CHECK(solver.steps() == before + 1);
}

TEST_CASE("step_multiple above 2^20 is refused by name") {
  SphOptions o = fixed_width_options(50, 0.3);
  o.step_multiple = (1u << 20) + 1;
  CHECK_THROWS_WITH_AS(SphSolver(rest, o), doctest::Contains("step_multiple"), InvalidArgument);
}
