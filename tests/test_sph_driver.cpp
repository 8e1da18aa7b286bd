// The SPH driver against the paper's cases and exact solutions, integrator orders, invariants.
#include <doctest/doctest.h>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "kinsph/solvers/sph/chebyshev_stages.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/core/exact_elongation.hpp"
#include "tests/chebyshev_support.hpp"
#include "tests/particle_positions_support.hpp"

using namespace kinsph;
using kinsph_test::max_difference;
using kinsph_test::positions_by_id;

namespace {

struct Trajectory {
  std::vector<double> t, S;
};

Trajectory run_S(SphSolver& solver, double t_end, double every) {
  Trajectory tr;
  for (int k = 0;; ++k) {
    const double target = std::min(t_end, k * every);
    if (k > 0) solver.advance_to(target);
    tr.t.push_back(solver.time());
    tr.S.push_back(scalar_order_parameter(solver.second_moment()));
    if (target >= t_end) break;
  }
  return tr;
}

double mean_after(const Trajectory& tr, double t0) {
  double s = 0;
  int n = 0;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= t0) {
      s += tr.S[k];
      ++n;
    }
  return s / n;
}

SphOptions paper_options(std::size_t N, double H, double dt) {
  SphOptions o;
  o.N = N;
  o.H = H;
  o.dt = dt;
  return o;
}

}  // namespace

// Steady S of the paper's elongation case (U 7.5, Pe 2, H 0.6, Dt 0.03, Euler): mean over t ∈ [6, 10].
double paper_elongation_steady_S(std::size_t N) {
  SphSolver solver({7.5, Flow::elongation(2.0)}, paper_options(N, 0.6, 0.03));
  solver.on_warning = {};
  return mean_after(run_S(solver, 10.0, 0.1), 6.0);
}

TEST_CASE("paper Fig. 5: elongation U=7.5 Pe=2 N=289 H=0.6 Dt=0.03 reaches the exact S within 1%") {
  const double exact = elongation_steady_state(7.5, 2.0).S;
  const double steady = paper_elongation_steady_S(289);
  MESSAGE("steady S = " << steady << ", exact " << exact);
  CHECK(std::abs(steady - exact) < 0.01 * exact);  // the paper's stated accuracy for this case
}

TEST_CASE("the lagged pilot (no pilot pass) keeps Fig. 5 within 1% of exact with half the pair sums") {
  // Widths from the previous evaluation's ψ instead of a pilot pass at the current positions:
  // the particles move dt·|v| ≲ 0.05 rad per step, far less than a width (h ≥ 0.19 here), so the
  // widths differ from the `previous` pilot's by O(dt) and the steady S by much less than the
  // paper's 1% (measured 0.079% for both against the exact 0.877625).
  const double exact = elongation_steady_state(7.5, 2.0).S;
  SphOptions o = paper_options(289, 0.6, 0.03);
  o.pilot = PilotWidths::lagged;
  SphSolver solver({7.5, Flow::elongation(2.0)}, o);
  solver.on_warning = {};
  const double steady = mean_after(run_S(solver, 10.0, 0.1), 6.0);
  MESSAGE("steady S (lagged pilot) = " << steady << ", exact " << exact);
  CHECK(std::abs(steady - exact) < 0.01 * exact);
  CHECK(parse_pilot_widths(to_string(PilotWidths::lagged)) == PilotWidths::lagged);  // the CLI name round-trips
}

TEST_CASE("paper Fig. 4: elongation with N=129 reaches the exact S within 1.5%") {
  const double exact = elongation_steady_state(7.5, 2.0).S;
  const double steady = paper_elongation_steady_S(129);
  MESSAGE("steady S = " << steady << ", exact " << exact);
  CHECK(std::abs(steady - exact) < 0.015 * exact);
}

TEST_CASE("rest nematic at U=8 from a nematic start holds S within 1% of 0.84063") {
  const double exact = elongation_steady_state(8.0, 0.0).S;
  CHECK(exact == doctest::Approx(0.840634306486571).epsilon(1e-12));
  SphOptions o = paper_options(289, 0.6, 0.02);
  o.init = "nematic-z";
  SphSolver solver({8.0, Flow::rest()}, o);
  solver.on_warning = {};
  const auto tr = run_S(solver, 4.0, 0.2);
  // At t = 0 the particles are exact Watson samples, and the kernel moment of Eq. 10 is smoothed
  // by the widths (S_kernel ≈ (α−β)·S_raw, about 10% low at h ≈ 0.35); the SPH dynamics relaxes
  // within t ~ 1/6 (the l = 2 rate) to its own equilibrium, whose kernel moment is the one judged.
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    if (tr.t[k] < 1.0) continue;
    INFO("t = " << tr.t[k]);
    CHECK(std::abs(tr.S[k] - exact) < 0.01 * exact);
  }
}

