// ExtrapolatedSphSolver (solvers/accuracy/extrapolated_sph_solver.hpp): SPH at N and 2N read as
// one solver whose every quantity is 2·X(2N) − X(N). Checked against the two runs made alone
// (bitwise: the pair adds no arithmetic but the combination), its step counts, its partner's
// options and refusals, and against the spectral oracle: the pair cancels the 1/N term.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "tests/fixed_wendland_support.hpp"

using namespace kinsph;
using kinsph_test::fixed_wendland;

namespace {

// The configuration of the extrapolation tests: fixed Wendland widths at 2NH² = 200 neighbours,
// Euler with --dt auto, on the mixed flow (fixed_wendland_support.hpp).
SphOptions pair_coarse(std::size_t N) {
  SphOptions o = fixed_wendland(N, std::sqrt(200.0 / (2.0 * static_cast<double>(N))), IntegratorKind::euler);
  o.auto_step = true;
  return o;
}

}  // namespace

TEST_CASE("the partner runs at 2N, H/sqrt(2) and twice the step multiple, or half a fixed dt") {
  SphOptions coarse = pair_coarse(300);
  for (const std::uint32_t m : {0u, 1u, 3u}) {
    coarse.step_multiple = m;
    const SphOptions fine = extrapolation_partner(coarse);
    CAPTURE(m);
    CHECK(fine.N == 600);
    CHECK(fine.H == coarse.H / std::sqrt(2.0));
    CHECK(fine.step_multiple == 2 * (m == 0 ? 1 : m));  // 0 (full steps at the limit) becomes equal steps
    CHECK(fine.kernel == coarse.kernel);
    CHECK(fine.width == coarse.width);
  }
  SphOptions fixed_dt = coarse;
  fixed_dt.auto_step = false;
  fixed_dt.dt = 0.01;
  fixed_dt.step_multiple = 0;
  CHECK(extrapolation_partner(fixed_dt).dt == 0.005);  // dt ∝ H², as the stability limit
  CHECK(extrapolation_partner(fixed_dt).step_multiple == 0);
  coarse.step_multiple = (1u << 19) + 1;
  CHECK_THROWS_WITH_AS(extrapolation_partner(coarse), doctest::Contains("step_multiple"), InvalidArgument);
  coarse.step_multiple = 1;
  coarse.N = (std::size_t{1} << 30) + 1;
  CHECK_THROWS_WITH_AS(extrapolation_partner(coarse), doctest::Contains("N"), InvalidArgument);
  // The pair checks its partner before either run exists: no 2^30-particle store is made.
  CHECK_THROWS_WITH_AS(ExtrapolatedSphSolver(kinsph_test::mixed_flow(), coarse), doctest::Contains("N"), InvalidArgument);
}

TEST_CASE("a pair takes only the Fibonacci start: a sampled one would repeat its first N samples") {
  for (const char* sampled : {"isotropic", "nematic-z"}) {
    SphOptions o = pair_coarse(200);
    o.init = sampled;
    CAPTURE(sampled);
    CHECK_THROWS_WITH_AS(ExtrapolatedSphSolver(kinsph_test::mixed_flow(), o), doctest::Contains("init"), InvalidArgument);
  }
}

TEST_CASE("the pair is 2 X(2N) - X(N) of the two runs made alone, bitwise, in steps exactly 2x") {
  const DoiModel model = kinsph_test::mixed_flow();
  SphOptions coarse = pair_coarse(300);  // step multiple 0: the pair takes 1 and 2
  ExtrapolatedSphSolver pair(model, coarse);
  pair.set_on_warning({});
  SphOptions alone_coarse = coarse;
  alone_coarse.step_multiple = 1;
  SphSolver c(model, alone_coarse), f(model, extrapolation_partner(coarse));
  c.on_warning = {};
  f.on_warning = {};
  const std::vector<Eigen::Vector3d> points = {Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, 2, 3).normalized(),
                                               Eigen::Vector3d::UnitZ()};
  for (int k = 1; k <= 5; ++k) {
    const double t = 0.1 * k;
    pair.advance_to(t);
    c.advance_to(t);
    f.advance_to(t);
    CAPTURE(t);
    CHECK(pair.time() == t);
    CHECK(pair.second_moment() == Eigen::Matrix3d(2 * f.second_moment() - c.second_moment()));
    CHECK(pair.fourth_moment() == FourthMoment(2 * f.fourth_moment() - c.fourth_moment()));
    const std::vector<double> psi = pair.density_at(points), psi_c = c.density_at(points), psi_f = f.density_at(points);
    for (std::size_t j = 0; j < points.size(); ++j) CHECK(psi[j] == 2 * psi_f[j] - psi_c[j]);
    // Fixed widths at one neighbour count: the limits halve with N, so the counts are exactly 2x.
    CHECK(pair.fine().steps() == 2 * pair.coarse().steps());
    CHECK(pair.coarse().steps() == c.steps());
  }
  CHECK(pair.method() == "sph-pair");
}

TEST_CASE("the pair cancels the 1/N error of its runs: its own falls at second order (spectral oracle)") {
  // The runs' error is a/N + b/N² + …, the pair's −b/(2N²) + …: from N = 250 to 500 a run's error
  // halves and the pair's quarters. The line between the orders is their log midpoint, 1.5 (a
  // fall by 2^1.5 = 2.83): a pair with the wrong weights or with step counts not in ratio keeps
  // a 1/N term and falls at first order. Measured (t ≤ 2): the runs at 500 and 1000 1.24e-2 and
  // 5.33e-3 (order 1.2), the pairs 4.14e-3 and 8.88e-4 (order 2.2).
  const DoiModel model = kinsph_test::mixed_flow();
  const double t_end = 2;
  const auto oracle = kinsph_test::spectral_oracle(model, t_end);
  std::vector<double> run_error, pair_error;
  for (const std::size_t N : {250u, 500u}) {
    ExtrapolatedSphSolver pair(model, pair_coarse(N));
    pair.set_on_warning({});
    pair_error.push_back(rms_uu_error(sample_second_moments(pair, t_end), oracle));
    SphOptions fine = extrapolation_partner(pair_coarse(N));
    run_error.push_back(rms_uu_error(kinsph_test::sph_trajectory(model, fine, t_end), oracle));
    std::printf("N = %zu: the run at 2N %.3e, the pair %.3e\n", N, run_error.back(), pair_error.back());
  }
  const double run_order = std::log2(run_error[0] / run_error[1]);
  const double pair_order = std::log2(pair_error[0] / pair_error[1]);
  CAPTURE(run_order);
  CAPTURE(pair_order);
  CHECK(run_order < 1.5);
  CHECK(pair_order > 1.5);
}
