#include "kinsph/search/locality_order.hpp"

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

// t in [−1, 1] → 0 … 2^bits − 1, i.e. clamp(floor((t + 1)/2 · 2^bits)): the argument of the cast is
// positive, where the truncation is the floor (no libm floor on the baseline instruction set; NaN → 0).
std::uint32_t cell_of(double t) noexcept {
  constexpr double cells = 1 << bits;
  const double c = (t + 1.0) * (0.5 * cells);
  return c >= cells - 1.0 ? static_cast<std::uint32_t>(cells - 1.0) : c > 0.0 ? static_cast<std::uint32_t>(c) : 0u;
}

}  // namespace

std::uint32_t locality_key(const Eigen::Vector3d& u) noexcept {
  // The first axis of the largest |component|, by selects rather than a loop (the keys are a
  // visible share of a small merged-source step).
  const double ax = std::abs(u[0]), ay = std::abs(u[1]), az = std::abs(u[2]);
  const bool y_over_x = ay > ax;
  const double top_xy = y_over_x ? ay : ax;
  const bool z_top = az > top_xy;
  const double top = z_top ? az : top_xy;
  if (!(top > 0.0)) return 0;  // not a unit vector: any key will do, the caller checks
  const double lead = z_top ? u[2] : y_over_x ? u[1] : u[0];
  const double next = z_top ? u[0] : y_over_x ? u[2] : u[1];   // u[(axis + 1) % 3]
  const double after = z_top ? u[1] : y_over_x ? u[0] : u[2];  // u[(axis + 2) % 3]
  const std::uint32_t axis = z_top ? 2u : y_over_x ? 1u : 0u;
  const double fold = (lead < 0.0 ? -1.0 : 1.0) / top;
  const std::uint32_t a = cell_of(fold * next), b = cell_of(fold * after);
  return (axis << (2 * bits)) | spread_bits(a) | (spread_bits(b) << 1);
}

std::vector<std::uint32_t> locality_order(std::span<const Eigen::Vector3d> points) {
  LocalityOrder sorter;
  const std::span<const std::uint32_t> order = sorter.sort(points);
  return {order.begin(), order.end()};
}

std::span<const std::uint32_t> LocalityOrder::sort(std::span<const Eigen::Vector3d> points) {
  if (points.size() > std::numeric_limits<std::uint32_t>::max())
    throw_invalid("points", points.size(), "at most 2^32 - 1 points");
  const std::size_t n = points.size();
  std::vector<std::uint32_t>&key = key_, &order = order_, &key_next = key_next_, &order_next = order_next_;
  for (auto* v : {&key, &order, &key_next, &order_next}) v->resize(n);
  for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t i) { key[i] = locality_key(points[i]); });
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  // Least-significant-digit radix sort, 8 bits a pass: stable, so from the identity ties stay in
  // index order (the order of one sort by key then index). The merged sources sort every
  // evaluation's points; at N = 4000 a comparison sort of key-index words was ~4 % of an
  // elongation run's profile, these four counting passes a fraction of that.
  // The four digits' counts in one pass over the keys.
  std::size_t counts[4][257] = {};
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 4; ++d) ++counts[d][((key[i] >> (8 * d)) & 0xFFu) + 1];
  for (int shift = 0; shift < 32; shift += 8) {
    std::size_t* count = counts[shift / 8];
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
