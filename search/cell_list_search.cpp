#include "kinsph/search/cell_list_search.hpp"

#include <cmath>
#include <limits>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/parallel_threshold.hpp"
#include "kinsph/search/collect_neighbours.hpp"
#include "kinsph/search/second_moment_frame.hpp"

namespace kinsph {

namespace {

constexpr auto parallel_from = static_cast<std::ptrdiff_t>(light_loop_parallel_from);

constexpr int cell_coord(double v, double lo, double inv_edge, int n) noexcept {
  const double t = (v - lo) * inv_edge;
  if (!(t > 0.0)) return 0;
  return t >= n ? n - 1 : static_cast<int>(t);
}

}  // namespace

void CellListSearch::build(ParticleStore& store) {
  search_detail::validate_for_search(store);
  search_detail::classify_widths(store, classes_scratch_);
  fold(store);
  const std::size_t total_cells = size_grids(classes_scratch_);
  counting_sort(classes_scratch_, total_cells);
  store.reorder(order_);
  n_ = store.size();
  built_version_ = store.version();
}

// The per-particle loops of a build are independent writes (threads cannot change the result);
// only the count, scan and permutation of the counting sort stay serial, to keep the sort stable.
void CellListSearch::fold(const ParticleStore& store) {
  const Eigen::Matrix3d frame = search_detail::frame_with_third_axis(search_detail::particle_director(store));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) frame_[static_cast<std::size_t>(3 * r + c)] = frame(r, c);
  // Folded frame coordinates: the representative of {u_j, −u_j} with a non-negative third one.
  std::vector<std::array<double, 3>>& p = folded_;
  p.resize(store.size());
  const auto count = static_cast<std::ptrdiff_t>(store.size());
  for_each_index(count, count >= parallel_from, [&](std::ptrdiff_t j) {
    const Eigen::Vector3d q = frame * Eigen::Vector3d(store.x[j], store.y[j], store.z[j]);
    const double s = q[2] < 0.0 ? -1.0 : 1.0;
    p[j] = {s * q[0], s * q[1], s * q[2]};
  });
}

std::size_t CellListSearch::size_grids(const search_detail::WidthClasses& wc) {
  const std::vector<std::array<double, 3>>& p = folded_;
  classes_ = wc.count;
  members_.fill(0);
  std::array<std::array<double, 3>, search_detail::max_width_classes> lo, hi;
  for (auto& a : lo) a.fill(std::numeric_limits<double>::infinity());
  for (auto& a : hi) a.fill(-std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < p.size(); ++j) {
    const int k = wc.class_of[j];
    ++members_[static_cast<std::size_t>(k)];
    for (int d = 0; d < 3; ++d) {
      lo[k][d] = std::min(lo[k][d], p[j][d]);
      hi[k][d] = std::max(hi[k][d], p[j][d]);
    }
  }

  std::size_t total_cells = 0;
  for (int k = 0; k < classes_; ++k) {
    Grid& g = grid_[k];
    g = Grid{};
    g.first_cell = total_cells;
    if (members_[k] == 0) continue;
    g.reach = wc.reach[k];
    g.lo = lo[k];
    // Edge ≥ reach/cells_per_reach (with a margin for rounding) bounds the cells a window meets.
    double edge = g.reach * (1.0 + 1e-9) / cells_per_reach;
    const double cap = 8.0 * static_cast<double>(members_[k]) + 64.0;
    for (;;) {
      double cells = 1.0;
      for (int d = 0; d < 3; ++d) cells *= std::max(1.0, std::ceil((hi[k][d] - lo[k][d]) / edge));
      if (cells <= cap) break;
      edge *= std::max(1.01, std::cbrt(cells / cap));
    }
    g.inv_edge = 1.0 / edge;
    for (int d = 0; d < 3; ++d) g.n[d] = static_cast<int>(std::max(1.0, std::ceil((hi[k][d] - lo[k][d]) * g.inv_edge)));
    g.cells = static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(g.n[2]);
    total_cells += g.cells;
  }
  for (int k = classes_; k < search_detail::max_width_classes; ++k) grid_[k] = Grid{};
  return total_cells;
}

// Counting sort by (class, cell): count → exclusive scan → stable permute (deterministic).
void CellListSearch::counting_sort(const search_detail::WidthClasses& wc, std::size_t total_cells) {
  const std::vector<std::array<double, 3>>& p = folded_;
  const std::size_t n = p.size();
  std::vector<std::size_t>& key = key_;
  key.resize(n);
  cell_start_.assign(total_cells + 1, 0);
  const auto count = static_cast<std::ptrdiff_t>(n);
  for_each_index(count, count >= parallel_from, [&](std::ptrdiff_t j) {
    const Grid& g = grid_[wc.class_of[j]];
    const int c0 = cell_coord(p[j][0], g.lo[0], g.inv_edge, g.n[0]);
    const int c1 = cell_coord(p[j][1], g.lo[1], g.inv_edge, g.n[1]);
    const int c2 = cell_coord(p[j][2], g.lo[2], g.inv_edge, g.n[2]);
    key[j] = g.first_cell +
             (static_cast<std::size_t>(c2) * static_cast<std::size_t>(g.n[1]) + static_cast<std::size_t>(c1)) *
                 static_cast<std::size_t>(g.n[0]) +
             static_cast<std::size_t>(c0);
  });
  for (std::size_t j = 0; j < n; ++j) ++cell_start_[key[j] + 1];
  for (std::size_t c = 0; c < total_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Permute with the cell starts themselves as insertion cursors (each ends at the next cell's
  // start), then shift them back by one cell: no second per-cell array (4 B per cell, up to
  // 32 B per particle at the cell cap).
  order_.resize(n);
  for (std::size_t j = 0; j < n; ++j) order_[cell_start_[key[j]]++] = static_cast<std::uint32_t>(j);
  for (std::size_t c = total_cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
  for (int k = 0; k < classes_; ++k) {
    Grid& g = grid_[k];
    g.slot_begin = cell_start_[g.first_cell];
    g.slot_end = cell_start_[g.first_cell + g.cells];
    g.flat = false;
    if (g.cells == 0) continue;
    // At most this share of the grid's cells meets one window (window_cells along an axis at
    // most; fewer near the grid's edge).
    constexpr double window_cells = 2 * cells_per_reach + 1;
    double coverage = 1.0;
    for (int d = 0; d < 3; ++d) coverage *= std::min(1.0, window_cells / g.n[d]);
    g.flat = members_[k] <= flat_class_members || coverage > flat_class_coverage;
  }
}

NeighbourList CellListSearch::neighbour_list(const ParticleStore& store) const {
  NeighbourList out;
  neighbour_list(store, out);
  return out;
}

void CellListSearch::neighbour_list(const ParticleStore& store, NeighbourList& out) const {
  search_detail::require_built_version(store, built_version_);
  search_detail::collect_neighbours(*this, store, out);
}

}  // namespace kinsph
