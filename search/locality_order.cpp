#include "kinsph/search/locality_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinsph/core/errors.hpp"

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
  // Key and index in one word, so one sort of integers gives the order with its ties broken.
  std::vector<std::uint64_t> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    keyed[i] = (static_cast<std::uint64_t>(locality_key(points[i])) << 32) | i;
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) order[i] = static_cast<std::uint32_t>(keyed[i]);
  return order;
}

}  // namespace kinsph