TEST_CASE("U=4 Pe=0: an isotropic start stays isotropic") {
  // For N independent uniform points, N·S² of the raw moments is χ²₅/5 (5 components of a
  // traceless tensor, E[S²] = 1/N); the kernel moments shrink S by (α−β) < 1 and the SPH
  // repulsion only makes the points more uniform. P(S > 4/√N) = P(χ²₅ > 80) < 1e-15.
  const std::size_t N = 500;
  SphSolver solver({4.0, Flow::rest()}, paper_options(N, 0.5, 0.02));
  solver.on_warning = {};
  const auto tr = run_S(solver, 3.0, 0.25);
  for (double S : tr.S) CHECK(S < 4.0 / std::sqrt(double(N)));
}

TEST_CASE("Euler, Heun and RK4 converge at orders 1, 2 and 4 on the N-particle ODE") {
  // Fixed widths make the right-hand side a smooth function of the positions. Richardson:
  // with e(dt) ≈ C dt^p, (y_dt − y_dt/2)/(y_dt/2 − y_dt/4) → 2^p.
  // rkc: at these steps (below 0.03 of Euler's limit 0.19) its two-stage form.
  for (auto [kind, p] : {std::pair{IntegratorKind::euler, 1}, std::pair{IntegratorKind::heun, 2},
                         std::pair{IntegratorKind::rk4, 4}, std::pair{IntegratorKind::rkc, 2}}) {
    std::vector<std::vector<double>> y;
    for (double dt : {0.04, 0.02, 0.01}) {
      SphOptions o = paper_options(60, 0.5, dt);
      o.width = WidthMode::fixed;
      o.init = "fibonacci";
      o.integrator = kind;
      o.search = SearchKind::brute;
      SphSolver solver({4.0, Flow::shear(1.0)}, o);
      solver.on_warning = {};
      solver.advance_to(0.4);
      y.push_back(positions_by_id(solver.particles()));
    }
    const double ratio = max_difference(y[0], y[1]) / max_difference(y[1], y[2]);
    const double expected = std::pow(2.0, p);
    INFO(to_string(kind) << ": ratio " << ratio << ", expected " << expected);
    // The leading error term dominates to within a relative O(dt) correction: allow ±25%.
    CHECK(ratio > 0.75 * expected);
    CHECK(ratio < 1.25 * expected);
  }
}

namespace {

// The local error constant of s Chebyshev stages on y' = λy: P_s(z) = 1 + z + z²/2 + (e3 + 1/6) z³ + …
double chebyshev_error_constant(int s) {
  const ChebyshevStages k = chebyshev_stages(s);
  const auto factor = [&](double z) { return kinsph_test::chebyshev_step_factor(k, z); };
  const double z = 1e-3;  // odd part of (P − 1 − z − z²/2)/z³: the z⁴ term cancels
  return 0.5 * ((factor(z) - 1 - z - z * z / 2) / (z * z * z) + (factor(-z) - 1 + z - z * z / 2) / (-z * z * z)) - 1.0 / 6;
}

}  // namespace

TEST_CASE("rkc: past Euler's limit its stages keep it stable, at the error constant of its stages") {
  // A smooth set (fixed widths, Fibonacci start) at 40 neighbours: the Brownian term is stiff, so
  // Euler's stable step (0.0079 here) is far below what the flow needs. RKC's global error is
  // C_s dt², and C_s follows the stages' local error constant e3(s) (e3(2) = −1/6, e3(8) ≈ −0.070):
  // C_2 is measured from two-stage steps, the many-stage errors must then be C_2 e3(s)/e3(2) dt²
  // within a factor 2 (the nonlinear terms of the third-order error have other constants; measured
  // 1.0–1.15). Euler at twice its limit, for scale, lets the particle noise grow.
  int stages = 0;  // of the last rkc run's last step
  const auto run = [&](IntegratorKind kind, double dt) {
    SphOptions o = paper_options(2000, 0.1, dt);
    o.width = WidthMode::fixed;
    o.kernel = KernelKind::wendland;
    o.init = "fibonacci";
    o.integrator = kind;
    SphSolver solver({4.0, Flow::shear(1.0)}, o);
    solver.on_warning = {};
    solver.advance_to(0.4);
    stages = solver.chebyshev_stages();
    return solver.second_moment();
  };
  SphOptions probe_options = paper_options(2000, 0.1, 1e-6);
  probe_options.width = WidthMode::fixed;
  probe_options.kernel = KernelKind::wendland;
  probe_options.init = "fibonacci";
  SphSolver probe({4.0, Flow::shear(1.0)}, probe_options);
  probe.step(1e-6);
  const double limit = probe.stable_step();
  const Eigen::Matrix3d exact = run(IntegratorKind::rk4, 0.1 * limit);
  const double e_fine = (run(IntegratorKind::rkc, 0.1 * limit) - exact).norm();
  const double e_coarse = (run(IntegratorKind::rkc, 0.2 * limit) - exact).norm();
  CHECK(e_coarse / e_fine == doctest::Approx(4.0).epsilon(0.25));  // two stages: order 2
  const double c2 = e_fine / std::pow(0.1 * limit, 2);
  for (const double factor : {6.4, 12.7}) {
    // Equal steps that land on t = 0.4, so that the last one's stages are every step's.
    const double dt = 0.4 / std::round(0.4 / (factor * limit));
    const double e = (run(IntegratorKind::rkc, dt) - exact).norm();
    const int s = stages;
    const double predicted = c2 * chebyshev_error_constant(s) / chebyshev_error_constant(2) * dt * dt;
    INFO(factor << "x Euler's limit, " << s << " stages: error " << e << ", predicted " << predicted);
    CHECK(s >= 6);
    CHECK(e < 2.0 * predicted);
    CHECK(e > 0.5 * predicted);
  }
  const double e_euler = (run(IntegratorKind::euler, 2.0 * limit) - exact).norm();
  MESSAGE("Euler at 2x its limit: error " << e_euler);
  CHECK(e_euler > 10.0 * (run(IntegratorKind::rkc, 12.7 * limit) - exact).norm());
}

