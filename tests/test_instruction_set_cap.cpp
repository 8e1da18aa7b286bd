// KINSPH_ISA caps the instruction set of the pair sums: the capped set is the one that runs, and
// a value that names no set, or a set this CPU lacks, is refused by name at the first use.
// (The sums of every set against the scalar reference and across thread counts:
// tests/test_density_paths.cpp.)
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "kinsph/core/errors.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/kernels/instruction_set_cap.hpp"
#include "kinsph/kernels/pair_sums.hpp"

using namespace kinsph;

namespace {
constexpr const char* sets[] = {"avx512", "avx2", "sse2"};
constexpr bool all_run[] = {true, true, true};
constexpr bool no_avx512[] = {false, true, true};
constexpr bool baseline_only[] = {false, false, true};

std::string refusal(std::span<const bool> runs, const char* cap) {
  try {
    pair_sums::capped_set(sets, runs, cap);
  } catch (const InvalidArgument& e) {
    CHECK(e.parameter() == "KINSPH_ISA");
    CHECK(e.value() == cap);
    return e.allowed();
  }
  FAIL("no refusal for KINSPH_ISA=" << cap);
  return {};
}
}  // namespace

// First in this file (doctest runs a file's cases in order), before anything has used the sums:
// the choice is made once per process, at the first use.
TEST_CASE("the variable caps the set that the estimator runs") {
  const std::string baseline = pair_sums::baseline_range_functions().instruction_set;  // "sse2" on x86-64
  REQUIRE(setenv("KINSPH_ISA", baseline.c_str(), 1) == 0);
  CHECK(std::string(pair_sums::best_range_functions().instruction_set) == baseline);
  DensityEstimator est(KernelKind::cusp);
  CHECK(std::string(est.instruction_set()) == baseline);
  if (pair_sums::find_range_functions("avx2") != nullptr) {
    est.use_instruction_set("avx2");  // an explicit choice is not capped
    CHECK(std::string(est.instruction_set()) == "avx2");
  }
  est.use_baseline_instructions(false);  // back to the automatic, capped choice
  CHECK(std::string(est.instruction_set()) == baseline);
}

TEST_CASE("a cap the CPU runs selects that set") {
  for (const char* name : {"sse2", "avx2", "avx512", "neon"}) {
    if (pair_sums::find_range_functions(name) == nullptr) {
      MESSAGE("this build or CPU does not run " << name << ": refused");
      CHECK_THROWS_AS(pair_sums::capped_range_functions(name), InvalidArgument);
      continue;
    }
    CHECK(std::string(pair_sums::capped_range_functions(name).instruction_set) == name);
  }
  CHECK(std::string(pair_sums::capped_range_functions("").instruction_set) ==
        pair_sums::capped_range_functions(nullptr).instruction_set);
}

TEST_CASE("the cap picks the best set at or below it") {
  CHECK(pair_sums::capped_set(sets, all_run, nullptr) == 0);
  CHECK(pair_sums::capped_set(sets, all_run, "") == 0);
  CHECK(pair_sums::capped_set(sets, all_run, "avx2") == 1);
  CHECK(pair_sums::capped_set(sets, no_avx512, nullptr) == 1);
  CHECK(pair_sums::capped_set(sets, baseline_only, nullptr) == 2);
  CHECK(pair_sums::capped_set(sets, baseline_only, "sse2") == 2);
}

TEST_CASE("a name that is no set, or a set the CPU lacks, is refused with the allowed names") {
  CHECK(refusal(all_run, "avx3") == "sse2, avx2, avx512 (the instruction sets this CPU runs)");
  CHECK(refusal(all_run, "AVX2") == "sse2, avx2, avx512 (the instruction sets this CPU runs)");
  CHECK(refusal(no_avx512, "avx512") == "sse2, avx2 (the instruction sets this CPU runs)");
  CHECK(refusal(baseline_only, "avx2") == "sse2 (the instruction sets this CPU runs)");
  CHECK_THROWS_AS(pair_sums::capped_range_functions("avx3"), InvalidArgument);
}
