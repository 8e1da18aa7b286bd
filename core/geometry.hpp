#pragma once
// Geometry on the unit sphere S²: geodesic distance, tangent projection, the surface gradient of
// the distance, steps that stay on the sphere, and rotations of a whole particle set.
#include <Eigen/Dense>
#include <cmath>

#include "kinsph/core/particle_store.hpp"

namespace kinsph {

/// a·d − b·c from the exact parts of both products (p = a·d rounded, its error by an FMA, the same
/// for b·c): to a few ulp, exactly 0 when the two products are equal and exactly the negation
/// when the pairs are swapped, whatever the compiler contracts. The plain a·d − b·c does not
/// give that: GCC's default -ffp-contract=fast makes it fma(a, d, −b·c), so u × u is the rounding
/// error of one product (≈ 1e-17, not 0) — on every aarch64 build and x86-64 ones with FMA.
inline double difference_of_products(double a, double d, double b, double c) noexcept {
  const double p = a * d, q = b * c;
  return (p - q) + (std::fma(a, d, -p) - std::fma(b, c, -q));
}

/// u × v by difference_of_products: u × u = 0 and v × u = −(u × v) exactly.
inline Eigen::Vector3d cross_exact(const Eigen::Vector3d& u, const Eigen::Vector3d& v) noexcept {
  return {difference_of_products(u.y(), v.z(), u.z(), v.y()), difference_of_products(u.z(), v.x(), u.x(), v.z()),
          difference_of_products(u.x(), v.y(), u.y(), v.x())};
}

/// θ = atan2(|u×v|, u·v) ∈ [0, π]: accurate to ~1 ulp of π absolute also at θ ≈ 0 and θ ≈ π,
/// where acos(u·v) loses half the digits. Inputs need not be normalised (the ratio is used).
double geodesic_distance(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

/// (I − uu) w for unit u: the part of w tangent to the sphere at u.
Eigen::Vector3d tangent_projection(const Eigen::Vector3d& u, const Eigen::Vector3d& w);

/// ∇_sθ(u; v) = −(v − (u·v)u)/sinθ: the unit tangent at u pointing away from v. Exactly 0 when
/// u ∥ v (θ = 0 or π), where the direction is undefined. Computed as −((u×v)×u)/|(u×v)×u| so that
/// it is a unit vector to rounding even for nearly parallel pairs.
Eigen::Vector3d geodesic_gradient(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

/// Retraction by projection: (u + s)/|u + s|. Lands on the geodesic through u along s at angle
/// atan|s| (exact), so it agrees with the exponential map to O(|s|³): second order.
Eigen::Vector3d step_normalised(const Eigen::Vector3d& u, const Eigen::Vector3d& tangent_step);

/// Exponential map: cos|s| u + sin|s| s/|s| (the geodesic of length |s|; exact). The normal part
/// of the step, if any, is removed first, and the result is renormalised against rounding drift.
Eigen::Vector3d step_exponential(const Eigen::Vector3d& u, const Eigen::Vector3d& tangent_step);

/// A proper rotation R with R e_z = axis/|axis| (columns e1, e2, n: a right-handed orthonormal
/// frame about the axis, continuous except at axis ∥ −e_z). Throws InvalidArgument("axis") for a
/// zero or non-finite axis.
Eigen::Matrix3d rotation_from_z(const Eigen::Vector3d& axis);

/// Apply an orthogonal matrix to every vector field of the store (the x, y, z triples of its
/// member table: positions, density gradients, rates); scalars (h, ψ) are invariant. Throws InvalidArgument("rotation") unless ‖RᵀR − I‖_max ≤ 1e-12.
void rotate(ParticleStore& store, const Eigen::Matrix3d& rotation);

}  // namespace kinsph
