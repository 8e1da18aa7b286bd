// Richardson extrapolation in 1/N (solvers/accuracy/richardson.hpp): exact on a series with a
// known error expansion, its argument checks, and the property it is used for — SPH with fixed
// Wendland widths at a fixed neighbour count has an error ∝ 1/N (the kernel's H² bias), which
// the extrapolation of an (N, 2N) pair removes.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/richardson.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tests/fixed_wendland_support.hpp"
#include "tests/invalid_argument_support.hpp"

using namespace kinsph;

TEST_CASE("richardson: X(n) = X + A/n + B/n² extrapolates to X − B/(2n²) from (n, 2n), p = 1") {
  Eigen::Matrix3d X, A, B;
  X << 0.5, 0.1, 0, 0.1, 0.3, 0.02, 0, 0.02, 0.2;
  A << 1, -2, 0.5, -2, 3, 0, 0.5, 0, -4;
  B << -3, 1, 0, 1, 2, 0.7, 0, 0.7, 1;
  const double n = 400;
  auto at = [&](double m) { return Eigen::Matrix3d(X + A / m + B / (m * m)); };
  const std::vector<Eigen::Matrix3d> coarse{at(n), at(n)}, fine{at(2 * n), at(2 * n)};
  const auto x = richardson_extrapolate(coarse, n, fine, 2 * n);
  REQUIRE(x.size() == 2);
  // (2n X(2n) − n X(n))/n = X + (B/(2n) − B/n)/n: the 1/n term cancels exactly.
  CHECK((x[1] - (X - B / (2 * n * n))).norm() < 1e-15);
  // p = 2 cancels a 1/n² term: X + A/n² from (n, 3n) gives X exactly.
  const std::vector<Eigen::Matrix3d> c2{Eigen::Matrix3d(X + A / (n * n))}, f2{Eigen::Matrix3d(X + A / (9 * n * n))};
  CHECK((richardson_extrapolate(c2, n, f2, 3 * n, 2.0)[0] - X).norm() < 1e-15);
}

TEST_CASE("richardson: bad arguments name the parameter") {
  const std::vector<Eigen::Matrix3d> one(1, Eigen::Matrix3d::Identity()), two(2, Eigen::Matrix3d::Identity());
  CHECK_THROWS_AS(richardson_extrapolate(one, 1, two, 2), InvalidArgument);
  CHECK_THROWS_AS(richardson_extrapolate({}, 1, {}, 2), InvalidArgument);
  CHECK_THROWS_AS(richardson_extrapolate(one, 2, one, 2), InvalidArgument);
  CHECK_THROWS_AS(richardson_extrapolate(one, 0, one, 2), InvalidArgument);
  CHECK_THROWS_AS(richardson_extrapolate(one, 1, one, 2, 0.0), InvalidArgument);
  CHECK(kinsph_test::parameter_of([&] { richardson_extrapolate(one, 3, one, 2); }) == "n");
}

