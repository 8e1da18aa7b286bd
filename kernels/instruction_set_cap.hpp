#pragma once
// KINSPH_ISA: a cap on the instruction set the pair sums pick at run time, so that a machine
// with a wider set can run (and measure, and test) a narrower one. The value names a set; the
// choice is then the best set this CPU runs that is not above it. A name that is not a set of
// this build, or one the CPU does not run, is an error at the first use of the sums, never a
// silent fallback to another set.
#include <cstddef>
#include <span>

namespace kinsph::pair_sums {

inline constexpr const char* instruction_set_variable = "KINSPH_ISA";

/// The position in `sets` (this build's set names, best first; the last runs everywhere) of the
/// set to run: the first at or after the one named `cap` (null or empty: no cap) that this CPU
/// runs (`runs[k]` for sets[k]). InvalidArgument naming the variable, the value and the allowed
/// values (the sets this CPU runs) if `cap` is not in `sets` or names a set the CPU lacks.
std::size_t capped_set(std::span<const char* const> sets, std::span<const bool> runs, const char* cap);

}  // namespace kinsph::pair_sums
