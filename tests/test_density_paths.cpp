// The vectorised sums against independent paths: the scalar reference loop (libm atan2,
// branches), the baseline instruction set, 1 vs 2 threads, and a different search.
#include <doctest/doctest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "kinsph/kernels/density_reference.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/search/brute_force_search.hpp"
#include "kinsph/search/cell_list_search.hpp"
#include "kinsph/search/locality_order.hpp"
#include "tests/invalid_argument_support.hpp"
#include "test_density_support.hpp"

using namespace kinsph;

namespace {

constexpr KernelKind all_kinds[] = {KernelKind::cusp, KernelKind::spline, KernelKind::wendland,
                                    KernelKind::wendland_c4};

// Every set the library has, on the processor it was compiled for (those this CPU runs are the
// ones KINSPH_ISA can force: instruction_set_cap.hpp): the first is the baseline (what
// use_baseline_instructions picks); `foreign` is a set of the other architecture, which this
// binary must refuse.
#if defined(__aarch64__)
constexpr const char* instruction_sets[] = {"neon"};
constexpr const char* foreign_set = "avx2";
#else
constexpr const char* instruction_sets[] = {"sse2", "avx2", "avx512"};
constexpr const char* foreign_set = "neon";
#endif

// A sharp state with widths spread over the whole allowed range, so every path meets wide and
// narrow kernels, close pairs and pairs at the support edge.
ParticleStore mixed_state(std::size_t n, std::uint64_t seed) {
  ParticleStore s;
  test::sample_watson(s, n, 10.0, seed);
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> width(0.05, std::numbers::pi / 4);
  for (std::size_t i = 0; i < n; ++i) s.set_width(i, width(rng));
  return s;
}

// Tolerances. Every pair term is computed to a few ulp on each path; ψ is a sum of positive
// terms, so the paths differ by ≲ (few + summation depth)·ε·ψ — with ≲ 10³ terms per sum and
// the lane-wise summation of the vector path, 1e-13·ψ (the figure) bounds it. Gradient
// terms have either sign; their absolute sum is at most max|K'|/h_min · ψ ≤ 1.5 ψ / h_min, the
// scale against which the same 1e-13 is applied.
void check_close(const ParticleStore& a, const ParticleStore& b, double h_min) {
  double worst_psi = 0.0, worst_grad = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst_psi = std::max(worst_psi, std::abs(a.psi[i] - b.psi[i]) / a.psi[i]);
    const double scale = 1.5 * a.psi[i] / h_min;
    worst_grad = std::max({worst_grad, std::abs(a.gx[i] - b.gx[i]) / scale, std::abs(a.gy[i] - b.gy[i]) / scale,
                           std::abs(a.gz[i] - b.gz[i]) / scale});
  }
  MESSAGE("worst relative difference: psi " << worst_psi << ", gradient " << worst_grad);
  CHECK(worst_psi < 1e-13);
  CHECK(worst_grad < 1e-13);
}

}  // namespace

TEST_CASE("vectorised sums of every instruction set match the scalar reference loop to 1e-13") {
  for (KernelKind kind : all_kinds) {
    const std::string kind_name = to_string(kind);
    CAPTURE(kind_name);
    ParticleStore slow = mixed_state(3000, 11);
    test::AllPairsSearch search;
    search.build(slow);
    const std::size_t pairs = density_and_gradient_reference(kind, search, slow);
    for (const char* isa : instruction_sets) {
      if (pair_sums::find_range_functions(isa) == nullptr) {
        MESSAGE("this CPU does not run " << isa << ": not tested");
        continue;
      }
      CAPTURE(std::string(isa));
      ParticleStore fast = mixed_state(3000, 11);
      DensityEstimator est(kind);
      est.use_instruction_set(isa);
      est.prepare(fast);
      const std::uint64_t fast_pairs = est.density_and_gradient(search, fast);
      CHECK(fast_pairs == pairs);
      check_close(slow, fast, 0.05);
      // The density-only pass gives the same ψ as the fused one, bit for bit or to rounding.
      ParticleStore only = fast;
      est.density(search, only);
      for (std::size_t i = 0; i < fast.size(); ++i)
        REQUIRE(only.psi[i] == doctest::Approx(fast.psi[i]).epsilon(1e-14));
    }
  }
}

