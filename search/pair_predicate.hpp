#pragma once
// The one pair test shared by every search and every kernel sum (method.md, scatter form: the
// source's width decides). Keeping it in one inline place means a borderline pair can never be
// accepted by one sum and rejected by another.
//
// j is a real neighbour of a query u iff   u·u_j > cos_support[j];
// the ghost of j (at −u_j) is a neighbour iff −u·u_j > cos_support[j].
// Widths satisfy 0 < h ≤ π/4, so cos_support ≥ 0 and no j is ever both.
namespace kinsph {

inline bool in_support(double dot, double cos_support) noexcept { return dot > cos_support; }

/// u·u_j, always summed in this order so that every caller rounds a borderline pair the same way.
inline double unit_dot(double ux, double uy, double uz, double xj, double yj, double zj) noexcept {
  return ux * xj + uy * yj + uz * zj;
}

}  // namespace kinsph
