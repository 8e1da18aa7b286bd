// This machine's peak double-precision FMA rate per instruction set, so the density benchmark
// can state what fraction of the compute limit it reaches. Twelve independent accumulator
// chains per thread hide the FMA latency (4 cycles × 2–3 pipes); the loop body is nothing but
// packed multiply-adds. Counters: fma_per_second (lane FMAs, all threads, per wall second), flops_per_second
// (2 per FMA) and fma_per_cpu_second (per second of process CPU time). The baseline (SSE2) has no FMA instruction: there a "FMA" is a mul + add pair.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdint>
#include <ctime>

namespace {

constexpr int chains = 12;

#define KINSPH_FMA_KERNEL(NAME, LANES)                                                       \
  using NAME##_vec = double __attribute__((vector_size(8 * LANES)));                         \
  __attribute__((noinline)) double NAME(std::int64_t iterations, double seed) {              \
    NAME##_vec acc[chains];                                                                  \
    for (int c = 0; c < chains; ++c) acc[c] = NAME##_vec{} + (seed + c);                     \
    const NAME##_vec m = NAME##_vec{} + 0.999999, a = NAME##_vec{} + 1e-7;                    \
    for (std::int64_t k = 0; k < iterations; ++k) {                                          \
      for (int c = 0; c < chains; ++c) acc[c] = acc[c] * m + a;                              \
    }                                                                                        \
    double s = 0.0;                                                                          \
    for (int c = 0; c < chains; ++c)                                                         \
      for (int l = 0; l < LANES; ++l) s += acc[c][l];                                        \
    return s;                                                                                \
  }

KINSPH_FMA_KERNEL(fma_sse2, 2)

#pragma GCC push_options
#pragma GCC target("avx2,fma")
KINSPH_FMA_KERNEL(fma_avx2, 4)
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,fma")
KINSPH_FMA_KERNEL(fma_avx512, 8)
#pragma GCC pop_options

using Kernel = double (*)(std::int64_t, double);

void run(benchmark::State& st, Kernel kernel, int lanes, bool supported) {
  if (!supported) {
    st.SkipWithError("instruction set not supported by this CPU");
    return;
  }
  const int threads = static_cast<int>(st.range(0));
  constexpr std::int64_t iterations = 20'000'000;
  omp_set_num_threads(threads);
  timespec c0{}, c1{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
  for (auto _ : st) {
    double sink = 0.0;
#pragma omp parallel reduction(+ : sink)
    sink += kernel(iterations, 1.0 + omp_get_thread_num());
    benchmark::DoNotOptimize(sink);
  }
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
  const double cpu_seconds = static_cast<double>(c1.tv_sec - c0.tv_sec) + 1e-9 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
  const double fmas = static_cast<double>(st.iterations()) * threads * iterations * chains * lanes;
  // On a shared, loaded machine the wall-clock rate undercounts; per CPU second (all threads'
  // CPU time) is the rate of the core while it ran this code.
  st.counters["fma_per_cpu_second"] = fmas / cpu_seconds;
  st.counters["fma_per_second"] = benchmark::Counter(fmas, benchmark::Counter::kIsRate);
  st.counters["flops_per_second"] = benchmark::Counter(2 * fmas, benchmark::Counter::kIsRate);
  st.counters["threads"] = threads;
}

void BM_fma_peak_sse2(benchmark::State& st) { run(st, fma_sse2, 2, true); }
void BM_fma_peak_avx2(benchmark::State& st) {
  run(st, fma_avx2, 4, __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"));
}
void BM_fma_peak_avx512(benchmark::State& st) { run(st, fma_avx512, 8, __builtin_cpu_supports("avx512f")); }

}  // namespace

BENCHMARK(BM_fma_peak_sse2)->Arg(1)->Arg(2)->ArgNames({"threads"})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_fma_peak_avx2)->Arg(1)->Arg(2)->ArgNames({"threads"})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_fma_peak_avx512)->Arg(1)->Arg(2)->ArgNames({"threads"})->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
