// The SPH --accuracy preset (solvers/accuracy/sph_resolution.hpp): its configuration, its promise
// on flows the model was NOT fitted to (the fit, bench/accuracy_model/fit_sph_error_model.cpp,
// used the time-to-accuracy grid's uniaxial and planar elongation, shear U = 4 and a weak mixed
// κ), and its refusals. docs/accuracy.md.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/flow.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/accuracy/resolution.hpp"
#include "kinsph/solvers/accuracy/sph_resolution.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

using namespace kinsph;

TEST_CASE("the preset's configuration keeps K = 2NH² = 100 neighbours, widths capped at π/4, RKC2 at its step") {
  const DoiModel model{4.0, Flow::shear(1.0)};
  const double rate = sph_step_rate(model, 10.0);
  CHECK(rate == doctest::Approx(6.0 + 1.0 + 8.0));  // 6 + ‖κ‖_F + 2U
  for (const std::size_t N : {250u, 1000u, 8000u}) {
    const SphOptions o = sph_preset_options(N, rate);
    CHECK(2.0 * static_cast<double>(N) * o.H * o.H == doctest::Approx(sph_preset_neighbours).epsilon(1e-12));
    CHECK(o.kernel == KernelKind::wendland);
    CHECK(o.width == WidthMode::adaptive);
    CHECK(o.pilot == PilotWidths::bingham);
    CHECK(o.integrator == IntegratorKind::rkc);
    CHECK_FALSE(o.auto_step);
    CHECK(o.dt == sph_preset_step(N, rate));
    CHECK(o.init == "fibonacci");
    CHECK_NOTHROW(o.validate());
  }
  CHECK(sph_preset_options(50, rate).H == doctest::Approx(std::numbers::pi / 4));  // sqrt(100/100) = 1 > π/4
}

TEST_CASE("the preset's step is the largest divisor of 0.1 within λ·dt·√(N/1000) ≤ θ, so it falls as N^(−½)") {
  for (const double rate : {7.0, 15.0, 23.45, 43.0}) {
    for (const std::size_t N : {100u, 250u, 483u, 1000u, 2000u, 4000u, 8000u, 100000u}) {
      CAPTURE(rate);
      CAPTURE(N);
      const double dt = sph_preset_step(N, rate), scale = rate * std::sqrt(static_cast<double>(N) / 1000.0);
      const double k = 0.1 / dt;
      CHECK(k == doctest::Approx(std::round(k)).epsilon(1e-12));  // the steps land on the samples
      CHECK(scale * dt <= sph_step_scale * (1 + 1e-12));
      if (std::round(k) > 1) CHECK(scale * 0.1 / (std::round(k) - 1) > sph_step_scale);  // the largest such
    }
    // Four times the particles take twice the steps, up to the rounding of each count k = ⌈x⌉
    // (x ≤ k < x + 1): |k₄/k₁ − 2| < 2/k₁.
    const double k1 = 0.1 / sph_preset_step(100000, rate), k4 = 0.1 / sph_preset_step(400000, rate);
    CHECK(std::abs(k4 / k1 - 2.0) < 2.0 / k1);
  }
  // The fit's uniaxial elongation, κ = Pe·diag(−1, −1, 2): λ = 6 + 2√6 + 15 = 25.9; at N = 1000
  // 1.2/λ = 0.046, so three steps an output interval.
  const double elongation = sph_step_rate({7.5, Flow::elongation(2.0)}, 6.0);
  CHECK(elongation == doctest::Approx(21.0 + 2.0 * std::sqrt(6.0)));
  CHECK(sph_preset_step(1000, elongation) == doctest::Approx(0.1 / 3));
  for (const double bad : {0.0, -1.0, std::nan(""), HUGE_VAL})
    CHECK_THROWS_WITH_AS(sph_preset_step(1000, bad), doctest::Contains("rate"), InvalidArgument);
}

