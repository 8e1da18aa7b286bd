#pragma once
// Stability limit of an explicit step for the SPH Brownian term −∇_sψ/ψ.
//
// Linearise about a uniform state ψ0: a density mode ψ0(1 + ε e^{ik·x}) makes the kernel
// estimate ε ψ0 Ŵ(kh) e^{ik·x}, so the particle velocity −∇ψ/ψ carries it with the flux
// −ψ0 ∇ψ_est/ψ0 and the mode decays at the rate λ(k) = k² Ŵ(kh), Ŵ the kernel's planar
// Fourier (Hankel) transform normalised to Ŵ(0) = 1 (the sphere is locally a plane at the
// kernel scale). The fastest mode decays at λ_max = c_K / h², with
// c_K = max_q q² Ŵ(q): 2.5695 (cusp, at q ≈ 2.65), 2.2121 (spline, q ≈ 2.40),
// 2.5445 (Wendland, q ≈ 2.60), 3.3570 (Wendland C4, q ≈ 2.97: the smoother kernel passes
// more of the short waves) — tests/test_stable_step.cpp recomputes them by quadrature.
// (The chordal Wendland kernels' planar length is sin h, not h: their true rate is c_K/sin²h,
// above c_K/h² by (h/sin h)² ≈ 1 + h²/3 — 1.16× at h = 0.67, so 0.8 of the estimate is 0.93 of
// the limit there; the constants are kept in h for all kernels, measured stable at 0.8.)
// An explicit method with real stability interval [−r, 0] is stable for dt·λ_max ≤ r; the
// smallest width sets it: dt_max = r h_min² / c_K. The flow and mean-field drift contract the
// large-scale orientation mode at rate μ_max − μ_min of sym(κ + 3U S); the fastest diffusive mode
// is at the kernel scale, so the two do not act on one mode: dt_max = r / max(c_K/h_min², drift).
// Measured (Euler): on a uniform set at fixed h = 0.12 and 0.2, dt = 0.8·dt_max damps the
// particle noise and 1.2·dt_max amplifies it to O(1); in the paper's Fig. 5 case (h_min ≈ 0.23,
// dt_max ≈ 0.040) dt = 0.042 still reproduces S to 0.1% and dt = 0.05 fails (S 8% low), whereas
// adding the drift rate to the diffusive one would have put the limit at 0.028.
#include "kinsph/solvers/sph/integrator_kind.hpp"
#include "kinsph/kernels/kernel_kind.hpp"

namespace kinsph {

/// c_K = max_q q² Ŵ(q) of the kernel's normalised planar Hankel transform.
double kernel_diffusion_rate_constant(KernelKind kind);

/// Largest stable fixed step for the given smallest width and the non-diffusive rate bound.
double stable_step_estimate(KernelKind kind, IntegratorKind integrator, double h_min, double drift_rate_bound);

}  // namespace kinsph
