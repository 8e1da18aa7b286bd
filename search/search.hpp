#pragma once
// Public header of the search module: neighbour searches on the unit sphere (paper §5.7).
//
// Every search offers the same members (no virtual calls: kernels are templates on it):
//   void build(ParticleStore&);                          // may reorder the store
//   template <class F> void for_each_candidate_range(double ux, double uy, double uz, F&& f) const;
//   NeighbourList neighbour_list(const ParticleStore&) const;
//   void neighbour_list(const ParticleStore&, NeighbourList& reused) const;
// f is called as f(std::size_t begin, std::size_t end). The visitor's ranges are disjoint, in
// increasing slot order, and contain every real and ghost neighbour of the query; the caller
// applies in_support (search/pair_predicate.hpp). neighbour_list returns exactly the pairs brute
// force finds, each row in increasing slot order. Searches are exact: there is no approximation
// and so no order of accuracy; the tests demand equality with the defining predicate.
// A search must be rebuilt after positions or widths change (build() is also what reorders). The
// binning searches record the store's version() after their build and neighbour_list refuses a
// store of another version (InvalidArgument("store version")); positions are not versioned.
// The members are checked at compile time: search/neighbour_search.hpp (concept NeighbourSearch).
// Optional (CellListSearch has it; the density sums use it where it exists):
//   template <class F> bool for_each_candidate_range_of_group(const double* u, std::size_t count, F&& f) const;
// the same ranges' guarantee for each of `count` points at once, in one walk, or false (and no
// call of f) where the search declines the group (concept GroupNeighbourSearch).
#include <variant>

#include "kinsph/search/brute_force_search.hpp"
#include "kinsph/search/cell_list_search.hpp"
#include "kinsph/search/locality_order.hpp"
#include "kinsph/search/neighbour_list.hpp"
#include "kinsph/search/neighbour_search.hpp"
#include "kinsph/search/pair_predicate.hpp"
#include "kinsph/search/projection_sort_search.hpp"
#include "kinsph/search/search_kind.hpp"

namespace kinsph {

/// One of the searches, chosen at run time; std::visit it once outside the hot loop.
using AnySearch = std::variant<BruteForceSearch, ProjectionSortSearch, CellListSearch>;
static_assert(require_neighbour_list_search<BruteForceSearch>() && require_neighbour_list_search<ProjectionSortSearch>() &&
              require_neighbour_list_search<CellListSearch>() && require_group_neighbour_search<CellListSearch>());

inline AnySearch make_search(SearchKind kind) {
  switch (kind) {
    case SearchKind::brute: return BruteForceSearch{};
    case SearchKind::projection: return ProjectionSortSearch{};
    case SearchKind::cells: return CellListSearch{};
  }
  return BruteForceSearch{};
}

}  // namespace kinsph
