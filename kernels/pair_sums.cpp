#include "kinsph/kernels/pair_sums.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "kinsph/kernels/fast_math.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define KINSPH_PAIR_SUMS_X86 1
#elif defined(__aarch64__) && defined(__GNUC__) && !defined(__clang__)
#include <arm_neon.h>
#define KINSPH_PAIR_SUMS_NEON 1
#endif

namespace kinsph::pair_sums {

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

namespace {
RangeFunctions with_name(RangeFunctions f, const char* name) {
  f.instruction_set = name;
  return f;
}
}  // namespace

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

const RangeFunctions& best_range_functions() noexcept {
  static const RangeFunctions* f = [] {
    for (const char* name : {"avx512", "avx2"})
      if (const RangeFunctions* g = find_range_functions(name)) return g;
    return &baseline_range_functions();
  }();
  return *f;
}

#elif defined(KINSPH_PAIR_SUMS_NEON)

// aarch64: Advanced SIMD (NEON) is part of the base architecture, so one set, 2 doubles per
// vector, serves every Arm CPU and is the baseline as well as the best. Checked in the assembly
// (aarch64-linux-gnu-objdump -d of pair_sums.cpp.o, GCC 12 -O3): the kept-pair loop issues fsqrt
// v.2d (twice for cusp and spline gradients), fdiv v.2d and fmla/fmls v.2d, no libm call.
namespace isa_neon {
#define KINSPH_PAIR_LANES 2
#include "kinsph/kernels/pair_sums_body.hpp"
#undef KINSPH_PAIR_LANES
}  // namespace isa_neon

const RangeFunctions& baseline_range_functions() noexcept {
  static const RangeFunctions f = [] {
    RangeFunctions g = isa_neon::functions;
    g.instruction_set = "neon";
    return g;
  }();
  return f;
}

const RangeFunctions* find_range_functions(std::string_view name) noexcept {
  return name == "neon" ? &baseline_range_functions() : nullptr;
}

const RangeFunctions& best_range_functions() noexcept { return baseline_range_functions(); }

#else
#error "kernels/pair_sums.cpp: only x86-64 and aarch64 with GCC are provided for now"
#endif

}  // namespace kinsph::pair_sums