TEST_CASE("every instruction set this CPU runs agrees with the baseline (SSE2, NEON) to 1e-13") {
  for (KernelKind kind : all_kinds) {
    const std::string kind_name = to_string(kind);
    CAPTURE(kind_name);
    ParticleStore base = mixed_state(2000, 12);
    test::AllPairsSearch search;
    search.build(base);
    DensityEstimator est(kind);
    est.prepare(base);
    est.use_baseline_instructions(true);
    CHECK(std::string(est.instruction_set()) == instruction_sets[0]);
    est.density_and_gradient(search, base);
    for (const char* isa : std::span(instruction_sets).subspan(1)) {
      if (pair_sums::find_range_functions(isa) == nullptr) {
        MESSAGE("this CPU does not run " << isa << ": not tested");
        continue;
      }
      CAPTURE(std::string(isa));
      ParticleStore other = base;
      est.use_instruction_set(isa);
      est.density_and_gradient(search, other);
      check_close(base, other, 0.05);
    }
  }
  DensityEstimator est(KernelKind::cusp);
  CHECK_THROWS_AS(est.use_instruction_set(foreign_set), InvalidArgument);
}

// The particle sums take queries in groups of pair_sums::group_size through one support pass
// and one gather over the union of their ranges, each query summing only its own (tagged) pairs;
// the point sums take them one by one. Same estimator, same search, every instruction set: the
// same pairs (the count exactly) and the same values to rounding. N = 3003 is not a multiple of
// the group size, so the last queries go down the single path as well.
TEST_CASE("queries summed in groups match queries summed one by one") {
  for (KernelKind kind : all_kinds) {
    const std::string kind_name = to_string(kind);
    CAPTURE(kind_name);
    for (const char* isa : instruction_sets) {
      if (pair_sums::find_range_functions(isa) == nullptr) continue;
      CAPTURE(std::string(isa));
      static_assert(3003 % pair_sums::group_size != 0);
      ParticleStore paired = mixed_state(3003, 16);
      CellListSearch search;
      search.build(paired);
      DensityEstimator est(kind);
      est.use_instruction_set(isa);
      est.prepare(paired);
      const std::uint64_t paired_pairs = est.density_and_gradient(search, paired);
      // One point per call: fewer points than a group, so each is summed alone.
      ParticleStore single = paired;
      std::uint64_t single_pairs = 0;
      for (std::size_t i = 0; i < single.size(); ++i) {
        const Eigen::Vector3d point{paired.x[i], paired.y[i], paired.z[i]};
        Eigen::Vector3d gradient;
        single_pairs += est.density_and_gradient_at(search, single, std::span(&point, 1),
                                                    std::span(&single.psi[i], 1), std::span(&gradient, 1));
        single.gx[i] = gradient.x(), single.gy[i] = gradient.y(), single.gz[i] = gradient.z();
      }
      CHECK(single_pairs == paired_pairs);
      check_close(single, paired, 0.05);
      // All points in one call, shuffled: grouped in locality order, whatever order they come in.
      std::vector<std::size_t> shuffled(paired.size());
      for (std::size_t i = 0; i < shuffled.size(); ++i) shuffled[i] = i;
      std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(18));
      std::vector<Eigen::Vector3d> points(paired.size()), gradient(paired.size());
      std::vector<double> psi(paired.size());
      for (std::size_t k = 0; k < shuffled.size(); ++k) {
        const std::size_t i = shuffled[k];
        points[k] = {paired.x[i], paired.y[i], paired.z[i]};
      }
      CHECK(est.density_and_gradient_at(search, paired, points, psi, gradient) == paired_pairs);
      ParticleStore grouped = paired;
      for (std::size_t k = 0; k < shuffled.size(); ++k) {
        const std::size_t i = shuffled[k];
        grouped.psi[i] = psi[k], grouped.gx[i] = gradient[k].x(), grouped.gy[i] = gradient[k].y(),
        grouped.gz[i] = gradient[k].z();
      }
      check_close(grouped, single, 0.05);
    }
  }
}

