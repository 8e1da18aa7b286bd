// Fused density + gradient sums on a Watson κ = 50 state with adaptive widths (the sharp
// nematic case the solver spends its time on), N = 10³…10⁶, through the cell-list search.
// Widths: H = 0.354·(N/1000)^(-1/3) so the work per particle grows only as N^(1/3) and the
// largest case stays a few seconds per pass on this machine.
// Counters: pair_evals_per_second (kept pairs / wall second, all threads) and
// pair_evals_per_second_per_thread; rms errors of ψ and ∇ψ against the exact Watson density,
// for the accuracy-per-second comparison of the kernels. Each label names the instruction set
// that ran; KINSPH_ISA=sse2|avx2|avx512 caps the automatic choice (kernels/instruction_set_cap.hpp).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <tuple>
#include <vector>

#include "kinsph/core/particle_store.hpp"
#include "kinsph/core/watson.hpp"
#include "kinsph/kernels/adaptive_width.hpp"
#include "kinsph/kernels/density_reference.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/search/cell_list_search.hpp"

using namespace kinsph;

namespace {

constexpr double kappa = 50.0;

struct State {
  ParticleStore store;
  CellListSearch search;
};

double width_for(std::size_t n) { return 0.354 * std::pow(static_cast<double>(n) / 1000.0, -1.0 / 3.0); }

// One prepared state per (N, kernel), built once: Watson samples, widths from the rule at the
// exact density, one pilot pass of the estimator, then the search over the final widths.
State& state(std::size_t n, KernelKind kind) {
  static std::map<std::pair<std::size_t, KernelKind>, std::unique_ptr<State>> cache;
  auto& slot = cache[{n, kind}];
  if (slot) return *slot;
  slot = std::make_unique<State>();
  ParticleStore& s = slot->store;
  s.resize(n);
  std::mt19937_64 rng(2024 + n);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double c = watson_abs_cos_quantile(kappa, uni(rng)) * (uni(rng) < 0.5 ? -1.0 : 1.0);
    const double r = std::sqrt(std::max(0.0, 1.0 - c * c)), phi = 2.0 * std::numbers::pi * uni(rng);
    s.x[i] = r * std::cos(phi), s.y[i] = r * std::sin(phi), s.z[i] = c;
  }
  const double H = width_for(n);
  const AdaptiveWidthRule rule(kind, H, n);
  // Start the rule from the exact density (a pilot at the uniform H would cost ~10⁵ pairs per
  // particle in the peak at N = 10⁶), then one pilot pass of the estimator itself.
  for (std::size_t i = 0; i < n; ++i) s.set_width(i, rule.width(watson_density(kappa, s.z[i])));
  refine_adaptive_widths(rule, DensityEstimator(kind), slot->search, s, 1);
  slot->search.build(s);
  return *slot;
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// gradient: whether the pass filled ∇ψ (its error is reported only then).
void report(benchmark::State& st, std::uint64_t pairs_per_pass, int threads, const ParticleStore& s, double cpu_seconds,
            bool gradient = true) {
  const double pairs = static_cast<double>(pairs_per_pass) * static_cast<double>(st.iterations());
  // The machine is shared and loaded: pairs per second of process CPU time (all threads) is the
  // per-core rate while this code ran, next to the wall-clock rates.
  st.counters["pair_evals_per_cpu_second"] = pairs / cpu_seconds;
  st.counters["pair_evals_per_second"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  st.counters["pair_evals_per_second_per_thread"] = benchmark::Counter(pairs / threads, benchmark::Counter::kIsRate);
  st.counters["pairs_per_particle"] = static_cast<double>(pairs_per_pass) / static_cast<double>(s.size());
  st.counters["threads"] = threads;
  double e2 = 0.0, p2 = 0.0, g2 = 0.0, gg = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double c = s.z[i];
    const double psi = watson_density(kappa, c);
    const double f = psi * 2.0 * kappa * c;  // ∇ψ = f (z − c u)
    const double ex = s.gx[i] - f * (-c * s.x[i]), ey = s.gy[i] - f * (-c * s.y[i]), ez = s.gz[i] - f * (1.0 - c * c);
    e2 += (s.psi[i] - psi) * (s.psi[i] - psi);
    p2 += psi * psi;
    g2 += ex * ex + ey * ey + ez * ez;
    gg += f * f * (1.0 - c * c);
  }
  st.counters["psi_rel_rms_error"] = std::sqrt(e2 / p2);
  if (gradient) st.counters["grad_rel_rms_error"] = std::sqrt(g2 / gg);
}

// The particle sums of one pass, fused ψ + ∇ψ or ψ alone (the pilot pass of adaptive widths).
// args: N, threads, kernel (0 cusp, 1 spline, 2 wendland, 3 wendland-c4), instruction set (0 the automatic
// choice, capped by KINSPH_ISA; 1 sse2); the label names the set that ran.
template <bool Gradient>
void particle_sums(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  const int threads = static_cast<int>(st.range(1));
  const auto kind = static_cast<KernelKind>(st.range(2));
  State& s = state(n, kind);
  DensityEstimator est(kind);
  est.use_baseline_instructions(st.range(3) == 1);
  est.prepare(s.store);
  omp_set_num_threads(threads);
  const double cpu0 = process_cpu_seconds();
  std::uint64_t pairs = 0;
  for (auto _ : st) {
    pairs = Gradient ? est.density_and_gradient(s.search, s.store) : est.density(s.search, s.store);
    benchmark::ClobberMemory();
  }
  const double cpu = process_cpu_seconds() - cpu0;
  st.SetLabel(std::string(to_string(kind)) + "/" + est.instruction_set() + (Gradient ? "" : "/density only"));
  report(st, pairs, threads, s.store, cpu, Gradient);
}

void BM_density_gradient(benchmark::State& st) { particle_sums<true>(st); }
void BM_density(benchmark::State& st) { particle_sums<false>(st); }

// The scalar reference loop (single thread by construction), cusp kernel.
void BM_density_gradient_scalar_reference(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  State& s = state(n, KernelKind::cusp);
  std::size_t pairs = 0;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : st) {
    pairs = density_and_gradient_reference(KernelKind::cusp, s.search, s.store);
    benchmark::ClobberMemory();
  }
  const double cpu = process_cpu_seconds() - cpu0;
  st.SetLabel("cusp/scalar-reference");
  report(st, pairs, 1, s.store, cpu);
}

