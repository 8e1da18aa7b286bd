// The body of the pair sums, written once on a GCC vector type of KINSPH_PAIR_LANES doubles and
// included by kernels/pair_sums.cpp once per instruction set, each inside its own
// `#pragma GCC target` region and namespace (so no include guard: that is deliberate).
//
// Why explicit vectors rather than leaving it to the auto-vectoriser: without -fno-math-errno
// (which this file cannot set for itself) GCC keeps every sqrt scalar, and the OpenMP simd
// reduction does not survive that. Here each sqrt is the packed instruction, and the lane
// accumulators are summed in a fixed order, so the result is a function of the inputs and the
// instruction set only — never of the thread count.
//
// Per candidate (pass 1): 4 loads, 3 FMA for u·u_j, |·| and a compare against cos(2h_j) — the
// mask — then a branch-free compaction of the kept slots (AVX-512: one register compress per 8).
// Per kept pair (pass 2, lanes all valid): 6 gathered loads, u·u_j again for the sign fold
// (3 FMA, 2 bit ops), chord (3 FMA + 3 FMA), one packed sqrt; cusp/spline: cos(θ/2) (1 sqrt),
// asin (degree-12 polynomial: 13 FMA, 2 blends), the shape (≈5 FMA, spline 2 blends), one
// division for 1/sin θ; then 5 accumulations. Wendland: no asin, no second sqrt, no division.
// Checked in the assembly (objdump of pair_sums.cpp.o, GCC 12 -O3): the AVX-512 cusp gradient
// sum is 536 instructions, 134 on zmm registers; its kept-pair loop issues 2 vsqrtpd zmm and
// one masked vdivpd zmm per 8 pairs, and 31 FMAs over both passes; no scalar libm call.

#ifndef KINSPH_PAIR_LANES
#error "define KINSPH_PAIR_LANES before including kernels/pair_sums_body.hpp"
#endif

using Vec = double __attribute__((vector_size(8 * KINSPH_PAIR_LANES)));
using Mask = long long __attribute__((vector_size(8 * KINSPH_PAIR_LANES)));
inline constexpr std::size_t lanes = KINSPH_PAIR_LANES;

