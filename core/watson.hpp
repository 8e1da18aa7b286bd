#pragma once
// The Watson distribution on S²: ψ(u) = exp(κ (u·n)²)/Z(κ), ∫ψ dA = 1, for any real κ
// (κ > 0 prolate, κ < 0 oblate, κ = 0 isotropic). It is the exact steady state of rigid rods in
// uniaxial elongation and at rest (exact_elongation.hpp).
//
// Accuracy: relative error ≲ 1e-14 for all finite κ (tested up to |κ| = 1e4), and no loss of
// digits near κ = 0 (⟨P₂⟩ ≈ 2κ/15, ⟨P₄⟩ ≈ 4κ²/315 to full relative precision). How: with t = cosθ,
// for 0 ≤ κ ≤ 50 the moments are power series in κ with positive terms whose leading terms that
// cancel in P₂, P₄ are removed exactly; for −50 ≤ κ < 0 the same in w = 1 − t², again with terms of
// one sign; beyond |κ| = 50 the asymptotic series of Dawson's integral (κ > 0, error < e^-50) or
// the closed form with erf (κ < 0). Non-finite κ throws InvalidArgument("kappa").
namespace kinsph {

/// log Z(κ), Z = ∫ exp(κ cos²θ) dA = 4π ∫_0^1 e^{κt²} dt. Finite for every finite κ.
double watson_log_normalisation(double kappa);
/// Z(κ) = exp(log Z); overflows to +inf beyond κ ≈ 705 (use the log there).
double watson_normalisation(double kappa);
/// ⟨P₂(cosθ)⟩ = (3⟨cos²θ⟩ − 1)/2 ∈ (−1/2, 1).
double watson_p2(double kappa);
/// ⟨P₄(cosθ)⟩ = (35⟨cos⁴θ⟩ − 30⟨cos²θ⟩ + 3)/8.
double watson_p4(double kappa);
/// ψ at an orientation with u·n = cos_theta (per unit area, ∫ψ dA = 1). |cos_theta| may exceed 1
/// by rounding (≤ 1e-12, clamped); beyond that, or non-finite, InvalidArgument("cos_theta").
double watson_density(double kappa, double cos_theta);

/// P(|cosθ| ≤ tau) for tau ∈ [0, 1] (the distribution of |u·n|).
double watson_abs_cos_cdf(double kappa, double tau);
/// Its inverse: the tau with P(|cosθ| ≤ tau) = probability, probability ∈ [0, 1], solved by
/// safeguarded Newton to a few ulp (in 1 − tau for κ > 0, in the upper tail by erfc for κ < 0,
/// so that large |κ| keep their relative precision). InvalidArgument("probability") outside [0, 1].
double watson_abs_cos_quantile(double kappa, double probability);
/// The same quantile as the pair (τ, 1 − τ), each to its own relative precision (1 − τ is not
/// recomputed from a rounded τ), for building sinθ = sqrt((1 − τ)(1 + τ)) near the poles.
struct AbsCos {
  double tau, one_minus_tau;
};
AbsCos watson_abs_cos_quantile_pair(double kappa, double probability);

}  // namespace kinsph
