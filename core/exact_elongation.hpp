#pragma once
// Exact steady states of rigid rods with the Maier–Saupe potential in uniaxial elongation
// (paper §6, method.md): with Ω = 0 the probability flux vanishes for
//   ψ(θ) ∝ exp(k cos²θ),  k = (3/2)(Pe + U s),  s = ⟨P₂(cosθ)⟩_k,
// θ from the stretching axis z. Pe = 0 is the rest state (isotropic s = 0 and, for U above
// ≈ 4.48766, nematic branches). The scalar order parameter of a branch is |s|.
#include <vector>

namespace kinsph {

struct ElongationSteadyState {
  double S;             // s = ⟨P₂(cosθ)⟩, signed (negative: oblate branch)
  double watson_kappa;  // k = (3/2)(Pe + U S)
  /// ψ(θ) per unit area (∫ψ dA = 2π ∫_0^π ψ sinθ dθ = 1), θ the angle from the stretching axis.
  double density(double theta) const;
};

/// Every self-consistent branch, sorted by S descending. The roots of ⟨P₂⟩_{k(s)} − s on
/// s ∈ [−1/2, 1] are bracketed on a grid fine enough to separate them (2048 + 20|U| cells), double
/// roots (a fold) are caught by minimising |residual| between nodes, and every bracket is refined
/// by Brent's method to full precision. U and Pe must be finite (InvalidArgument "U"/"Pe").
std::vector<ElongationSteadyState> elongation_steady_states(double U, double Pe);

/// The prolate branch: the one with the largest S.
ElongationSteadyState elongation_steady_state(double U, double Pe);

}  // namespace kinsph
