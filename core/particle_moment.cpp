#include "kinsph/core/particle_moment.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/parallel_threshold.hpp"

namespace kinsph {

Eigen::Matrix3d particle_second_moment(const ParticleStore& store) {
  const std::size_t n = store.size();
  if (n == 0) throw_invalid("store.size()", n, "at least 1 particle");
  // Fixed 512-particle blocks: the sum is the same for any thread count. The pass runs twice a
  // step (the search's frame); it is threaded only from light_loop_parallel_from, below which a
  // thread wake-up costs more than the pass.
  constexpr std::size_t block = 512;
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::array<double, 6>> partial(blocks);
  const double* x = store.x.data();
  const double* y = store.y.data();
  const double* z = store.z.data();
  for_each_index(static_cast<std::ptrdiff_t>(blocks), n >= light_loop_parallel_from, [&](std::ptrdiff_t b) {
    std::array<double, 6> s{};
    const std::size_t end = std::min(n, (static_cast<std::size_t>(b) + 1) * block);
    for (std::size_t j = static_cast<std::size_t>(b) * block; j < end; ++j) {
      s[0] += x[j] * x[j], s[1] += x[j] * y[j], s[2] += x[j] * z[j];
      s[3] += y[j] * y[j], s[4] += y[j] * z[j], s[5] += z[j] * z[j];
    }
    partial[static_cast<std::size_t>(b)] = s;
  });
  std::array<double, 6> t{};
  for (const auto& s : partial)
    for (int k = 0; k < 6; ++k) t[k] += s[k];
  const double inv_n = 1.0 / static_cast<double>(n);
  for (double& v : t) v *= inv_n;
  Eigen::Matrix3d uu;
  uu << t[0], t[1], t[2], t[1], t[3], t[4], t[2], t[4], t[5];
  return uu;
}

}  // namespace kinsph