TEST_CASE("rkc needs a fixed step") {
  SphOptions o;
  o.integrator = IntegratorKind::rkc;
  o.auto_step = true;
  try {
    SphSolver s({1.0, Flow::rest()}, o);
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(e.parameter() == "dt");
  }
}

TEST_CASE("adaptive Bogacki-Shampine: the error falls with the tolerance") {
  auto run = [](double tol) {
    SphOptions o = paper_options(60, 0.5, 0.05);
    o.width = WidthMode::fixed;
    o.init = "fibonacci";
    o.integrator = IntegratorKind::adaptive;
    o.tol = tol;
    o.search = SearchKind::brute;
    SphSolver solver({4.0, Flow::shear(1.0)}, o);
    solver.advance_to(0.4);
    return std::pair{positions_by_id(solver.particles()), solver.steps()};
  };
  SphOptions ref = paper_options(60, 0.5, 0.0025);
  ref.width = WidthMode::fixed;
  ref.init = "fibonacci";
  ref.integrator = IntegratorKind::rk4;
  ref.search = SearchKind::brute;
  SphSolver reference({4.0, Flow::shear(1.0)}, ref);
  reference.advance_to(0.4);
  const auto exact = positions_by_id(reference.particles());
  const auto [coarse, n_coarse] = run(1e-4);
  const auto [fine, n_fine] = run(1e-7);
  const double e_coarse = max_difference(coarse, exact), e_fine = max_difference(fine, exact);
  MESSAGE("tol 1e-4: err " << e_coarse << " in " << n_coarse << " steps; tol 1e-7: err " << e_fine << " in " << n_fine);
  CHECK(e_fine < e_coarse / 30.0);  // 1000× tighter tolerance, error ∝ tol^(3/3)… at least 30× smaller
  CHECK(n_fine > n_coarse);
  CHECK(e_fine < 1e-5);
}

TEST_CASE("points stay unit length to 1e-14 over 10^4 steps") {
  SphOptions o = paper_options(50, 0.6, 0.001);
  o.search = SearchKind::brute;
  SphSolver solver({7.5, Flow::elongation(2.0)}, o);
  solver.on_warning = {};
  solver.advance_to(10.0);
  CHECK(solver.steps() == 10000);
  const auto& p = solver.particles();
  double worst = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    worst = std::max(worst, std::abs(std::sqrt(p.x[k] * p.x[k] + p.y[k] * p.y[k] + p.z[k] * p.z[k]) - 1.0));
  CHECK(worst < 1e-14);
}

TEST_CASE("1- and 2-thread trajectories are bitwise identical") {
  for (auto search : {SearchKind::cells, SearchKind::projection}) {
    std::vector<std::vector<double>> y;
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      SphOptions o = paper_options(1500, 0.4, 0.01);
      o.search = search;
      o.integrator = IntegratorKind::heun;
      SphSolver solver({4.0, Flow::shear(1.0)}, o);
      solver.on_warning = {};
      solver.advance_to(0.2);
      y.push_back(positions_by_id(solver.particles()));
      o.integrator = IntegratorKind::rkc;  // stages from the state's rates: the same for any team
      o.dt = 0.1;
      SphSolver chebyshev({4.0, Flow::shear(1.0)}, o);
      chebyshev.advance_to(0.2);
      y.push_back(positions_by_id(chebyshev.particles()));
    }
    omp_set_num_threads(2);
    CHECK(y[0] == y[2]);
    CHECK(y[1] == y[3]);
  }
}

