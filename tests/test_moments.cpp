// Moments of the SPH distribution (Eq. 10): exact kernel integrals per particle, contraction
// identities, thread independence, and the Watson moment within the derived bias and variance.
#include <doctest/doctest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "kinsph/core/order_parameter.hpp"
#include "kinsph/core/watson.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/kernels/kernel_integrals.hpp"
#include "kinsph/kernels/moments.hpp"
#include "test_density_support.hpp"

using namespace kinsph;

TEST_CASE("one particle: alpha nn + beta (I - nn) and the axisymmetric fourth moment") {
  std::mt19937_64 rng(1);
  for (KernelKind kind : {KernelKind::cusp, KernelKind::spline, KernelKind::wendland, KernelKind::wendland_c4}) {
    for (double h : {0.05, 0.3, std::numbers::pi / 4}) {
      ParticleStore s;
      test::sample_uniform(s, 1, rng());
      s.set_uniform_width(h);
      const Eigen::Vector3d n(s.x[0], s.y[0], s.z[0]);
      const double alpha = kernel_second_moment(kind, h), beta = kernel_transverse_second_moment(kind, h);
      const Eigen::Matrix3d expect = alpha * n * n.transpose() + beta * (Eigen::Matrix3d::Identity() - n * n.transpose());
      CHECK((second_moment_estimate(s, kind) - expect).cwiseAbs().maxCoeff() < 1e-15);
      const FourthMoment m4 = axisymmetric_fourth_moment(kernel_fourth_moment_coefficients(kind, h), n);
      CHECK((fourth_moment_estimate(s, kind) - m4).cwiseAbs().maxCoeff() < 1e-15);
    }
  }
}

