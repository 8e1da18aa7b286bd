// Cost of one SPH step with merged sources (SphOptions::source_cap) in a peaked state: the
// time-to-accuracy grid's elongation (U = 7.5, Pe = 2), fixed widths of the Wendland C2 or C4
// kernel at 200 neighbours (H² = 200/2N), Fibonacci start, advanced to t = 1 (S ≈ 0.88: the steady peak),
// then Euler steps of 0.8 × the stable step, as the grid runs them. Cap 0 is the plain sums.
//
// The grid's cheapest converged points in peaked flows are runs of N = 500 … 4000 with merged
// sources, whose evaluations take 0.1–1 ms: there the step's serial part (the locality order of
// the points, the runs, the merged store's build) and the thread team's start weigh against the
// sums, which is what this measures.
//
// Arguments: C (2: the C2 kernel, 4: C4), N, cap, threads.
// Counters: steps_per_second, sources (of the last evaluation: N where nothing merges),
// cpu_per_wall (process CPU seconds per wall second). Labels name the pair sums' instruction set.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <tuple>

#include "kinsph/kernels/kernel_kind.hpp"
#include "kinsph/kernels/pair_sums.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

namespace {

using namespace kinsph;

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One warmed solver per (kernel, N, cap), kept across the thread counts that follow it.
SphSolver& warmed(KernelKind kernel, std::size_t n, double cap) {
  static std::tuple<KernelKind, std::size_t, double> key{KernelKind::cusp, 0, -1.0};
  static std::unique_ptr<SphSolver> cache;
  if (cache && key == std::make_tuple(kernel, n, cap)) return *cache;
  cache.reset();
  SphOptions o;
  o.N = n;
  o.H = std::sqrt(200.0 / (2.0 * static_cast<double>(n)));
  o.width = WidthMode::fixed;
  o.kernel = kernel;
  o.init = "fibonacci";
  o.auto_step = true;
  o.source_cap = cap;
  cache = std::make_unique<SphSolver>(DoiModel{7.5, Flow::elongation(2.0)}, o);
  cache->on_warning = {};
  cache->advance_to(1.0);
  key = {kernel, n, cap};
  return *cache;
}

void BM_merged_step(benchmark::State& state) {
  const KernelKind kernel = state.range(0) == 4 ? KernelKind::wendland_c4 : KernelKind::wendland;
  const auto n = static_cast<std::size_t>(state.range(1));
  const double cap = static_cast<double>(state.range(2));
  const int threads = static_cast<int>(state.range(3));
  omp_set_num_threads(threads);
  SphSolver& solver = warmed(kernel, n, cap);
  const double cpu0 = process_cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  for (auto _ : state) solver.step(1.0);  // auto_step: a step of at most 1, i.e. 0.8 × the stable step
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["sources"] = static_cast<double>(solver.source_count());
  state.counters["cpu_per_wall"] = (process_cpu_seconds() - cpu0) / wall;
  state.SetLabel(std::string(to_string(kernel)) + "/" + pair_sums::best_range_functions().instruction_set);
}

// Threads innermost, so that the runs of one warmed solver are consecutive.
void merged_cases(benchmark::internal::Benchmark* b) {
  for (long kernel : {2L, 4L})
    for (long n : {1000L, 2000L, 4000L})
      for (long cap : {0L, 100L, 300L})
        for (long threads : {1L, 2L}) b->Args({kernel, n, cap, threads});
}

}  // namespace

BENCHMARK(BM_merged_step)
    ->Apply(merged_cases)
    ->ArgNames({"C", "N", "cap", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.2);

BENCHMARK_MAIN();
