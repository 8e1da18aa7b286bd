#pragma once
// SPH density and surface gradient (paper Eqs. 8–9 with ghosts, method.md):
//   ψ(u)   = 1/(2N) Σ_j [W(θ(u, u_j); h_j) + W(θ(u, −u_j); h_j)],   W = K(θ/h)/A(h),
//   ∇_sψ(u) = 1/(2N) Σ_j ∂W/∂θ ∇_sθ,   ∇_sθ(u; v) = −(v − (u·v)u)/sin θ,
// self term included in ψ, its (undefined) gradient taken as 0. Scatter form: pair (u, j)
// counts while θ < 2h_j, tested as |u·u_j| > cos(2h_j) (the nearer of j and its ghost).
//
// Work split: a search (BruteForceSearch, CellListSearch, ...) names candidate slot ranges per
// query; the vectorised range sums of kernels/pair_sums.hpp add them up; OpenMP runs over the
// queries. Each query's sum is taken by one thread in the search's fixed range order, so ψ and
// ∇ψ are bitwise the same for any thread count.
//
// Order of accuracy (paper Eqs. 7, 14; the kernels are symmetric and non-negative, i.e. second
// order): ψ has bias O(h²) and variance O(1/(N h²)), so MISE ∝ N^(−2/3) at h ∝ N^(−1/6);
// ∇ψ has bias O(h²) and variance O(1/(N h⁴)), rms error ∝ N^(−2/9) at h ∝ N^(−1/9). Both rates
// are tested (tests/test_density_statistics.cpp).
// Accuracy per pair: θ to 2 ulp (kernels/fast_math.hpp), so ψ and ∇ψ carry relative rounding errors
// of order (number of pairs)·ε — the estimate's own statistical error dominates by far.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "kinsph/core/aligned_vector.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/core/particle_store.hpp"
#include "kinsph/kernels/kernel_kind.hpp"
#include "kinsph/kernels/pair_sums.hpp"
#include "kinsph/search/locality_order.hpp"
#include "kinsph/search/neighbour_search.hpp"
#include "kinsph/search/slot_range.hpp"

namespace kinsph {

class DensityEstimator {
 public:
  explicit DensityEstimator(KernelKind kind);
  KernelKind kind() const noexcept { return kind_; }

  /// Per-particle constants from the store's current widths (1/h_j, 1/(2N A(h_j)), ...), and
  /// the store's version(). Call after the widths change and after anything reorders the store
  /// (a search's build): the sums compare the version (O(1)) and throw
  /// InvalidArgument("store version") if it is not the one prepared.
  void prepare(const ParticleStore& store);
  /// The same with every source's mass multiplied by source_factor[j] (store order, size
  /// store.size(), each finite and > 0): the sums are then Σ_j f_j w_j W_ij.
  void prepare(const ParticleStore& store, std::span<const double> source_factor);

  // Every sum returns the pairs inside the support it added up (self pairs included), a
  // function of the store and the points only, so that benchmarks can count pair evaluations.

