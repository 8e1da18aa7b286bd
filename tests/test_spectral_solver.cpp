// SpectralSolver against exact solutions: pure diffusion (each degree decays at l(l+1)), rigid
// rotation (Δ commutes with rotations, so ψ(t) is the rotated, diffused initial state), exact mass,
// exact moments, start-up/cessation, and invalid input. Steady states and L-convergence are in
// test_spectral_convergence.cpp.
#include <doctest/doctest.h>

#include <omp.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/order_parameter.hpp"
#include "kinsph/solvers/spectral/gauss_legendre.hpp"
#include "kinsph/solvers/spectral/real_harmonics.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/spectral/watson_equilibrium.hpp"
#include "tests/invalid_argument_support.hpp"

using namespace kinsph;
using spectral::basis_index;

namespace {

SpectralSolver make(double U, Flow flow, int L, std::string init = "isotropic", double perturb = 0.0, double tol = 1e-10) {
  SpectralOptions o;
  o.L = L;
  o.tol = tol;
  o.init = std::move(init);
  o.perturb = perturb;
  return SpectralSolver(DoiModel{U, std::move(flow)}, o);
}

/// ∫ψ dA by a product rule that is exact for ψ of degree ≤ L.
double integral_of_density(const SpectralSolver& s, int L) {
  const auto rule = spectral::gauss_legendre(L / 2 + 1);
  const int nphi = L + 2;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  for (std::size_t q = 0; q < rule.x.size(); ++q)
    for (int k = 0; k < nphi; ++k) {
      const double x = rule.x[q], r = std::sqrt(1 - x * x), phi = 2 * std::numbers::pi * k / nphi;
      points.emplace_back(r * std::cos(phi), r * std::sin(phi), x);
      weights.push_back(rule.w[q] * 2 * std::numbers::pi / nphi);
    }
  const auto psi = s.density_at(points);
  double sum = 0.0;
  for (std::size_t i = 0; i < psi.size(); ++i) sum += weights[i] * psi[i];
  return sum;
}

}  // namespace

TEST_CASE("invalid options and arguments throw InvalidArgument naming the parameter") {
  const auto param = [](auto&& f) { return kinsph_test::parameter_of(f); };
  CHECK(param([] { make(0, Flow::rest(), 3); }) == "L");
  CHECK(param([] { make(0, Flow::rest(), 0); }) == "L");
  CHECK(param([] { make(0, Flow::rest(), 66); }) == "L");
  CHECK(param([] { make(0, Flow::rest(), 8, "isotropic", 0.0, 0.0); }) == "tol");
  CHECK(param([] { make(0, Flow::rest(), 8, "nematic-w"); }) == "init");
  CHECK(param([] { make(0, Flow::rest(), 8, "isotropic", 0.2); }) == "perturb");
  CHECK(param([] { make(2.0, Flow::rest(), 8, "nematic-z"); }) == "U");  // no nematic branch at U = 2
  CHECK(param([] { make(std::nan(""), Flow::rest(), 8); }) == "U");
  SpectralSolver s = make(0, Flow::rest(), 8);
  s.advance_to(0.5);
  CHECK(param([&] { s.advance_to(0.25); }) == "t_target");
  const std::vector<Eigen::Vector3d> bad{Eigen::Vector3d::Zero()};
  CHECK(param([&] { s.density_at(bad); }) == "points");
  CHECK(param([&] { s.set_coefficients(Eigen::VectorXd::Zero(3)); }) == "coefficients");
  CHECK(s.method() == "spectral");
  CHECK(s.time() == 0.5);
}

TEST_CASE("pure diffusion: degree l decays at rate l(l+1)") {
  const int L = 12;
  SpectralSolver s = make(0.0, Flow::rest(), L, "isotropic", 0.0, 1e-12);
  Eigen::VectorXd c0 = s.coefficients();
  for (int i = 1; i < c0.size(); ++i) c0[i] = 0.01 * std::sin(1.0 + i);
  s.set_coefficients(c0);
  const auto labels = spectral::basis_labels(L);
  for (double t : {0.02, 0.1, 0.3}) {
    s.advance_to(t);
    CHECK(s.time() == t);
    double worst = 0.0;
    for (int i = 0; i < c0.size(); ++i) {
      const int l = labels[static_cast<std::size_t>(i)].l;
      worst = std::max(worst, std::abs(s.coefficients()[i] - c0[i] * std::exp(-l * (l + 1.0) * t)));
    }
    // A linear decaying system: global error ≤ Σ local errors ≤ steps·tol ≈ 100·1e-12.
    CHECK(worst < 1e-10);
  }
  // The rate itself, degree by degree, from two times: log(c(t1)/c(t2))/(t2 − t1).
  SpectralSolver r = make(0.0, Flow::rest(), L, "isotropic", 0.0, 1e-12);
  r.set_coefficients(c0);
  r.advance_to(0.01);
  const Eigen::VectorXd c1 = r.coefficients();
  r.advance_to(0.03);
  for (int l : {2, 4, 6, 8}) {
    const int i = basis_index(l, 1);
    const double rate = std::log(c1[i] / r.coefficients()[i]) / 0.02;
    // δrate ≈ (abs error 1e-11)/(|c| ≥ 1e-3 · 0.02) ≈ 5e-7 at most.
    CHECK(rate == doctest::Approx(l * (l + 1.0)).epsilon(1e-6));
  }
}

