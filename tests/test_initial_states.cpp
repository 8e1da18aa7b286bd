// Initial particle sets: unit length, statistics against exact moments (within 5 standard
// errors), exact deterministic moments of the Fibonacci set, and bitwise reproducibility.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/exact_elongation.hpp"
#include "kinsph/core/initial_states.hpp"
#include "kinsph/core/watson.hpp"
#include "tests/invalid_argument_support.hpp"

using namespace kinsph;

namespace {

double max_unit_defect(const ParticleStore& s) {
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    worst = std::max(worst, std::abs(std::sqrt(s.x[i] * s.x[i] + s.y[i] * s.y[i] + s.z[i] * s.z[i]) - 1.0));
  return worst;
}

bool same_bits(const AlignedVector<double>& a, const AlignedVector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool same_positions(const ParticleStore& a, const ParticleStore& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// Sample mean of P₂(u·n) and its standard error from the exact variance
// Var P₂ = ⟨P₂²⟩ − ⟨P₂⟩², P₂² = (18/35)P₄ + (2/7)P₂ + 1/5.
struct P2Estimate {
  double mean, standard_error;
};
P2Estimate sample_p2(const ParticleStore& s, const Eigen::Vector3d& n, double kappa) {
  double sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double c = s.x[i] * n.x() + s.y[i] * n.y() + s.z[i] * n.z();
    sum += 1.5 * c * c - 0.5;
  }
  const double p2 = watson_p2(kappa), p4 = watson_p4(kappa);
  const double var = 18.0 / 35 * p4 + 2.0 / 7 * p2 + 0.2 - p2 * p2;
  return {sum / s.size(), std::sqrt(var / s.size())};
}

}  // namespace

TEST_CASE("the raw-bits transform gives [0, 1) on a 53-bit grid") {
  CHECK(unit_interval_from_bits(0) == 0.0);
  CHECK(unit_interval_from_bits(~0ull) == 1.0 - 0x1.0p-53);
  CHECK(unit_interval_from_bits(1ull << 63) == 0.5);
}

TEST_CASE("uniform random points: unit length, isotropic second moment within 5 standard errors") {
  const std::size_t N = 1'000'000;
  ParticleStore s;
  fill_uniform_random(s, N, 2024);
  REQUIRE(s.size() == N);
  CHECK(max_unit_defect(s) <= 1e-15);
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < N; ++i) {
    const Eigen::Vector3d u(s.x[i], s.y[i], s.z[i]);
    m += u * u.transpose();
  }
  m /= double(N);
  // Isotropic: Var(u_a²) = ⟨u_a⁴⟩ − 1/9 = 1/5 − 1/9 = 4/45, Var(u_a u_b) = ⟨u_a² u_b²⟩ = 1/15.
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double se = std::sqrt((a == b ? 4.0 / 45 : 1.0 / 15) / N);
      CHECK(std::abs(m(a, b) - (a == b ? 1.0 / 3 : 0.0)) <= 5 * se);
    }
}

TEST_CASE("Fibonacci set: unit length and its exact polar moments") {
  for (std::size_t N : {1u, 2u, 129u, 289u, 10000u}) {
    ParticleStore s;
    fill_fibonacci(s, N);
    CHECK(max_unit_defect(s) <= 1e-15);
    // z_i = 1 − (2i+1)/N is a midpoint grid: Σ z = 0, (1/N) Σ z² = 1/3 − 1/(3N²) exactly.
    double sz = 0, szz = 0;
    for (std::size_t i = 0; i < N; ++i) {
      sz += s.z[i];
      szz += s.z[i] * s.z[i];
    }
    const double n = double(N);
    CHECK(std::abs(sz / n) <= 1e-15);
    CHECK(szz / n == doctest::Approx(1.0 / 3 - 1.0 / (3 * n * n)).epsilon(1e-14));
    ParticleStore again;
    fill_fibonacci(again, N);
    CHECK(same_positions(s, again));
  }
}

