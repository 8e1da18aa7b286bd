#include "kernels/density_sum.hpp"

#include <algorithm>
#include <cstring>
#include <numbers>

#include "kernels/kernel_integrals.hpp"

namespace kinsph {

DensityEstimator::DensityEstimator(KernelKind kind) : kind_(kind), functions_(&pair_sums::best_range_functions()) {
  if (kind != KernelKind::cusp && kind != KernelKind::spline && kind != KernelKind::wendland)
    throw_invalid("kind", static_cast<int>(kind), "cusp, spline or wendland");
}

void DensityEstimator::use_baseline_instructions(bool on) noexcept {
  functions_ = on ? &pair_sums::baseline_range_functions() : &pair_sums::best_range_functions();
}

void DensityEstimator::use_instruction_set(std::string_view name) {
  const pair_sums::RangeFunctions* f = pair_sums::find_range_functions(name);
  if (f == nullptr) throw_invalid("instruction set", name, "sse2, or avx2 / avx512 where the CPU has them");
  functions_ = f;
}

void DensityEstimator::prepare(const ParticleStore& store) {
  const std::size_t n = store.size();
  if (n == 0) throw_invalid("store.size()", n, "at least 1 particle");
  for (std::size_t j = 0; j < n; ++j) {
    const double h = store.h[j];
    // h ≤ π/4 keeps a particle's support and its ghost's apart (§5.4), which the folded sum needs.
    if (!(h > 0.0 && h <= std::numbers::pi / 4)) throw_invalid("store.h", h, "0 < h <= pi/4");
  }
  width_.assign(store.h.begin(), store.h.end());
  inv_scale_.resize(n);
  weight_.resize(n);
  grad_weight_.resize(n);
  const double inv_2n = 0.5 / static_cast<double>(n);
  const bool chordal = kind_ == KernelKind::wendland;
  auto constants = [&](double h, double& inv_scale, double& weight, double& grad_weight) {
    weight = inv_2n / kernel_normalisation(kind_, h);
    if (chordal) {
      // q = chord/sin h; ∂K/∂q / chord = −5(1 − q/2)³ / sin h (pair_sums.hpp).
      const double s = std::sin(h);
      inv_scale = 1.0 / s;
      grad_weight = 5.0 * weight / (s * s);
    } else {
      inv_scale = 1.0 / h;
      grad_weight = weight / h;
    }
  };
  const bool uniform = std::all_of(width_.begin(), width_.end(), [&](double h) { return h == width_[0]; });
  if (uniform) {
    double a, b, c;
    constants(width_[0], a, b, c);
    std::fill(inv_scale_.begin(), inv_scale_.end(), a);
    std::fill(weight_.begin(), weight_.end(), b);
    std::fill(grad_weight_.begin(), grad_weight_.end(), c);
    return;
  }
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t j = 0; j < count; ++j) constants(width_[j], inv_scale_[j], weight_[j], grad_weight_[j]);
}

pair_sums::Sources DensityEstimator::sources_for(const ParticleStore& store) const {
  const std::size_t n = store.size();
  if (n != width_.size() || std::memcmp(store.h.data(), width_.data(), n * sizeof(double)) != 0)
    throw_invalid("store", n, "the store last passed to prepare(), with the same widths and order");
  return {store.x.data(),      store.y.data(),      store.z.data(),          store.cos_support.data(),
          inv_scale_.data(),   weight_.data(),      grad_weight_.data()};
}

pair_sums::RangeFunction DensityEstimator::range_function(bool gradient) const noexcept {
  const pair_sums::RangeFunctions& f = *functions_;
  switch (kind_) {
    case KernelKind::spline:
      return gradient ? f.spline_density_gradient : f.spline_density;
    case KernelKind::wendland:
      return gradient ? f.wendland_density_gradient : f.wendland_density;
    case KernelKind::cusp:
    default:
      return gradient ? f.cusp_density_gradient : f.cusp_density;
  }
}

}  // namespace kinsph
