// Google Highway against the hand-written pair sums (kernels/pair_sums_body.hpp), to decide
// whether the library's vector code should move to Highway (docs/benchmarks.md). The operation is
// the hand-written body's single-query path for the cusp kernel, density and gradient: pass 1
// tests the support of every candidate of a query's ranges and compresses the kept slots into a
// buffer; pass 2 gathers them and evaluates θ/h (the degree-19 polynomial of fast_math.hpp by
// Estrin), sin θ, one division, the kernel and its slope, and five accumulations, in full vectors.
// Written once on Highway's portable ops, compiled per target with dynamic dispatch
// (foreach_target.h); a target is forced with hwy::SetSupportedTargetsForTest.
//
// Both sides get the same input: each query's candidate ranges, collected from the cell list
// once before timing (so the search is not timed on either side), the same sources, one thread.
// args: set (0 avx2, 1 avx512), side (0 hand-written, 1 Highway with CompressStore, 2 Highway with
// Compress and StoreU). Counters: pair_evals_per_cpu_second; worst_rel_diff_to_hand_written
// (ψ and the radial sum, every query: the same work, to rounding).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bench/bench_highway.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

#include "kinsph/kernels/fast_math.hpp"
#include "kinsph/kernels/pair_sums.hpp"

HWY_BEFORE_NAMESPACE();
namespace kinsph_hwy::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using kinsph::pair_sums::SlotRange;
using kinsph::pair_sums::Sources;
using kinsph::pair_sums::Sums;

constexpr std::size_t batch = 512, max_lanes = 8;

struct Buffers {
  alignas(64) std::int64_t idx[batch + 5 * max_lanes];
  alignas(64) double x[batch + 5 * max_lanes], y[batch + 5 * max_lanes], z[batch + 5 * max_lanes],
      inv[batch + 5 * max_lanes], w[batch + 5 * max_lanes];
};

template <class D, class V = hn::Vec<D>>
HWY_INLINE V AngleOverWidth(D d, V c, V c2, V c2_sq, V inv_scale) {
  constexpr const double* a = kinsph::fast_math_detail::chord_sq_angle_poly.c;
  const V x = c2, x2 = c2_sq, x4 = hn::Mul(x2, x2), x8 = hn::Mul(x4, x4), x16 = hn::Mul(x8, x8);
  V e[10];
  for (int k = 0; k < 10; ++k) e[k] = hn::MulAdd(hn::Set(d, a[2 * k + 1]), x, hn::Set(d, a[2 * k]));
  const V f0 = hn::MulAdd(e[1], x2, e[0]), f1 = hn::MulAdd(e[3], x2, e[2]), f2 = hn::MulAdd(e[5], x2, e[4]),
          f3 = hn::MulAdd(e[7], x2, e[6]), f4 = hn::MulAdd(e[9], x2, e[8]);
  const V g = hn::MulAdd(f4, x16, hn::MulAdd(hn::MulAdd(f3, x4, f2), x8, hn::MulAdd(f1, x4, f0)));
  const V ci = hn::Mul(c, inv_scale);
  return hn::MulAdd(hn::Mul(ci, x), g, ci);
}

