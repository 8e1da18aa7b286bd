#pragma once
// The hot loops of the SPH estimates: the kernel sum of one query point u over the contiguous
// slot ranges [begin, end) of source particles that a search names for it (scatter form, ghosts
// folded in). DensityEstimator collects a query's ranges and calls one of these once per query.
//
// Per pair (all lanes computed, then blended by the support mask; no other branch):
//   d = u·u_j; s = sign d (the nearer of j and its ghost −u_j, since h_j ≤ π/4 at most one
//   of them reaches u); keep = |d| > cos(2h_j)   — the one support test, as in pair_predicate;
//   e = u − s·u_j, c² = |e|², c = √c²            — chord, accurate as θ → 0;
//   cusp/spline: θ = 2 asin(c/2) (kernels/fast_math.hpp: a polynomial in c², times c),
//                q = θ/h_j, K(q), −K'(q);
//                gradient weight −K'(q)·w_j/(h_j sin θ), sin θ = √(c² − c⁴/4)  (2 √, 1 ÷);
//   wendland:    q = c/sin h_j, K(q) = (1−q/2)^4(1+2q); its gradient weight 5(1−q/2)^3·w_j/sin²h_j
//                has no 1/c singularity and needs neither asin nor a division (1 √);
//   wendland-c4: the same q, K(q) = (1−q/2)^6(1+3q+35q²/12), gradient weight
//                (14/3)(1+5q/2)(1−q/2)^5·w_j/sin²h_j.
// The gradient of a pair is weight·(v − (u·v)u) with v = s·u_j, written −e + (c²/2)u (exact
// for unit vectors since 1 − u·v = c²/2), so the sums are T = Σ weight·e and R = Σ weight·c²
// and ∇ψ = −T + (R/2)·u — no cancellation for close pairs.
// The self pair and coincident pairs (c = 0) add K(0) to ψ and nothing to ∇ψ (§5.1).
//
// These functions are compiled for three instruction sets (x86-64 baseline SSE2, AVX2+FMA,
// AVX-512) and the best one for the running CPU is picked once at run time (KINSPH_ISA caps the
// choice: kernels/instruction_set_cap.hpp), so the default
// (non -march=native) build is fast too. Within one binary on one CPU the summation order is fixed:
// results do not depend on the thread count.
#include <cstddef>
#include <string_view>

#include "kinsph/search/slot_range.hpp"

namespace kinsph::pair_sums {

/// Per-slot source data, every pointer to an array of the store's length.
struct Sources {
  const double* x;
  const double* y;
  const double* z;
  const double* cos_support;  // cos(2 h_j)
  // Interleaved pairs {s_j, w_j}: s_j = 1/h_j (cusp, spline) or 1/sin h_j (Wendland), the weight
  // w_j = 1/(2N A(h_j)). Side by side because both are read for each kept pair (gathered by
  // slot, or loaded as two vectors by a query alone on AVX-512 and AVX2): one cache line, not
  // two. The gradient weight is derived: w_j·s_j (cusp, spline), w_j·s_j²·(−K'(q)/q)
  // (Wendland C2: 5(1 − q/2)³; C4: (14/3)(1 + 5q/2)(1 − q/2)⁵).
  const double* scale_weight;
};

/// Partial sums for one query point; `pairs` counts kept (in-support) pairs.
struct Sums {
  double psi = 0.0;
  double tx = 0.0, ty = 0.0, tz = 0.0;
  double radial = 0.0;
  double pairs = 0.0;  // a double so that the vector loop reduces it like the others
};

/// A contiguous run of source slots [begin, end), as the searches name them.
using SlotRange = kinsph::SlotRange;

/// Adds the sums of query u over the source slots of ranges[0, range_count) to `out` (all of a
/// query's ranges in one call: the kept pairs of short ranges fill whole vectors together).
using RangeFunction = void (*)(const Sources& sources, const SlotRange* ranges, std::size_t range_count, double ux,
                               double uy, double uz, Sums& out) noexcept;

/// Queries that share one pass over their candidates, on the sets that group them (AVX-512, AVX2).
inline constexpr std::size_t group_size = 8;

/// The sums of `group_size` queries (coordinates u[3q], u[3q + 1], u[3q + 2] for query q) over
/// the union of their candidate ranges (sorted, disjoint): each candidate is loaded and tested
/// once for all of them, each kept source gathered once, and each query sums exactly the pairs
/// in its own support — the same pairs as single calls, summed in the order of the union's slots.
using GroupRangeFunction = void (*)(const Sources& sources, const SlotRange* ranges, std::size_t range_count,
                                    const double* u, Sums* out) noexcept;

/// The sums of one kernel shape: density only or density and gradient, for one query and for a
/// group (the group functions are null where a set takes every query alone).
struct ShapeFunctions {
  RangeFunction density, density_gradient;
  GroupRangeFunction density_group, density_gradient_group;
};

/// One instruction set's sums, per kernel shape.
struct RangeFunctions {
  ShapeFunctions cusp, spline, wendland, wendland_c4;
  const char* instruction_set;
};

/// The fastest set this CPU runs (AVX-512, else AVX2+FMA, else the x86-64 baseline) that is not
/// above the cap of the environment variable KINSPH_ISA (kernels/instruction_set_cap.hpp),
/// chosen once; InvalidArgument if KINSPH_ISA names no set or one this CPU lacks.
const RangeFunctions& best_range_functions();
/// The same choice under the cap `cap` (a set's name; null or empty: none), not cached.
const RangeFunctions& capped_range_functions(const char* cap);
/// The x86-64 baseline (SSE2, 2 doubles per vector) set, whatever the CPU.
const RangeFunctions& baseline_range_functions() noexcept;
/// The set named "sse2", "avx2" or "avx512" if this CPU runs it, else nullptr.
const RangeFunctions* find_range_functions(std::string_view name) noexcept;

}  // namespace kinsph::pair_sums
