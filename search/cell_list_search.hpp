#pragma once
// Cell-list search.
//
// Binning, and why:
//  * Fold: a query must find j near u or near −u, so it is enough to bin one representative of
//    {u_j, −u_j} and query both u and −u. Each particle is binned at ±u_j, whichever lies in the
//    hemisphere of the particle director; a bipolar (nematic) cluster becomes one cluster.
//  * Frame: coordinates are taken in a frame whose third axis is that director, so a cluster at
//    any orientation sits in a small axis-aligned box.
//  * Width classes (powers of √2 of the chord reach, search/width_classes.hpp): one grid per
//    class with cell edge ≥ half that class's largest chord reach, so a query visits at most
//    5×5×5 cells per class and side, and a few h = π/4 particles do not coarsen the grid of the rest.
//  * Each grid covers only the bounding box of its class's folded positions, with at most
//    8·N_class + 64 cells (the edge grows if needed): memory stays O(N) even for sharp
//    clusters, where a grid over the whole [−1,1]³ would need (2/edge)³ mostly empty cells.
//  * The store is sorted by (class, cell) with cells in row-major order (axis 0 fastest), built
//    by count → exclusive scan → stable permute. A row of up to five cells along axis 0 is then
//    one contiguous slot range, so a query emits at most 25 ranges per side and class; the real
//    and ghost sides' ranges are merged so no slot is visited twice.
//  * A class of at most 128 members (the wide kernels of a sparse region, every class of a
//    small N) is one slot range: walking its ≤ 50 rows of mostly empty cells cost more than the
//    dot products of its members (measured: 128 is ~5% faster per step than none at N = 10³–10⁴,
//    ≤ 2% at 10⁵; 256 and 512 are slower). So is a class whose grid is small against one window
//    (a window meets at most 5 cells along an axis; more than 60 % of the grid's cells by that
//    bound): its rows would name most of its slots anyway, in several ranges a side merged with
//    the ghost side's. That is the merged sources of a peaked state (section 6 of
//    docs/benchmarks.md: ~215 in a 6 × 6 × 1 grid at N = 2000, 69 % by the bound, 44 % on
//    average over a window's positions), where one range made a step 5 % faster; at N = 4000
//    (~460 in 9 × 9 × 2, 31 %) it made none. A large class in so small a grid lies within a few
//    supports: its queries keep most of it, and pass 2 outweighs the extra support tests.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kinsph/core/particle_store.hpp"
#include "kinsph/search/neighbour_list.hpp"
#include "kinsph/search/slot_range.hpp"
#include "kinsph/search/width_classes.hpp"

namespace kinsph {

class CellListSearch {
 public:
  /// Bin the store and sort it by (width class, cell): REORDERS the store.
  void build(ParticleStore& store);

  /// Calls f(begin, end) for disjoint, increasing slot ranges that contain every real and
  /// ghost neighbour of the unit vector u. Allocation- and lock-free; safe to call concurrently.
  template <class F>
  void for_each_candidate_range(double ux, double uy, double uz, F&& f) const {
    const double q0 = frame_[0] * ux + frame_[1] * uy + frame_[2] * uz;
    const double q1 = frame_[3] * ux + frame_[4] * uy + frame_[5] * uz;
    const double q2 = frame_[6] * ux + frame_[7] * uy + frame_[8] * uz;
    SlotRange real[max_rows], ghost[max_rows];
    for (int k = 0; k < classes_; ++k) {
      const Grid& g = grid_[k];
      if (g.cells == 0) continue;
      if (g.flat) {
        // A sparse class is cheaper to hand over whole (its few members are rejected by one
        // dot product each) than to walk up to 50 rows of mostly empty cells.
        if (box_near(g, q0, q1, q2) || box_near(g, -q0, -q1, -q2)) f(g.slot_begin, g.slot_end);
        continue;
      }
      const int nr = rows_near(g, q0, q1, q2, real);
      const int ng = rows_near(g, -q0, -q1, -q2, ghost);
      merge_ranges(real, nr, ghost, ng, [&](SlotRange r) { f(r.begin, r.end); });
    }
  }

