// Properties of the estimate that hold exactly for any sample: normalisation, linearity in the
// particles, the isolated self term, and the gradient as the derivative of the density.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/kernels/kernel_integrals.hpp"
#include "test_density_support.hpp"

using namespace kinsph;

namespace {

constexpr KernelKind all_kinds[] = {KernelKind::cusp, KernelKind::spline, KernelKind::wendland,
                                    KernelKind::wendland_c4};

// Polar grid about n covering the support of the kernel at n and of its ghost: Gauss–Legendre
// in θ on [0, h] and [h, 2h] (the pieces on which K(θ/h) sin θ is smooth for every kernel; the
// Wendland kernel is smooth in θ on the whole support), 16 equal steps in φ (the integrand is
// constant in φ). Returns points and area weights.
void polar_grid(const Eigen::Vector3d& n, double h, std::vector<Eigen::Vector3d>& pts, std::vector<double>& wts) {
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<double> tx, tw;
  const int m_phi = 16;
  for (auto [a, b] : {std::pair{0.0, h}, std::pair{h, 2 * h}}) {
    test::gauss_legendre(24, a, b, tx, tw);
    for (std::size_t k = 0; k < tx.size(); ++k)
      for (int p = 0; p < m_phi; ++p) {
        const double phi = 2 * std::numbers::pi * (p + 0.5) / m_phi;
        for (double side : {1.0, -1.0}) {
          pts.push_back(side * (std::cos(tx[k]) * n + std::sin(tx[k]) * (std::cos(phi) * e1 + std::sin(phi) * e2)));
          wts.push_back(tw[k] * std::sin(tx[k]) * 2 * std::numbers::pi / m_phi);
        }
      }
  }
}

}  // namespace

// Gauss–Legendre with 24 nodes per piece integrates the degree ≤ 4 polynomial pieces times
// sin θ (entire, Taylor terms falling as (2h)^k/k!) to ~1e-16: the 1e-10 demanded is loose.
TEST_CASE("a single kernel and its ghost integrate to 1 (quadrature, 1e-10)") {
  std::mt19937_64 rng(21);
  for (KernelKind kind : all_kinds)
    for (double h : {0.02, 0.3, 0.6, std::numbers::pi / 4}) {
      ParticleStore s;
      test::sample_uniform(s, 1, rng());
      s.set_uniform_width(h);
      test::AllPairsSearch search;
      search.build(s);
      DensityEstimator est(kind);
      est.prepare(s);
      std::vector<Eigen::Vector3d> pts;
      std::vector<double> wts;
      polar_grid(Eigen::Vector3d(s.x[0], s.y[0], s.z[0]), h, pts, wts);
      std::vector<double> psi(pts.size());
      est.density_at(search, s, pts, psi);
      double mass = 0.0;
      for (std::size_t k = 0; k < pts.size(); ++k) mass += wts[k] * psi[k];
      CAPTURE(h);
      CHECK(std::abs(mass - 1.0) < 1e-10);
      // Outside both supports ψ is exactly zero.
      const Eigen::Vector3d n(s.x[0], s.y[0], s.z[0]);
      const Eigen::Vector3d side = n.unitOrthogonal();
      const double beyond = std::min(2 * h + 1e-9, std::numbers::pi / 2);
      if (beyond < std::numbers::pi / 2) {
        const Eigen::Vector3d out[] = {std::cos(beyond) * n + std::sin(beyond) * side, side};
        std::vector<double> z(2);
        est.density_at(search, s, out, z);
        CHECK(z[0] == 0.0);
        CHECK(z[1] == 0.0);
      }
    }
}

// With ∫ψ^(j) dA = 1 for each single-particle density above, linearity makes ∫ψ dA = 1 for
// any N: ψ_N(u) = (1/N) Σ_j ψ^(j)(u), checked here at random points to rounding.
TEST_CASE("the N-particle density is the mean of the single-particle densities") {
  std::mt19937_64 rng(22);
  for (KernelKind kind : all_kinds) {
    ParticleStore s;
    test::sample_watson(s, 40, 3.0, rng());
    std::uniform_real_distribution<double> width(0.1, std::numbers::pi / 4);
    for (std::size_t i = 0; i < s.size(); ++i) s.set_width(i, width(rng));
    ParticleStore q;
    test::sample_uniform(q, 500, rng());
    std::vector<Eigen::Vector3d> pts;
    for (std::size_t k = 0; k < q.size(); ++k) pts.emplace_back(q.x[k], q.y[k], q.z[k]);
    test::AllPairsSearch search;
    search.build(s);
    DensityEstimator est(kind);
    est.prepare(s);
    std::vector<double> all(pts.size()), mean(pts.size(), 0.0), one(pts.size());
    est.density_at(search, s, pts, all);
    for (std::size_t j = 0; j < s.size(); ++j) {
      ParticleStore single(1);
      single.x[0] = s.x[j], single.y[0] = s.y[j], single.z[0] = s.z[j];
      single.set_width(0, s.h()[j]);
      test::AllPairsSearch ss;
      ss.build(single);
      DensityEstimator e1(kind);
      e1.prepare(single);
      e1.density_at(ss, single, pts, one);
      for (std::size_t k = 0; k < pts.size(); ++k) mean[k] += one[k] / static_cast<double>(s.size());
    }
    for (std::size_t k = 0; k < pts.size(); ++k) REQUIRE(all[k] == doctest::Approx(mean[k]).epsilon(1e-13).scale(1e-3));
  }
}

