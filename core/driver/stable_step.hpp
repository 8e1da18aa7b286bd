#pragma once
// Stability limit of an explicit step for the SPH Brownian term −∇_sψ/ψ.
//
// Linearise about a uniform state ψ0: a density mode ψ0(1 + ε e^{ik·x}) makes the kernel
// estimate ε ψ0 Ŵ(kh) e^{ik·x}, so the particle velocity −∇ψ/ψ carries it with the flux
// −ψ0 ∇ψ_est/ψ0 and the mode decays at the rate λ(k) = k² Ŵ(kh), Ŵ the kernel's planar
// Fourier (Hankel) transform normalised to Ŵ(0) = 1 (the sphere is locally a plane at the
// kernel scale). The fastest mode decays at λ_max = c_K / h², with
// c_K = max_q q² Ŵ(q): 2.5695 (cusp, at q ≈ 2.65), 2.2121 (spline, q ≈ 2.40),
// 2.5445 (Wendland, q ≈ 2.60) — tests/test_stable_step.cpp recomputes them by quadrature.
// An explicit method with real stability interval [−r, 0] is stable for dt·λ_max ≤ r; the
// smallest width sets it: dt_max = r h_min² / c_K. The flow and mean-field drift add its
// fastest contraction rate (at a density peak both are negative real and add up), so
// dt_max = r / (c_K / h_min² + drift_rate_bound).
#include "core/driver/integrator_kind.hpp"
#include "kernels/kernel_kind.hpp"

namespace kinsph {

/// c_K = max_q q² Ŵ(q) of the kernel's normalised planar Hankel transform.
double kernel_diffusion_rate_constant(KernelKind kind);

/// Largest stable fixed step for the given smallest width and the non-diffusive rate bound.
double stable_step_estimate(KernelKind kind, IntegratorKind integrator, double h_min, double drift_rate_bound);

}  // namespace kinsph
