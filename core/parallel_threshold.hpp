#pragma once
// Where a per-particle loop starts to pay for its threads.
//
// A parallel region costs a thread wake-up and a join: ≈ 20–50 µs each on this 2-vCPU VM with
// OMP_WAIT_POLICY=passive (what a shared machine should run with), ~1 µs with spinning threads.
// Below these sizes the loops run on the calling thread; the result is the same either way
// (every threaded loop here writes disjoint slots or reduces in a fixed order).
#include <cstddef>

namespace kinsph {

/// Loops of a few nanoseconds a particle: the cell list's fold and keys, the width classes, the
/// search frame's particle ⟨uu⟩, the width rule, the driver's rate and position loops, the
/// store's permutation. At N = 10⁴ a cell-list build took 284 µs on one thread and 400–420 µs on
/// two while its six such loops were threaded; serial, 258 µs on either (measured).
inline constexpr std::size_t light_loop_parallel_from = std::size_t{1} << 16;

/// Loops of tens of nanoseconds a particle (a kernel's normalisation or moment integrals for
/// each width): threaded from a few thousand particles on. Two-thread step at N = 100:
/// 0.174 → 0.117 ms once these stopped waking a thread (measured).
inline constexpr std::size_t moderate_loop_parallel_from = std::size_t{1} << 12;

/// body(i) for i = 0 … n−1, on the thread team (static schedule) where `threaded` (a size against
/// one of the thresholds above) and otherwise on the calling thread without entering a parallel
/// region: libgomp starts a team of one even for `#pragma omp parallel if (false)`, ≈ 1.1 µs and a
/// futex system call each on this VM, and a small SPH step would pass through ~25 such regions
/// (bench_merged_step, N = 1000: ~15 % of a 190 µs step). The body must write disjoint slots, so
/// the result is the same either way.
template <class Index, class Body>
inline void for_each_index(Index n, bool threaded, Body&& body) {
  if (threaded) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) body(i);
  } else {
    for (Index i = 0; i < n; ++i) body(i);
  }
}

}  // namespace kinsph