  /// The same for a group of `count` points at once (coordinates u[3k], u[3k + 1], u[3k + 2]):
  /// disjoint, increasing ranges that contain every real and ghost neighbour of each of them,
  /// found in one walk over the cells that meet the union of their windows (the points' bounding
  /// box, widened by each class's reach). Returns false, having called nothing, when the group
  /// spreads over more than max_group_cells cells of some class along an axis (store neighbours
  /// at a class boundary, say); the caller then takes the points one by one.
  template <class F>
  bool for_each_candidate_range_of_group(const double* u, std::size_t count, F&& f) const {
    Box real_box, ghost_box;
    for (std::size_t k = 0; k < count; ++k) {
      const double q0 = frame_[0] * u[3 * k] + frame_[1] * u[3 * k + 1] + frame_[2] * u[3 * k + 2];
      const double q1 = frame_[3] * u[3 * k] + frame_[4] * u[3 * k + 1] + frame_[5] * u[3 * k + 2];
      const double q2 = frame_[6] * u[3 * k] + frame_[7] * u[3 * k + 1] + frame_[8] * u[3 * k + 2];
      // Folded as the store is binned: u and −u have the same candidates (real and ghost swap),
      // and store neighbours in one cell may be antipodes unfolded.
      const double f = q2 < 0.0 ? -1.0 : 1.0;
      real_box.add(f * q0, f * q1, f * q2);
      ghost_box.add(-f * q0, -f * q1, -f * q2);
    }
    // Every class's windows are checked first, so that nothing is emitted for a group that
    // falls back.
    for (int k = 0; k < classes_; ++k) {
      const Grid& g = grid_[k];
      if (g.cells > 0 && !g.flat && !(box_fits(g, real_box) && box_fits(g, ghost_box))) return false;
    }
    SlotRange real[max_group_rows], ghost[max_group_rows];
    for (int k = 0; k < classes_; ++k) {
      const Grid& g = grid_[k];
      if (g.cells == 0) continue;
      if (g.flat) {
        if (box_near(g, real_box) || box_near(g, ghost_box)) f(g.slot_begin, g.slot_end);
        continue;
      }
      const int nr = rows_near_box(g, real_box, real);
      const int ng = rows_near_box(g, ghost_box, ghost);
      merge_ranges(real, nr, ghost, ng, [&](SlotRange r) { f(r.begin, r.end); });
    }
    return true;
  }

  /// All real and ghost pairs of every particle of the (built, same-order) store.
  NeighbourList neighbour_list(const ParticleStore& store) const;
  /// Same, into `out`, reusing its capacity (no page faults when called every step).
  void neighbour_list(const ParticleStore& store, NeighbourList& out) const;

  int width_class_count() const noexcept { return classes_; }
  /// Cells over all class grids (memory: 4 bytes each).
  std::size_t cell_count() const noexcept { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }
  std::size_t size() const noexcept { return n_; }

 private:
  // Cell edge ≥ reach / cells_per_reach: a window [q − r, q + r] then meets at most
  // 2·cells_per_reach + 1 cells per axis, so (2·cells_per_reach + 1)² rows along axis 0 per side.
  // 2 rather than 1: the scanned box shrinks from ~3r to ~2.5r a side, which measured ~30% fewer
  // candidates per pair (6.6–7.2 → 4.5–4.9 on Watson κ = 50, adaptive widths) for 25 rows, not 9.
  static constexpr int cells_per_reach = 2;
  static constexpr int max_rows = (2 * cells_per_reach + 1) * (2 * cells_per_reach + 1);

  // A group's window may be wider than one point's by the group's extent: up to this many cells
  // along an axis (one point's window meets at most 2·cells_per_reach + 1).
  static constexpr int max_group_cells = 2 * cells_per_reach + 3;
  static constexpr int max_group_rows = max_group_cells * max_group_cells;

