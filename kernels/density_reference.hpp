#pragma once
// The plain scalar reference of the density and gradient sums: one pair at a time, branches on
// real / ghost / outside, θ = atan2(|u×v|, u·v) from libm (method.md's formula), the kernel
// shapes of kernels/*_kernel.hpp and A(h) from kernel_integrals. It shares no arithmetic with
// the vectorised path (kernels/pair_sums.hpp) beyond the support test, so tests use it as the
// oracle and benchmarks as the scalar baseline. O(pairs) like the fast path, just slower.
#include <cmath>
#include <cstddef>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/geometry.hpp"
#include "kinsph/core/particle_store.hpp"
#include "kinsph/kernels/cusp_kernel.hpp"
#include "kinsph/kernels/kernel_integrals.hpp"
#include "kinsph/kernels/kernel_kind.hpp"
#include "kinsph/kernels/spline_kernel.hpp"
#include "kinsph/kernels/wendland_kernel.hpp"
#include "kinsph/search/pair_predicate.hpp"

namespace kinsph {

namespace reference_detail {

/// K(q) and dK/dθ for one pair at angle θ (cos_half = cos(θ/2)) and width h.
inline void kernel_and_slope(KernelKind kind, double theta, double cos_half, double h, double& k,
                             double& dk_dtheta) {
  switch (kind) {
    case KernelKind::spline:
      k = SplineKernel::value(theta / h);
      dk_dtheta = SplineKernel::derivative(theta / h) / h;
      return;
    case KernelKind::wendland: {
      const double q = 2.0 * std::sin(0.5 * theta) / std::sin(h);
      k = WendlandKernel::value(q);
      dk_dtheta = WendlandKernel::derivative(q) * cos_half / std::sin(h);
      return;
    }
    case KernelKind::wendland_c4: {
      const double q = 2.0 * std::sin(0.5 * theta) / std::sin(h);
      k = WendlandC4Kernel::value(q);
      dk_dtheta = WendlandC4Kernel::derivative(q) * cos_half / std::sin(h);
      return;
    }
    case KernelKind::cusp:
    default:
      k = CuspKernel::value(theta / h);
      dk_dtheta = CuspKernel::derivative(theta / h) / h;
      return;
  }
}

}  // namespace reference_detail

/// ψ and ∇_sψ at every particle, written to store.psi, gx, gy, gz. Returns the pairs counted.
template <class Search>
std::size_t density_and_gradient_reference(KernelKind kind, const Search& search, ParticleStore& store) {
  const std::size_t n = store.size();
  if (n == 0) throw_invalid("store.size()", n, "at least 1 particle");
  std::vector<double> weight(n);  // 1/(2N A(h_j))
  for (std::size_t j = 0; j < n; ++j) weight[j] = 0.5 / (static_cast<double>(n) * kernel_normalisation(kind, store.h()[j]));
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ux = store.x[i], uy = store.y[i], uz = store.z[i];
    double psi = 0.0, gx = 0.0, gy = 0.0, gz = 0.0;
    search.for_each_candidate_range(ux, uy, uz, [&](std::size_t b, std::size_t e) {
      for (std::size_t j = b; j < e; ++j) {
        const double dot = unit_dot(ux, uy, uz, store.x[j], store.y[j], store.z[j]);
        double sign;
        if (in_support(dot, store.cos_support()[j]))
          sign = 1.0;
        else if (in_support(-dot, store.cos_support()[j]))
          sign = -1.0;
        else
          continue;
        ++pairs;
        const double vx = sign * store.x[j], vy = sign * store.y[j], vz = sign * store.z[j];
        const double d = sign * dot;
        // Exactly 0 for the self pair under any contraction (core/geometry.hpp).
        const double cx = difference_of_products(uy, vz, uz, vy), cy = difference_of_products(uz, vx, ux, vz),
                     cz = difference_of_products(ux, vy, uy, vx);
        const double sin_theta = std::sqrt(cx * cx + cy * cy + cz * cz);
        const double theta = std::atan2(sin_theta, d);
        double k, dk;
        reference_detail::kernel_and_slope(kind, theta, std::cos(0.5 * theta), store.h()[j], k, dk);
        psi += weight[j] * k;
        if (sin_theta > 0.0) {
          // ∂W/∂θ · ∇_sθ with ∇_sθ = −(v − (u·v)u)/sin θ.
          const double f = -weight[j] * dk / sin_theta;
          gx += f * (vx - d * ux);
          gy += f * (vy - d * uy);
          gz += f * (vz - d * uz);
        }
      }
    });
    store.psi[i] = psi;
    store.gx[i] = gx;
    store.gy[i] = gy;
    store.gz[i] = gz;
  }
  return pairs;
}

}  // namespace kinsph
