#pragma once
// Where a light per-particle loop starts to pay for its threads.
//
// A parallel region costs a thread wake-up and a join: ≈ 20 µs each on this 2-vCPU VM with
// OMP_WAIT_POLICY=passive (what a shared machine should run with), ~1 µs with spinning threads.
// Loops doing a few nanoseconds per particle (the cell list's fold and keys, the width classes,
// the particle ⟨uu⟩ of the search frame) save less than that below ~10⁵ particles: at N = 10⁴ a
// cell-list build took 284 µs on one thread and 400–420 µs on two when each of its six such loops
// was threaded (measured). Heavier loops (the kernel sums, the store's permutation) keep their own
// thresholds.
#include <cstddef>

namespace kinsph {

inline constexpr std::size_t light_loop_parallel_from = std::size_t{1} << 16;

/// Loops of tens of nanoseconds a particle (a kernel's normalisation or moment integrals for
/// each width) pay for their threads from a few thousand particles on.
inline constexpr std::size_t moderate_loop_parallel_from = std::size_t{1} << 12;

}  // namespace kinsph