  // The frame coordinates' bounding box of a group of points (one point: lo = hi).
  struct Box {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    void add(double q0, double q1, double q2) noexcept {
      const double q[3] = {q0, q1, q2};
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], q[d]), hi[d] = std::max(hi[d], q[d]);
    }
  };
  struct Grid {
    std::array<double, 3> lo{};
    std::array<int, 3> n{};
    double inv_edge = 0.0;
    double reach = 0.0;
    std::size_t first_cell = 0;
    std::size_t cells = 0;
    bool flat = false;  // few members, or a grid within one window: queried as one range
    std::size_t slot_begin = 0, slot_end = 0;
  };

  // Members up to which a class is handed to the sums whole (header comment).
  static constexpr std::size_t flat_class_members = 128;
  // ... or whose grid one window covers more of than this share (header comment).
  static constexpr double flat_class_coverage = 0.6;

  // Whether the window of half-width reach around q meets the class's grid box.
  static bool box_near(const Grid& g, double q0, double q1, double q2) noexcept {
    int c0, c1;
    return axis_window(q2, q2, g.reach, g.lo[2], g.inv_edge, g.n[2], c0, c1) &&
           axis_window(q1, q1, g.reach, g.lo[1], g.inv_edge, g.n[1], c0, c1) &&
           axis_window(q0, q0, g.reach, g.lo[0], g.inv_edge, g.n[0], c0, c1);
  }
  static bool box_near(const Grid& g, const Box& b) noexcept {
    int c0, c1;
    for (int d = 0; d < 3; ++d)
      if (!axis_window(b.lo[d], b.hi[d], g.reach, g.lo[d], g.inv_edge, g.n[d], c0, c1)) return false;
    return true;
  }

  // Cells c0..c1 along one axis that meet [q_lo − r, q_hi + r]; false if the window misses the grid.
  static bool axis_window(double q_lo, double q_hi, double r, double lo, double inv_edge, int n, int& c0,
                          int& c1) noexcept {
    const double t0 = (q_lo - r - lo) * inv_edge;
    const double t1 = (q_hi + r - lo) * inv_edge;
    if (!(t1 >= 0.0) || !(t0 <= n)) return false;  // also rejects NaN
    c0 = t0 <= 0.0 ? 0 : std::min(static_cast<int>(t0), n - 1);
    c1 = t1 >= n ? n - 1 : static_cast<int>(t1);
    return true;
  }

  int rows_near(const Grid& g, double q0, double q1, double q2, SlotRange* out) const noexcept {
    int a0, b0, a1, b1, a2, b2;
    if (!axis_window(q2, q2, g.reach, g.lo[2], g.inv_edge, g.n[2], a2, b2)) return 0;
    if (!axis_window(q1, q1, g.reach, g.lo[1], g.inv_edge, g.n[1], a1, b1)) return 0;
    if (!axis_window(q0, q0, g.reach, g.lo[0], g.inv_edge, g.n[0], a0, b0)) return 0;
    return cell_rows(g, a0, b0, a1, b1, a2, b2, out);
  }
  // Whether a group's window meets at most max_group_cells cells of the grid along every axis.
  static bool box_fits(const Grid& g, const Box& b) noexcept {
    for (int d = 0; d < 3; ++d) {
      int c0, c1;
      if (axis_window(b.lo[d], b.hi[d], g.reach, g.lo[d], g.inv_edge, g.n[d], c0, c1) && c1 - c0 >= max_group_cells)
        return false;
    }
    return true;
  }
  // The rows of a group's box (box_fits must hold, so that they fit in max_group_rows).
  int rows_near_box(const Grid& g, const Box& b, SlotRange* out) const noexcept {
    int a[3], e[3];
    for (int d = 2; d >= 0; --d)
      if (!axis_window(b.lo[d], b.hi[d], g.reach, g.lo[d], g.inv_edge, g.n[d], a[d], e[d])) return 0;
    return cell_rows(g, a[0], e[0], a[1], e[1], a[2], e[2], out);
  }
  // The nonempty rows of cells a0..b0 along axis 0, for each (c1, c2) in a1..b1 × a2..b2.
  int cell_rows(const Grid& g, int a0, int b0, int a1, int b1, int a2, int b2, SlotRange* out) const noexcept {
    const std::uint32_t* start = cell_start_.data();
    int m = 0;
    for (int c2 = a2; c2 <= b2; ++c2)
      for (int c1 = a1; c1 <= b1; ++c1) {
        const std::size_t row =
            g.first_cell + (static_cast<std::size_t>(c2) * static_cast<std::size_t>(g.n[1]) + static_cast<std::size_t>(c1)) *
                               static_cast<std::size_t>(g.n[0]);
        const std::size_t begin = start[row + static_cast<std::size_t>(a0)];
        const std::size_t end = start[row + static_cast<std::size_t>(b0) + 1];
        if (begin < end) out[m++] = {begin, end};
      }
    return m;
  }

  // The phases of build().
  /// The frame (third axis the director) and every particle's folded frame coordinates.
  void fold(const ParticleStore& store);
  /// Each class's grid over the bounding box of its folded members; returns the cells in all.
  std::size_t size_grids(const search_detail::WidthClasses& wc);
  /// Sorts the slots by (class, cell) into order_ and fills cell_start_ and the classes' slot ranges.
  void counting_sort(const search_detail::WidthClasses& wc, std::size_t total_cells);

  std::array<double, 9> frame_{1, 0, 0, 0, 1, 0, 0, 0, 1};  // rows e1, e2, e3 (e3 = director)
  int classes_ = 0;
  std::array<Grid, search_detail::max_width_classes> grid_{};
  std::vector<std::uint32_t> cell_start_;  // first slot of each cell, all grids; size cells + 1
  std::size_t n_ = 0;
  std::uint64_t built_version_ = 0;  // the store's version() after build's reorder
  std::array<std::size_t, search_detail::max_width_classes> members_{};  // per class, of the last build
  // Build scratch kept between builds: a rebuild every step then touches no fresh pages.
  search_detail::WidthClasses classes_scratch_;
  std::vector<std::array<double, 3>> folded_;
  std::vector<std::size_t> key_;
  std::vector<std::uint32_t> order_;
};

}  // namespace kinsph