TEST_CASE("extrapolate_runs: each model is its function, and the run count is the model's") {
  // Three series of known expansions, exact for the model that matches each.
  Eigen::Matrix3d X, A, B;
  X << 0.5, 0.1, 0, 0.1, 0.3, 0.02, 0, 0.02, 0.2;
  A << 1, -2, 0.5, -2, 3, 0, 0.5, 0, -4;
  B << -3, 1, 0, 1, 2, 0.7, 0, 0.7, 1;
  const std::array<double, 3> n{300, 600, 1200};
  auto series = [&](auto error) {
    std::vector<std::vector<Eigen::Matrix3d>> runs;
    for (double m : n) runs.push_back({Eigen::Matrix3d(X + error(m))});
    return runs;
  };
  const auto quadratic = series([&](double m) { return Eigen::Matrix3d(A / m + B / (m * m)); });
  const auto log_model = series([&](double m) { return Eigen::Matrix3d((A + B * std::log(m)) / m); });
  const auto pair = series([&](double m) { return Eigen::Matrix3d(A / m); });
  // Round-off: entries of order 1 through weights of absolute sum ≤ 9.
  CHECK((extrapolate_runs(quadratic, n, ExtrapolationModel::quadratic)[0] - X).norm() < 1e-13);
  CHECK((extrapolate_runs(log_model, n, ExtrapolationModel::log)[0] - X).norm() < 1e-13);
  const std::vector<std::vector<Eigen::Matrix3d>> two(pair.begin(), pair.begin() + 2);
  CHECK((extrapolate_runs(two, std::span(n).first(2), ExtrapolationModel::pair)[0] - X).norm() < 1e-13);
  CHECK(kinsph_test::parameter_of([&] { extrapolate_runs(two, n, ExtrapolationModel::pair); }) == "n");
  CHECK(kinsph_test::parameter_of([&] { extrapolate_runs(quadratic, n, ExtrapolationModel::pair); }) == "runs");
  CHECK(kinsph_test::parameter_of([&] { extrapolate_runs(two, std::span(n).first(2), ExtrapolationModel::log); }) == "runs");
  CHECK(extrapolation_model_names.parse("log") == ExtrapolationModel::log);
  CHECK(kinsph_test::parameter_of([] { extrapolation_model_names.parse("cubic"); }) == "model");
}

TEST_CASE("richardson: SPH with fixed Wendland widths at 100 neighbours: error ∝ 1/N, removed by the (N, 2N) pair") {
  // A flow with strain and rotation (mixed κ, U = 3, isotropic start, t ≤ 3): a weakly ordered
  // state where the fixed widths resolve ψ everywhere. Heun at half the stable step: its O(dt²)
  // error is far below the O(H²) kernel bias (halving dt moves the error in the 4th digit).
  const DoiModel model = kinsph_test::mixed_flow();
  const double t_end = 3.0, neighbours = 100;
  const auto oracle = kinsph_test::spectral_oracle(model, t_end);
  auto options = [&](std::size_t N, IntegratorKind integrator) {
    SphOptions o = kinsph_test::fixed_wendland(N, std::sqrt(neighbours / (2.0 * static_cast<double>(N))), integrator);
    o.dt = 0.5 * SphSolver(model, o).stable_step();
    return o;
  };
  auto sph = [&](std::size_t N, IntegratorKind integrator = IntegratorKind::heun) {
    return kinsph_test::sph_trajectory(model, options(N, integrator), t_end);
  };
  const auto coarse = sph(300), fine = sph(600);
  const double e_coarse = rms_uu_error(coarse, oracle), e_fine = rms_uu_error(fine, oracle);
  const double e_x = rms_uu_error(richardson_extrapolate(coarse, 300, fine, 600), oracle);
  MESSAGE("RMS errors: N = 300 " << e_coarse << ", N = 600 " << e_fine << ", extrapolated " << e_x);
  // 1/N: the ratio is 2 up to the next order, O(H²) relative with H² = 0.17 and 0.083 — 20 %.
  CHECK(e_coarse / e_fine == doctest::Approx(2.0).epsilon(0.2));
  // What is left after the cancellation is that next order and the neighbour-count part, both
  // far below the H² bias: at most a quarter of the fine run's error (measured: a sixth).
  CHECK(e_x < 0.25 * e_fine);

  // Euler at the same step: its O(dt) error is ∝ H² too where the stable step is (fixed widths:
  // c_K/H² dominates the drift's rate at large N), so it is one more c/N term that the pair
  // removes with the kernel bias — the cheapest extrapolated run (one evaluation per step;
  // docs/benchmarks.md). Its time error, Euler − Heun (Heun's own is O(dt²)), must be ∝ dt:
  // the ratio of the two N's time errors is that of their steps up to the next order, O(r·dt)
  // relative with r ≈ 3 the flow's rate (‖κ‖, U) and dt = 0.033–0.065, i.e. 10–20 %: within 25 %
  // (measured 1.65 against 2). And the pair must cut the fine run's error at least in half
  // (measured 3.2×; what is left is the next order, O(H²) relative as above, and the time
  // error's own O(dt²)).
  const double dt_coarse = options(300, IntegratorKind::euler).dt, dt_fine = options(600, IntegratorKind::euler).dt;
  const auto euler_coarse = sph(300, IntegratorKind::euler), euler_fine = sph(600, IntegratorKind::euler);
  const double time_error_coarse = rms_uu_error(euler_coarse, coarse), time_error_fine = rms_uu_error(euler_fine, fine);
  const double e_euler_fine = rms_uu_error(euler_fine, oracle);
  const double e_euler_x = rms_uu_error(richardson_extrapolate(euler_coarse, 300, euler_fine, 600), oracle);
  MESSAGE("Euler: time error N = 300 " << time_error_coarse << ", N = 600 " << time_error_fine << "; RMS error N = 600 "
                                       << e_euler_fine << ", extrapolated " << e_euler_x);
  MESSAGE("steps: N = 300 " << dt_coarse << ", N = 600 " << dt_fine);
  CHECK(std::abs((time_error_coarse / time_error_fine) / (dt_coarse / dt_fine) - 1.0) < 0.25);
  CHECK(e_euler_x < 0.5 * e_euler_fine);
}