// A caller that has the points' locality order (the merged sources do) may hand it in: that order
// gives the bits of the call that sorts for itself, any other permutation the same pairs and the
// same values to rounding, and what is no permutation is refused by name.
TEST_CASE("point sums with their grouping order given") {
  ParticleStore store = mixed_state(3003, 19);
  CellListSearch search;
  search.build(store);
  DensityEstimator est(KernelKind::wendland);
  est.prepare(store);
  std::vector<Eigen::Vector3d> points(store.size()), g_own(store.size()), g_given(store.size()),
      g_identity(store.size());
  for (std::size_t i = 0; i < store.size(); ++i) points[(i * 1000) % store.size()] = {store.x[i], store.y[i], store.z[i]};
  std::vector<double> own(store.size()), given(store.size()), identity(store.size());
  const std::uint64_t pairs = est.density_and_gradient_at(search, store, points, own, g_own);
  const std::vector<std::uint32_t> order = locality_order(points);
  CHECK(est.density_and_gradient_at(search, store, points, order, given, g_given) == pairs);
  CHECK(given == own);
  CHECK(g_given == g_own);
  std::vector<std::uint32_t> in_index_order(points.size());
  for (std::uint32_t k = 0; k < in_index_order.size(); ++k) in_index_order[k] = k;
  CHECK(est.density_and_gradient_at(search, store, points, in_index_order, identity, g_identity) == pairs);
  // Another grouping may sum each query's few hundred pairs in other vector lanes: relative
  // differences of a few hundred ε (≈ 1e-13) at most; 1e-12 bounds that. (Whether any bit moves
  // depends on the instruction set and compiler, so it is not asked.)
  for (std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(identity[i] == doctest::Approx(own[i]).epsilon(1e-12));
    REQUIRE((g_identity[i] - g_own[i]).norm() <= 1e-12 * (1.0 + g_own[i].norm()));
  }
  std::vector<std::uint32_t> doubled = order;
  doubled[1] = doubled[0];
  CHECK(kinsph_test::parameter_of([&] { est.density_and_gradient_at(search, store, points, doubled, given, g_given); }) == "order");
  const std::span<const std::uint32_t> short_order(order.data(), order.size() - 1);
  CHECK(kinsph_test::parameter_of([&] { est.density_and_gradient_at(search, store, points, short_order, given, g_given); }) == "order.size()");
  CHECK(kinsph_test::parameter_of([&] {
          est.density_and_gradient_at(search, store, points, std::span<const std::uint32_t>{}, given, g_given);
        }) == "order.size()");
}

// A search is free to name a query's ranges in any order: one that names the upper half of the
// store before the lower half must not lose or double any pair on the paired path.
struct HalvesReversed {
  std::size_t n = 0;
  void build(ParticleStore& store) { n = store.size(); }
  template <class F>
  void for_each_candidate_range(double, double, double, F&& f) const {
    f(n / 2, n);
    f(std::size_t{0}, n / 2);
  }
};

TEST_CASE("ranges out of order take the single path and keep every pair") {
  ParticleStore whole = mixed_state(2001, 17);
  ParticleStore halves = whole;
  test::AllPairsSearch all;
  all.build(whole);
  HalvesReversed reversed;
  reversed.build(halves);
  DensityEstimator est(KernelKind::cusp);
  est.prepare(whole);
  const std::uint64_t pairs = est.density_and_gradient(all, whole);
  CHECK(est.density_and_gradient(reversed, halves) == pairs);
  check_close(whole, halves, 0.05);
}

