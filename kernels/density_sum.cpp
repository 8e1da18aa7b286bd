#include "kinsph/kernels/density_sum.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <numbers>

#include "kinsph/core/parallel_threshold.hpp"
#include "kinsph/kernels/kernel_integrals.hpp"

namespace kinsph {

DensityEstimator::DensityEstimator(KernelKind kind) : kind_(kind), functions_(&pair_sums::best_range_functions()) {
  if (kind != KernelKind::cusp && kind != KernelKind::spline && !is_chordal(kind))
    throw_invalid("kind", static_cast<int>(kind), "cusp, spline, wendland or wendland-c4");
}

void DensityEstimator::use_baseline_instructions(bool on) {
  functions_ = on ? &pair_sums::baseline_range_functions() : &pair_sums::best_range_functions();
}

void DensityEstimator::use_instruction_set(std::string_view name) {
  const pair_sums::RangeFunctions* f = pair_sums::find_range_functions(name);
#if defined(__aarch64__)
  if (f == nullptr) throw_invalid("instruction set", name, "neon");
#else
  if (f == nullptr) throw_invalid("instruction set", name, "sse2, or avx2 / avx512 where the CPU has them");
#endif
  functions_ = f;
}

void DensityEstimator::prepare(const ParticleStore& store) {
  const std::size_t n = store.size();
  if (n == 0) throw_invalid("store.size()", n, "at least 1 particle");
  for (std::size_t j = 0; j < n; ++j) {
    const double h = store.h()[j];
    // h ≤ π/4 keeps a particle's support and its ghost's apart (§5.4), which the folded sum needs.
    if (!(h > 0.0 && h <= std::numbers::pi / 4)) throw_invalid("store.h", h, "0 < h <= pi/4");
  }
  const AlignedVector<double>& width = store.h();
  prepared_version_ = store.version();
  scale_weight_.resize(2 * n);
  const double inv_2n = 0.5 / static_cast<double>(n);
  const bool chordal = is_chordal(kind_);
  // q = θ/h (cusp, spline) or chord/sin h (Wendland C2, C4: ∂K/∂q / chord = K'(q)/q / sin h).
  auto constants = [&](double h, double* sw) {
    sw[0] = chordal ? 1.0 / std::sin(h) : 1.0 / h;
    sw[1] = inv_2n / kernel_normalisation(kind_, h);
  };
  const bool uniform = std::all_of(width.begin(), width.end(), [&](double h) { return h == width[0]; });
  if (uniform) {
    double sw[2];
    constants(width[0], sw);
    for (std::size_t j = 0; j < n; ++j) scale_weight_[2 * j] = sw[0], scale_weight_[2 * j + 1] = sw[1];
    return;
  }
  const auto count = static_cast<std::ptrdiff_t>(n);
  for_each_index(count, n >= moderate_loop_parallel_from,
                 [&](std::ptrdiff_t j) { constants(width[j], &scale_weight_[2 * j]); });
}

void DensityEstimator::prepare(const ParticleStore& store, std::span<const double> source_factor) {
  const std::size_t n = store.size();
  if (source_factor.size() != n) throw_invalid("source_factor.size()", source_factor.size(), "store.size()");
  for (double f : source_factor)
    if (!(f > 0.0 && std::isfinite(f))) throw_invalid("source_factor", f, "finite and > 0");
  prepare(store);
  for (std::size_t j = 0; j < n; ++j) scale_weight_[2 * j + 1] *= source_factor[j];
}

pair_sums::Sources DensityEstimator::sources_for(const ParticleStore& store) const {
  if (store.version() != prepared_version_)
    throw_invalid("store version", store.version(),
                  "that of the store last passed to prepare() (" + std::to_string(prepared_version_) +
                      "): prepare again after a reorder (a search's build), a resize or new widths");
  return {store.x.data(), store.y.data(), store.z.data(), store.cos_support().data(), scale_weight_.data()};
}

const pair_sums::ShapeFunctions& DensityEstimator::shape_functions() const noexcept {
  switch (kind_) {
    case KernelKind::spline:
      return functions_->spline;
    case KernelKind::wendland:
      return functions_->wendland;
    case KernelKind::wendland_c4:
      return functions_->wendland_c4;
    case KernelKind::cusp:
    default:
      return functions_->cusp;
  }
}

}  // namespace kinsph
