#include "kinsph/search/locality_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/parallel_threshold.hpp"

namespace kinsph {

namespace {

constexpr int bits = 15;

// The 15 low bits of v spread to the even bit positions 0, 2, …, 28.
std::uint32_t spread_bits(std::uint32_t v) noexcept {
  v &= 0x7FFFu;
  v = (v | (v << 8)) & 0x00FF00FFu;
  v = (v | (v << 4)) & 0x0F0F0F0Fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
}

std::uint32_t cell_of(double t) noexcept {  // t in [−1, 1] → 0 … 2^bits − 1
  constexpr double cells = 1 << bits;
  const double c = std::floor((t + 1.0) * 0.5 * cells);
  return static_cast<std::uint32_t>(std::clamp(c, 0.0, cells - 1.0));
}

}  // namespace

std::uint32_t locality_key(const Eigen::Vector3d& u) noexcept {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(u[k]) > std::abs(u[axis])) axis = k;
  const double top = std::abs(u[axis]);
  if (!(top > 0.0)) return 0;  // not a unit vector: any key will do, the caller checks
  const double fold = u[axis] < 0.0 ? -1.0 / top : 1.0 / top;
  const std::uint32_t a = cell_of(fold * u[(axis + 1) % 3]), b = cell_of(fold * u[(axis + 2) % 3]);
  return (static_cast<std::uint32_t>(axis) << (2 * bits)) | spread_bits(a) | (spread_bits(b) << 1);
}

std::vector<std::uint32_t> locality_order(std::span<const Eigen::Vector3d> points) {
  if (points.size() > std::numeric_limits<std::uint32_t>::max())
    throw_invalid("points", points.size(), "at most 2^32 - 1 points");
  const std::size_t n = points.size();
  std::vector<std::uint32_t> key(n), order(n), key_next(n), order_next(n);
  for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t i) { key[i] = locality_key(points[i]); });
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  // Least-significant-digit radix sort, 8 bits a pass: stable, so from the identity ties stay in
  // index order (the order of one sort by key then index). The merged sources sort every
  // evaluation's points twice; at N = 4000 a comparison sort of key-index words was ~4 % of an
  // elongation run's profile, these four counting passes a fraction of that.
  for (int shift = 0; shift < 32; shift += 8) {
    std::size_t count[257] = {};
    for (std::size_t i = 0; i < n; ++i) ++count[((key[i] >> shift) & 0xFFu) + 1];
    if (n == 0 || count[((key[0] >> shift) & 0xFFu) + 1] == n) continue;  // one digit: nothing moves
    for (int d = 0; d < 256; ++d) count[d + 1] += count[d];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t slot = count[(key[i] >> shift) & 0xFFu]++;
      key_next[slot] = key[i];
      order_next[slot] = order[i];
    }
    key.swap(key_next);
    order.swap(order_next);
  }
  return order;
}

}  // namespace kinsph
