#pragma once
// The one pair test shared by every search and every kernel sum (method.md, scatter form: the
// source's width decides).
//
// j is a real neighbour of a query u iff   u·u_j > cos_support[j];
// the ghost of j (at −u_j) is a neighbour iff −u·u_j > cos_support[j].
// Widths satisfy 0 < h ≤ π/4, so cos_support ≥ 0 and no j is ever both.
//
// What agrees bit for bit, and what does not: the comparison is the same everywhere, but u·u_j
// is rounded in three ways (tests/test_pair_predicate.cpp builds pairs on which they disagree):
//  * unit_dot below, in the default build (x86-64 baseline, no FMA instruction), rounds
//    ((ux·xj + uy·yj) + uz·zj) one product and one sum at a time, as do the SSE2 kernel sums
//    (kernels/pair_sums_body.hpp, support_mask). The searches' neighbour lists, the reference
//    sums (kernels/density_reference.hpp) and the SSE2 sums keep and drop exactly the same pairs.
//  * The AVX-512 sums round it as fma(uz, zj, fma(uy, yj, ux·xj)), written out (support_keep).
//  * The AVX2 sums run support_mask's plain expression inside an "fma" target region, where GCC
//    contracts it (-ffp-contract=fast is GCC's default in C++, ISO mode included); GCC 12 gives
//    fma(uz, zj, fma(ux, xj, uy·yj)). A KINSPH_NATIVE (-march=native) build contracts unit_dot
//    and the SSE2 sums too, in an order of the compiler's choosing.
//  * On aarch64 every CPU has FMA, so GCC contracts unit_dot as well (in an order of its
//    choosing), and the NEON sums run support_mask as AVX2 does: fma(uz, zj, fma(ux, xj, uy·yj)),
//    GCC 12.
// The roundings differ by an ulp or two of 1, so a pair with |u·u_j| within ~2⁻⁵¹ of cos(2h_j)
// may be kept under one and dropped under another: by the AVX-512 sums and not by a neighbour
// list, say. Such a pair sits at the edge of its support, where every kernel of the library
// vanishes with its first derivative, so its weight is far below rounding; but it changes the
// pair count by one and, through the lane packing of the sums, the last bits of ψ. What holds in
// every build: within one binary on one CPU all sums take one instruction set's test (the single
// and the group path alike), so they are one fixed function of the store, for any thread count.
namespace kinsph {

inline bool in_support(double dot, double cos_support) noexcept { return dot > cos_support; }

/// u·u_j, summed in this order by every scalar caller (its rounding: header comment).
inline double unit_dot(double ux, double uy, double uz, double xj, double yj, double zj) noexcept {
  return ux * xj + uy * yj + uz * zj;
}

}  // namespace kinsph
