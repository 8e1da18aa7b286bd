#include "search/second_moment_frame.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "core/order_parameter.hpp"

namespace kinsph::search_detail {

Eigen::Vector3d particle_director(const ParticleStore& store) {
  if (store.empty()) return Eigen::Vector3d::UnitZ();
  // Fixed blocks summed in order: the frame (and so the cell order) is the same for any number
  // of threads, and the pass no longer runs on one thread while the other waits (2 per step).
  constexpr std::size_t block = 512;
  const std::size_t n = store.size();
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::array<double, 6>> partial(blocks);
  const double* x = store.x.data();
  const double* y = store.y.data();
  const double* z = store.z.data();
#pragma omp parallel for schedule(static) if (blocks > 4)
  for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(blocks); ++b) {
    std::array<double, 6> s{};
    const std::size_t end = std::min(n, (static_cast<std::size_t>(b) + 1) * block);
    for (std::size_t j = static_cast<std::size_t>(b) * block; j < end; ++j) {
      s[0] += x[j] * x[j], s[1] += x[j] * y[j], s[2] += x[j] * z[j];
      s[3] += y[j] * y[j], s[4] += y[j] * z[j], s[5] += z[j] * z[j];
    }
    partial[b] = s;
  }
  std::array<double, 6> t{};
  for (const auto& s : partial)
    for (int k = 0; k < 6; ++k) t[k] += s[k];
  Eigen::Matrix3d uu;
  uu << t[0], t[1], t[2], t[1], t[3], t[4], t[2], t[4], t[5];
  return director(uu / static_cast<double>(n));
}

Eigen::Matrix3d frame_with_third_axis(const Eigen::Vector3d& a) {
  const Eigen::Vector3d e3 = a.normalized();
  // Cross with the basis vector least aligned with e3: the cross product is then well conditioned.
  Eigen::Index k = 0;
  e3.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d e1 = e3.cross(Eigen::Vector3d::Unit(k)).normalized();
  const Eigen::Vector3d e2 = e3.cross(e1);
  Eigen::Matrix3d r;
  r.row(0) = e1.transpose();
  r.row(1) = e2.transpose();
  r.row(2) = e3.transpose();
  return r;
}

}  // namespace kinsph::search_detail