inline Vec splat(double s) noexcept { return Vec{} + s; }
inline Vec load(const double* p) noexcept {
  Vec v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline Vec select(Mask m, Vec a, Vec b) noexcept { return m ? a : b; }
inline Vec vsqrt(Vec v) noexcept {
#if KINSPH_PAIR_LANES == 8
  // The merge form (all lanes on): the plain one trips GCC 12's maybe-uninitialized warning.
  const __m512d m = reinterpret_cast<__m512d>(v);
  return reinterpret_cast<Vec>(_mm512_mask_sqrt_pd(m, static_cast<__mmask8>(0xFF), m));
#elif KINSPH_PAIR_LANES == 4
  return reinterpret_cast<Vec>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
#else
  return reinterpret_cast<Vec>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
#endif
}
inline Vec vabs(Vec v) noexcept {
  return reinterpret_cast<Vec>(reinterpret_cast<Mask>(v) & (Mask{} + 0x7fffffffffffffffLL));
}
/// ±1 with the sign of v.
inline Vec unit_sign(Vec v) noexcept {
  const Mask sign = reinterpret_cast<Mask>(v) & (Mask{} + static_cast<long long>(0x8000000000000000ULL));
  return reinterpret_cast<Vec>(sign | reinterpret_cast<Mask>(splat(1.0)));
}
inline double horizontal_sum(Vec v) noexcept {
  double s = v[0];
  for (std::size_t l = 1; l < lanes; ++l) s += v[l];
  return s;
}

/// asin(t) for t = c/2 ∈ [0, 1/√2] given also cos_half = √(1 − t²), with the fast_math
/// polynomial. For t > 1/2 the identity asin t = π/4 + asin((t − cos_half)/√2) maps the
/// argument into [−0.26, 0] — reusing cos_half (needed for sin θ anyway) instead of a third sqrt.
inline Vec asin_half_chord(Vec t, Vec cos_half) noexcept {
  constexpr double inv_sqrt2 = 0.70710678118654752440;
  constexpr double quarter_pi = 0.78539816339744830962;
  const Mask far = t > 0.5;
  const Vec x = select(far, (t - cos_half) * inv_sqrt2, t);
  const Vec s = x * x;
  Vec p = splat(fast_math_detail::asin_poly[0]);
  for (int k = 1; k < 13; ++k) p = p * s + fast_math_detail::asin_poly[k];
  const Vec r = x + x * (s * p);
  return select(far, quarter_pi + r, r);
}

struct CuspShape {
  static constexpr bool angular = true;
  // K = (1 − q/2)³, −K' = (3/2)(1 − q/2)² (Eq. 13).
  static void eval(Vec q, Vec& k, Vec& minus_dk) noexcept {
    const Vec r = 1.0 - 0.5 * q;
    const Vec r2 = r * r;
    k = r2 * r;
    minus_dk = 1.5 * r2;
  }
};

struct SplineShape {
  static constexpr bool angular = true;
  // Eq. 12, both pieces computed and one selected.
  static void eval(Vec q, Vec& k, Vec& minus_dk) noexcept {
    const Vec r = 2.0 - q;
    const Mask inner = q < 1.0;
    k = select(inner, 1.0 + q * q * (-1.5 + 0.75 * q), 0.25 * r * r * r);
    minus_dk = select(inner, q * (3.0 - 2.25 * q), 0.75 * r * r);
  }
};

struct WendlandShape {
  static constexpr bool angular = false;
};

struct Accumulators {
  Vec psi{}, tx{}, ty{}, tz{}, radial{};
};

/// u·u_j against cos(2h_j) for one vector of candidates: the support mask.
[[gnu::always_inline]] inline Mask support_mask(const double* x, const double* y, const double* z,
                                                const double* cos_support, Vec ux, Vec uy, Vec uz) noexcept {
  const Vec d = ux * load(x) + uy * load(y) + uz * load(z);
  return vabs(d) > load(cos_support);
}

/// Append the slots j + l of the lanes l set in `keep` to idx[count...] (branch-free; may write
/// up to `lanes` entries past the new count, which the buffers leave room for).
[[gnu::always_inline]] inline void compact(Mask keep, std::size_t j, std::int64_t* idx, std::size_t& count) noexcept {
#if KINSPH_PAIR_LANES == 8
  const __mmask8 bits = _mm512_movepi64_mask(reinterpret_cast<__m512i>(keep));
  const __m512i slots = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(j)),
                                         _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0));
  // Compress in a register, then a plain store: the memory form of vpcompressq is microcoded
  // and slow on AMD Zen 4/5.
  _mm512_storeu_si512(idx + count, _mm512_maskz_compress_epi64(bits, slots));
  count += static_cast<std::size_t>(__builtin_popcount(bits));
#else
#if KINSPH_PAIR_LANES == 4
  const unsigned bits = static_cast<unsigned>(_mm256_movemask_pd(reinterpret_cast<__m256d>(keep)));
#else
  const unsigned bits = static_cast<unsigned>(_mm_movemask_pd(reinterpret_cast<__m128d>(keep)));
#endif
  for (std::size_t l = 0; l < lanes; ++l) {
    idx[count] = static_cast<std::int64_t>(j + l);
    count += (bits >> l) & 1u;
  }
#endif
}

/// The full kernel evaluation for one vector of kept pairs (contiguous, gathered buffers).
/// Padding lanes carry weight 0 and add nothing.
template <class Shape, bool Gradient>
[[gnu::always_inline]] inline void kept_step(const double* x, const double* y, const double* z,
                                             const double* inv_scale, const double* weight,
                                             const double* grad_weight, Vec ux, Vec uy, Vec uz,
                                             Accumulators& acc) noexcept {
  const Vec xj = load(x), yj = load(y), zj = load(z);
  const Vec sign = unit_sign(ux * xj + uy * yj + uz * zj);
  const Vec ex = ux - sign * xj;
  const Vec ey = uy - sign * yj;
  const Vec ez = uz - sign * zj;
  const Vec c2 = ex * ex + ey * ey + ez * ez;
  const Vec c = vsqrt(c2);
  Vec k, g{};
  if constexpr (Shape::angular) {
    const Vec cos_half = vsqrt(1.0 - 0.25 * c2);
    const Vec q = 2.0 * asin_half_chord(0.5 * c, cos_half) * load(inv_scale);
    Vec minus_dk;
    Shape::eval(q, k, minus_dk);
    if constexpr (Gradient) {
      const Mask apart = c2 > 0.0;
      const Vec sin_theta = select(apart, c * cos_half, splat(1.0));
      g = select(apart, load(grad_weight) * minus_dk / sin_theta, Vec{});
    }
  } else {
    const Vec q = c * load(inv_scale);
    const Vec r = 1.0 - 0.5 * q;
    const Vec r3 = r * r * r;
    k = r3 * r * (1.0 + 2.0 * q);
    if constexpr (Gradient) g = load(grad_weight) * r3;
  }
  acc.psi += load(weight) * k;
  if constexpr (Gradient) {
    acc.tx += g * ex;
    acc.ty += g * ey;
    acc.tz += g * ez;
    acc.radial += g * c2;
  }
}

