#pragma once
// Particle positions in particle-id order, so that runs whose searches sorted the slots
// differently compare particle by particle (test_sph_driver, test_ensemble, test_step_plan).
#include <algorithm>
#include <cmath>
#include <vector>

#include "kinsph/core/particle_store.hpp"

namespace kinsph_test {

/// x, y, z of particle i at 3i, 3i + 1, 3i + 2.
inline std::vector<double> positions_by_id(const kinsph::ParticleStore& s) {
  std::vector<double> out(3 * s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    out[3 * s.id[k]] = s.x[k];
    out[3 * s.id[k] + 1] = s.y[k];
    out[3 * s.id[k] + 2] = s.z[k];
  }
  return out;
}

/// max_i |a_i − b_i| over two vectors of one length.
inline double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace kinsph_test
