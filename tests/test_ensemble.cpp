// Batched ensembles: M material points advanced together must be, bitwise, M separate runs —
// for any thread count — and must report each point's own moments and stress.
#include <doctest/doctest.h>
#include <omp.h>

#include <algorithm>
#include <vector>

#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/solvers/ensemble/ensemble.hpp"
#include "kinsph/solvers/ensemble/solver_factories.hpp"
#include "kinsph/core/errors.hpp"
#include "tests/invalid_argument_support.hpp"
#include "tests/particle_positions_support.hpp"

using namespace kinsph;
using kinsph_test::positions_by_id;

namespace {

SphOptions small_sph(std::size_t N, double H, double dt) {
  SphOptions o;
  o.N = N;
  o.H = H;
  o.dt = dt;
  o.integrator = IntegratorKind::heun;
  return o;
}

// Five points with different flows and their own seeds: what a heterogeneous macro flow gives.
std::vector<DoiModel> mixed_models() {
  return {{4.0, Flow::shear(1.0)},
          {7.5, Flow::elongation(2.0)},
          {4.0, Flow::rest()},
          {8.0, Flow::shear(3.0)},
          {6.0, Flow::start_up(elongation_kappa(0.5), 0.1)}};
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::equal(a.data(), a.data() + a.size(), b.data());  // == on doubles: exact, and NaN-free here
}

}  // namespace

TEST_CASE("M points advanced together equal M separate runs bitwise, with 1 and with 2 threads") {
  const SphOptions base = small_sph(200, 0.5, 0.02);
  const auto models = mixed_models();
  const double t_end = 0.3;

  std::vector<SphSolver> separate;
  for (std::size_t p = 0; p < models.size(); ++p) {
    SphOptions o = base;
    o.seed = base.seed + p;
    separate.emplace_back(models[p], o);
    separate.back().on_warning = {};
    separate.back().advance_to(0.1);
    separate.back().advance_to(t_end);
  }

  const int before = omp_get_max_threads();
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    omp_set_num_threads(threads);
    Ensemble ensemble(models, sph_points(base, PointSeeds::distinct));
    ensemble.advance_to(0.1);
    ensemble.advance_to(t_end);
    CHECK(ensemble.time() == t_end);
    // The outer region must not leak its nested team size of 1 into the caller.
    CHECK(omp_get_max_threads() == threads);
    const auto uu = ensemble.second_moments();
    const auto uuuu = ensemble.fourth_moments();
    for (std::size_t p = 0; p < models.size(); ++p) {
      CAPTURE(p);
      const auto& point = dynamic_cast<const SphSolver&>(ensemble.local(p));
      CHECK(point.steps() == separate[p].steps());
      CHECK(positions_by_id(point.particles()) == positions_by_id(separate[p].particles()));
      CHECK(same_bits(uu[p], separate[p].second_moment()));
      CHECK(same_bits(uuuu[p], separate[p].fourth_moment()));
    }
  }
  omp_set_num_threads(before);
}

TEST_CASE("set_kappa between advances equals a single run with the same step change of rate") {
  SphOptions base = small_sph(150, 0.5, 0.025);
  // Euler reads κ at the start of each step only, so "κ1 on [0, t_switch), κ2 from t_switch on"
  // (Flow::step_rate) is exactly what the ensemble holds over each interval.
  base.integrator = IntegratorKind::euler;
  const double t_switch = 0.1, t_end = 0.2;
  const Eigen::Matrix3d k1 = shear_kappa(2.0), k2 = elongation_kappa(1.0);
  SphSolver single({4.0, Flow::step_rate(k1, k2, t_switch)}, base);
  single.on_warning = {};
  single.advance_to(t_switch);
  single.advance_to(t_end);

  Ensemble ensemble(3, PointRange{0, 3}, 4.0, sph_points(base, PointSeeds::shared));
  for (std::size_t i = 0; i < 3; ++i) ensemble.set_kappa(i, k1);
  ensemble.advance_to(t_switch);
  for (std::size_t i = 0; i < 3; ++i) ensemble.set_kappa(i, k2);
  CHECK(same_bits(ensemble.kappa(1), k2));
  ensemble.advance_to(t_end);
  for (std::size_t i = 0; i < 3; ++i)
    CHECK(same_bits(ensemble.local(i).second_moment(), single.second_moment()));
}

