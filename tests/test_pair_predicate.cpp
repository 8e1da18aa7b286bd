// What search/pair_predicate.hpp says holds for a borderline pair, tested on pairs built to be
// borderline: the three roundings of u·u_j that the header names (one operation at a time, as
// unit_dot in the default build; AVX2's contraction; AVX-512's two FMAs) do not all agree, and
// cos(2h_j) is set to the smallest of them, so that the strict test keeps the pair under some
// roundings and drops it under the others. The neighbour list and each instruction set's sums
// (where the CPU runs them) must decide as the header says they round.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/kernels/pair_sums.hpp"
#include "kinsph/search/search.hpp"

using namespace kinsph;

namespace {

// The roundings of u·u_j named in search/pair_predicate.hpp.
enum Rounding { plain, avx2_contracted, avx512_fma, rounding_count };

struct Borderline {
  Eigen::Vector3d u, v;
  double h;
  bool kept[rounding_count];
};

std::array<double, rounding_count> dots(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // volatile: each product rounded on its own, and not contracted with what follows.
  volatile double xx = a.x() * b.x(), yy = a.y() * b.y(), zz = a.z() * b.z();
  volatile double xy = xx + yy;
  return {xy + zz, std::fma(a.z(), b.z(), std::fma(a.x(), b.x(), yy)), std::fma(a.z(), b.z(), std::fma(a.y(), b.y(), xx))};
}

// Pairs 0.5 rad apart whose roundings differ, and an h with cos(2h) exactly the smallest (h is
// stepped by ulps from acos(d)/2: near d = 0.88 a step of h moves cos 2h by less than an ulp
// of d, so it meets every double there).
std::vector<Borderline> borderline_pairs(int wanted) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  std::vector<Borderline> out;
  while (static_cast<int>(out.size()) < wanted) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d t = (Eigen::Vector3d(g(rng), g(rng), g(rng)).cross(u)).normalized();
    const Eigen::Vector3d v = (std::cos(0.5) * u + std::sin(0.5) * t).normalized();
    const auto d = dots(u, v);
    const double low = *std::min_element(d.begin(), d.end()), high = *std::max_element(d.begin(), d.end());
    if (low == high) continue;
    double h = 0.5 * std::acos(low);
    for (int k = 0; k < 64 && std::cos(2.0 * h) != low; ++k) h = std::nextafter(h, std::cos(2.0 * h) < low ? 0.0 : 1.0);
    if (std::cos(2.0 * h) != low) continue;
    out.push_back({u, v, h, {d[plain] > low, d[avx2_contracted] > low, d[avx512_fma] > low}});
  }
  return out;
}

}  // namespace

TEST_CASE("borderline pairs: neighbour lists and SSE2 sums round u.u_j as unit_dot; AVX2 and AVX-512 as the header says") {
  const std::vector<Borderline> pairs = borderline_pairs(60);
  // Each rounding keeps some pairs and drops others, so a sum that rounds otherwise fails on some.
  for (int r = 0; r < rounding_count; ++r) {
    int kept = 0;
    for (const Borderline& b : pairs) kept += b.kept[r];
    CAPTURE(r);
    REQUIRE(kept > 0);
    REQUIRE(kept < static_cast<int>(pairs.size()));
  }

#if defined(__FMA__) || defined(__aarch64__)
  // A KINSPH_NATIVE build on an FMA machine contracts unit_dot and the SSE2 sums as well, in an
  // order of the compiler's choosing: the header promises nothing for them there. Every aarch64
  // CPU has FMA, so there GCC always contracts unit_dot.
  constexpr bool plain_promised = false;
#else
  constexpr bool plain_promised = true;
#endif
  const std::pair<const char*, Rounding> sets[] = {
      {"sse2", plain}, {"avx2", avx2_contracted}, {"avx512", avx512_fma}, {"neon", avx2_contracted}};
  for (const auto& [isa, rounding] : sets) {
    if (pair_sums::find_range_functions(isa) == nullptr) continue;  // this CPU does not run it
    if (rounding == plain && !plain_promised) continue;
    CAPTURE(isa);
    int wrong = 0;
    for (const Borderline& b : pairs) {
      ParticleStore s(1);
      s.x[0] = b.v.x(), s.y[0] = b.v.y(), s.z[0] = b.v.z();
      s.set_width(0, b.h);
      BruteForceSearch search;
      search.build(s);
      DensityEstimator est(KernelKind::cusp);
      est.use_instruction_set(isa);
      est.prepare(s);
      const Eigen::Vector3d point[] = {b.u};
      double psi[1];
      wrong += est.density_at(search, s, point, psi) != static_cast<std::uint64_t>(b.kept[rounding]);
    }
    CHECK(wrong == 0);
  }

  // The scalar path: a neighbour list of the query and the source decides as unit_dot does.
  if (!plain_promised) return;
  int wrong = 0;
  for (const Borderline& b : pairs) {
    ParticleStore s(2);
    s.x[0] = b.u.x(), s.y[0] = b.u.y(), s.z[0] = b.u.z();
    s.x[1] = b.v.x(), s.y[1] = b.v.y(), s.z[1] = b.v.z();
    s.set_widths([&](std::size_t k) { return k == 0 ? 1e-3 : b.h; });  // the query reaches nothing
    BruteForceSearch search;
    search.build(s);
    const NeighbourList list = search.neighbour_list(s);
    bool found = false;
    for (auto k = list.offsets[0]; k < list.offsets[1]; ++k) found = found || list.index[k] == 1;
    wrong += found != b.kept[plain];
  }
  CHECK(wrong == 0);
}