// StoreForm: the kept slots by CompressStore (on AVX3 the memory form of vpcompressq), else by
// Compress into a register and a plain store (the hand-written AVX-512 path's choice).
template <bool StoreForm>
HWY_INLINE void CuspSums(const Sources& src, const SlotRange* ranges, std::size_t range_count, double ux, double uy,
                         double uz, Sums& out) {
  const hn::ScalableTag<double> d;
  const hn::RebindToSigned<decltype(d)> di;
  using V = hn::Vec<decltype(d)>;
  const std::size_t N = hn::Lanes(d);
  Buffers b;
  const V vx = hn::Set(d, ux), vy = hn::Set(d, uy), vz = hn::Set(d, uz), one = hn::Set(d, 1.0);
  V psi = hn::Zero(d), tx = psi, ty = psi, tz = psi, radial = psi;
  std::size_t count = 0, kept = 0;

  auto test = [&](std::size_t j, V x, V y, V z, V cs) HWY_ATTR {
    const V dot = hn::MulAdd(vz, z, hn::MulAdd(vy, y, hn::Mul(vx, x)));
    const auto keep = hn::RebindMask(di, hn::Gt(hn::Abs(dot), cs));
    // Compress in a register, then a plain store (the memory form is microcoded on AMD Zen 4/5).
    const auto slots = hn::Add(hn::Iota(di, 0), hn::Set(di, static_cast<std::int64_t>(j)));
    if constexpr (StoreForm) {
      count += hn::CompressStore(slots, keep, di, b.idx + count);
    } else {  // compress in a register, then a plain store
      hn::StoreU(hn::Compress(slots, keep), di, b.idx + count);
      count += hn::CountTrue(di, keep);
    }
  };
  auto gather = [&](std::size_t from, std::size_t to) HWY_ATTR {
    for (std::size_t k = from; k < to; ++k) {
      const auto s = static_cast<std::size_t>(b.idx[k]);
      b.x[k] = src.x[s], b.y[k] = src.y[s], b.z[k] = src.z[s];
      b.inv[k] = src.scale_weight[2 * s], b.w[k] = src.scale_weight[2 * s + 1];
    }
  };
  auto evaluate = [&](std::size_t n) HWY_ATTR {
    // Local accumulators: through the captured references GCC would store all five on every
    // iteration (it cannot tell them from the buffers the loop reads).
    V p = psi, sx = tx, sy = ty, sz = tz, rad = radial;
    for (std::size_t k = 0; k < n; k += N) {
      const V xj = hn::Load(d, b.x + k), yj = hn::Load(d, b.y + k), zj = hn::Load(d, b.z + k);
      const V inv = hn::Load(d, b.inv + k), w = hn::Load(d, b.w + k);
      const V sign = hn::CopySign(one, hn::MulAdd(vz, zj, hn::MulAdd(vy, yj, hn::Mul(vx, xj))));
      const V ex = hn::NegMulAdd(sign, xj, vx), ey = hn::NegMulAdd(sign, yj, vy), ez = hn::NegMulAdd(sign, zj, vz);
      const V c2 = hn::MulAdd(ez, ez, hn::MulAdd(ey, ey, hn::Mul(ex, ex)));
      const V c = hn::Sqrt(c2), c2_sq = hn::Mul(c2, c2);
      const auto apart = hn::Gt(c2, hn::Zero(d));
      const V sin_theta = hn::Sqrt(hn::IfThenElse(apart, hn::NegMulAdd(hn::Set(d, 0.25), c2_sq, c2), one));
      const V grad_scale = hn::IfThenElseZero(apart, hn::Div(hn::Mul(w, inv), sin_theta));
      const V q = AngleOverWidth(d, c, c2, c2_sq, inv);
      const V r = hn::NegMulAdd(hn::Set(d, 0.5), q, one), r2 = hn::Mul(r, r);
      const V g = hn::Mul(grad_scale, hn::Mul(hn::Set(d, 1.5), r2));
      p = hn::MulAdd(w, hn::Mul(r2, r), p);
      sx = hn::MulAdd(g, ex, sx), sy = hn::MulAdd(g, ey, sy), sz = hn::MulAdd(g, ez, sz);
      rad = hn::MulAdd(g, c2, rad);
    }
    psi = p, tx = sx, ty = sy, tz = sz, radial = rad;
  };
  auto flush_if_full = [&]() HWY_ATTR {
    if (count < batch) return;
    const std::size_t full = count / N * N;
    gather(0, full);
    evaluate(full);
    kept += full;
    for (std::size_t k = full; k < count; ++k) b.idx[k - full] = b.idx[k];
    count -= full;
  };

  for (std::size_t r = 0; r < range_count; ++r) {
    const std::size_t end = ranges[r].end;
    std::size_t j = ranges[r].begin;
    for (; j + N <= end; j += N) {
      test(j, hn::LoadU(d, src.x + j), hn::LoadU(d, src.y + j), hn::LoadU(d, src.z + j),
           hn::LoadU(d, src.cos_support + j));
      flush_if_full();
    }
    if (j < end) {  // masked loads zero the lanes past the range: |u·0| > 0 never holds
      const auto live = hn::FirstN(d, end - j);
      test(j, hn::MaskedLoad(live, d, src.x + j), hn::MaskedLoad(live, d, src.y + j),
           hn::MaskedLoad(live, d, src.z + j), hn::MaskedLoad(live, d, src.cos_support + j));
      flush_if_full();
    }
  }
  gather(0, count);
  for (double* a : {b.x, b.y, b.z, b.inv, b.w}) hn::StoreU(hn::Zero(d), d, a + count);
  evaluate((count + N - 1) / N * N);
  kept += count;
  out.psi += hn::GetLane(hn::SumOfLanes(d, psi));
  out.tx += hn::GetLane(hn::SumOfLanes(d, tx));
  out.ty += hn::GetLane(hn::SumOfLanes(d, ty));
  out.tz += hn::GetLane(hn::SumOfLanes(d, tz));
  out.radial += hn::GetLane(hn::SumOfLanes(d, radial));
  out.pairs += static_cast<double>(kept);
}