TEST_CASE("the ensemble's stress is the Doi stress of each point's own moments, U and kappa") {
  const SphOptions base = small_sph(150, 0.5, 0.025);
  std::vector<DoiModel> models = {{4.0, Flow::shear(1.0)}, {6.0, Flow::elongation(0.5)}};
  Ensemble ensemble(models, sph_points(base, PointSeeds::distinct));
  ensemble.advance_to(0.2);
  const auto s = ensemble.stresses();
  for (std::size_t p = 0; p < models.size(); ++p) {
    const auto& point = ensemble.local(p);
    const auto expect = polymer_stress(point.second_moment(), point.fourth_moment(), models[p].U,
                                       models[p].flow.kappa(0.2));
    CHECK(same_bits(s[p].elastic, expect.elastic));
    CHECK(same_bits(s[p].viscous, expect.viscous));
  }
  CHECK(ensemble.total_steps() == ensemble.local(0).steps() + ensemble.local(1).steps());
}

TEST_CASE("spectral and Brownian points run in an ensemble too, bitwise as alone") {
  std::vector<DoiModel> models = {{4.0, Flow::shear(1.0)}, {4.0, Flow::shear(2.0)}, {7.5, Flow::elongation(2.0)}};
  SpectralOptions so;
  so.L = 12;
  Ensemble spectral(models, spectral_points(so));
  BrownianOptions bo;
  bo.N = 2000;
  bo.dt = 0.01;
  Ensemble brownian(models, brownian_points(bo, PointSeeds::distinct));
  spectral.advance_to(0.3);
  brownian.advance_to(0.3);
  for (std::size_t p = 0; p < models.size(); ++p) {
    SpectralSolver s(models[p], so);
    s.advance_to(0.3);
    CHECK(same_bits(spectral.local(p).second_moment(), s.second_moment()));
    BrownianOptions b = bo;
    b.seed += p;
    BrownianSolver r(models[p], b);
    r.advance_to(0.3);
    CHECK(same_bits(brownian.local(p).fourth_moment(), r.fourth_moment()));
  }
}

TEST_CASE("a failing point is reported after the others arrived; the ensemble's time stays") {
  SphOptions o = small_sph(100, 0.5, 1.0);
  o.integrator = IntegratorKind::euler;
  // Pe = 1e4 with dt = 1 trips the divergence guard of the SPH driver; the rest point is fine.
  std::vector<DoiModel> models = {{4.0, Flow::rest()}, {4.0, Flow::shear(1e4)}, {4.0, Flow::rest()}};
  SphOptions calm = o;
  calm.dt = 0.01;
  Ensemble ensemble(models, [&](const DoiModel& m, std::size_t p) -> std::unique_ptr<Solver> {
    auto s = std::make_unique<SphSolver>(m, p == 1 ? o : calm);
    s->on_warning = {};
    return s;
  });
  CHECK_THROWS_AS(ensemble.advance_to(0.05), RuntimeFailure);
  CHECK(ensemble.time() == 0.0);
  CHECK(ensemble.local(0).time() == doctest::Approx(0.05).epsilon(1e-15));
  CHECK(ensemble.local(2).time() == doctest::Approx(0.05).epsilon(1e-15));
  CHECK(ensemble.local(1).time() == 0.0);
}

TEST_CASE("bad inputs throw InvalidArgument naming the parameter") {
  const auto make = sph_points(small_sph(50, 0.5, 0.02), PointSeeds::shared);
  const auto param = [](auto&& f) { return kinsph_test::parameter_of(f); };
  CHECK(param([&] { Ensemble(4, PointRange{3, 2}, 4.0, make); }) == "range");
  CHECK(param([&] { Ensemble(4, PointRange{0, 4}, -1.0, make); }) == "U");
  CHECK(param([&] { Ensemble(4, PointRange{0, 4}, 4.0, SolverFactory{}); }) == "make");
  Ensemble e(2, PointRange{0, 2}, 4.0, make);
  CHECK(param([&] { e.set_kappa(2, shear_kappa(1.0)); }) == "point");
  CHECK(param([&] { e.set_kappa(0, Eigen::Matrix3d::Identity()); }) == "kappa");
  CHECK(param([&] { e.advance_to(-1.0); }) == "t_target");
  Ensemble own(std::vector<DoiModel>{{4.0, Flow::shear(1.0)}}, make);
  CHECK(param([&] { own.set_kappa(0, shear_kappa(1.0)); }) == "point");
  CHECK(param([] { block_range(10, 0, 0); }) == "parts");
  CHECK(param([] { block_range(10, 3, 3); }) == "part");
}

TEST_CASE("block ranges tile the points in rank order with sizes differing by at most one") {
  for (std::size_t total : {0u, 1u, 7u, 10u, 1000u})
    for (int parts : {1, 2, 3, 8}) {
      std::size_t next = 0, lo = total, hi = 0;
      for (int r = 0; r < parts; ++r) {
        const PointRange range = block_range(total, parts, r);
        CHECK(range.first == next);
        next = range.end();
        lo = std::min(lo, range.count);
        hi = std::max(hi, range.count);
      }
      CHECK(next == total);
      CHECK(hi - lo <= 1);
    }
}