TEST_CASE("1 and 2 threads give bitwise identical results on every instruction set") {
  for (KernelKind kind : all_kinds)
  for (const char* isa : instruction_sets) {
    if (pair_sums::find_range_functions(isa) == nullptr) continue;
    const std::string kind_name = to_string(kind);
    CAPTURE(kind_name);
    CAPTURE(std::string(isa));
    ParticleStore one = mixed_state(4000, 13);
    CellListSearch search;
    search.build(one);
    ParticleStore two = one;
    DensityEstimator est(kind);
    est.use_instruction_set(isa);
    est.prepare(one);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    est.density_and_gradient(search, one);
    omp_set_num_threads(2);
    est.density_and_gradient(search, two);
    omp_set_num_threads(saved);
    const std::size_t bytes = one.size() * sizeof(double);
    CHECK(std::memcmp(one.psi.data(), two.psi.data(), bytes) == 0);
    CHECK(std::memcmp(one.gx.data(), two.gx.data(), bytes) == 0);
    CHECK(std::memcmp(one.gy.data(), two.gy.data(), bytes) == 0);
    CHECK(std::memcmp(one.gz.data(), two.gz.data(), bytes) == 0);
    // The point sums too (their groups come from the points' locality order, not the thread).
    std::vector<Eigen::Vector3d> points(one.size()), g1(one.size()), g2(one.size());
    std::vector<double> p1(one.size()), p2(one.size());
    std::mt19937_64 rng(19);
    std::normal_distribution<double> normal;
    for (auto& p : points) p = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    omp_set_num_threads(1);
    est.density_and_gradient_at(search, one, points, p1, g1);
    omp_set_num_threads(2);
    est.density_and_gradient_at(search, one, points, p2, g2);
    omp_set_num_threads(saved);
    CHECK(std::memcmp(p1.data(), p2.data(), bytes) == 0);
    CHECK(std::memcmp(g1.data(), g2.data(), one.size() * sizeof(Eigen::Vector3d)) == 0);
  }
}

TEST_CASE("brute-force and cell-list driven sums agree to 1e-13") {
  for (KernelKind kind : all_kinds) {
    const std::string kind_name = to_string(kind);
    CAPTURE(kind_name);
    ParticleStore brute = mixed_state(5000, 14);
    ParticleStore cells = brute;
    BruteForceSearch bf;
    bf.build(brute);
    CellListSearch cl;
    cl.build(cells);  // reorders: compare particle by particle through the ids
    DensityEstimator est(kind);
    est.prepare(brute);
    const std::uint64_t brute_pairs = est.density_and_gradient(bf, brute);
    est.prepare(cells);
    CHECK(est.density_and_gradient(cl, cells) == brute_pairs);
    ParticleStore aligned = brute;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const std::uint32_t i = cells.id[k];
      aligned.psi[i] = cells.psi[k], aligned.gx[i] = cells.gx[k], aligned.gy[i] = cells.gy[k],
      aligned.gz[i] = cells.gz[k];
    }
    check_close(brute, aligned, 0.05);
  }
}

TEST_CASE("a store that no longer matches prepare() is refused") {
  ParticleStore s = mixed_state(100, 15);
  test::AllPairsSearch search;
  search.build(s);
  DensityEstimator est(KernelKind::cusp);
  est.prepare(s);
  s.set_width(3, 0.2);
  CHECK_THROWS_AS(est.density(search, s), InvalidArgument);
  ParticleStore bigger = mixed_state(101, 15);
  CHECK_THROWS_AS(est.density(search, bigger), InvalidArgument);
  s.set_width(3, 0.9);  // beyond π/4: support and ghost support would overlap
  CHECK_THROWS_AS(est.prepare(s), InvalidArgument);
  CHECK_THROWS_AS(est.prepare(ParticleStore{}), InvalidArgument);
  CHECK_THROWS_AS(DensityEstimator(static_cast<KernelKind>(7)), InvalidArgument);
}
