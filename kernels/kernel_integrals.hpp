#pragma once
// Exact integrals of the smoothing kernels over the unit sphere (paper Eqs. 8 and 10, §5.6).
// Every function takes the width h with 0 < h ≤ π/2 (support cap θ < 2h within a hemisphere
// pair) and throws InvalidArgument("h") otherwise. θ is measured from the kernel's centre n,
// W = K/A, and for the Wendland kernels K is evaluated in its chord variable (wendland_kernel.hpp).
//
// Accuracy: relative error ≲ 2e-14 for every h in (0, π/2] (measured against 32-digit quadrature:
// worst 1.3e-14, the spline's c at h = 0.85; a = ⟨P₄⟩ changes sign and is good to 5e-16 absolute).
// The closed forms of the cusp and spline integrals lose ~h⁻⁸ in cancellation for small h, so
// below kernel_series_switch_width a convergent power series in h (with the cancelling leading
// terms removed exactly) is used instead; the Wendland integrals are polynomials in sin²h.
// Cost (loaded 2-core machine, CPU time): kernel_moments ≈ 0.1–0.2 µs, kernel_normalisation ≈ 10–50 ns.
// The derivation is in kernel_integrals.cpp.
#include <Eigen/Dense>

#include "kinsph/core/order_parameter.hpp"
#include "kinsph/kernels/kernel_kind.hpp"

namespace kinsph {

/// Below this width the cusp/spline integrals use their power series, at and above it the closed form.
inline constexpr double kernel_series_switch_width = 0.8;

/// A(h) = 2π ∫_0^{2h} K(θ/h) sinθ dθ (Wendland: ∫ K(q(θ)) dA = (4π/7) sin²h; C4: (4π/9) sin²h).
double kernel_normalisation(KernelKind kind, double h);
/// α(h) = ∫ W cos²θ dA.
double kernel_second_moment(KernelKind kind, double h);
/// β(h) = ∫ W sin²θ cos²φ dA = (1 − α)/2, computed without the cancellation of 1 − α.
double kernel_transverse_second_moment(KernelKind kind, double h);
/// μ4(h) = ∫ W cos⁴θ dA.
double kernel_fourth_moment(KernelKind kind, double h);

/// ∫ W u_a u_b u_c u_d dA = a n_a n_b n_c n_d + b Sym(δnn)_abcd + c Sym(δδ)_abcd, with the
/// unnormalised symmetrisations (sums of distinct index placements):
///   Sym(δnn)_abcd = δ_ab n_c n_d + δ_ac n_b n_d + δ_ad n_b n_c + δ_bc n_a n_d + δ_bd n_a n_c + δ_cd n_a n_b,
///   Sym(δδ)_abcd  = δ_ab δ_cd + δ_ac δ_bd + δ_ad δ_bc.
/// Contracting c = d gives back the second moment: (a + 7b) nn + (b + 5c) I = α nn + β (I − nn),
/// i.e. a + 7b = α − β and b + 5c = β. Here c = ⟨sin⁴θ⟩/8, b = ⟨sin²θ cos²θ⟩/2 − c, a = μ4 − 6b − 3c.
struct AxisymmetricFourthMoment {
  double a, b, c;
};
AxisymmetricFourthMoment kernel_fourth_moment_coefficients(KernelKind kind, double h);

/// α and β alone: what ⟨uu⟩ needs, from 3 of the 7 integrals (the sin 5θ terms of the fourth
/// moments are what make kernel_moments' power series long), so ~3× cheaper.
struct SecondMoments {
  double alpha, beta;
};
SecondMoments kernel_second_moments(KernelKind kind, double h);

/// Everything above from one evaluation (the integrals share their work).
struct KernelMoments {
  double normalisation;  // A(h)
  double alpha;          // ∫ W cos²θ dA
  double beta;           // (1 − α)/2
  double mu4;            // ∫ W cos⁴θ dA
  AxisymmetricFourthMoment fourth;
};
KernelMoments kernel_moments(KernelKind kind, double h);

/// The 9×9 tensor a nnnn + b Sym(δnn) + c Sym(δδ) in the FourthMoment layout ((3a+b), (3c+d)).
FourthMoment axisymmetric_fourth_moment(const AxisymmetricFourthMoment& coefficients,
                                        const Eigen::Vector3d& n);

}  // namespace kinsph
