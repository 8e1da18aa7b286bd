#include "kinsph/kernels/pair_sums.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>

#include "kinsph/kernels/fast_math.hpp"
#include "kinsph/kernels/instruction_set_cap.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define KINSPH_PAIR_SUMS_X86 1
#elif defined(__aarch64__) && defined(__GNUC__) && !defined(__clang__)
#include <arm_neon.h>
#define KINSPH_PAIR_SUMS_ONE_SET "neon"
#elif defined(__x86_64__) && defined(__clang__)
#include <immintrin.h>
#define KINSPH_PAIR_SUMS_ONE_SET "sse2"
#endif

namespace kinsph::pair_sums {

namespace {
RangeFunctions with_name(RangeFunctions f, const char* name) {
  f.instruction_set = name;
  return f;
}
}  // namespace

#ifdef KINSPH_PAIR_SUMS_X86

// The same body three times, each compiled for its instruction set; only the one the CPU
// supports is ever called (see best_range_functions).
namespace isa_baseline {
#define KINSPH_PAIR_LANES 2
#include "kinsph/kernels/pair_sums_body.hpp"
#undef KINSPH_PAIR_LANES
}  // namespace isa_baseline

#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace isa_avx2 {
#define KINSPH_PAIR_LANES 4
#include "kinsph/kernels/pair_sums_body.hpp"
#undef KINSPH_PAIR_LANES
}  // namespace isa_avx2
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx2,fma")
namespace isa_avx512 {
#define KINSPH_PAIR_LANES 8
#include "kinsph/kernels/pair_sums_body.hpp"
#undef KINSPH_PAIR_LANES
}  // namespace isa_avx512
#pragma GCC pop_options

const RangeFunctions& baseline_range_functions() noexcept {
  static const RangeFunctions f = with_name(isa_baseline::functions, "sse2");
  return f;
}

const RangeFunctions* find_range_functions(std::string_view name) noexcept {
  static const RangeFunctions avx2 = with_name(isa_avx2::functions, "avx2");
  static const RangeFunctions avx512 = with_name(isa_avx512::functions, "avx512");
  __builtin_cpu_init();
  if (name == "sse2") return &baseline_range_functions();
  if (name == "avx2" && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return &avx2;
  if (name == "avx512" && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl"))
    return &avx512;
  return nullptr;
}

// This architecture's sets, best first; the last (the baseline) runs on every CPU.
constexpr const char* set_names[] = {"avx512", "avx2", "sse2"};

#elif defined(KINSPH_PAIR_SUMS_ONE_SET)

// One set, 2 doubles per vector, the baseline as well as the best:
// - aarch64 ("neon"): Advanced SIMD is part of the base architecture, so it serves every Arm CPU.
//   Checked in the assembly (aarch64-linux-gnu-objdump -d of pair_sums.cpp.o, GCC 12 -O3): the
//   kept-pair loop issues fsqrt v.2d (twice for cusp and spline gradients), fdiv v.2d and
//   fmla/fmls v.2d, no libm call.
// - clang on x86-64 ("sse2": the libFuzzer build of .ci/run, tooling). The AVX2 and AVX-512
//   regions above rely on GCC's `#pragma GCC target` reaching the included body's inline
//   functions, which this file has not been made to do under clang; a clang build is for
//   checking the code, not for speed.
namespace isa_baseline {
#define KINSPH_PAIR_LANES 2
#include "kinsph/kernels/pair_sums_body.hpp"
#undef KINSPH_PAIR_LANES
}  // namespace isa_baseline

// The one set, for the shared choice below (KINSPH_ISA accepts its name and refuses any other).
constexpr const char* set_names[] = {KINSPH_PAIR_SUMS_ONE_SET};

const RangeFunctions& baseline_range_functions() noexcept {
  static const RangeFunctions f = with_name(isa_baseline::functions, set_names[0]);
  return f;
}

const RangeFunctions* find_range_functions(std::string_view name) noexcept {
  return name == set_names[0] ? &baseline_range_functions() : nullptr;
}

#else
#error "kernels/pair_sums.cpp: only x86-64 (GCC: SSE2, AVX2, AVX-512; clang: SSE2) and aarch64 with GCC are provided for now"
#endif

// The choice among set_names, for every architecture.
const RangeFunctions& capped_range_functions(const char* cap) {
  bool runs[std::size(set_names)];
  for (std::size_t k = 0; k < std::size(set_names); ++k) runs[k] = find_range_functions(set_names[k]) != nullptr;
  return *find_range_functions(set_names[capped_set(set_names, runs, cap)]);
}

const RangeFunctions& best_range_functions() {
  // Chosen once; an initialisation that throws is retried (and throws again) at the next use.
  static const RangeFunctions* f = &capped_range_functions(std::getenv(instruction_set_variable));
  return *f;
}

}  // namespace kinsph::pair_sums
