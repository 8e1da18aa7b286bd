#include "kinsph/core/geometry.hpp"

#include <cmath>
#include <type_traits>

#include "kinsph/core/errors.hpp"

namespace kinsph {

double geodesic_distance(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(cross_exact(u, v).norm(), u.dot(v));
}

Eigen::Vector3d tangent_projection(const Eigen::Vector3d& u, const Eigen::Vector3d& w) {
  return w - u.dot(w) * u;
}

Eigen::Vector3d geodesic_gradient(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const Eigen::Vector3d towards = cross_exact(cross_exact(u, v), u);  // |u|² v − (u·v) u
  const double norm = towards.norm();
  if (norm == 0.0) return Eigen::Vector3d::Zero();
  return -towards / norm;
}

Eigen::Vector3d step_normalised(const Eigen::Vector3d& u, const Eigen::Vector3d& tangent_step) {
  return (u + tangent_step).normalized();
}

Eigen::Vector3d step_exponential(const Eigen::Vector3d& u, const Eigen::Vector3d& tangent_step) {
  const Eigen::Vector3d s = tangent_projection(u, tangent_step);
  const double angle = s.norm();
  if (angle == 0.0) return u;
  return (std::cos(angle) * u + (std::sin(angle) / angle) * s).normalized();
}

Eigen::Matrix3d rotation_from_z(const Eigen::Vector3d& axis) {
  const double norm = axis.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) throw_invalid("axis", norm, "a finite non-zero vector (its length is shown)");
  const Eigen::Vector3d n = axis / norm;
  // Duff et al. (2017), "Building an orthonormal basis, revisited": branch only on the sign of n_z.
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  r.col(1) = Eigen::Vector3d(b, sign + n.y() * n.y() * a, -n.y());
  r.col(2) = n;
  if (r.determinant() < 0.0) r.col(0) = -r.col(0);
  return r;
}

void rotate(ParticleStore& store, const Eigen::Matrix3d& rotation) {
  const double defect = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(defect <= 1e-12)) throw_invalid("rotation", defect, "an orthogonal matrix (max |RᵀR − I| ≤ 1e-12 is shown)");
  // The member table lists each vector field as consecutive x, y, z arrays.
  AlignedVector<double>* component[3] = {};
  store.for_each_free_array([&](const char*, ArrayRole role, auto& array) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(array)>, AlignedVector<double>>) {
      if (role == ArrayRole::vector_x) component[0] = &array;
      if (role == ArrayRole::vector_y) component[1] = &array;
      if (role != ArrayRole::vector_z) return;
      AlignedVector<double>&x = *component[0], &y = *component[1], &z = array;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const Eigen::Vector3d v = rotation * Eigen::Vector3d(x[i], y[i], z[i]);
        x[i] = v.x();
        y[i] = v.y();
        z[i] = v.z();
      }
    }
  });
}

}  // namespace kinsph