TEST_CASE("richardson_extrapolate_log: exact on X + (A + B ln n)/n, and leaves r² of a pure power where the pair leaves r") {
  Eigen::Matrix3d X, A, B;
  X << 0.5, 0.1, 0, 0.1, 0.3, 0.02, 0, 0.02, 0.2;
  A << 1, -2, 0.5, -2, 3, 0, 0.5, 0, -4;
  B << -3, 1, 0, 1, 2, 0.7, 0, 0.7, 1;
  auto at = [&](double m) { return Eigen::Matrix3d(X + (A + B * std::log(m)) / m); };
  // Doubling (the weights are then (1, −4, 4)) and uneven resolutions.
  for (const auto& n : {std::array<double, 3>{1000, 2000, 4000}, std::array<double, 3>{300, 700, 1600}}) {
    const std::vector<Eigen::Matrix3d> c{at(n[0])}, m{at(n[1])}, f{at(n[2])};
    // Round-off only: the weights' condition (κ ≈ 35) × their absolute sum (≤ 9) × ‖X‖·ε ≈ 5e-14.
    CHECK((richardson_extrapolate_log(c, n[0], m, n[1], f, n[2])[0] - X).norm() < 1e-13);
  }
  const std::vector<Eigen::Matrix3d> c{at(1000)}, m{at(2000)}, f{at(4000)};
  const Eigen::Matrix3d weights = c[0] - 4 * m[0] + 4 * f[0];
  CHECK((richardson_extrapolate_log(c, 1000, m, 2000, f, 4000)[0] - weights).norm() < 1e-13);

  // X + C n^(−p): the pair (n, 2n) in p = 1 leaves C n^(−p)·r with r = 2^(1−p) − 1, the triple
  // (n, 2n, 4n) leaves C n^(−p)·r² (the weights 1 − 4·2^(−p) + 4·4^(−p) = (1 − 2^(1−p))²).
  const double n = 500;
  for (const double p : {0.6, 0.8, 1.3}) {
    auto power = [&](double k) { return Eigen::Matrix3d(X + A * std::pow(k * n, -p)); };
    const std::vector<Eigen::Matrix3d> c1{power(1)}, m1{power(2)}, f1{power(4)};
    const double r = std::pow(2.0, 1 - p) - 1;
    const Eigen::Matrix3d pair = richardson_extrapolate(c1, n, m1, 2 * n)[0] - X;
    const Eigen::Matrix3d triple = richardson_extrapolate_log(c1, n, m1, 2 * n, f1, 4 * n)[0] - X;
    const Eigen::Matrix3d lead = A * std::pow(n, -p);
    // Round-off only: the pair's weights are closed-form (absolute sum 3); the triple's come from a
    // 3×3 solve (κ ≈ 35, absolute sum 9): ≈ 5e-14 with ‖X‖ ≈ 0.7.
    CHECK((pair - r * lead).norm() < 1e-14);
    CHECK((triple - r * r * lead).norm() < 1e-13);
  }
}