TEST_CASE("Watson samples reproduce the exact <P2> within 5 standard errors, for any axis") {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const std::size_t N = 100'000;
  for (double kappa : {-1e4, -50.0, -5.0, -0.3, 0.0, 0.5, 5.0, 50.0, 500.0, 1e4}) {
    CAPTURE(kappa);
    ParticleStore s;
    fill_watson(s, N, kappa, axis * 3.0, 77);
    CHECK(max_unit_defect(s) <= 1e-15);
    const P2Estimate e = sample_p2(s, axis, kappa);
    CHECK(std::abs(e.mean - watson_p2(kappa)) <= 5 * e.standard_error);
    // Whole tensor (catches a wrong frame or a non-uniform azimuth): ⟨uu⟩ = α nn + β(I − nn),
    // α = (1 + 2⟨P₂⟩)/3, β = (1 − α)/2; each component within 5 of its sample standard errors.
    const double alpha = (1 + 2 * watson_p2(kappa)) / 3, beta = (1 - alpha) / 2;
    const Eigen::Matrix3d exact = alpha * axis * axis.transpose() + beta * (Eigen::Matrix3d::Identity() - axis * axis.transpose());
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero(), sum_sq = Eigen::Matrix3d::Zero();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < N; ++i) {
      const Eigen::Vector3d u(s.x[i], s.y[i], s.z[i]);
      const Eigen::Matrix3d uu = u * u.transpose();
      sum += uu;
      sum_sq += uu.cwiseProduct(uu);
      mean += u;
    }
    const Eigen::Matrix3d m = sum / double(N);
    const Eigen::Matrix3d se = ((sum_sq / double(N) - m.cwiseProduct(m)) / double(N)).cwiseSqrt();
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) CHECK(std::abs(m(a, b) - exact(a, b)) <= 5 * se(a, b) + 1e-15);
    // Fore-aft symmetry: ⟨u⟩ = 0, with Var(u_a) ≤ ⟨u_a²⟩ ≤ 1.
    CHECK((mean / double(N)).cwiseAbs().maxCoeff() <= 5 / std::sqrt(double(N)));
  }
}

TEST_CASE("Watson quantile inverts the CDF") {
  for (double kappa : {-1000.0, -20.0, -1e-6, 1e-6, 3.0, 60.0, 1000.0}) {
    for (double v = 0.0; v <= 1.0; v += 1.0 / 64) {
      const double tau = watson_abs_cos_quantile(kappa, v);
      CHECK(tau >= 0.0);
      CHECK(tau <= 1.0);
      // Rounding τ to a double moves F by up to ρ(τ)·ulp(τ), ρ = F' ≤ 2|κ| + 1 (the density of |cosθ|).
      const double tol = 8 * std::numeric_limits<double>::epsilon() * (2 * std::abs(kappa) + 2);
      CHECK(std::abs(watson_abs_cos_cdf(kappa, tau) - v) <= tol);
    }
  }
  CHECK_THROWS_AS(watson_abs_cos_quantile(1.0, 1.5), InvalidArgument);
}

TEST_CASE("rest nematic: Watson at the self-consistent kappa; isotropic below the nematic spinodal") {
  const Eigen::Vector3d z(0, 0, 1);
  const std::size_t N = 100'000;
  ParticleStore s;
  fill_rest_nematic(s, N, 8.0, z, 5);
  CHECK(max_unit_defect(s) <= 1e-15);
  const ElongationSteadyState rest = elongation_steady_state(8.0, 0.0);
  CHECK(rest.S == doctest::Approx(0.840634306486571).epsilon(1e-12));
  P2Estimate e = sample_p2(s, z, rest.watson_kappa);
  CHECK(std::abs(e.mean - rest.S) <= 5 * e.standard_error);

  fill_rest_nematic(s, N, 3.0, z, 5);  // U = 3 < 4.4856: only the isotropic state exists
  e = sample_p2(s, z, 0.0);
  CHECK(std::abs(e.mean) <= 5 * e.standard_error);
}

TEST_CASE("same seed gives bit-identical states, another seed another state; widths are untouched") {
  const Eigen::Vector3d axis(0, 1, 0);
  ParticleStore a, b;
  fill_uniform_random(a, 1000, 42);
  fill_uniform_random(b, 1000, 42);
  CHECK(same_positions(a, b));
  fill_uniform_random(b, 1000, 43);
  CHECK_FALSE(same_positions(a, b));

  fill_watson(a, 1000, 20.0, axis, 9);
  fill_watson(b, 1000, 20.0, axis, 9);
  CHECK(same_positions(a, b));
  fill_watson(b, 1000, 20.0, axis, 10);
  CHECK_FALSE(same_positions(a, b));

  fill_rest_nematic(a, 1000, 6.0, axis, 1);
  fill_rest_nematic(b, 1000, 6.0, axis, 1);
  CHECK(same_positions(a, b));

  a.set_uniform_width(0.3);
  fill_uniform_random(a, 1000, 1);
  CHECK(a.h()[999] == 0.3);
  CHECK(a.cos_support()[0] == std::cos(0.6));
}

TEST_CASE("invalid inputs throw InvalidArgument naming the parameter") {
  ParticleStore s;
  using kinsph_test::parameter_of;
  CHECK(parameter_of([&] { fill_watson(s, 10, std::nan(""), {0, 0, 1}, 1); }) == "kappa");
  CHECK(parameter_of([&] { fill_watson(s, 10, 1.0, {0, 0, 0}, 1); }) == "axis");
  CHECK(parameter_of([&] { fill_rest_nematic(s, 10, INFINITY, {0, 0, 1}, 1); }) == "U");
}
