#include "kinsph/kernels/moments.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/parallel_threshold.hpp"
#include "kinsph/kernels/kernel_integrals.hpp"

namespace kinsph {

namespace {

// Fixed blocks make the sum independent of the thread count; 512 keeps two threads balanced
// at N = 10⁴ (4096 gave one thread 8192 particles and the other 1808).
constexpr std::size_t block_size = 512;

// Symmetric tensors stored by their distinct entries: 6 of rank 2, 15 of rank 4.
constexpr int pair_count = 6;
constexpr int quad_count = 15;
constexpr std::array<std::array<int, 2>, pair_count> pairs = {{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};

struct QuadTable {
  std::array<std::array<int, 4>, quad_count> index{};
  std::array<int, 81> slot{};  // (a,b,c,d) → distinct entry
  QuadTable() {
    int k = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b)
        for (int c = b; c < 3; ++c)
          for (int d = c; d < 3; ++d) index[k++] = {a, b, c, d};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) {
            std::array<int, 4> s = {a, b, c, d};
            std::sort(s.begin(), s.end());
            for (int q = 0; q < quad_count; ++q)
              if (index[q] == s) slot[27 * a + 9 * b + 3 * c + d] = q;
          }
  }
};
const QuadTable& quad_table() {
  static const QuadTable t;
  return t;
}

// Σ w0_j, Σ w2_j n n, Σ w4_j n⊗4 over particles, with per-particle weights from `weights`.
struct Sums {
  double w0 = 0.0;
  std::array<double, pair_count> m2{};
  std::array<double, quad_count> m4{};
};

template <bool Fourth, class Weights>
Sums reduce(const ParticleStore& store, Weights&& weights) {
  const std::size_t n = store.size();
  if (n == 0) throw_invalid("store.size()", n, "at least 1 particle");
  const QuadTable& qt = quad_table();
  const std::size_t blocks = (n + block_size - 1) / block_size;
  std::vector<Sums> partial(blocks);
  const auto nb = static_cast<std::ptrdiff_t>(blocks);
  for_each_index(nb, n >= moderate_loop_parallel_from, [&](std::ptrdiff_t b) {
    Sums s;
    auto w = weights;  // per-thread copy (it may cache the last width's integrals)
    const std::size_t end = std::min(n, (static_cast<std::size_t>(b) + 1) * block_size);
    for (std::size_t j = static_cast<std::size_t>(b) * block_size; j < end; ++j) {
      const double u[3] = {store.x[j], store.y[j], store.z[j]};
      double w0, w2, w4;
      w(store.h()[j], w0, w2, w4);
      s.w0 += w0;
      for (int p = 0; p < pair_count; ++p) s.m2[p] += w2 * u[pairs[p][0]] * u[pairs[p][1]];
      if constexpr (Fourth)
        for (int q = 0; q < quad_count; ++q) {
          const auto& i = qt.index[q];
          s.m4[q] += w4 * u[i[0]] * u[i[1]] * u[i[2]] * u[i[3]];
        }
    }
    partial[b] = s;
  });
  Sums total;
  for (const Sums& s : partial) {
    total.w0 += s.w0;
    for (int p = 0; p < pair_count; ++p) total.m2[p] += s.m2[p];
    for (int q = 0; q < quad_count; ++q) total.m4[q] += s.m4[q];
  }
  const double inv_n = 1.0 / static_cast<double>(n);
  total.w0 *= inv_n;
  for (double& v : total.m2) v *= inv_n;
  for (double& v : total.m4) v *= inv_n;
  return total;
}

Eigen::Matrix3d symmetric_matrix(const std::array<double, pair_count>& m) {
  Eigen::Matrix3d r;
  for (int p = 0; p < pair_count; ++p) r(pairs[p][0], pairs[p][1]) = r(pairs[p][1], pairs[p][0]) = m[p];
  return r;
}

// T4 + Sym(δ B) + c Sym(δδ) in the FourthMoment layout.
FourthMoment assemble_fourth(const std::array<double, quad_count>& t4, const Eigen::Matrix3d& b, double c) {
  const QuadTable& qt = quad_table();
  auto delta = [](int i, int j) { return i == j ? 1.0 : 0.0; };
  FourthMoment m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          const double sym_db = delta(i, j) * b(k, l) + delta(i, k) * b(j, l) + delta(i, l) * b(j, k) +
                                delta(j, k) * b(i, l) + delta(j, l) * b(i, k) + delta(k, l) * b(i, j);
          const double sym_dd = delta(i, j) * delta(k, l) + delta(i, k) * delta(j, l) + delta(i, l) * delta(j, k);
          m(3 * i + j, 3 * k + l) = t4[qt.slot[27 * i + 9 * j + 3 * k + l]] + sym_db + c * sym_dd;
        }
  return m;
}

// The kernel integrals of the last width seen: uniform or slowly varying widths repeat.
// `Integrals` is kernel_moments (everything) or kernel_second_moments (α, β: ⟨uu⟩ needs no more).
template <class Moments, Moments (*Integrals)(KernelKind, double)>
struct CachedIntegrals {
  KernelKind kind;
  double h = -1.0;
  Moments m{};
  const Moments& at(double hj) {
    if (hj != h) {
      m = Integrals(kind, hj);
      h = hj;
    }
    return m;
  }
};

}  // namespace

Eigen::Matrix3d second_moment_estimate(const ParticleStore& store, KernelKind kind) {
  CachedIntegrals<SecondMoments, kernel_second_moments> cache{kind};
  const Sums s = reduce<false>(store, [cache](double h, double& w0, double& w2, double& w4) mutable {
    const SecondMoments& m = cache.at(h);
    w0 = m.beta;
    w2 = m.alpha - m.beta;
    w4 = 0.0;
  });
  return s.w0 * Eigen::Matrix3d::Identity() + symmetric_matrix(s.m2);
}

FourthMoment fourth_moment_estimate(const ParticleStore& store, KernelKind kind) {
  CachedIntegrals<KernelMoments, kernel_moments> cache{kind};
  const Sums s = reduce<true>(store, [cache](double h, double& w0, double& w2, double& w4) mutable {
    const KernelMoments& m = cache.at(h);
    w0 = m.fourth.c;
    w2 = m.fourth.b;
    w4 = m.fourth.a;
  });
  return assemble_fourth(s.m4, symmetric_matrix(s.m2), s.w0);
}

FourthMoment particle_fourth_moment(const ParticleStore& store) {
  const Sums s = reduce<true>(store, [](double, double& w0, double& w2, double& w4) { w0 = 0.0, w2 = 0.0, w4 = 1.0; });
  return assemble_fourth(s.m4, Eigen::Matrix3d::Zero(), 0.0);
}

}  // namespace kinsph
