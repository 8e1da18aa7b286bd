// BrownianSolver as a Solver: its contract (arguments, time stepping, moments, density) and its
// reproducibility (seeded, independent of the thread count, bit for bit).
#include <doctest/doctest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <tuple>
#include <numbers>
#include <vector>

#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/bd/rod_density.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/core/initial_states.hpp"
#include "tests/invalid_argument_support.hpp"

using namespace kinsph;

namespace {

BrownianOptions options(std::size_t N, double dt, const char* init = "isotropic", std::uint64_t seed = 1) {
  BrownianOptions o;
  o.N = N;
  o.dt = dt;
  o.init = init;
  o.seed = seed;
  return o;
}

DoiModel nematic_in_shear() {
  DoiModel m;
  m.U = 6.0;
  m.flow = Flow::shear(3.0);
  return m;
}

struct Rods {
  std::vector<double> x, y, z;
  bool operator==(const Rods&) const = default;
};
Rods rods_of(const BrownianSolver& s) {
  return {{s.x().begin(), s.x().end()}, {s.y().begin(), s.y().end()}, {s.z().begin(), s.z().end()}};
}

}  // namespace

TEST_CASE("bad arguments raise InvalidArgument naming the parameter") {
  using kinsph_test::parameter_of;
  CHECK(parameter_of([] { BrownianSolver(DoiModel{}, options(0, 1e-3)); }) == "N");
  for (double dt : {0.0, -1e-3, std::nan(""), std::numeric_limits<double>::infinity()})
    CHECK(parameter_of([dt] { BrownianSolver(DoiModel{}, options(10, dt)); }) == "dt");
  for (const char* init : {"", "isotropic ", "nematic", "nematic-w", "aligned-xy", "random"})
    CHECK(parameter_of([init] { BrownianSolver(DoiModel{}, options(10, 1e-3, init)); }) == "init");
  for (double w : {-0.1, 1e-5, 5.0, std::nan("")})
    CHECK(parameter_of([w] {
            BrownianOptions o = options(10, 1e-3);
            o.kde_width = w;
            BrownianSolver(DoiModel{}, o);
          }) == "kde_width");
  CHECK(parameter_of([] { BrownianSolver(DoiModel{std::nan(""), Flow{}}, options(10, 1e-3)); }) == "U");
  BrownianSolver s(DoiModel{}, options(10, 0.1));
  s.advance_to(0.3);
  CHECK(parameter_of([&] { s.advance_to(0.2); }) == "t_target");
  CHECK(parameter_of([&] { s.advance_to(std::nan("")); }) == "t_target");
  CHECK(s.time() == 0.3);
}

TEST_CASE("every documented initial state: unit rods, the requested statistics") {
  for (const char* init : {"isotropic", "fibonacci", "nematic-x", "nematic-y", "nematic-z", "aligned-x", "aligned-y",
                           "aligned-z"}) {
    CAPTURE(init);
    DoiModel m;
    m.U = 8.0;
    const BrownianSolver s(m, options(3000, 1e-3, init, 5));
    CHECK(s.method() == "bd");
    CHECK(s.size() == 3000);
    CHECK(s.time() == 0.0);
    CHECK(s.steps() == 0);
    for (std::size_t i = 0; i < s.size(); ++i) CHECK(std::abs(std::hypot(s.x()[i], s.y()[i], s.z()[i]) - 1.0) < 1e-14);
    CHECK(s.second_moment().trace() == doctest::Approx(1.0).epsilon(1e-14));
  }
  DoiModel m;
  m.U = 8.0;
  const BrownianSolver aligned(m, options(100, 1e-3, "aligned-y"));
  CHECK(aligned.second_moment()(1, 1) == 1.0);
  // nematic-z samples the rest nematic of U = 8 (S = 0.8406...): within 4 standard errors,
  // sd(P2) < 1 so SE < 1/√N.
  const BrownianSolver nematic(m, options(20000, 1e-3, "nematic-z", 3));
  const double p2 = 1.5 * nematic.second_moment()(2, 2) - 0.5;
  CHECK(std::abs(p2 - 0.840634306486571) < 4.0 / std::sqrt(20000.0));
  // The shared sampler is used as is (same seed, same points).
  ParticleStore store;
  fill_uniform_random(store, 100, 9);
  const BrownianSolver iso(DoiModel{}, options(100, 1e-3, "isotropic", 9));
  for (std::size_t i = 0; i < 100; ++i) CHECK(iso.x()[i] == store.x[i]);
}

TEST_CASE("advance_to takes steps of dt and lands exactly on the target") {
  BrownianSolver s(nematic_in_shear(), options(2000, 0.1));
  s.advance_to(0.25);
  CHECK(s.time() == 0.25);
  CHECK(s.steps() == 3);  // 0.1, 0.1, 0.05
  s.advance_to(0.25);
  CHECK(s.steps() == 3);
  s.advance_to(1.0);
  CHECK(s.time() == 1.0);
  CHECK(s.steps() == 11);  // from 0.25: eight of 0.1 to 1.05 → seven to 0.95, one of 0.05
  // No sliver step: a target within 1e-9·dt of a step end takes that step's place.
  s.advance_to(1.1 + 1e-12);
  CHECK(s.steps() == 12);
  CHECK(s.time() == 1.1 + 1e-12);
}

