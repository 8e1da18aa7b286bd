// The --accuracy preset (solvers/accuracy/): the error measure, the BD error model's statistical
// constant where it is exact, and the preset's promise on flows the model was NOT fitted to
// (the fit, bench/accuracy_model/fit_bd_error_model.cpp, used shear and uniaxial elongation):
// planar elongation and two mixed κ with strain and rotation, isotropic start. docs/accuracy.md.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/flow.hpp"
#include "kinsph/solvers/accuracy/bd_error_model.hpp"
#include "kinsph/solvers/accuracy/resolution.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"

using namespace kinsph;

namespace {

// A solver whose ⟨uu⟩ records the time it is asked at: ⟨uu⟩ = t·e_x e_xᵀ.
class ClockSolver final : public Solver {
 public:
  std::string method() const override { return "clock"; }
  double time() const override { return t_; }
  std::uint64_t steps() const override { return 0; }
  void advance_to(double t) override { t_ = t; }
  Eigen::Matrix3d second_moment() const override {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m(0, 0) = t_;
    return m;
  }
  FourthMoment fourth_moment() const override { return FourthMoment::Zero(); }
  std::vector<double> density_at(std::span<const Eigen::Vector3d> p) const override {
    return std::vector<double>(p.size(), 0.0);
  }

 private:
  double t_ = 0;
};

struct HeldOutFlow {
  const char* name;
  DoiModel model;
  double t_end;
};

// U from 2 to 8, ‖κ‖_F up to ≈ 18, none of them shear or uniaxial elongation.
std::vector<HeldOutFlow> held_out_flows() {
  Eigen::Matrix3d rotating_strain;  // E = diag(−2, −1, 3)·…, Ω about x and z
  rotating_strain << -2, 3, 0, -1, -1, 2, 0, -2, 3;
  Eigen::Matrix3d strong_mixed;
  strong_mixed << -5, 0, 12, 2, -4, 0, 4, -3, 9;
  return {{"planar elongation U=6 Pe=3", {6.0, Flow::planar_elongation(3.0)}, 4.0},
          {"mixed U=3 |k|=6", {3.0, Flow(rotating_strain)}, 4.0},
          {"mixed U=8 |k|=17", {8.0, Flow(strong_mixed)}, 2.0}};
}

std::vector<Eigen::Matrix3d> oracle(const HeldOutFlow& f, int L = 32, double tol = 1e-10) {
  SpectralSolver s(f.model, SpectralOptions{L, tol, "isotropic", 0.0});
  return sample_second_moments(s, f.t_end);
}

}  // namespace

TEST_CASE("the error measure samples every 0.1 from t = 0 to t_end and is the RMS of the Frobenius norms") {
  ClockSolver clock;
  const auto uu = sample_second_moments(clock, 0.36);  // round(3.6) + 1 = 5 samples, the last at 0.36
  REQUIRE(uu.size() == 5);
  const double times[] = {0.0, 0.1, 0.2, 0.3, 0.36};
  for (std::size_t k = 0; k < uu.size(); ++k) CHECK(uu[k](0, 0) == doctest::Approx(times[k]).epsilon(1e-15));
  // Against a zero reference the error is sqrt(mean t_k²), computed by hand.
  const std::vector<Eigen::Matrix3d> zero(5, Eigen::Matrix3d::Zero());
  CHECK(rms_uu_error(uu, zero) == doctest::Approx(std::sqrt((0.01 + 0.04 + 0.09 + 0.1296) / 5)).epsilon(1e-14));
  CHECK_THROWS_AS(rms_uu_error(uu, std::vector<Eigen::Matrix3d>(4)), InvalidArgument);
  CHECK_THROWS_AS(sample_second_moments(clock, 1.0), InvalidArgument);  // not at t = 0
}

