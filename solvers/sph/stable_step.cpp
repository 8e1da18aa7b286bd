#include "kinsph/solvers/sph/stable_step.hpp"

#include <algorithm>

namespace kinsph {

double kernel_diffusion_rate_constant(KernelKind kind) {
  switch (kind) {
    case KernelKind::cusp: return 2.5695;
    case KernelKind::spline: return 2.2121;
    case KernelKind::wendland: return 2.5445;
    case KernelKind::wendland_c4: return 3.3570;
  }
  return 2.5695;
}

double stable_step_estimate(KernelKind kind, IntegratorKind integrator, double h_min, double drift_rate_bound) {
  const double lambda = std::max(kernel_diffusion_rate_constant(kind) / (h_min * h_min), drift_rate_bound);
  return real_stability_limit(integrator) / lambda;
}

}  // namespace kinsph