TEST_CASE("the fused mean field is the rods' own second moment; fourth moment by brute force") {
  BrownianSolver s(nematic_in_shear(), options(5000 + 17, 2e-3, "nematic-x"));
  s.advance_to(0.05);
  Eigen::Matrix3d uu = Eigen::Matrix3d::Zero();
  FourthMoment q = FourthMoment::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d u(s.x()[i], s.y()[i], s.z()[i]);
    CHECK(std::abs(u.norm() - 1.0) < 1e-14);
    uu += u * u.transpose();
    Eigen::Matrix<double, 9, 1> uu9;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) uu9(3 * a + b) = u(a) * u(b);
    q += uu9 * uu9.transpose();
  }
  const double n = static_cast<double>(s.size());
  // Sums of n terms ≤ 1 in different orders: rounding ≤ n·1.1e-16 relative to the O(1) mean.
  CHECK((s.second_moment() - uu / n).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((s.fourth_moment() - q / n).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("identical rods for 1 and 2 threads, bit for bit; the seed is what changes a run") {
  auto run = [](int threads, std::uint64_t seed) {
    omp_set_num_threads(threads);
    BrownianSolver s(nematic_in_shear(), options(3 * 1024 + 333, 1e-2, "isotropic", seed));
    s.advance_to(0.5);
    const Eigen::Matrix3d uu = s.second_moment();
    const FourthMoment q = s.fourth_moment();
    const std::vector<Eigen::Vector3d> points = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 1, 0).normalized()};
    return std::tuple{rods_of(s), uu, q, s.density_at(points)};
  };
  const int before = omp_get_max_threads();
  const auto one = run(1, 11);
  const auto two = run(2, 11);
  omp_set_num_threads(before);
  CHECK(std::get<0>(one) == std::get<0>(two));
  CHECK(std::get<1>(one) == std::get<1>(two));
  CHECK(std::get<2>(one) == std::get<2>(two));
  CHECK(std::get<3>(one) == std::get<3>(two));
  const auto other_seed = run(2, 12);
  CHECK(!(std::get<0>(other_seed) == std::get<0>(two)));
}

TEST_CASE("density_at: the symmetric von Mises–Fisher estimate, exact for identical rods") {
  DoiModel m;
  const BrownianSolver s(m, options(1000, 1e-3, "aligned-z"));
  const double h = s.kde_width();
  CHECK(h == doctest::Approx(std::pow(1000.0, -1.0 / 6.0)).epsilon(1e-15));
  const double kappa = 1.0 / (h * h);
  std::vector<Eigen::Vector3d> points;
  for (double c : {1.0, 0.9, 0.3, 0.0, -0.5, -1.0}) points.emplace_back(std::sqrt(1 - c * c), 0.0, c);
  const std::vector<double> psi = s.density_at(points);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double c = points[k].z();
    const double exact = kappa / (4 * std::numbers::pi * std::sinh(kappa)) * std::cosh(kappa * c);
    CHECK(psi[k] == doctest::Approx(exact).epsilon(1e-13));
  }
  // ∫ψ̂ dA = 2π ∫ ψ̂(c) dc = 1: composite Simpson on 4000 intervals, error ~ (κ·2/4000)⁴ ≈ 1e-11.
  const int intervals = 4000;
  double integral = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double c = -1.0 + 2.0 * i / intervals;
    const double w = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    integral += w * bd::symmetric_vmf_kernel(h, c);
  }
  integral *= 2.0 * std::numbers::pi * (2.0 / intervals) / 3.0;
  CHECK(integral == doctest::Approx(1.0).epsilon(1e-9));
  // Isotropic rods: ψ̂(p) is 1/(4π) up to sampling noise, Var ψ̂ = (E K² − (4π)⁻²)/N with
  // E K² = ½ ∫ K(c)² dc (Simpson again); each point within 4 standard deviations.
  BrownianOptions o = options(20000, 1e-3, "isotropic", 4);
  o.kde_width = 0.3;
  const BrownianSolver iso(m, o);
  double second = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double c = -1.0 + 2.0 * i / intervals;
    const double w = (i == 0 || i == intervals) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    second += w * std::pow(bd::symmetric_vmf_kernel(0.3, c), 2);
  }
  second *= 0.5 * (2.0 / intervals) / 3.0;
  const double sd = std::sqrt((second - 1.0 / std::pow(4 * std::numbers::pi, 2)) / 20000.0);
  std::vector<Eigen::Vector3d> probe = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                        Eigen::Vector3d(1, -2, 3).normalized()};
  for (double v : iso.density_at(probe)) CHECK(std::abs(v - 1.0 / (4 * std::numbers::pi)) < 4 * sd);
}