void CuspCompressStore(const Sources& src, const SlotRange* ranges, std::size_t range_count, double ux, double uy,
                       double uz, Sums& out) {
  CuspSums<true>(src, ranges, range_count, ux, uy, uz, out);
}
void CuspCompressRegister(const Sources& src, const SlotRange* ranges, std::size_t range_count, double ux, double uy,
                          double uz, Sums& out) {
  CuspSums<false>(src, ranges, range_count, ux, uy, uz, out);
}

}  // namespace kinsph_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <vector>

#include "kinsph/core/initial_states.hpp"
#include "kinsph/core/particle_store.hpp"
#include "kinsph/core/watson.hpp"
#include "kinsph/kernels/adaptive_width.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/kernels/kernel_integrals.hpp"
#include "kinsph/search/cell_list_search.hpp"

namespace kinsph_hwy {
HWY_EXPORT(CuspCompressStore);
HWY_EXPORT(CuspCompressRegister);
}  // namespace kinsph_hwy

namespace {
using namespace kinsph;

// A state like bench_density's at N = 10⁴ (Watson κ = 50 from fill_watson, adaptive widths,
// cusp), every query's ranges collected once, and the sums' per-slot constants as
// DensityEstimator::prepare makes them.
struct Case {
  ParticleStore store;
  CellListSearch search;
  std::vector<SlotRange> ranges;
  std::vector<std::size_t> first;  // query i's ranges: ranges[first[i], first[i + 1])
  std::vector<double> scale_weight;
  pair_sums::Sources src{};
};

const Case& the_case() {
  static const std::unique_ptr<Case> c = [] {
    auto k = std::make_unique<Case>();
    constexpr std::size_t n = 10000;
    constexpr double kappa = 50.0;
    ParticleStore& s = k->store;
    fill_watson(s, n, kappa, Eigen::Vector3d::UnitZ(), 2024 + n);
    const AdaptiveWidthRule rule(KernelKind::cusp, 0.354 * std::pow(10.0, -1.0 / 3.0), n);
    for (std::size_t i = 0; i < n; ++i) s.set_width(i, rule.width(watson_density(kappa, s.z[i])));
    refine_adaptive_widths(rule, DensityEstimator(KernelKind::cusp), k->search, s, 1);
    k->search.build(s);
    for (std::size_t i = 0; i < n; ++i) {
      k->first.push_back(k->ranges.size());
      k->search.for_each_candidate_range(s.x[i], s.y[i], s.z[i],
                                         [&](std::size_t b, std::size_t e) { k->ranges.push_back({b, e}); });
    }
    k->first.push_back(k->ranges.size());
    k->scale_weight.resize(2 * n);
    for (std::size_t j = 0; j < n; ++j) {
      const double h = s.h()[j];
      k->scale_weight[2 * j] = 1.0 / h;
      k->scale_weight[2 * j + 1] = 0.5 / static_cast<double>(n) / kernel_normalisation(KernelKind::cusp, h);
    }
    k->src = {s.x.data(), s.y.data(), s.z.data(), s.cos_support().data(), k->scale_weight.data()};
    return k;
  }();
  return *c;
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_cusp_single_query(benchmark::State& st) {
  const char* set = st.range(0) == 0 ? "avx2" : "avx512";
  const bool highway = st.range(1) >= 1, store_form = st.range(1) == 1;
  const pair_sums::RangeFunctions* hand = pair_sums::find_range_functions(set);
  if (hand == nullptr) {
    st.SkipWithError("this CPU does not run the instruction set");
    return;
  }
  const Case& c = the_case();
  const std::int64_t target = st.range(0) == 0 ? HWY_AVX2 : HWY_AVX3;
  if (highway) {
    hwy::SetSupportedTargetsForTest(target);
    if (hwy::SupportedTargets() != target) {
      st.SkipWithError("Highway cannot run the target");
      return;
    }
  }
  const std::size_t n = c.store.size();
  double pairs = 0.0, checksum = 0.0;
  auto pass = [&](auto f) {
    pairs = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      pair_sums::Sums s;
      f(c.src, c.ranges.data() + c.first[i], c.first[i + 1] - c.first[i], c.store.x[i], c.store.y[i], c.store.z[i], s);
      pairs += s.pairs;
      checksum += s.psi + s.radial;
    }
    benchmark::DoNotOptimize(checksum);
  };
  if (highway) {  // the same work: every query's pairs, and its sums to rounding, as the hand-written
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      pair_sums::Sums a, b;
      const SlotRange* r = c.ranges.data() + c.first[i];
      const std::size_t m = c.first[i + 1] - c.first[i];
      hand->cusp.density_gradient(c.src, r, m, c.store.x[i], c.store.y[i], c.store.z[i], a);
      if (store_form) HWY_DYNAMIC_DISPATCH(kinsph_hwy::CuspCompressStore)(c.src, r, m, c.store.x[i], c.store.y[i], c.store.z[i], b);
      else HWY_DYNAMIC_DISPATCH(kinsph_hwy::CuspCompressRegister)(c.src, r, m, c.store.x[i], c.store.y[i], c.store.z[i], b);
      if (a.pairs != b.pairs) {
        st.SkipWithError("Highway kept other pairs than the hand-written sums");
        return;
      }
      worst = std::max({worst, std::abs(a.psi - b.psi) / a.psi, std::abs(a.radial - b.radial) / (a.radial + 1e-300)});
    }
    st.counters["worst_rel_diff_to_hand_written"] = worst;
  }
  const double cpu0 = process_cpu_seconds();
  for (auto _ : st) {
    if (!highway) pass(hand->cusp.density_gradient);
    else if (store_form) pass(HWY_DYNAMIC_DISPATCH(kinsph_hwy::CuspCompressStore));
    else pass(HWY_DYNAMIC_DISPATCH(kinsph_hwy::CuspCompressRegister));
  }
  const double cpu = process_cpu_seconds() - cpu0;
  const double total = pairs * static_cast<double>(st.iterations());
  st.counters["pair_evals_per_cpu_second"] = total / cpu;
  st.counters["pair_evals_per_second"] = benchmark::Counter(total, benchmark::Counter::kIsRate);
  st.counters["pairs_per_query"] = pairs / static_cast<double>(n);
  double candidates = 0.0;  // support tests in pass 1, for the operation count per pair
  for (const SlotRange& r : c.ranges) candidates += static_cast<double>(r.end - r.begin);
  st.counters["candidates_per_pair"] = candidates / pairs;
  st.SetLabel(std::string(set) + (highway ? std::string("/highway-") + hwy::TargetName(target) + (store_form ? "/compress-store" : "/compress-register")
                                           : "/hand-written"));
  hwy::SetSupportedTargetsForTest(0);  // back to the CPU's own targets
}

}  // namespace

BENCHMARK(BM_cusp_single_query)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->ArgNames({"avx512", "highway"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.1);

BENCHMARK_MAIN();
#endif  // HWY_ONCE
