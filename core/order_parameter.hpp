#pragma once
// Scalar summaries of the second moment (method.md): S = ⟨uu⟩ − I/3, S = sqrt(3/2 S:S),
// director = leading eigenvector of ⟨uu⟩.
#include <Eigen/Dense>

namespace kinsph {

using FourthMoment = Eigen::Matrix<double, 9, 9>;  // ⟨u_a u_b u_c u_d⟩ at (3a+b, 3c+d)

Eigen::Matrix3d order_tensor(const Eigen::Matrix3d& uu);
double scalar_order_parameter(const Eigen::Matrix3d& uu);
/// Unit eigenvector of the largest eigenvalue (sign fixed: largest |component| positive).
Eigen::Vector3d director(const Eigen::Matrix3d& uu);

}  // namespace kinsph
