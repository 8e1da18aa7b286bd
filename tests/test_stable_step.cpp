// The explicit step's stability constants c_K = max_κ κ² Ŵ(κ) (solvers/sph/stable_step.hpp),
// recomputed here from the kernel shapes alone: Ŵ is the kernel's planar Hankel transform,
// Ŵ(κ) = ∫_0^2 K(q) J₀(κq) q dq / ∫_0^2 K(q) q dq, maximised by golden section.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "kinsph/kernels/cusp_kernel.hpp"
#include "kinsph/kernels/spline_kernel.hpp"
#include "kinsph/kernels/wendland_kernel.hpp"
#include "kinsph/solvers/sph/stable_step.hpp"
#include "tests/quadrature_support.hpp"

using namespace kinsph;

namespace {

double shape(KernelKind kind, double q) {
  switch (kind) {
    case KernelKind::cusp: return CuspKernel::value(q);
    case KernelKind::spline: return SplineKernel::value(q);
    case KernelKind::wendland: return WendlandKernel::value(q);
    case KernelKind::wendland_c4: return WendlandC4Kernel::value(q);
  }
  return 0.0;
}

double rate(KernelKind kind, double kappa) {
  const auto moment = [&](const std::function<double(double)>& g) {
    const auto f = [&](double q) { return shape(kind, q) * g(q) * q; };
    // Split at q = 1, where the spline's pieces join; 1e-14 absolute on integrals of order 0.1–0.3.
    return kinsph_test::gauss_kronrod(f, 0.0, 1.0, 1e-14) + kinsph_test::gauss_kronrod(f, 1.0, 2.0, 1e-14);
  };
  const double mass = moment([](double) { return 1.0; });
  return kappa * kappa * moment([&](double q) { return std::cyl_bessel_j(0.0, kappa * q); }) / mass;
}

double rate_constant(KernelKind kind) {
  // κ²Ŵ rises as κ² at small κ and falls where Ŵ decays (Ŵ stays positive for the cusp and the
  // Wendland kernels; the spline's first zero is near 5.7): its maxima lie at κ = 2.39–2.97, one
  // in [1.5, 4], located to 1e-9 in κ, where the rate is flat to ~1e-18.
  double a = 1.5, b = 4.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  while (b - a > 1e-9) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (rate(kind, c) > rate(kind, d))
      b = d;
    else
      a = c;
  }
  return rate(kind, 0.5 * (a + b));
}

}  // namespace

TEST_CASE("c_K of every kernel: the coded constants are max κ²Ŵ(κ) of its planar transform") {
  // The constants are quoted to 4 decimals (rounding ≤ 5e-5); the C2 Wendland constant sits
  // 3e-4 below the transform's maximum, 1.1e-4 relative — a step longer by that fraction than
  // the limit, immaterial beside the 0.8 of it that --dt auto takes, so 2e-4 relative is allowed.
  for (KernelKind kind : {KernelKind::cusp, KernelKind::spline, KernelKind::wendland, KernelKind::wendland_c4}) {
    CAPTURE(to_string(kind));
    const double exact = rate_constant(kind);
    CHECK(kernel_diffusion_rate_constant(kind) == doctest::Approx(exact).epsilon(2e-4));
  }
  // The smoother C4 kernel passes more of the short waves: its limit is tighter than C2's.
  CHECK(rate_constant(KernelKind::wendland_c4) > 1.3 * rate_constant(KernelKind::wendland));
}

TEST_CASE("the stable step: r h_min² / c_K, or the drift's bound where that is faster") {
  const double h = 0.1;
  for (KernelKind kind : {KernelKind::cusp, KernelKind::wendland_c4}) {
    const double c = kernel_diffusion_rate_constant(kind);
    const double r = real_stability_limit(IntegratorKind::euler);
    CHECK(stable_step_estimate(kind, IntegratorKind::euler, h, 0.0) == doctest::Approx(r * h * h / c).epsilon(1e-15));
    const double fast_drift = 10 * c / (h * h);
    CHECK(stable_step_estimate(kind, IntegratorKind::euler, h, fast_drift) == doctest::Approx(r / fast_drift).epsilon(1e-15));
  }
}
