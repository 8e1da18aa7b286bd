#include "core/particle_store.hpp"

#include <cmath>
#include <numeric>

#include "core/errors.hpp"

namespace kinsph {

namespace {
template <class T>
void permute(AlignedVector<T>& a, std::span<const std::uint32_t> order, AlignedVector<T>& scratch) {
  scratch.resize(a.size());
  const auto n = static_cast<std::ptrdiff_t>(order.size());
  // A gather: every slot written once, so threads cannot change the result.
#pragma omp parallel for schedule(static) if (n >= 4096)
  for (std::ptrdiff_t k = 0; k < n; ++k) scratch[k] = a[order[k]];
  a.swap(scratch);
}
}  // namespace

void ParticleStore::resize(std::size_t n) {
  for (auto* a : {&x, &y, &z, &h, &psi, &gx, &gy, &gz, &vx, &vy, &vz, &x0, &y0, &z0}) a->resize(n, 0.0);
  // A particle without a width yet has h = 0, whose support cos(0) = 1 reaches nothing.
  cos_support.resize(n, 1.0);
  const std::size_t old = id.size();
  id.resize(n);
  for (std::size_t k = old; k < n; ++k) id[k] = static_cast<std::uint32_t>(k);
}

void ParticleStore::reorder(std::span<const std::uint32_t> order) {
  if (order.size() != size()) throw_invalid("order.size()", order.size(), "equal to the particle count");
  std::vector<char> seen(size(), 0);
  for (auto k : order) {
    if (k >= size() || seen[k]) throw_invalid("order", k, "a permutation of 0..N-1");
    seen[k] = 1;
  }
  AlignedVector<double> scratch;
  for (auto* a : {&x, &y, &z, &h, &cos_support, &psi, &gx, &gy, &gz, &vx, &vy, &vz, &x0, &y0, &z0})
    permute(*a, order, scratch);
  AlignedVector<std::uint32_t> iscratch;
  permute(id, order, iscratch);
}

void ParticleStore::set_width(std::size_t i, double hi) {
  h[i] = hi;
  cos_support[i] = std::cos(2.0 * hi);
}

void ParticleStore::set_uniform_width(double hi) {
  const double c = std::cos(2.0 * hi);
  for (std::size_t i = 0; i < size(); ++i) {
    h[i] = hi;
    cos_support[i] = c;
  }
}

}  // namespace kinsph