TEST_CASE("the step's probe sets θ from the θ it ran at, as RKC2's error ∝ θ², never past the nominal, shrinking at most 8×") {
  const double d0 = 1e-2, share = sph_step_share * d0;
  CHECK(sph_probed_step_scale(1.2, 1.2, share, d0) == 1.2);  // at its share: kept
  CHECK(sph_probed_step_scale(1.2, 1.2, 0.0, d0) == 1.2);
  // Four times the share asks for half the θ, and the error falls to it.
  const double shrunk = sph_probed_step_scale(1.2, 1.2, 4 * share, d0);
  CHECK(shrunk == doctest::Approx(0.6).epsilon(1e-12));
  CHECK(4 * share * (shrunk / 1.2) * (shrunk / 1.2) == doctest::Approx(share));
  CHECK(sph_probed_step_scale(1.2, 1.2, 1.0, 1e-9) == doctest::Approx(1.2 / 8));  // d₀ near 0: at most 8
  // Where the step is capped at the output interval the probe ran below the nominal θ: λ = 12 at
  // N₀ = 250 runs dt = 0.1, θ_eff = 0.6. Twice its share there asks for 0.6/√2, which takes the
  // step below the cap; a quarter of its share allows 2 × 0.6, held to the nominal 1.2.
  const double effective = sph_effective_step_scale(250, 12.0, sph_preset_step(250, 12.0));
  CHECK(effective == doctest::Approx(0.6));
  const double capped = sph_probed_step_scale(1.2, effective, 2 * share, d0);
  CHECK(capped == doctest::Approx(0.6 / std::sqrt(2.0)));
  CHECK(sph_preset_step(250, 12.0, capped) < 0.1);
  CHECK(sph_probed_step_scale(1.2, effective, share / 4, d0) == 1.2);
  // From the probe's three trajectories: e_t = 2·RMS‖X(dt) − X(dt/2)‖, d₀ = RMS‖X(N₀) − X(2N₀)‖
  // (constant offsets in ⟨uu⟩_xx: the RMS of a constant is itself).
  const std::vector<Eigen::Matrix3d> at(11, Eigen::Matrix3d::Identity() / 3.0);
  std::vector<Eigen::Matrix3d> halved = at, next = at;
  for (auto& m : halved) m(0, 0) += 2 * share;  // e_t = 4 × the share
  for (auto& m : next) m(0, 0) += d0;
  CHECK(sph_step_scale_from_probe(250, 12.0, 1.2, at, halved, next) ==
        doctest::Approx(sph_probed_step_scale(1.2, effective, 4 * share, d0)).epsilon(1e-12));
  CHECK(sph_step_scale_from_probe(250, 12.0, 1.2, at, halved, next) == doctest::Approx(0.3));
}

TEST_CASE("the pair preset's configuration keeps K = 2NH² = 200 neighbours and equal steps") {
  for (const std::size_t N : {250u, 1000u, 4000u}) {
    const SphOptions o = sph_pair_preset_options(N);
    CHECK(2.0 * static_cast<double>(N) * o.H * o.H == doctest::Approx(sph_pair_neighbours).epsilon(1e-12));
    CHECK(o.kernel == KernelKind::wendland);
    CHECK(o.width == WidthMode::adaptive);
    CHECK(o.pilot == PilotWidths::bingham);
    CHECK(o.integrator == IntegratorKind::euler);  // its O(dt) term is one the pair cancels
    CHECK(o.auto_step);
    CHECK(o.step_multiple == 1);
    CHECK(o.init == "fibonacci");
    CHECK_NOTHROW(o.validate());
  }
}

TEST_CASE("targets and times outside the model's range are refused with the parameter and the range") {
  const DoiModel model{4.0, Flow::shear(1.0)};
  for (const double bad : {0.0, -1e-2, 9.9e-4, 0.6, std::nan("")}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH_AS(choose_resolution(Method::sph, model, 1.0, bad), doctest::Contains("target_rms_error"),
                         InvalidArgument);
    CHECK_THROWS_WITH_AS(choose_resolution(Method::sph, model, 1.0, bad), doctest::Contains("[1e-3, 0.5]"),
                         InvalidArgument);
  }
  for (const double bad : {0.0, -1.0, 2000.0})
    CHECK_THROWS_WITH_AS(choose_resolution(Method::sph, model, bad, 1e-2), doctest::Contains("t_end"),
                         InvalidArgument);
}