// Candidates are taken in batches: pass 1 tests the support for a whole batch (3 FMA and a
// compare per candidate) and compacts the kept slots; pass 2 gathers the kept sources into
// contiguous buffers and evaluates the kernel only there. A cell-list query keeps 15–60 % of
// its candidates, so the transcendental part runs on kept pairs only.
inline constexpr std::size_t batch = 512;

template <class Shape, bool Gradient>
void accumulate(const Sources& src, std::size_t begin, std::size_t end, double ux, double uy, double uz,
                Sums& out) noexcept {
  const Vec vx = splat(ux), vy = splat(uy), vz = splat(uz);
  alignas(64) std::int64_t idx[batch + lanes];
  alignas(64) double bx[batch + lanes], by[batch + lanes], bz[batch + lanes], binv[batch + lanes],
      bw[batch + lanes], bgw[batch + lanes];
  Accumulators acc;
  std::size_t kept = 0;
  for (std::size_t b0 = begin; b0 < end; b0 += batch) {
    const std::size_t b1 = std::min(end, b0 + batch);
    std::size_t count = 0, j = b0;
    for (; j + lanes <= b1; j += lanes)
      compact(support_mask(src.x + j, src.y + j, src.z + j, src.cos_support + j, vx, vy, vz), j, idx, count);
    if (j < b1) {
      // The remainder, padded with lanes that never pass (cos_support = 2 > |d|): the same
      // vector arithmetic as the full lanes, so a pair's fate never depends on its position.
      alignas(64) double px[lanes] = {}, py[lanes] = {}, pz[lanes] = {}, pcs[lanes];
      for (std::size_t l = 0; l < lanes; ++l) {
        const bool real = j + l < b1;
        px[l] = real ? src.x[j + l] : 0.0;
        py[l] = real ? src.y[j + l] : 0.0;
        pz[l] = real ? src.z[j + l] : 0.0;
        pcs[l] = real ? src.cos_support[j + l] : 2.0;
      }
      compact(support_mask(px, py, pz, pcs, vx, vy, vz), j, idx, count);
    }
    for (std::size_t k = 0; k < count; ++k) {
      const auto s = static_cast<std::size_t>(idx[k]);
      bx[k] = src.x[s];
      by[k] = src.y[s];
      bz[k] = src.z[s];
      binv[k] = src.inv_scale[s];
      bw[k] = src.weight[s];
      bgw[k] = src.grad_weight[s];
    }
    const std::size_t padded = (count + lanes - 1) / lanes * lanes;
    for (std::size_t k = count; k < padded; ++k) bx[k] = by[k] = bz[k] = binv[k] = bw[k] = bgw[k] = 0.0;
    for (std::size_t k = 0; k < padded; k += lanes)
      kept_step<Shape, Gradient>(bx + k, by + k, bz + k, binv + k, bw + k, bgw + k, vx, vy, vz, acc);
    kept += count;
  }
  out.psi += horizontal_sum(acc.psi);
  out.pairs += static_cast<double>(kept);
  if constexpr (Gradient) {
    out.tx += horizontal_sum(acc.tx);
    out.ty += horizontal_sum(acc.ty);
    out.tz += horizontal_sum(acc.tz);
    out.radial += horizontal_sum(acc.radial);
  }
}

inline constexpr RangeFunctions functions = {
    &accumulate<CuspShape, false>,     &accumulate<CuspShape, true>,     &accumulate<SplineShape, false>,
    &accumulate<SplineShape, true>,    &accumulate<WendlandShape, false>, &accumulate<WendlandShape, true>,
    nullptr,
};
