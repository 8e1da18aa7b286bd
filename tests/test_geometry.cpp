// Sphere geometry: distances exact near 0 and π (against long-double and analytic pairs),
// gradients against finite differences, steps against their exact landing angles.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/geometry.hpp"
#include "kinsph/core/initial_states.hpp"

using namespace kinsph;

namespace {

constexpr double pi = std::numbers::pi;

// The exact angle between the two given double vectors, from long-double (64-bit mantissa)
// cross and dot products: its own error is ~1e-19, far below the 1e-15 being tested.
double reference_angle(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const long double cx = (long double)u.y() * v.z() - (long double)u.z() * v.y();
  const long double cy = (long double)u.z() * v.x() - (long double)u.x() * v.z();
  const long double cz = (long double)u.x() * v.y() - (long double)u.y() * v.x();
  const long double dot = (long double)u.x() * v.x() + (long double)u.y() * v.y() + (long double)u.z() * v.z();
  return static_cast<double>(std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot));
}

Eigen::Vector3d random_unit(std::mt19937_64& engine) {
  const double z = 2 * unit_interval_from_bits(engine()) - 1, phi = 2 * pi * unit_interval_from_bits(engine());
  const double r = std::sqrt((1 - z) * (1 + z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace

TEST_CASE("geodesic distance is exact to 1e-15 for nearly parallel and nearly antiparallel pairs") {
  std::mt19937_64 engine(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d frame = rotation_from_z(random_unit(engine));
    for (double delta : {0.0, 1e-16, 1e-15, 3e-13, 1e-10, 1e-7, 1e-4, 0.01, 0.3}) {
      const Eigen::Vector3d u = frame.col(2);
      const Eigen::Vector3d v = frame * Eigen::Vector3d(std::sin(delta), 0.0, std::cos(delta));
      // Against long double on the very same doubles, and against the construction angle δ
      // (which the rounded v represents to ~1e-16).
      CHECK(std::abs(geodesic_distance(u, v) - reference_angle(u, v)) <= 1e-15);
      CHECK(std::abs(geodesic_distance(u, v) - delta) <= 1e-15);
      CHECK(std::abs(geodesic_distance(u, -v) - reference_angle(u, -v)) <= 1e-15);
      CHECK(std::abs(geodesic_distance(u, -v) - (pi - delta)) <= 1e-15);
    }
  }
}

TEST_CASE("geodesic distance is symmetric, in [0, pi], 0 on itself and pi on the antipode") {
  std::mt19937_64 engine(11);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d u = random_unit(engine), v = random_unit(engine);
    const double d = geodesic_distance(u, v);
    CHECK(d == geodesic_distance(v, u));
    CHECK(d >= 0.0);
    CHECK(d <= pi);
    CHECK(geodesic_distance(u, u) == 0.0);
    CHECK(geodesic_distance(u, -u) == pi);
  }
}

TEST_CASE("geodesic gradient: unit tangent away from v, equal to the directional derivative of theta") {
  std::mt19937_64 engine(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d u = random_unit(engine), v = random_unit(engine);
    const Eigen::Vector3d g = geodesic_gradient(u, v);
    CHECK(std::abs(g.norm() - 1.0) <= 1e-15);
    CHECK(std::abs(g.dot(u)) <= 1e-15);
    // Central difference along tangent directions through the exponential map: truncation
    // ε²·|θ'''|/6 with ε = 1e-5 and θ''' = O(1/sin²θ) on these pairs (θ well inside (0.05, π − 0.05)),
    // rounding 1e-16/ε: tolerance 1e-7.
    const double theta = geodesic_distance(u, v);
    if (theta < 0.05 || theta > pi - 0.05) continue;
    const Eigen::Vector3d t1 = tangent_projection(u, random_unit(engine)).normalized();
    const double eps = 1e-5;
    const double fd = (geodesic_distance(step_exponential(u, eps * t1), v) -
                       geodesic_distance(step_exponential(u, -eps * t1), v)) / (2 * eps);
    CHECK(std::abs(fd - g.dot(t1)) <= 1e-7);
  }
  const Eigen::Vector3d u(0, 0, 1);
  CHECK(geodesic_gradient(u, u) == Eigen::Vector3d::Zero());
  CHECK(geodesic_gradient(u, -u) == Eigen::Vector3d::Zero());
  // Points away from v: moving along g increases the distance.
  const Eigen::Vector3d v = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
  CHECK(geodesic_gradient(u, v).x() == doctest::Approx(-1.0).epsilon(1e-15));
}

TEST_CASE("tangent projection removes the normal part") {
  const Eigen::Vector3d u = Eigen::Vector3d(1, 2, 2) / 3.0, w(0.3, -1.0, 4.0);
  const Eigen::Vector3d t = tangent_projection(u, w);
  CHECK(std::abs(t.dot(u)) <= 1e-15);
  CHECK((w - t - u.dot(w) * u).norm() <= 1e-15);
}

TEST_CASE("steps: exponential map lands at |s|, projection at atan|s|; they differ by |s|^3/3 (second order)") {
  std::mt19937_64 engine(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d u = random_unit(engine);
    const Eigen::Vector3d dir = tangent_projection(u, random_unit(engine)).normalized();
    for (double sigma : {1e-12, 1e-6, 0.01, 0.5, 2.0, 3.0}) {
      const Eigen::Vector3d e = step_exponential(u, sigma * dir), n = step_normalised(u, sigma * dir);
      CHECK(std::abs(e.norm() - 1.0) <= 4e-16);
      CHECK(std::abs(n.norm() - 1.0) <= 4e-16);
      // The inputs are unit and tangent only to ~1e-16, an error the step carries scaled by σ.
      CHECK(std::abs(geodesic_distance(u, e) - sigma) <= 1e-15 * (1 + sigma));
      CHECK(std::abs(geodesic_distance(u, n) - std::atan(sigma)) <= 1e-15 * (1 + sigma));
    }
    // Order: |exp − normalised| = 2 sin((σ − atan σ)/2) = σ³/3 − σ⁵/5·... so |diff|/σ³ → 1/3 with
    // relative deviation ≈ (3/5)σ² (≤ 6e-5 at σ = 0.01; rounding 1e-16/σ³ = 1e-10 there).
    for (double sigma : {0.08, 0.04, 0.02, 0.01}) {
      const double diff = (step_exponential(u, sigma * dir) - step_normalised(u, sigma * dir)).norm();
      CHECK(diff / (sigma * sigma * sigma) == doctest::Approx(1.0 / 3.0).epsilon(0.7 * sigma * sigma + 1e-9).scale(0));
    }
  }
  const Eigen::Vector3d u(0, 0, 1);
  CHECK(step_exponential(u, Eigen::Vector3d::Zero()) == u);
  // The normal component of a step is ignored by the exponential map.
  CHECK((step_exponential(u, Eigen::Vector3d(0.2, 0, 5.0)) - step_exponential(u, Eigen::Vector3d(0.2, 0, 0))).norm() <= 1e-16);
}

TEST_CASE("rotation_from_z: proper orthonormal frame taking e_z to the axis, also near the poles") {
  std::mt19937_64 engine(9);
  std::vector<Eigen::Vector3d> axes{{0, 0, 1}, {0, 0, -1}, {1e-17, 0, -1}, {0, 1e-9, -1}, {1, 0, 0}, {3, -4, 12}};
  for (int i = 0; i < 100; ++i) axes.push_back(random_unit(engine));
  for (const auto& axis : axes) {
    const Eigen::Matrix3d r = rotation_from_z(axis);
    CHECK((r * Eigen::Vector3d::UnitZ() - axis.normalized()).norm() <= 1e-15);
    CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-15);
    CHECK(r.determinant() == doctest::Approx(1.0).epsilon(1e-15));
  }
  CHECK_THROWS_AS(rotation_from_z(Eigen::Vector3d::Zero()), InvalidArgument);
  CHECK_THROWS_AS(rotation_from_z(Eigen::Vector3d(std::nan(""), 0, 1)), InvalidArgument);
}

TEST_CASE("rotate moves every vector array of a store and keeps distances; rejects non-orthogonal matrices") {
  ParticleStore store;
  fill_uniform_random(store, 200, 1);
  for (std::size_t i = 0; i < store.size(); ++i) {
    store.gx[i] = store.y[i];
    store.vz[i] = 1.0;
  }
  const ParticleStore before = store;
  const Eigen::Matrix3d r = rotation_from_z(Eigen::Vector3d(1, 2, -3));
  rotate(store, r);
  for (std::size_t i = 0; i < store.size(); ++i) {
    const Eigen::Vector3d u(store.x[i], store.y[i], store.z[i]);
    CHECK((u - r * Eigen::Vector3d(before.x[i], before.y[i], before.z[i])).norm() <= 1e-15);
    CHECK((Eigen::Vector3d(store.gx[i], store.gy[i], store.gz[i]) - r * Eigen::Vector3d(before.gx[i], 0, 0)).norm() <= 1e-15);
    CHECK((Eigen::Vector3d(store.vx[i], store.vy[i], store.vz[i]) - r.col(2)).norm() <= 1e-15);
    CHECK(std::abs(u.norm() - 1.0) <= 1e-15);
    const std::size_t j = (i + 1) % store.size();
    CHECK(std::abs(geodesic_distance(u, Eigen::Vector3d(store.x[j], store.y[j], store.z[j])) -
                   geodesic_distance(Eigen::Vector3d(before.x[i], before.y[i], before.z[i]),
                                     Eigen::Vector3d(before.x[j], before.y[j], before.z[j]))) <= 1e-15);
  }
  try {
    rotate(store, 1.001 * Eigen::Matrix3d::Identity());
    FAIL("no throw");
  } catch (const InvalidArgument& e) {
    CHECK(e.parameter() == "rotation");
  }
}