TEST_CASE("the stable-step estimate separates growing from decaying particle noise") {
  // A random uniform set at rest with fixed widths: explicit Euler below the estimated limit
  // damps the noise in ψ; above it the fastest mode is amplified.
  auto spread_after = [](double factor) {
    SphOptions o = paper_options(3000, 0.12, 1.0);
    o.width = WidthMode::fixed;
    o.init = "isotropic";
    SphSolver probe({0.0, Flow::rest()}, o);
    probe.step(1e-6);  // one tiny step, so the estimate sees the rates
    o.dt = factor * probe.stable_step();
    SphSolver solver({0.0, Flow::rest()}, o);
    solver.on_warning = {};
    for (int k = 0; k < 120; ++k) solver.step(o.dt);
    const auto& p = solver.particles();
    double lo = 1e300, hi = 0;
    for (double v : p.psi) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return (hi - lo) / (hi + lo);
  };
  // The estimate is sharp, not merely safe: 20% below it the random-start noise in ψ (relative
  // spread ~0.3) decays to < 1% in 120 steps; 25% above it the kernel-scale mode grows until the
  // nonlinearity saturates it at O(0.3).
  const double stable = spread_after(0.8), unstable = spread_after(1.25);
  MESSAGE("relative psi spread after 120 steps: dt = 0.8 limit " << stable << ", 1.25 limit " << unstable);
  CHECK(stable < 0.01);
  CHECK(unstable > 0.1);
}

TEST_CASE("a fixed dt above the stable estimate warns; the warning names dt and the limit") {
  SphOptions o = paper_options(801, 0.3, 0.05);
  SphSolver solver({4.0, Flow::shear(1.0)}, o);
  std::string warning;
  solver.on_warning = [&](const std::string& w) { warning = w; };
  solver.advance_to(0.5);
  CHECK(warning.find("dt = 0.05") != std::string::npos);
  CHECK(warning.find("stable step") != std::string::npos);
}

TEST_CASE("divergence guard: Pe = 1e4 with dt = 1 stops with a diagnostic and keeps the last good state") {
  SphOptions o = paper_options(200, 0.5, 1.0);
  SphSolver solver({4.0, Flow::elongation(1e4)}, o);
  solver.on_warning = {};
  bool thrown = false;
  try {
    solver.advance_to(50.0);
  } catch (const RuntimeFailure& e) {
    thrown = true;
    const std::string msg = e.what();
    CHECK(msg.find("diverged") != std::string::npos);
    CHECK(msg.find("dt") != std::string::npos);
  }
  REQUIRE(thrown);
  const auto& p = solver.particles();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double r = std::sqrt(p.x[k] * p.x[k] + p.y[k] * p.y[k] + p.z[k] * p.z[k]);
    REQUIRE(std::isfinite(r));
    CHECK(std::abs(r - 1.0) < 1e-12);
  }
}

TEST_CASE("divergence guard: the diagnostic names the same particle and step for 1 and 2 threads") {
  // The message (particle, step, displacement) must not depend on the thread count. At this N the
  // guard's own scans run on one thread (they are threaded from 2^16 particles, where they report
  // the lowest offending index); the sums before them run on both.
  std::string messages[2];
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    SphOptions o = paper_options(3000, 0.3, 1.0);
    SphSolver solver({4.0, Flow::elongation(1e4)}, o);
    solver.on_warning = {};
    try {
      solver.advance_to(50.0);
    } catch (const RuntimeFailure& e) {
      messages[threads - 1] = e.what();
    }
  }
  omp_set_num_threads(2);
  REQUIRE(messages[0].find("diverged") != std::string::npos);
  CHECK(messages[0] == messages[1]);
}

TEST_CASE("bad options throw InvalidArgument naming the parameter") {
  auto expect_param = [](SphOptions o, double U, const std::string& param) {
    try {
      SphSolver s({U, Flow::rest()}, o);
      FAIL("no exception for " << param);
    } catch (const InvalidArgument& e) {
      CHECK(e.parameter() == param);
      CHECK(std::string(e.what()).find(param) != std::string::npos);
    }
  };
  SphOptions o;
  o.N = 0;
  expect_param(o, 1.0, "N");
  o = SphOptions{};
  o.H = 0.9;
  expect_param(o, 1.0, "H");
  o.H = 0.0;
  expect_param(o, 1.0, "H");
  o = SphOptions{};
  o.dt = -1;
  expect_param(o, 1.0, "dt");
  o.dt = std::nan("");
  expect_param(o, 1.0, "dt");
  o = SphOptions{};
  o.init = "nematic-w";
  expect_param(o, 1.0, "init");
  expect_param(SphOptions{}, std::nan(""), "U");
  CHECK_THROWS_AS(parse_integrator_kind("rk5"), InvalidArgument);
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  CHECK_THROWS_AS(Flow(k, "custom"), InvalidArgument);
}
