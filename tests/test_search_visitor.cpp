// The visitor form: ranges are disjoint, increasing, inside [0, N), and cover every real and
// ghost neighbour of arbitrary query points (not only particle positions).
#include <doctest/doctest.h>

#include <numbers>
#include <random>

#include "search/search.hpp"
#include "tests/test_search_cases.hpp"

using namespace kinsph;
using namespace kinsph::test;

namespace {

struct VisitReport {
  std::size_t bad_ranges = 0;   // out of [0, N), empty, overlapping or out of order
  std::size_t missed = 0;       // true neighbours outside every range
  std::size_t visited = 0;      // slots visited in all (to see the search prunes at all)
};

std::vector<Eigen::Vector3d> query_points(std::size_t count, std::uint64_t seed) {
  std::vector<Eigen::Vector3d> q = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                    -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ(),
                                    Eigen::Vector3d(1, 2, 2) / 3.0, -Eigen::Vector3d(1, 2, 2) / 3.0};
  const ParticleStore r = uniform_random(count, seed);
  for (std::size_t k = 0; k < count; ++k) q.emplace_back(r.x[k], r.y[k], r.z[k]);
  return q;
}

template <class Search>
VisitReport visit_all(const Search& search, const ParticleStore& built, const std::vector<Eigen::Vector3d>& queries) {
  VisitReport rep;
  const std::size_t n = built.size();
  std::vector<char> covered(n);
  for (const auto& u : queries) {
    std::fill(covered.begin(), covered.end(), 0);
    std::size_t previous_end = 0;
    bool first = true;
    search.for_each_candidate_range(u[0], u[1], u[2], [&](std::size_t b, std::size_t e) {
      if (b >= e || e > n || (!first && b < previous_end)) ++rep.bad_ranges;
      first = false;
      previous_end = e;
      for (std::size_t j = b; j < std::min(e, n); ++j) covered[j] = 1;
      rep.visited += e - b;
    });
    for (std::size_t j = 0; j < n; ++j) {
      const double d = u[0] * built.x[j] + u[1] * built.y[j] + u[2] * built.z[j];
      if ((d > built.cos_support[j] || -d > built.cos_support[j]) && !covered[j]) ++rep.missed;
    }
  }
  return rep;
}

}  // namespace

TEST_CASE("visitor ranges are ordered, disjoint and cover all neighbours of arbitrary points") {
  const auto queries = query_points(300, 77);
  for (Dist d : {Dist::uniform, Dist::fibonacci, Dist::watson50, Dist::watson500})
    for (Widths w : {Widths::constant, Widths::varying})
      for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{17}, std::size_t{5000}}) {
        CAPTURE(name(d));
        CAPTURE(name(w));
        CAPTURE(n);
        ParticleStore s = make_state(d, n, 31 + n);
        set_widths(s, d, w, n + 1);
        ParticleStore sp = s, sc = s, sb = s;
        ProjectionSortSearch proj;
        CellListSearch cells;
        BruteForceSearch brute;
        proj.build(sp);
        cells.build(sc);
        brute.build(sb);
        const VisitReport rp = visit_all(proj, sp, queries), rc = visit_all(cells, sc, queries),
                          rb = visit_all(brute, sb, queries);
        CHECK(rp.bad_ranges == 0);
        CHECK(rp.missed == 0);
        CHECK(rc.bad_ranges == 0);
        CHECK(rc.missed == 0);
        CHECK(rb.bad_ranges == 0);
        CHECK(rb.missed == 0);
        CHECK(rb.visited == n * queries.size());
        // The cell list must actually prune when the supports are small.
        if (n == 5000 && w == Widths::constant) CHECK(rc.visited < rb.visited / 10);
      }
}

TEST_CASE("the cell list prunes the wide and the narrow width classes separately") {
  // 1% of particles at h = π/4, the rest at π/200: a single-reach search would scan the whole
  // store; with width classes a query scans the wide ones plus a few cells of narrow ones.
  ParticleStore s = uniform_random(20000, 5);
  for (std::size_t j = 0; j < s.size(); ++j) s.set_width(j, j % 100 == 0 ? std::numbers::pi / 4 : std::numbers::pi / 200);
  CellListSearch cells;
  cells.build(s);
  CHECK(cells.width_class_count() >= 5);  // log2 of the reach ratio sin(π/4)/sin(π/200) ≈ 5.8
  const auto queries = query_points(200, 8);
  const VisitReport rc = visit_all(cells, s, queries);
  CHECK(rc.missed == 0);
  CHECK(rc.bad_ranges == 0);
  // Wide class: ≤ 200 slots; narrow class: a few hundred candidates. Bound far below N = 20000.
  CHECK(rc.visited < queries.size() * 2000);
}
