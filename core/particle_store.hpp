#pragma once
// Structure-of-arrays particle store. Every array is contiguous and 64-byte aligned so that
// kernel sums stream through x, y, z, ... with unit stride. Ghosts (antipodes, paper §5.3) are
// implicit: -u_j with width h_j is never stored.
//
// One member table (`double_arrays`, below the class) names every array once; resize,
// reorder, for_each_array and so the checkpoint, rotate and the tests walk it, so an array
// added there is moved, saved and rotated everywhere.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kinsph/core/aligned_vector.hpp"
#include "kinsph/core/parallel_threshold.hpp"

namespace kinsph {

/// What an array of the store holds, for the code that treats arrays by kind.
enum class ArrayRole : std::uint8_t {
  scalar,    // a per-particle number (ψ)
  width,     // h, set only with its derived cos(2h) (set_width, set_widths)
  derived,   // cos(2h): a function of h, never set on its own
  vector_x,  // the components of a vector field (positions, ∇ψ, rates), in x, y, z order:
  vector_y,  //   rotate turns each x, y, z triple
  vector_z,
  identity,  // the particle's stable id (a permutation of 0..N-1)
};

class ParticleStore {
 public:
  ParticleStore() = default;
  explicit ParticleStore(std::size_t n) { resize(n); }

  std::size_t size() const noexcept { return x.size(); }
  bool empty() const noexcept { return x.empty(); }
  void resize(std::size_t n);

  /// Apply a permutation to every array together: new slot k holds old particle order[k].
  /// `order` must be a permutation of 0..size()-1 (checked).
  void reorder(std::span<const std::uint32_t> order);

  /// A stamp of the slot order and the widths: resize, reorder and every width setter give the
  /// store a new one, taken from one process-wide counter, so two stores share a version only
  /// where one is a copy of the other with neither changed since. What caches per-slot data
  /// (DensityEstimator::prepare, a search's build) records it and compares it in O(1).
  /// Positions and the other free arrays are written directly and do not change it.
  std::uint64_t version() const noexcept { return version_; }

  /// Widths h_j (geodesic; support radius 2h_j) and the derived support cosine cos(2h_j), kept
  /// in step: the search and the sums reject a pair by u_i·u_j against it, with no
  /// transcendental per pair. Read-only; set through the setters below.
  const AlignedVector<double>& h() const noexcept { return h_; }
  const AlignedVector<double>& cos_support() const noexcept { return cos_support_; }

  /// One width (serial callers; from a parallel loop use set_widths).
  void set_width(std::size_t i, double hi);
  void set_uniform_width(double hi);
  /// h_i = width_of(i) for every slot i (threaded above light_loop_parallel_from; width_of is
  /// called once per slot, from any thread).
  template <class WidthOf>
  void set_widths(WidthOf&& width_of);

  /// Calls f(name, role, array) for every array, `array` a const AlignedVector<double>& or, for
  /// the ids, a const AlignedVector<std::uint32_t>&, in the member table's order.
  template <class F>
  void for_each_array(F&& f) const;
  /// The same with mutable arrays, for every array but h and cos(2h) (widths go through the
  /// setters, so that the two stay in step and the version changes).
  template <class F>
  void for_each_free_array(F&& f);

  /// Bytes held per particle by the store's arrays (for memory reports).
  static constexpr std::size_t bytes_per_particle() noexcept;

  // Positions on the unit sphere.
  AlignedVector<double> x, y, z;
  // Density estimate and its surface gradient at each particle.
  AlignedVector<double> psi, gx, gy, gz;
  // Rates du/dt of the last evaluation.
  AlignedVector<double> vx, vy, vz;
  // Stable identity of each particle (moves with reorder), so trajectories can be followed.
  AlignedVector<std::uint32_t> id;

 private:
  struct DoubleArray {
    const char* name;
    ArrayRole role;
    AlignedVector<double> ParticleStore::*member;
  };
  static constexpr std::size_t double_array_count = 12;
  /// The member table: every per-particle double array, once (the ids are the one other array).
  static const std::array<DoubleArray, double_array_count> double_arrays;

  void bump_version() noexcept;
  void store_width(std::size_t i, double hi);

  AlignedVector<double> h_, cos_support_;
  std::uint64_t version_ = 0;
};

inline const std::array<ParticleStore::DoubleArray, ParticleStore::double_array_count> ParticleStore::double_arrays{{
    {"x", ArrayRole::vector_x, &ParticleStore::x},
    {"y", ArrayRole::vector_y, &ParticleStore::y},
    {"z", ArrayRole::vector_z, &ParticleStore::z},
    {"h", ArrayRole::width, &ParticleStore::h_},
    {"cos_support", ArrayRole::derived, &ParticleStore::cos_support_},
    {"psi", ArrayRole::scalar, &ParticleStore::psi},
    {"gx", ArrayRole::vector_x, &ParticleStore::gx},
    {"gy", ArrayRole::vector_y, &ParticleStore::gy},
    {"gz", ArrayRole::vector_z, &ParticleStore::gz},
    {"vx", ArrayRole::vector_x, &ParticleStore::vx},
    {"vy", ArrayRole::vector_y, &ParticleStore::vy},
    {"vz", ArrayRole::vector_z, &ParticleStore::vz},
}};

constexpr std::size_t ParticleStore::bytes_per_particle() noexcept {
  return double_array_count * sizeof(double) + sizeof(std::uint32_t);
}

template <class WidthOf>
void ParticleStore::set_widths(WidthOf&& width_of) {
  const auto n = static_cast<std::ptrdiff_t>(size());
  // A cosine per particle: light (core/parallel_threshold.hpp). Each slot is written once.
  for_each_index(n, size() >= light_loop_parallel_from,
                 [&](std::ptrdiff_t i) { store_width(static_cast<std::size_t>(i), width_of(static_cast<std::size_t>(i))); });
  bump_version();
}

template <class F>
void ParticleStore::for_each_array(F&& f) const {
  for (const DoubleArray& a : double_arrays) f(a.name, a.role, this->*a.member);
  f("id", ArrayRole::identity, id);
}

template <class F>
void ParticleStore::for_each_free_array(F&& f) {
  for (const DoubleArray& a : double_arrays)
    if (a.role != ArrayRole::width && a.role != ArrayRole::derived) f(a.name, a.role, this->*a.member);
  f("id", ArrayRole::identity, id);
}

}  // namespace kinsph