// The instruction sets side by side (for docs/benchmarks.md's per-set table): each set this CPU
// runs, forced, one thread, every kernel, through the particle sums (queries in groups where the
// set groups them) and through the point sums at the particles' own positions (the same pairs),
// shuffled, either all in one call (`points`: grouped again in locality order) or one point per
// call (`single`: every query alone, the call's own overhead included). args: N, kernel (as
// BM_density_gradient's), set
// (0 sse2, 1 avx2, 2 avx512), path (0 particles, 1 points, 2 single). A set the CPU lacks is
// skipped with a message.
void BM_density_gradient_set(benchmark::State& st) {
  static constexpr const char* set_names[] = {"sse2", "avx2", "avx512"};
  static constexpr const char* path_names[] = {"groups", "points", "single"};
  const auto n = static_cast<std::size_t>(st.range(0));
  const auto kind = static_cast<KernelKind>(st.range(1));
  const char* isa = set_names[st.range(2)];
  const auto path = st.range(3);
  if (pair_sums::find_range_functions(isa) == nullptr) {
    st.SkipWithError("this CPU does not run the instruction set");
    return;
  }
  State& s = state(n, kind);
  DensityEstimator est(kind);
  est.use_instruction_set(isa);
  est.prepare(s.store);
  omp_set_num_threads(1);
  const std::size_t m = path == 0 ? 0 : n;
  std::vector<std::size_t> slot(m);
  for (std::size_t k = 0; k < m; ++k) slot[k] = k;
  std::shuffle(slot.begin(), slot.end(), std::mt19937_64(7));
  std::vector<Eigen::Vector3d> at(m), gradient(m);
  std::vector<double> psi(m);
  for (std::size_t k = 0; k < m; ++k) at[k] = {s.store.x[slot[k]], s.store.y[slot[k]], s.store.z[slot[k]]};
  const double cpu0 = process_cpu_seconds();
  std::uint64_t pairs = 0;
  for (auto _ : st) {
    if (path == 0) {
      pairs = est.density_and_gradient(s.search, s.store);
    } else if (path == 1) {
      pairs = est.density_and_gradient_at(s.search, s.store, at, psi, gradient);
    } else {
      pairs = 0;
      for (std::size_t k = 0; k < m; ++k)
        pairs += est.density_and_gradient_at(s.search, s.store, std::span(&at[k], 1), std::span(&psi[k], 1),
                                             std::span(&gradient[k], 1));
    }
    benchmark::ClobberMemory();
  }
  const double cpu = process_cpu_seconds() - cpu0;
  for (std::size_t k = 0; k < m; ++k) {  // for the error counters
    const std::size_t i = slot[k];
    s.store.psi[i] = psi[k], s.store.gx[i] = gradient[k].x(), s.store.gy[i] = gradient[k].y(),
    s.store.gz[i] = gradient[k].z();
  }
  st.SetLabel(std::string(to_string(kind)) + "/" + est.instruction_set() + "/" + path_names[path]);
  report(st, pairs, 1, s.store, cpu);
}

// The fused cusp sum at every size and 1, 2 threads; the baseline (SSE2) build of the same sum
// and the spline and Wendland kernels single-threaded up to 10⁵ (the comparisons the docs
// quote), leaving 10⁶ to the main case so the whole program runs in minutes on this machine.
void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {1000L, 10000L, 100000L, 1000000L}) {
    b->Args({n, 1, 0, 0});
    b->Args({n, 2, 0, 0});
    if (n <= 100000L) {
      b->Args({n, 1, 0, 1});
      b->Args({n, 1, 1, 0});
      b->Args({n, 1, 2, 0});
    }
  }
}

}  // namespace

BENCHMARK(BM_density_gradient)
    ->Apply(sizes)
    ->ArgNames({"N", "threads", "kernel", "sse2"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.05);
BENCHMARK(BM_density)
    ->Apply(sizes)
    ->ArgNames({"N", "threads", "kernel", "sse2"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.05);
BENCHMARK(BM_density_gradient_set)
    ->ArgsProduct({{10000}, {0, 1, 2, 3}, {0, 1, 2}, {0, 1, 2}})
    ->ArgNames({"N", "kernel", "set", "path"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.05);
BENCHMARK(BM_density_gradient_scalar_reference)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->ArgNames({"N"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.05);

BENCHMARK_MAIN();