  /// Fills store.psi (ψ at every particle).
  template <class Search>
  std::uint64_t density(const Search& search, ParticleStore& store) const {
    return run_at_particles<false>(search, store);
  }
  /// Fills store.psi and store.gx, gy, gz (∇_sψ, tangent at u_i) in one fused pass.
  template <class Search>
  std::uint64_t density_and_gradient(const Search& search, ParticleStore& store) const {
    return run_at_particles<true>(search, store);
  }
  /// ψ at arbitrary unit vectors (a grid, a ψ(θ) profile); out.size() == points.size(). Nearby
  /// points are summed in groups, as the particle sums are (so the same rounding class of result,
  /// not the bits of a point taken alone); one point, or fewer than pair_sums::group_size, alone.
  template <class Search>
  std::uint64_t density_at(const Search& search, const ParticleStore& store, std::span<const Eigen::Vector3d> points,
                           std::span<double> out) const;
  /// ψ and ∇_sψ at arbitrary unit vectors (gradient rows of `gradient`).
  template <class Search>
  std::uint64_t density_and_gradient_at(const Search& search, const ParticleStore& store,
                                        std::span<const Eigen::Vector3d> points, std::span<double> out,
                                        std::span<Eigen::Vector3d> gradient) const;
  /// The same with the points' grouping order given: any permutation of 0…points.size()−1 gives
  /// the same pairs and the same values to rounding (each query keeps only its own pairs; the
  /// groups set the summation order), locality_order(points) the fast ones and the bits of the
  /// call above; a caller that already has that order saves its sort. InvalidArgument
  /// ("order.size()") if its size is not points.size(), ("order") if it is no permutation.
  template <class Search>
  std::uint64_t density_and_gradient_at(const Search& search, const ParticleStore& store,
                                        std::span<const Eigen::Vector3d> points,
                                        std::span<const std::uint32_t> order, std::span<double> out,
                                        std::span<Eigen::Vector3d> gradient) const;

  /// Run the baseline sums (x86-64: SSE2; aarch64: NEON) instead of the best the CPU offers
  /// (for comparisons). (Off: the set best_range_functions() chooses, under the cap of KINSPH_ISA.)
  void use_baseline_instructions(bool on);
  /// Run the sums of one instruction set: "sse2", "avx2" or "avx512" on x86-64, "neon" on
  /// aarch64; InvalidArgument if this CPU does not run it.
  void use_instruction_set(std::string_view name);
  /// "sse2", "avx2", "avx512" or "neon": the range sums in use.
  const char* instruction_set() const noexcept { return functions_->instruction_set; }

 private:
  pair_sums::Sources sources_for(const ParticleStore& store) const;
  const pair_sums::ShapeFunctions& shape_functions() const noexcept;  // of this estimator's kernel

  template <bool Gradient, class Search>
  std::uint64_t run_at_particles(const Search& search, ParticleStore& store) const;
  template <bool Gradient, class Search>
  std::uint64_t run_at_points(const Search& search, const ParticleStore& store, std::span<const Eigen::Vector3d> points,
                     std::span<const std::uint32_t> given_order, std::span<double> out,
                     std::span<Eigen::Vector3d> gradient) const;