TEST_CASE("richardson_extrapolate_log: bad arguments name the parameter") {
  const std::vector<Eigen::Matrix3d> one(1, Eigen::Matrix3d::Identity()), two(2, Eigen::Matrix3d::Identity());
  CHECK(kinsph_test::parameter_of([&] { richardson_extrapolate_log(one, 1, one, 2, two, 4); }) == "samples");
  CHECK(kinsph_test::parameter_of([&] { richardson_extrapolate_log({}, 1, {}, 2, {}, 4); }) == "samples");
  CHECK(kinsph_test::parameter_of([&] { richardson_extrapolate_log(one, 1, one, 1, one, 4); }) == "n");
  CHECK(kinsph_test::parameter_of([&] { richardson_extrapolate_log(one, 1, one, 4, one, 2); }) == "n");
  CHECK(kinsph_test::parameter_of([&] { richardson_extrapolate_log(one, 0, one, 2, one, 4); }) == "n");
  CHECK(kinsph_test::parameter_of([&] { richardson_extrapolate_log(one, 1, one, 2, one, INFINITY); }) == "n");
}

TEST_CASE("richardson_extrapolate_quadratic: exact on X + A/n + B/n², leaves C/(8n³) of C/n³ at doubling") {
  Eigen::Matrix3d X, A, B, C;
  X << 0.5, 0.1, 0, 0.1, 0.3, 0.02, 0, 0.02, 0.2;
  A << 1, -2, 0.5, -2, 3, 0, 0.5, 0, -4;
  B << -3, 1, 0, 1, 2, 0.7, 0, 0.7, 1;
  C << 2, 0, 1, 0, -1, 0.3, 1, 0.3, 5;
  for (const auto& n : {std::array<double, 3>{1000, 2000, 4000}, std::array<double, 3>{300, 700, 1600}}) {
    auto at = [&](double m) { return Eigen::Matrix3d(X + A / m + B / (m * m)); };
    const std::vector<Eigen::Matrix3d> c{at(n[0])}, m{at(n[1])}, f{at(n[2])};
    // Round-off: κ ≈ 60 × absolute sum ≤ 6.4 × ‖X‖·ε ≈ 6e-14.
    CHECK((richardson_extrapolate_quadratic(c, n[0], m, n[1], f, n[2])[0] - X).norm() < 1e-13);
  }
  const double n = 50;  // C/n³ = 8e-6·C: far above the round-off of the weights (≈ 6e-14, above)
  auto cubic = [&](double m) { return Eigen::Matrix3d(X + A / m + B / (m * m) + C / (m * m * m)); };
  const std::vector<Eigen::Matrix3d> c{cubic(n)}, m{cubic(2 * n)}, f{cubic(4 * n)};
  const Eigen::Matrix3d left = richardson_extrapolate_quadratic(c, n, m, 2 * n, f, 4 * n)[0] - X;
  // (1 − 6/8 + 8/64)/3 = 1/8 of the coarse run's C/n³.
  CHECK((left - C / (8 * n * n * n)).norm() < 1e-13);
  // The argument checks are the log variant's.
  const std::vector<Eigen::Matrix3d> one(1, Eigen::Matrix3d::Identity()), two(2, Eigen::Matrix3d::Identity());
  CHECK_THROWS_AS(richardson_extrapolate_quadratic(one, 1, one, 2, two, 4), InvalidArgument);
  CHECK_THROWS_AS(richardson_extrapolate_quadratic(one, 2, one, 2, one, 4), InvalidArgument);
}

