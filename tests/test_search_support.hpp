#pragma once
// Shared by the search tests: test states and an oracle written independently of the library's
// searches (a plain double loop over the pair predicate's definition).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "core/particle_store.hpp"

namespace kinsph::test {

// Local state generators (core/initial_states.hpp was not in the tree when these tests were written).
inline void set_position(ParticleStore& s, std::size_t j, Eigen::Vector3d u) {
  u.normalize();
  s.x[j] = u[0];
  s.y[j] = u[1];
  s.z[j] = u[2];
}

inline ParticleStore uniform_random(std::size_t n, std::uint64_t seed) {
  ParticleStore s(n);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  for (std::size_t j = 0; j < n; ++j) {
    Eigen::Vector3d u;
    do u = Eigen::Vector3d(g(rng), g(rng), g(rng));
    while (u.norm() < 1e-3);
    set_position(s, j, u);
  }
  return s;
}

inline ParticleStore fibonacci(std::size_t n) {
  ParticleStore s(n);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (std::size_t k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * static_cast<double>(k) + 1.0) / static_cast<double>(n);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * static_cast<double>(k);
    set_position(s, k, Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z));
  }
  return s;
}

/// Watson ψ ∝ exp(κ (a·u)²). |t| = |a·u| is drawn by rejection from the envelope ∝ exp(κ t)
/// (κ t² ≤ κ t on [0, 1]); acceptance exp(−κ t (1 − t)) stays near e^(−1) for large κ.
inline ParticleStore watson(std::size_t n, double kappa, Eigen::Vector3d axis, std::uint64_t seed) {
  ParticleStore s(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  axis.normalize();
  Eigen::Index k = 0;
  axis.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d e1 = axis.cross(Eigen::Vector3d::Unit(k)).normalized();
  const Eigen::Vector3d e2 = axis.cross(e1);
  for (std::size_t j = 0; j < n; ++j) {
    double t = 0.0;
    for (;;) {
      t = 1.0 + std::log1p(-unif(rng) * (-std::expm1(-kappa))) / kappa;
      if (unif(rng) <= std::exp(-kappa * t * (1.0 - t))) break;
    }
    if (unif(rng) < 0.5) t = -t;
    const double phi = 2.0 * std::numbers::pi * unif(rng);
    const double rho = std::sqrt(std::max(0.0, 1.0 - t * t));
    set_position(s, j, t * axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2));
  }
  return s;
}

/// (source id, ghost) pairs of one query, sorted.
using Row = std::vector<std::pair<std::uint32_t, std::uint8_t>>;

/// The definition: j real iff u·u_j > cos_support[j], ghost iff −u·u_j > cos_support[j].
inline Row oracle_row(const ParticleStore& s, double ux, double uy, double uz) {
  Row row;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double d = ux * s.x[j] + uy * s.y[j] + uz * s.z[j];
    if (d > s.cos_support[j]) row.emplace_back(s.id[j], 0);
    else if (-d > s.cos_support[j]) row.emplace_back(s.id[j], 1);
  }
  std::sort(row.begin(), row.end());
  return row;
}

}  // namespace kinsph::test