// ∫ uu ψ dA by quadrature of the estimator's own ψ (density_at) on a polar grid about the
// particle (Gauss–Legendre in θ over the support, which is polynomial × sin θ there, and
// equal steps in φ, exact for trigonometric polynomials of degree < the step count): an
// oracle for Eq. 10 that shares nothing with it but ψ.
TEST_CASE("Eq. 10 equals the quadrature of uu psi for single kernels") {
  std::mt19937_64 rng(2);
  std::vector<double> tx, tw;
  for (KernelKind kind : {KernelKind::cusp, KernelKind::spline, KernelKind::wendland, KernelKind::wendland_c4}) {
    ParticleStore s;
    test::sample_uniform(s, 1, rng());
    const double h = 0.37;
    s.set_uniform_width(h);
    test::AllPairsSearch search;
    search.build(s);
    DensityEstimator est(kind);
    est.prepare(s);
    const Eigen::Vector3d n(s.x[0], s.y[0], s.z[0]);
    Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::vector<Eigen::Vector3d> pts;
    std::vector<double> wts;
    const int m_phi = 16;
    // Spline: Gauss-Legendre per polynomial piece [0,h], [h,2h].
    for (auto [a, b] : {std::pair{0.0, h}, std::pair{h, 2 * h}}) {
      test::gauss_legendre(20, a, b, tx, tw);
      for (std::size_t k = 0; k < tx.size(); ++k)
        for (int p = 0; p < m_phi; ++p) {
          const double phi = 2 * std::numbers::pi * (p + 0.5) / m_phi;
          for (double side : {1.0, -1.0}) {  // the particle and its ghost
            pts.push_back(side * (std::cos(tx[k]) * n + std::sin(tx[k]) * (std::cos(phi) * e1 + std::sin(phi) * e2)));
            wts.push_back(tw[k] * std::sin(tx[k]) * 2 * std::numbers::pi / m_phi);
          }
        }
    }
    std::vector<double> psi(pts.size());
    est.density_at(search, s, pts, psi);
    Eigen::Matrix3d quad = Eigen::Matrix3d::Zero();
    double mass = 0.0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      quad += wts[k] * psi[k] * pts[k] * pts[k].transpose();
      mass += wts[k] * psi[k];
    }
    CHECK(mass == doctest::Approx(1.0).epsilon(1e-12));
    CHECK((quad - second_moment_estimate(s, kind)).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("contractions: M4(a,b,c,c) = M2(a,b); the raw moments; trace one") {
  ParticleStore s;
  test::sample_watson(s, 10000, 10.0, 3);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> width(0.05, std::numbers::pi / 4);
  for (std::size_t i = 0; i < s.size(); ++i) s.set_width(i, width(rng));
  for (KernelKind kind : {KernelKind::cusp, KernelKind::wendland}) {
    const Eigen::Matrix3d m2 = second_moment_estimate(s, kind);
    const FourthMoment m4 = fourth_moment_estimate(s, kind);
    CHECK(m2.trace() == doctest::Approx(1.0).epsilon(1e-14));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double c = m4(3 * a + b, 0) + m4(3 * a + b, 4) + m4(3 * a + b, 8);
        CHECK(c == doctest::Approx(m2(a, b)).epsilon(1e-13).scale(1.0));
      }
  }
  const Eigen::Matrix3d raw = particle_second_moment(s);
  const FourthMoment raw4 = particle_fourth_moment(s);
  Eigen::Matrix3d brute = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d u(s.x[i], s.y[i], s.z[i]);
    brute += u * u.transpose();
  }
  brute /= static_cast<double>(s.size());
  CHECK((raw - brute).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(raw4(8, 8) == doctest::Approx([&] {
          double z4 = 0;
          for (double z : s.z) z4 += z * z * z * z;
          return z4 / static_cast<double>(s.size());
        }()).epsilon(1e-13));
}

TEST_CASE("moment reductions are bitwise the same for 1 and 2 threads") {
  ParticleStore s;
  test::sample_watson(s, 30000, 50.0, 5);
  s.set_uniform_width(0.2);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const Eigen::Matrix3d a2 = second_moment_estimate(s, KernelKind::cusp);
  const FourthMoment a4 = fourth_moment_estimate(s, KernelKind::cusp);
  omp_set_num_threads(2);
  const Eigen::Matrix3d b2 = second_moment_estimate(s, KernelKind::cusp);
  const FourthMoment b4 = fourth_moment_estimate(s, KernelKind::cusp);
  omp_set_num_threads(saved);
  CHECK(std::memcmp(a2.data(), b2.data(), sizeof(double) * 9) == 0);
  CHECK(std::memcmp(a4.data(), b4.data(), sizeof(double) * 81) == 0);
}

// Fixed width h: E[⟨uu⟩_SPH] = β I + (α − β) ⟨uu⟩_exact exactly (Eq. 10 is linear in the
// samples), so bias = (α − β − 1)⟨uu⟩ + β I, and the sampling standard deviation of the zz
// entry is (α − β) sqrt(Var(u_z²)/N) with Var(u_z²) = ⟨u_z⁴⟩ − ⟨u_z²⟩² from the exact Watson
// P2, P4. The estimate must sit within 5σ of exact + bias; the director must be z.
TEST_CASE("Watson <uu> within the derived bias and variance") {
  for (double kappa : {2.0, 10.0, 50.0}) {
    CAPTURE(kappa);
    const std::size_t n = 20000;
    ParticleStore s;
    test::sample_watson(s, n, kappa, 100 + static_cast<std::uint64_t>(kappa));
    const double h = 0.15;
    s.set_uniform_width(h);
    const double alpha = kernel_second_moment(KernelKind::cusp, h), beta = kernel_transverse_second_moment(KernelKind::cusp, h);
    const double p2 = watson_p2(kappa), p4 = watson_p4(kappa);
    const double zz = (2.0 * p2 + 1.0) / 3.0;                           // ⟨cos²θ⟩
    const double z4 = (8.0 * p4 + 30.0 * zz - 3.0) / 35.0;               // ⟨cos⁴θ⟩
    const double sigma = (alpha - beta) * std::sqrt((z4 - zz * zz) / static_cast<double>(n));
    const Eigen::Matrix3d m = second_moment_estimate(s, KernelKind::cusp);
    const double expected = beta + (alpha - beta) * zz;
    MESSAGE("kappa " << kappa << ": estimate " << m(2, 2) << ", exact " << zz << ", exact + bias " << expected
                     << ", sigma " << sigma);
    CHECK(std::abs(m(2, 2) - expected) < 5.0 * sigma);
    CHECK(std::abs(director(m).z()) > 0.99);
    // Against the raw moment the relation is an identity.
    const Eigen::Matrix3d raw = particle_second_moment(s);
    CHECK((m - (beta * Eigen::Matrix3d::Identity() + (alpha - beta) * raw)).cwiseAbs().maxCoeff() < 1e-14);
  }
}
