#include "kinsph/core/particle_store.hpp"

#include <omp.h>

#include <atomic>
#include <cmath>
#include <numeric>

#include "kinsph/core/errors.hpp"

namespace kinsph {

namespace {
// Three regimes. Up to light_loop_parallel_from the permutation is serial (its 13 gathers are
// cheaper than waking a thread). From there to 2¹⁸ it is array-parallel: each thread moves whole
// arrays through its own scratch, one parallel region per reorder. Above 2¹⁸ it is element-
// parallel, one region per array with one scratch, which keeps the transient memory at 8 B a
// particle where the copying, not the wake-ups, is the cost. (At N = 10⁴ the element-parallel
// form costs ≈ 17 µs a region, one region per array, on two threads: measured 0.27 ms for 16.)
constexpr std::size_t array_parallel_below = std::size_t{1} << 18;

// A gather into the scratch, then a swap: every slot is written once, so threads cannot change
// the result. `threaded` splits the slots among the team (element-parallel).
template <class T>
void permute(AlignedVector<T>& a, std::span<const std::uint32_t> order, AlignedVector<T>& scratch, bool threaded) {
  scratch.resize(a.size());
  const auto n = static_cast<std::ptrdiff_t>(order.size());
  for_each_index(n, threaded, [&](std::ptrdiff_t k) { scratch[k] = a[order[k]]; });
  a.swap(scratch);
}

// One counter for every store of the process, so that no two unrelated stores share a version.
std::uint64_t next_store_version() noexcept {
  static std::atomic<std::uint64_t> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

}  // namespace

void ParticleStore::bump_version() noexcept { version_ = next_store_version(); }

void ParticleStore::resize(std::size_t n) {
  // A particle without a width yet has h = 0, whose support cos(0) = 1 reaches nothing.
  for (const DoubleArray& a : double_arrays) (this->*a.member).resize(n, a.role == ArrayRole::derived ? 1.0 : 0.0);
  const std::size_t old = id.size();
  id.resize(n);
  for (std::size_t k = old; k < n; ++k) id[k] = static_cast<std::uint32_t>(k);
  bump_version();
}

void ParticleStore::reorder(std::span<const std::uint32_t> order) {
  if (order.size() != size()) throw_invalid("order.size()", order.size(), "equal to the particle count");
  std::vector<char> seen(size(), 0);
  for (auto k : order) {
    if (k >= size() || seen[k]) throw_invalid("order", k, "a permutation of 0..N-1");
    seen[k] = 1;
  }
  bump_version();
  constexpr int array_count = static_cast<int>(double_array_count);
  const bool threads = size() >= light_loop_parallel_from && omp_get_max_threads() > 1;
  if (threads && size() < array_parallel_below) {
#pragma omp parallel
    {
      AlignedVector<double> scratch;
#pragma omp for schedule(static)
      for (int a = 0; a <= array_count; ++a) {
        if (a < array_count) {
          permute(this->*double_arrays[static_cast<std::size_t>(a)].member, order, scratch, false);
        } else {
          AlignedVector<std::uint32_t> iscratch;
          permute(id, order, iscratch, false);
        }
      }
    }
    return;
  }
  AlignedVector<double> scratch;
  for (const DoubleArray& a : double_arrays) permute(this->*a.member, order, scratch, threads);
  AlignedVector<std::uint32_t> iscratch;
  permute(id, order, iscratch, threads);
}

void ParticleStore::store_width(std::size_t i, double hi) {
  h_[i] = hi;
  cos_support_[i] = std::cos(2.0 * hi);
}

void ParticleStore::set_width(std::size_t i, double hi) {
  store_width(i, hi);
  bump_version();
}

void ParticleStore::set_uniform_width(double hi) {
  const double c = std::cos(2.0 * hi);
  for (std::size_t i = 0; i < size(); ++i) {
    h_[i] = hi;
    cos_support_[i] = c;
  }
  bump_version();
}

}  // namespace kinsph