TEST_CASE("the SPH preset's N meets 1e-2 and 5e-3 on held-out flows") {
  // Held out: weak shear at another U and rate than the fit's (U = 2, Pe = 2), planar elongation
  // at another U and rate (U = 5, Pe = 2), and a strong mixed κ with strain and rotation about
  // every axis (U = 5, ‖κ‖_F ≈ 15.7, rows −4 6 0 / −3 −2 8 / 0 −9 6; at 1e-2 only: its pilot to
  // N = 4000 for 5e-3 is the test's cost). The runs are deterministic (Fibonacci start). The
  // oracle: the spectral solver at L = 32, tol 1e-10 (⟨uu⟩ to ≲ 1e-9, docs/benchmarks.md), far
  // below E.
  Eigen::Matrix3d strong;
  strong << -4, 6, 0, -3, -2, 8, 0, -9, 6;
  struct HeldOut {
    const char* name;
    DoiModel model;
    double t_end;
    std::vector<double> targets;
  };
  for (const HeldOut& f : {HeldOut{"shear U=2 Pe=2", {2.0, Flow::shear(2.0)}, 2.0, {1e-2, 5e-3}},
                           HeldOut{"planar U=5 Pe=2", {5.0, Flow::planar_elongation(2.0)}, 2.0, {1e-2, 5e-3}},
                           HeldOut{"mixed U=5 |k|=16", {5.0, Flow(strong)}, 2.0, {1e-2}}}) {
    SpectralSolver oracle_solver(f.model, SpectralOptions{32, 1e-10, "isotropic", 0.0});
    const auto oracle = sample_second_moments(oracle_solver, f.t_end);
    for (const double target : f.targets) {
      const Resolution r = choose_resolution(Method::sph, f.model, f.t_end, target);
      // The plan: the predicted error, floor included, is within E/s.
      CHECK(r.predicted_rms_error <= target / sph_safety * (1 + 1e-12));
      SphSolver sph(f.model, r.sph);
      sph.on_warning = {};
      const double error = rms_uu_error(sample_second_moments(sph, f.t_end), oracle);
      std::printf("%s: %s -> measured %.3g\n", f.name, r.description.c_str(), error);
      CAPTURE(f.name);
      CAPTURE(target);
      CHECK(error <= target);
    }
  }
}

TEST_CASE("below 3e-3 the preset runs a pair, and its N meets 2.5e-3 to 1e-3 on held-out flows") {
  // The held-out flows of the single-run test above, t ≤ 2; the strong mixed κ is refused at 1e-3
  // (its pilot to the pair (2000, 4000) still has an error of 1e-2 and asks for N ≈ 10⁵), which
  // the refusal names. The pair runs as ExtrapolatedSphSolver (make_solver), as `kinsph run
  // --accuracy` runs it.
  struct HeldOut {
    const char* name;
    DoiModel model;
    std::vector<double> targets;
  };
  for (const HeldOut& f : {HeldOut{"shear U=2 Pe=2", {2.0, Flow::shear(2.0)}, {2.5e-3, 2e-3, 1e-3}},
                           HeldOut{"planar U=5 Pe=2", {5.0, Flow::planar_elongation(2.0)}, {1e-3}}}) {
    const double t_end = 2;
    SpectralSolver oracle_solver(f.model, SpectralOptions{32, 1e-10, "isotropic", 0.0});
    const auto oracle = sample_second_moments(oracle_solver, t_end);
    for (const double target : f.targets) {
      const Resolution r = choose_resolution(Method::sph, f.model, t_end, target);
      const std::string name = f.name;
      CAPTURE(name);
      CAPTURE(target);
      REQUIRE(r.sph_pair);
      CHECK(r.predicted_rms_error <= target / sph_safety * (1 + 1e-12));
      const double error = rms_uu_error(sample_second_moments(*make_solver(r, f.model), t_end), oracle);
      std::printf("%s: %s -> measured %.3g\n", f.name, r.description.c_str(), error);
      CHECK(error <= target);
    }
  }
  Eigen::Matrix3d strong;
  strong << -4, 6, 0, -3, -2, 8, 0, -9, 6;
  CHECK_THROWS_WITH_AS(choose_resolution(Method::sph, {5.0, Flow(strong)}, 2.0, 1e-3),
                       doctest::Contains("reaches with N <= 4000"), InvalidArgument);
  // At 3e-3 the preset runs one, whose step's probe on this flow shrinks θ (the step's error at
  // N₀ is ~11× its share: RKC2's error constant is ~300× elongation's, docs/accuracy.md).
  const Resolution one = choose_resolution(Method::sph, {5.0, Flow(strong)}, 2.0, 3e-3);
  CHECK_FALSE(one.sph_pair);
  CHECK(one.sph.integrator == IntegratorKind::rkc);
  CHECK(one.sph_step_scale < sph_step_scale);
  CHECK(one.sph.dt == sph_preset_step(one.sph.N, sph_step_rate({5.0, Flow(strong)}, 2.0), one.sph_step_scale));
  CHECK(one.predicted_rms_error <= 3e-3 / sph_safety * (1 + 1e-12));
}