TEST_CASE("an isolated particle sees only itself: psi = K(0)/(2N A(h)), zero gradient") {
  for (KernelKind kind : all_kinds) {
    ParticleStore s(3);  // three orthogonal axes; supports of 0.6 < π/2 never reach each other
    s.x = {1, 0, 0}, s.y = {0, 1, 0}, s.z = {0, 0, 1};
    s.set_uniform_width(0.3);
    test::AllPairsSearch search;
    search.build(s);
    DensityEstimator est(kind);
    est.prepare(s);
    const std::uint64_t pairs = est.density_and_gradient(search, s);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(s.psi[i] == doctest::Approx(1.0 / (6.0 * kernel_normalisation(kind, 0.3))).epsilon(1e-15));
      CHECK(s.gx[i] == 0.0);
      CHECK(s.gy[i] == 0.0);
      CHECK(s.gz[i] == 0.0);
    }
    CHECK(pairs == 3);
  }
}

// Central differences of ψ along two tangent directions: error O(δ²ψ''') + O(εψ/δ). With
// δ = 1e-5 and ψ''' ≲ ψ/h³ (h ≥ 0.2 here) both are below 1e-8·ψ/h, the tolerance. Near a
// centre the cusp kernel is a cone, whose third derivative grows as (1.5/h)·W/r² at distance
// r: keeping δ²/r² below 1e-8 times the ~50 contributing kernels needs r ≳ 0.015, so points
// within 0.03 of any centre or ghost are skipped (about 14 % of them).
TEST_CASE("the gradient is the surface derivative of the density (finite differences)") {
  std::mt19937_64 rng(23);
  for (KernelKind kind : all_kinds) {
    ParticleStore s;
    test::sample_watson(s, 300, 5.0, rng());
    std::uniform_real_distribution<double> width(0.2, std::numbers::pi / 4);
    for (std::size_t i = 0; i < s.size(); ++i) s.set_width(i, width(rng));
    test::AllPairsSearch search;
    search.build(s);
    DensityEstimator est(kind);
    est.prepare(s);
    ParticleStore q;
    test::sample_uniform(q, 200, rng());
    const double delta = 1e-5;
    int tested = 0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      const Eigen::Vector3d u(q.x[k], q.y[k], q.z[k]);
      bool near = false;
      for (std::size_t j = 0; j < s.size(); ++j)
        near |= 1.0 - std::abs(u.dot(Eigen::Vector3d(s.x[j], s.y[j], s.z[j]))) < 0.5 * 0.03 * 0.03;
      if (near) continue;
      const Eigen::Vector3d t1 = u.unitOrthogonal(), t2 = u.cross(t1);
      std::vector<Eigen::Vector3d> pts = {u};
      for (const Eigen::Vector3d& t : {t1, t2})
        for (double sgn : {1.0, -1.0}) pts.push_back(std::cos(delta) * u + std::sin(delta) * sgn * t);
      std::vector<double> psi(pts.size());
      std::vector<Eigen::Vector3d> grad(pts.size());
      est.density_and_gradient_at(search, s, pts, psi, grad);
      const double d1 = (psi[1] - psi[2]) / (2 * delta), d2 = (psi[3] - psi[4]) / (2 * delta);
      const double tol = 1e-8 * psi[0] / 0.2 + 1e-12;
      CHECK(std::abs(grad[0].dot(u)) < 1e-14 * (1.0 + grad[0].norm()));  // tangent
      CHECK(std::abs(grad[0].dot(t1) - d1) < tol);
      CHECK(std::abs(grad[0].dot(t2) - d2) < tol);
      ++tested;
    }
    CHECK(tested > 150);
  }
}

TEST_CASE("density_at validates its arguments") {
  ParticleStore s;
  test::sample_uniform(s, 10, 1);
  s.set_uniform_width(0.3);
  test::AllPairsSearch search;
  search.build(s);
  DensityEstimator est(KernelKind::cusp);
  est.prepare(s);
  std::vector<Eigen::Vector3d> pts = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 2)};
  std::vector<double> out(2), short_out(1);
  CHECK_THROWS_AS(est.density_at(search, s, pts, out), InvalidArgument);  // not a unit vector
  pts[1] = Eigen::Vector3d(1, 0, 0);
  CHECK_THROWS_AS(est.density_at(search, s, pts, short_out), InvalidArgument);
  CHECK_NOTHROW(est.density_at(search, s, pts, out));
}