  KernelKind kind_;
  const pair_sums::RangeFunctions* functions_;
  AlignedVector<double> scale_weight_;  // {s_j, w_j} per slot (pair_sums.hpp)
  std::uint64_t prepared_version_ = 0;  // the store's version() at prepare()
};

namespace density_detail {
/// The sums of one query: its candidate ranges collected on the stack (flushed to the range
/// function every `capacity` ranges, a fixed point in the range order) and summed in order.
template <class Search>
pair_sums::Sums query_sum(const Search& search, pair_sums::RangeFunction sum_range, const pair_sums::Sources& src,
                          double ux, double uy, double uz) {
  // 64 ranges cover a query of the cell list (6–30 ranges measured) without a flush; zeroing
  // them (1 KB) costs a few stores and keeps GCC's maybe-uninitialized analysis quiet under
  // the sanitizers (-Werror), which otherwise loses track of `count` through the search's callback.
  constexpr std::size_t capacity = 64;
  SlotRange ranges[capacity]{};
  std::size_t count = 0;
  pair_sums::Sums s;
  search.for_each_candidate_range(ux, uy, uz, [&](std::size_t b, std::size_t e) {
    if (count == capacity) {
      sum_range(src, ranges, count, ux, uy, uz, s);
      count = 0;
    }
    ranges[count++] = {b, e};
  });
  if (count > 0) sum_range(src, ranges, count, ux, uy, uz, s);  // no ranges: nothing to add
  return s;
}

/// The sums of a group of pair_sums::group_size queries (store neighbours, so nearly the same
/// candidates) through one pass over the union of their ranges. The library's searches name a
/// query's ranges sorted and disjoint, so the union is a linear merge per query (or one walk
/// of the search, where it offers that). A query whose
/// ranges are not (another search), or that has more than fit (none measured), sends the whole
/// group down the single path instead: a candidate in two overlapping ranges would otherwise
/// count twice.
template <class Search>
void query_group_sum(const Search& search, pair_sums::RangeFunction sum_range,
                     pair_sums::GroupRangeFunction sum_group, const pair_sums::Sources& src, const double* u,
                     pair_sums::Sums* out) {
  constexpr std::size_t capacity = 64, group = pair_sums::group_size;
  // A search that finds a group's candidates in one walk (CellListSearch) is asked first; one
  // that cannot for this group (it says so), or names more ranges than fit, leaves it to the
  // per-query walks and merges below.
  if constexpr (GroupNeighbourSearch<Search>) {
    // Not zeroed: only ranges[0, n) are read, and clearing its 2 KB (`rep stos`) was a third of
    // this function's time in a merged step of N = 2000 (~120 pairs a query).
    SlotRange ranges[2 * capacity];
    std::size_t n = 0;
    bool overflow = false;
    const bool found = search.for_each_candidate_range_of_group(u, group, [&](std::size_t begin, std::size_t end) {
      if (n == 2 * capacity) overflow = true;
      else ranges[n++] = {begin, end};
    });
    if (found && !overflow) {
      if (n > 0) sum_group(src, ranges, n, u, out);
      return;
    }
  }
  SlotRange own[capacity]{}, merged[2][group * capacity]{};
  std::size_t n = 0;
  bool single = false;
  for (std::size_t q = 0; q < group && !single; ++q) {
    std::size_t m = 0;
    search.for_each_candidate_range(u[3 * q], u[3 * q + 1], u[3 * q + 2], [&](std::size_t begin, std::size_t end) {
      if (m == capacity || (m > 0 && begin < own[m - 1].end)) single = true;
      else own[m++] = {begin, end};
    });
    // merged[q % 2] ← merged[(q + 1) % 2] ∪ own (at most group · capacity ranges: a union of
    // q + 1 lists of at most capacity each never holds more).
    SlotRange* to = merged[q % 2];
    std::size_t k = 0;
    merge_ranges(merged[(q + 1) % 2], n, own, m, [&](SlotRange r) { to[k++] = r; });
    n = k;
  }
  if (single) {
    for (std::size_t q = 0; q < group; ++q) out[q] = query_sum(search, sum_range, src, u[3 * q], u[3 * q + 1], u[3 * q + 2]);
    return;
  }
  if (n > 0) sum_group(src, merged[(group - 1) % 2], n, u, out);
}

/// The tangent gradient Σ g (v − (u·v)u) = −T + (R/2) u of a query at u (pair_sums.hpp).
inline void tangent_gradient(const pair_sums::Sums& s, double ux, double uy, double uz, double& gx, double& gy,
                             double& gz) noexcept {
  gx = 0.5 * s.radial * ux - s.tx;
  gy = 0.5 * s.radial * uy - s.ty;
  gz = 0.5 * s.radial * uz - s.tz;
}

/// Queries k = 0 … n−1 (at_query(k, ux, uy, uz) gives k's point) in fixed groups of
/// pair_sums::group_size consecutive k that share one pass 1 and one gather (pair_sums.hpp;
/// AVX-512 and AVX2); the last, short group, or a set without groups, takes each query alone.
/// The grouping depends on k alone, never on the thread. Dynamic chunks: neighbour counts vary a
/// lot across a nematic state. write(k, sums) returns the query's pairs; integer pair counts make
/// the only cross-thread reduction order-independent. prefetch(k), where given, is called with
/// the first query of the next group before a group's sums: queries read through a permutation
/// (the point sums) are a cache miss each on the thread that did not write them, which a group's
/// sums (~1 µs) hide when fetched a group ahead.
struct NoPrefetch {
  void operator()(std::ptrdiff_t) const noexcept {}
};
template <class Search, class AtQuery, class Write, class Prefetch = NoPrefetch>
std::uint64_t sum_in_groups(const Search& search, pair_sums::RangeFunction sum_range,
                            pair_sums::GroupRangeFunction sum_group, const pair_sums::Sources& src, std::ptrdiff_t n,
                            AtQuery at_query, Write write, Prefetch prefetch = {}) {
  constexpr auto group = static_cast<std::ptrdiff_t>(pair_sums::group_size);
  const std::ptrdiff_t groups = (n + group - 1) / group;
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(dynamic, 8) reduction(+ : pairs)
  for (std::ptrdiff_t m = 0; m < groups; ++m) {
    const std::ptrdiff_t first = group * m;
    if (first + group > n || sum_group == nullptr) {
      for (std::ptrdiff_t k = first; k < std::min(first + group, n); ++k) {
        double ux, uy, uz;
        at_query(k, ux, uy, uz);
        pairs += write(k, query_sum(search, sum_range, src, ux, uy, uz));
      }
      continue;
    }
    double u[3 * pair_sums::group_size];
    for (std::ptrdiff_t q = 0; q < group; ++q) at_query(first + q, u[3 * q], u[3 * q + 1], u[3 * q + 2]);
    if (first + 2 * group <= n) prefetch(first + group);
    pair_sums::Sums s[pair_sums::group_size];
    query_group_sum(search, sum_range, sum_group, src, u, s);
    for (std::ptrdiff_t q = 0; q < group; ++q) pairs += write(first + q, s[q]);
  }
  return pairs;
}
}  // namespace density_detail

template <bool Gradient, class Search>
std::uint64_t DensityEstimator::run_at_particles(const Search& search, ParticleStore& store) const {
  static_assert(require_neighbour_search<Search>());
  const pair_sums::Sources src = sources_for(store);
  const pair_sums::ShapeFunctions& f = shape_functions();
  const pair_sums::RangeFunction sum_range = Gradient ? f.density_gradient : f.density;
  const pair_sums::GroupRangeFunction sum_group = Gradient ? f.density_gradient_group : f.density_group;
  const auto n = static_cast<std::ptrdiff_t>(store.size());
  const double* x = store.x.data();
  const double* y = store.y.data();
  const double* z = store.z.data();
  double* psi = store.psi.data();
  double* gx = store.gx.data();
  double* gy = store.gy.data();
  double* gz = store.gz.data();
  // The groups are consecutive store slots — store neighbours, so after a search's build mostly
  // of one or two cells.
  return density_detail::sum_in_groups(
      search, sum_range, sum_group, src, n,
      [&](std::ptrdiff_t k, double& ux, double& uy, double& uz) { ux = x[k], uy = y[k], uz = z[k]; },
      [&](std::ptrdiff_t i, const pair_sums::Sums& s) {
        psi[i] = s.psi;
        if constexpr (Gradient) density_detail::tangent_gradient(s, x[i], y[i], z[i], gx[i], gy[i], gz[i]);
        return static_cast<std::uint64_t>(s.pairs);
      });
}

template <bool Gradient, class Search>
std::uint64_t DensityEstimator::run_at_points(const Search& search, const ParticleStore& store,
                                              std::span<const Eigen::Vector3d> points,
                                              std::span<const std::uint32_t> given_order, std::span<double> out,
                                              std::span<Eigen::Vector3d> gradient) const {
  static_assert(require_neighbour_search<Search>());
  if (out.size() != points.size()) throw_invalid("out.size()", out.size(), "equal to points.size()");
  if (Gradient && gradient.size() != points.size())
    throw_invalid("gradient.size()", gradient.size(), "equal to points.size()");
  for (const auto& p : points)
    if (!(std::abs(p.squaredNorm() - 1.0) < 1e-12)) throw_invalid("points", p.norm(), "unit vectors (|p| = 1)");
  if (!given_order.empty()) {
    if (given_order.size() != points.size())
      throw_invalid("order.size()", given_order.size(), "equal to points.size()");
    std::vector<char> seen(points.size(), 0);
    for (const std::uint32_t i : given_order) {
      if (i >= points.size() || seen[i]) throw_invalid("order", i, "a permutation of 0 ... points.size() - 1");
      seen[i] = 1;
    }
  }
  const pair_sums::Sources src = sources_for(store);
  const pair_sums::ShapeFunctions& f = shape_functions();
  const pair_sums::RangeFunction sum_range = Gradient ? f.density_gradient : f.density;
  const pair_sums::GroupRangeFunction sum_group = Gradient ? f.density_gradient_group : f.density_group;
  // Arbitrary points, taken in locality order (search/locality_order.hpp) in groups of
  // pair_sums::group_size, so that nearby ones share one pass 1 and one gather as store
  // neighbours do in the particle sums. Correct for any points (each query keeps only its own
  // pairs); fast where the points are dense enough that a group's candidates overlap. The groups
  // depend on the points alone, never on the thread; a short last group, fewer points than a
  // group, and a set without groups take each point alone.
  const auto n = static_cast<std::ptrdiff_t>(points.size());
  auto write = [&](std::size_t i, const pair_sums::Sums& s) {
    out[i] = s.psi;
    if constexpr (Gradient) {
      const Eigen::Vector3d& u = points[i];
      density_detail::tangent_gradient(s, u.x(), u.y(), u.z(), gradient[i].x(), gradient[i].y(), gradient[i].z());
    }
    return static_cast<std::uint64_t>(s.pairs);
  };
  if (n < static_cast<std::ptrdiff_t>(pair_sums::group_size)) {
    // No group: no order to find, no thread team to start (each costs about a query).
    std::uint64_t pairs = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      pairs += write(i, density_detail::query_sum(search, sum_range, src, points[i].x(), points[i].y(), points[i].z()));
    return pairs;
  }
  std::vector<std::uint32_t> own_order;
  if (given_order.empty()) own_order = locality_order(points);
  const std::span<const std::uint32_t> order = given_order.empty() ? std::span<const std::uint32_t>(own_order) : given_order;
  return density_detail::sum_in_groups(
      search, sum_range, sum_group, src, n,
      [&](std::ptrdiff_t k, double& ux, double& uy, double& uz) {
        const Eigen::Vector3d& u = points[order[k]];
        ux = u.x(), uy = u.y(), uz = u.z();
      },
      [&](std::ptrdiff_t k, const pair_sums::Sums& s) { return write(order[k], s); },
      [&](std::ptrdiff_t k) {
        for (std::ptrdiff_t q = 0; q < static_cast<std::ptrdiff_t>(pair_sums::group_size); ++q)
          __builtin_prefetch(points[order[k + q]].data());
      });
}

template <class Search>
std::uint64_t DensityEstimator::density_at(const Search& search, const ParticleStore& store,
                                           std::span<const Eigen::Vector3d> points, std::span<double> out) const {
  return run_at_points<false>(search, store, points, {}, out, {});
}

template <class Search>
std::uint64_t DensityEstimator::density_and_gradient_at(const Search& search, const ParticleStore& store,
                                                        std::span<const Eigen::Vector3d> points,
                                                        std::span<double> out,
                                                        std::span<Eigen::Vector3d> gradient) const {
  return run_at_points<true>(search, store, points, {}, out, gradient);
}

template <class Search>
std::uint64_t DensityEstimator::density_and_gradient_at(const Search& search, const ParticleStore& store,
                                                        std::span<const Eigen::Vector3d> points,
                                                        std::span<const std::uint32_t> order,
                                                        std::span<double> out,
                                                        std::span<Eigen::Vector3d> gradient) const {
  // An empty order with points would read as "find it": refuse it as the wrong size instead.
  if (order.empty() && !points.empty()) throw_invalid("order.size()", 0, "equal to points.size()");
  return run_at_points<true>(search, store, points, order, out, gradient);
}

}  // namespace kinsph