TEST_CASE("richardson_extrapolate_quadratic: SPH with fixed Wendland widths, the H⁴ term the pair leaves removed") {
  // The mixed flow of the pair's test at 200 neighbours, Heun at 0.8 × the stable step before
  // every step (`--dt auto`): the error is a·H² + b·H⁴ + d (d set by the neighbour count) with
  // H² = 100/N, so the pair (N, 2N) leaves Q/N² + d and the triple (N, 2N, 4N), which is
  // (4·pair(2N) − pair(N))/3, leaves d + O(1/N³). Two checks that can fail: the pairs' residual
  // falls like 1/N² (a pure 1/N² gives 4× per doubling, a floor 1×; ≥ 2.5× asked, 3.6× measured),
  // and the triple removes at least half of what the finer pair leaves (2.6× measured). These are
  // norms of whole ⟨uu⟩ trajectories, whose parts differ in sign over time, so they do not add as
  // the scalar model would: the halving is the bound asked, not a prediction from the ratio.
  const DoiModel model = kinsph_test::mixed_flow();
  const double t_end = 3.0, neighbours = 200;
  const auto oracle = kinsph_test::spectral_oracle(model, t_end);
  auto sph = [&](std::size_t N) {
    SphOptions o =
        kinsph_test::fixed_wendland(N, std::sqrt(neighbours / (2.0 * static_cast<double>(N))), IntegratorKind::heun);
    o.auto_step = true;
    return kinsph_test::sph_trajectory(model, o, t_end);
  };
  const auto r1 = sph(500), r2 = sph(1000), r4 = sph(2000);
  const double pair_coarse = rms_uu_error(richardson_extrapolate(r1, 500, r2, 1000), oracle);
  const double pair_fine = rms_uu_error(richardson_extrapolate(r2, 1000, r4, 2000), oracle);
  const double triple = rms_uu_error(richardson_extrapolate_quadratic(r1, 500, r2, 1000, r4, 2000), oracle);
  MESSAGE("RMS errors: N = 2000 " << rms_uu_error(r4, oracle) << ", pairs " << pair_coarse << " / " << pair_fine
                                  << ", triple " << triple);
  CHECK(pair_coarse > 2.5 * pair_fine);
  CHECK(triple < 0.5 * pair_fine);
}

TEST_CASE("richardson: the Wendland C4 kernel's (N, 2N) pair leaves less than the C2 kernel's") {
  // The reason the C4 kernel is offered: at a fixed neighbour count both kernels' errors are
  // a·H² + b·H⁴ + d, the pair removes a·H² whatever a is, and what it leaves — the H⁴ term and the
  // discrete sum's part d — is smaller for the smoother kernel. The mixed flow at 200 neighbours,
  // Heun at 0.8 × the stable step before every step, the pair (500, 1000): one inequality, which
  // fails if the smoother kernel buys nothing (1.3× here; 2.0× for the Euler pairs to t = 6).
  const DoiModel model = kinsph_test::mixed_flow();
  const double t_end = 3.0, neighbours = 200;
  const auto oracle = kinsph_test::spectral_oracle(model, t_end);
  auto pair_error = [&](KernelKind kernel) {
    auto sph = [&](std::size_t N) {
      SphOptions o = kinsph_test::fixed_wendland(N, std::sqrt(neighbours / (2.0 * static_cast<double>(N))),
                                                 IntegratorKind::heun, kernel);
      o.auto_step = true;
      return kinsph_test::sph_trajectory(model, o, t_end);
    };
    return rms_uu_error(richardson_extrapolate(sph(500), 500, sph(1000), 1000), oracle);
  };
  const double c2 = pair_error(KernelKind::wendland), c4 = pair_error(KernelKind::wendland_c4);
  MESSAGE("pair (500, 1000) RMS errors: C2 " << c2 << ", C4 " << c4);
  CHECK(c4 < c2);
}
