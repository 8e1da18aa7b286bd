#pragma once
// A smooth pilot density for the adaptive widths, from the Bingham distribution
// ψ_B = exp(u·B·u)/Z whose second moment is the particles' own (1/N) Σ u_j u_j
// (solvers/closure/bingham_inversion.hpp): the pilot is √(ψ_B ψ_iso), so the paper's rule
// h ∝ (ψ − C2)^(−1/2) gives widths that vary as ψ_B^(−1/4).
//
// Why a smooth pilot: the kernel-estimate pilots (`previous`, `fixed`, `lagged`) read ψ at the
// particles, where it carries the lattice's particle-to-particle fluctuation; widths copy that
// noise, the arrangement of the particles responds to the widths, and the stable step follows
// the smallest, noisiest width. This pilot is a smooth function of u and of one moment of the
// state (so Heun and RK4 keep their orders: no lag).
// Why ψ^(−1/4) and not Abramson's ψ^(−1/2): measured in uniaxial elongation (U = 7.5, Pe = 2,
// Wendland, 100 neighbours, Heun at half the stable step that follows the widths), RMS ⟨uu⟩ error:
//   fixed widths (ψ^0)      N = 1000: 4.9e-3 — a steady bias that does not fall with N (the
//                           edge of the occupied region is too sparse for its kernels);
//   ψ_B^(−1/2), cusp        N = 1000: 3.1e-3, N = 2000: 3.0e-3 (the `lagged` kernel pilot alike:
//                           3.1e-3, 3.0e-3) — a steady bias of +2.5e-3 in ⟨u_z²⟩, and 5× the steps;
//   ψ_B^(−1/4), Wendland    N = 1000: 2.1e-3, N = 2000: 1.0e-3 — falling as 1/N, 1500 and 3000 steps.
// docs/benchmarks.md ("SPH convergence") has the table.
#include <Eigen/Dense>
#include <span>

#include "kinsph/core/particle_store.hpp"

namespace kinsph {

/// The pilot √(ψ_B ψ_iso) for the Bingham ψ_B with the given second moment ⟨uu⟩ (symmetric, unit
/// trace, positive definite), at the store's particles into `psi` (size store.size()). Deterministic:
/// the fit starts from the same guess every call, so restarts and thread counts do not change it.
void bingham_pilot_density(const Eigen::Matrix3d& uu, const ParticleStore& store, std::span<double> psi);

}  // namespace kinsph