TEST_CASE("the BD pilot's C_s is 2/3 for independent isotropic rods") {
  // U = 0 at rest: the rods diffuse independently and stay uniform, so at every time
  // Σ_ab Var(u_a u_b) = ⟨(u·u)²⟩ − ‖I/3‖_F² = 2/3 exactly. The pilot estimates it from 16 seeds
  // at 21 times over t ≤ 2; the fluctuations of uu decorrelate as e^{−6t} (l = 2), i.e. by 0.55
  // between samples, so the 21 samples count as ≈ 21·0.45/1.55 ≈ 6 independent ones, each with 5
  // independent components (tr uu = 1): ν ≈ 16·6·5 = 480 degrees of freedom, a relative standard
  // deviation of √(2/ν) ≈ 0.065. The bound 0.33 is five of them.
  const BdPilot p = bd_pilot({0.0, Flow::rest()}, 2.0, 0.02, 2000, 16);
  CHECK(std::abs(p.seed_variance / (2.0 / 3.0) - 1.0) < 0.33);
  CHECK(p.independent == doctest::Approx(2.0 / 3.0).epsilon(0.01));  // 1 − ‖mean‖², mean ≈ I/3
}

TEST_CASE("bad targets are refused with the parameter named") {
  const DoiModel model{4.0, Flow::shear(1.0)};
  for (const double bad : {0.0, -1e-2, 1.0, std::nan("")}) {
    CHECK_THROWS_WITH_AS(choose_resolution(Method::bd, model, 1.0, bad), doctest::Contains("target_rms_error"),
                         InvalidArgument);
    CHECK_THROWS_WITH_AS(choose_resolution(Method::spectral, model, 1.0, bad), doctest::Contains("target_rms_error"),
                         InvalidArgument);
  }
  for (const Method m : {Method::bd, Method::spectral})
    CHECK_THROWS_WITH_AS(choose_resolution(m, model, 0.0, 1e-2), doctest::Contains("t_end"), InvalidArgument);
  // At rest above the transition the seeds order along random directions: the pilot's A is in the
  // hundreds (≈ 280–300 at U = 6, t = 3 measured), far past the 100 at which the preset refuses.
  CHECK_THROWS_WITH_AS(choose_resolution(Method::bd, {6.0, Flow::rest()}, 3.0, 1e-2), doctest::Contains("flow"),
                       InvalidArgument);
}

TEST_CASE("the spectral preset's L meets 1e-6 and 1e-9 on held-out flows") {
  // Reference: L + 8 at tol 1e-12 (one pilot step beyond the L + 4 the choice was measured
  // against: under geometric convergence, ρ < 1, its error is ρ² times that of L).
  for (const auto& f : held_out_flows())
    for (const double target : {1e-6, 1e-9}) {
      const Resolution r = choose_resolution(Method::spectral, f.model, f.t_end, target);
      SpectralSolver s(f.model, r.spectral);
      const double error = rms_uu_error(sample_second_moments(s, f.t_end), oracle(f, r.spectral.L + 8, 1e-12));
      std::printf("%s: %s -> measured %.3g\n", f.name, r.description.c_str(), error);
      CAPTURE(f.name);
      CAPTURE(target);
      CHECK(error <= target);
    }
}

TEST_CASE("the BD preset's N and dt meet 1e-2 and 3e-3 on held-out flows") {
  // The measured RMS is random. The run is planned for E/1.5 (bd_safety), so it fails only if the
  // mean square exceeds 2.25× its expectation (or the pilot under-estimates C_s by that much);
  // the mean square over ≥ 21 samples × 5 components has ≥ 30 effective degrees of freedom
  // (the correlation time is ≤ 0.2), and P(χ²_30/30 > 2.25) ≈ 1e-4. Seeds are fixed, so the
  // test is deterministic; the bound says how unlikely a seed is to fail it.
  for (const auto& f : held_out_flows()) {
    const auto reference = oracle(f);
    for (const double target : {1e-2, 3e-3}) {
      const Resolution r = choose_resolution(Method::bd, f.model, f.t_end, target);
      BrownianSolver bd(f.model, r.bd);
      const double error = rms_uu_error(sample_second_moments(bd, f.t_end), reference);
      std::printf("%s: %s -> measured %.3g\n", f.name, r.description.c_str(), error);
      CAPTURE(f.name);
      CAPTURE(target);
      CHECK(error <= target);
    }
  }
}