TEST_CASE("pure rotation turns psi rigidly (while diffusion, which commutes with it, smooths it)") {
  const int L = 16;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  const double omega = 5.0;
  Eigen::Matrix3d kappa;  // u̇ = ω axis × u
  kappa << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  kappa *= omega;
  SpectralSolver s = make(0.0, Flow(kappa, "rotation"), L, "isotropic", 0.0, 1e-12);
  const Eigen::VectorXd c0 = spectral::watson_coefficients(L, 4.0, Eigen::Vector3d(1, 0, 0.2));
  s.set_coefficients(c0);
  const auto labels = spectral::basis_labels(L);
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (double t : {0.05, 0.2}) {
    s.advance_to(t);
    // Exact: ψ(u, t) = ψ_d(Rᵀu) with R the rotation by ωt about axis and ψ_d the diffused ψ0.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(omega * t, axis).toRotationMatrix();
    SpectralSolver diffused = make(0.0, Flow::rest(), L);
    Eigen::VectorXd cd = c0;
    for (int i = 0; i < cd.size(); ++i) {
      const int l = labels[static_cast<std::size_t>(i)].l;
      cd[i] *= std::exp(-l * (l + 1.0) * t);
    }
    diffused.set_coefficients(cd);
    std::vector<Eigen::Vector3d> points, turned_back;
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      points.push_back(u);
      turned_back.push_back(R.transpose() * u);
    }
    const auto got = s.density_at(points);
    const auto want = diffused.density_at(turned_back);
    for (std::size_t k = 0; k < got.size(); ++k) CHECK(std::abs(got[k] - want[k]) < 1e-9);  // ψ ≈ 0.1, tol 1e-12·steps
  }
}

TEST_CASE("mass is exactly 1 throughout a nonlinear shear run") {
  const int L = 16;
  SpectralSolver s = make(8.0, Flow::shear(21.0), L, "isotropic", 1e-3);
  for (int k = 1; k <= 8; ++k) {
    s.advance_to(0.25 * k);
    CHECK(std::abs(std::sqrt(4 * std::numbers::pi) * s.coefficients()[0] - 1.0) < 1e-15);
    CHECK(std::abs(integral_of_density(s, L) - 1.0) < 1e-12);  // exact quadrature, rounding only
    CHECK(s.second_moment().trace() == doctest::Approx(1.0).epsilon(1e-14));
  }
}

TEST_CASE("moments: fourth contracts to second, second from density quadrature") {
  const int L = 16;
  SpectralSolver s = make(8.0, Flow::shear(3.0), L, "nematic-x", 0.01);
  s.advance_to(0.3);
  const FourthMoment m4 = s.fourth_moment();
  const Eigen::Matrix3d uu = s.second_moment();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double contracted = 0.0;
      for (int c = 0; c < 3; ++c) contracted += m4(3 * a + b, 3 * c + c);
      CHECK(std::abs(contracted - uu(a, b)) < 1e-14);  // ⟨u_a u_b (u·u)⟩ = ⟨u_a u_b⟩
    }
  CHECK((m4 - m4.transpose()).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("time-dependent flows: start-up and cessation") {
  const Eigen::Matrix3d shear = shear_kappa(3.0);
  SUBCASE("start-up from the isotropic rest state equals a shear run started later") {
    SpectralSolver s = make(4.0, Flow::start_up(shear, 0.5), 16);
    s.advance_to(0.5);
    CHECK(s.coefficients().tail(s.coefficients().size() - 1).cwiseAbs().maxCoeff() == 0.0);  // rest: isotropic exactly
    s.advance_to(2.0);
    SpectralSolver ref = make(4.0, Flow(shear, "shear"), 16);
    ref.advance_to(1.5);
    CHECK((s.coefficients() - ref.coefficients()).cwiseAbs().maxCoeff() < 1e-8);
  }
  SUBCASE("cessation inside a step agrees with landing on the switch") {
    SpectralSolver across = make(4.0, Flow::cessation(shear, 1.0), 16, "isotropic", 1e-3);
    SpectralSolver landing = make(4.0, Flow::cessation(shear, 1.0), 16, "isotropic", 1e-3);
    across.advance_to(0.9);  // from 0.9, the proposed steps step over t = 1
    across.advance_to(3.0);
    landing.advance_to(1.0);
    landing.advance_to(3.0);
    CHECK((across.coefficients() - landing.coefficients()).cwiseAbs().maxCoeff() < 1e-8);
    // At U = 4 the isotropic state is stable: linearised, the l = 2 modes (hence S) decay at
    // 6(1 − U/5) = 1.2. Late, S ≲ 1e-2, so the quadratic terms shift the measured rate by ≲ 1%.
    landing.advance_to(7.0);
    const double S7 = scalar_order_parameter(landing.second_moment());
    landing.advance_to(9.0);
    const double S9 = scalar_order_parameter(landing.second_moment());
    CHECK(S7 < 1e-2);
    CHECK(-std::log(S9 / S7) / 2.0 == doctest::Approx(1.2).epsilon(1e-2));
  }
}

TEST_CASE("results do not depend on the OpenMP thread count (bitwise)") {
  // The solver runs serially on purpose (fixed operation order); this pins that down, since
  // Eigen could otherwise thread its products.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    SpectralSolver s = make(8.0, Flow::shear(21.0), 16, "isotropic", 1e-3);
    s.advance_to(0.5);
    return s.coefficients();
  };
  const int saved = omp_get_max_threads();
  const Eigen::VectorXd one = run(1), two = run(2);
  omp_set_num_threads(saved);
  CHECK((one.array() == two.array()).all());
}