TEST_CASE("a form asked for is run where its model holds, with no fallback") {
  const DoiModel model{2.0, Flow::shear(2.0)};
  CHECK(choose_resolution(Method::sph, model, 0.5, 1e-2, {}, SphPresetForm::pair).sph_pair);
  CHECK_FALSE(choose_resolution(Method::sph, model, 0.5, 3e-3, {}, SphPresetForm::single).sph_pair);
  CHECK_THROWS_WITH_AS(choose_resolution(Method::sph, model, 0.5, 2e-3, {}, SphPresetForm::single),
                       doctest::Contains("[3e-3, 0.5] for one SPH run"), InvalidArgument);
}

TEST_CASE("the preset's form changes at sph_pair_below: a pair below it, one run from it on") {
  const DoiModel model{2.0, Flow::shear(2.0)};
  const Resolution below = choose_resolution(Method::sph, model, 0.5, 0.99 * sph_pair_below);
  const Resolution at = choose_resolution(Method::sph, model, 0.5, sph_pair_below);
  CHECK(below.sph_pair);
  CHECK(below.sph.integrator == IntegratorKind::euler);
  CHECK(below.description.find("sph pair N = ") != std::string::npos);
  CHECK_FALSE(at.sph_pair);
  CHECK(at.sph.integrator == IntegratorKind::rkc);
  CHECK(make_solver(below, model)->method() == "sph-pair");
  CHECK(make_solver(at, model)->method() == "sph");
}

TEST_CASE("the pilots tell each run as it ends, in the order they ran") {
  const DoiModel model{2.0, Flow::shear(2.0)};
  std::vector<std::string> lines;
  const PilotProgress collect = [&](const std::string& line) { lines.push_back(line); };
  const Resolution single = choose_resolution(Method::sph, model, 0.5, 1e-2, collect);
  // N₀ and 2N₀, the step's probe (N₀ at half the step), then 4N₀ at least; each with its step.
  REQUIRE(lines.size() >= 4);
  CHECK(lines[0].find("sph N = 250, dt = 0.1: ") == 0);  // λ = 6 + 2 + 4 = 12: θ/(λ·√0.25) = 0.2
  CHECK(lines[1].find("sph N = 500, dt = 0.1: ") == 0);
  CHECK(lines[2].find("sph N = 250, dt = 0.05 (the step's probe): ") == 0);
  // The last line is the finest level (a probe is followed by at least one level).
  const std::string last = lines.back().substr(std::string("sph N = ").size());
  CHECK(single.description.find("pilot to N = " + last.substr(0, last.find(','))) != std::string::npos);
  lines.clear();
  choose_resolution(Method::sph, model, 0.5, 2e-3, collect);
  REQUIRE(lines.size() >= 3);
  CHECK(lines[0].find("sph pair N = 250 and 500: ") == 0);
  lines.clear();
  const Resolution spectral = choose_resolution(Method::spectral, model, 0.5, 1e-6, collect);
  REQUIRE_FALSE(lines.empty());
  CHECK(lines[0].find("spectral L = 4: ") == 0);
  // Every degree the pilot ran, once (its runs are cached): L + 4, the choice's partner, among them.
  std::vector<std::string> degrees;
  for (const std::string& l : lines) degrees.push_back(l.substr(0, l.find(':')));
  std::sort(degrees.begin(), degrees.end());
  CHECK(std::adjacent_find(degrees.begin(), degrees.end()) == degrees.end());
  CHECK(std::count(degrees.begin(), degrees.end(), "spectral L = " + std::to_string(spectral.spectral.L + 4)) == 1);
}
