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
// mask — then a branch-free compaction of the kept slots (AVX-512: one register compress per 8,
// masked loads for a range's last vector, four vectors per loop test; and the particle sums
// take queries in pairs, so the 4 loads of a candidate serve two support tests).
// Per kept pair (pass 2, lanes all valid): 5 gathered loads ({1/h_j, w_j} side by side), u·u_j
// again for the sign fold (3 FMA, 2 bit ops), chord (3 FMA + 3 FMA), one packed sqrt;
// cusp/spline: cos(θ/2) (1 sqrt), asin (degree-12 polynomial by Estrin: 13 FMA/mul on a chain 4
// deep, 2 blends), the shape (≈5 FMA, spline 2 blends), one division for w_j/(h_j sin θ) issued
// beside the asin; then 5 accumulations. Wendland: no asin, no second sqrt, no division.
// The kept-pair loop is latency-bound (Horner's 13-deep chain cost 10–20 % of the rate, measured).
// The kept pairs of all of a query's ranges share one buffer, so pass 2 runs on full vectors.
// Checked in the assembly (objdump -dr of pair_sums.cpp.o, GCC 12 -O3): the kept-pair loop
// (inlined at each of its call sites) issues 2 vsqrtpd zmm and one vdivpd zmm per 8 pairs; the
// function calls nothing (no libm, no memset).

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
[[gnu::always_inline]] inline Vec asin_half_chord(Vec t, Vec cos_half) noexcept {
  constexpr double inv_sqrt2 = 0.70710678118654752440;
  constexpr double quarter_pi = 0.78539816339744830962;
  const Mask far = t > 0.5;
  const Vec x = select(far, (t - cos_half) * inv_sqrt2, t);
  const Vec s = x * x;
  // Estrin's scheme, not Horner's: the same degree-12 polynomial in s with a dependency chain of
  // 4 multiply-adds instead of 13, so the kept-pair loop (which is latency- not throughput-bound:
  // the out-of-order window holds only a couple of its iterations) is not serialised on it.
  constexpr const double* a = fast_math_detail::asin_poly;  // a[k]: coefficient of s^(12 − k)
  const Vec s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  const Vec e0 = a[12] + a[11] * s, e1 = a[10] + a[9] * s, e2 = a[8] + a[7] * s, e3 = a[6] + a[5] * s,
            e4 = a[4] + a[3] * s, e5 = a[2] + a[1] * s;
  const Vec f0 = e0 + e1 * s2, f1 = e2 + e3 * s2, f2 = e4 + e5 * s2;
  const Vec p = (f0 + f1 * s4) + (f2 + a[0] * s4) * s8;
  // The π/4 offset joins before the last multiply-add, off the dependency chain.
  return x * (s * p) + select(far, quarter_pi + x, x);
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
#if KINSPH_PAIR_LANES == 8
// AVX-512 takes the mask register itself (its support test compares straight into one).
[[gnu::always_inline]] inline void compact(__mmask8 keep, std::size_t j, std::int64_t* idx, std::size_t& count) noexcept {
  const __m512i slots = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(j)),
                                         _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0));
  // Compress in a register, then a plain store: the memory form of vpcompressq is microcoded
  // and slow on AMD Zen 4/5.
  _mm512_storeu_si512(idx + count, _mm512_maskz_compress_epi64(keep, slots));
  count += static_cast<std::size_t>(__builtin_popcount(keep));
}
#else
[[gnu::always_inline]] inline void compact(Mask keep, std::size_t j, std::int64_t* idx, std::size_t& count) noexcept {
#if KINSPH_PAIR_LANES == 4
  const unsigned bits = static_cast<unsigned>(_mm256_movemask_pd(reinterpret_cast<__m256d>(keep)));
#else
  const unsigned bits = static_cast<unsigned>(_mm_movemask_pd(reinterpret_cast<__m128d>(keep)));
#endif
  for (std::size_t l = 0; l < lanes; ++l) {
    idx[count] = static_cast<std::int64_t>(j + l);
    count += (bits >> l) & 1u;
  }
}
#endif

/// The full kernel evaluation for one vector of kept pairs (contiguous, gathered buffers).
/// Padding lanes carry weight 0 and add nothing.
template <class Shape, bool Gradient>
[[gnu::always_inline]] inline void kept_step(const double* x, const double* y, const double* z,
                                             const double* inv_scale, const double* weight, Vec ux, Vec uy,
                                             Vec uz, Accumulators& acc) noexcept {
  const Vec xj = load(x), yj = load(y), zj = load(z);
  const Vec sign = unit_sign(ux * xj + uy * yj + uz * zj);
  const Vec ex = ux - sign * xj;
  const Vec ey = uy - sign * yj;
  const Vec ez = uz - sign * zj;
  const Vec c2 = (ex * ex + ey * ey) + ez * ez;
  const Vec c = vsqrt(c2);
  Vec k, g{};
  if constexpr (Shape::angular) {
    const Vec cos_half = vsqrt(1.0 - 0.25 * c2);
    // The division by sin θ is issued here, beside the asin, so that its latency overlaps the
    // polynomial's rather than adding to the chain (the loop is latency-bound).
    Vec grad_scale{};
    if constexpr (Gradient) {
      const Mask apart = c2 > 0.0;
      const Vec sin_theta = select(apart, c * cos_half, splat(1.0));
      grad_scale = select(apart, load(weight) * load(inv_scale) / sin_theta, Vec{});
    }
    const Vec two_inv = 2.0 * load(inv_scale);
    const Vec q = asin_half_chord(0.5 * c, cos_half) * two_inv;
    Vec minus_dk;
    Shape::eval(q, k, minus_dk);
    if constexpr (Gradient) g = grad_scale * minus_dk;
  } else {
    const Vec q = c * load(inv_scale);
    const Vec r = 1.0 - 0.5 * q;
    const Vec r3 = r * r * r;
    k = r3 * r * (1.0 + 2.0 * q);
    if constexpr (Gradient) g = (5.0 * load(weight)) * (load(inv_scale) * load(inv_scale)) * r3;
  }
  acc.psi += load(weight) * k;
  if constexpr (Gradient) {
    acc.tx += g * ex;
    acc.ty += g * ey;
    acc.tz += g * ez;
    acc.radial += g * c2;
  }
}

// Candidates are taken in batches across all of a query's ranges: pass 1 tests the support of
// every candidate (3 FMA and a compare) and appends the kept slots to one buffer; when it holds
// `batch` slots, pass 2 gathers those sources into contiguous buffers and evaluates the kernel
// there, in full vectors. A cell-list query visits dozens of short ranges (a few cells each,
// 10–50 candidates, a third of them kept), so taking ranges one by one would spend most of pass 2
// on padding lanes and on per-range horizontal sums; here a query pads at most one vector and
// sums its lanes once. The order of the pairs is fixed by the ranges, not by the thread.
inline constexpr std::size_t batch = 512;

/// The kept pairs of a query awaiting pass 2: their slots, and the gathered source arrays. Room
/// for `batch` plus five vectors: up to four appends between flush tests once the count is just
/// under `batch`, each of which may write a whole vector past it (and the zero padding after the
/// last partial vector).
struct KeptBuffer {
  static constexpr std::size_t capacity = batch + 5 * lanes;
  alignas(64) std::int64_t idx[capacity];
  alignas(64) double x[capacity], y[capacity], z[capacity], inv[capacity], w[capacity];
  std::size_t count = 0;

  template <class Keep>
  [[gnu::always_inline]] void append(Keep keep, std::size_t j) noexcept {
    compact(keep, j, idx, count);
  }
  /// Gathers the sources of idx[from, to) into the arrays.
  [[gnu::always_inline]] void gather(const Sources& src, std::size_t from, std::size_t to) noexcept {
    for (std::size_t k = from; k < to; ++k) {
      const auto s = static_cast<std::size_t>(idx[k]);
      x[k] = src.x[s], y[k] = src.y[s], z[k] = src.z[s];
      inv[k] = src.scale_weight[2 * s], w[k] = src.scale_weight[2 * s + 1];
    }
  }
  [[gnu::always_inline]] void move_tail(std::size_t from) noexcept {
    for (std::size_t k = from; k < count; ++k) idx[k - from] = idx[k];
    count -= from;
  }
};

/// One query's side of the sums: its kept buffer, its lane accumulators and pass 2.
template <class Shape, bool Gradient>
struct QuerySums {
  Vec ux{}, uy{}, uz{};
  KeptBuffer buf;
  Accumulators acc;
  std::size_t kept = 0;

  void set_query(double x, double y, double z) noexcept { ux = splat(x), uy = splat(y), uz = splat(z); }

  [[gnu::always_inline]] void evaluate(std::size_t n) noexcept {  // pass 2 over buf[0, n), n a multiple of lanes
    for (std::size_t k = 0; k < n; k += lanes)
      kept_step<Shape, Gradient>(buf.x + k, buf.y + k, buf.z + k, buf.inv + k, buf.w + k, ux, uy, uz, acc);
  }
  [[gnu::always_inline]] void flush_if_full(const Sources& src) noexcept {
    if (buf.count < batch) return;
    const std::size_t full = buf.count / lanes * lanes;
    buf.gather(src, 0, full);
    evaluate(full);
    kept += full;
    buf.move_tail(full);
  }
  /// The last partial vector (padding lanes carry weight 0 and a finite position, and add
  /// nothing), then the lanes summed once, in a fixed order.
  [[gnu::always_inline]] void finish(const Sources& src, Sums& out) noexcept {
    const std::size_t n = buf.count, padded = (n + lanes - 1) / lanes * lanes;
    buf.gather(src, 0, n);
    // One zero vector per array at the end (the buffers have room past any final count): no memset.
    const Vec zero{};
    for (double* a : {buf.x, buf.y, buf.z, buf.inv, buf.w}) __builtin_memcpy(a + n, &zero, sizeof zero);
    evaluate(padded);
    kept += n;
    out.psi += horizontal_sum(acc.psi);
    out.pairs += static_cast<double>(kept);
    if constexpr (Gradient) {
      out.tx += horizontal_sum(acc.tx);
      out.ty += horizontal_sum(acc.ty);
      out.tz += horizontal_sum(acc.tz);
      out.radial += horizontal_sum(acc.radial);
    }
  }
};

/// Pass 1 for Q queries at once over the same candidate ranges: each candidate's position and
/// cos(2h_j) are loaded once and tested against every query, each of which appends its kept
/// slots to its own buffer (pass 2 then runs per query). Two store neighbours' candidates are
/// each ~96 % of their union (Watson κ = 50, N = 10³–10⁵), so a pair of queries halves the loads
/// and the per-range loop overhead of pass 1 for 4 % more support tests.
template <class Shape, bool Gradient, std::size_t Q>
[[gnu::always_inline]] inline void filter_ranges(const Sources& src, const SlotRange* ranges, std::size_t range_count,
                   QuerySums<Shape, Gradient>* (&queries)[Q]) noexcept {
#if KINSPH_PAIR_LANES == 8
  // AVX-512: one loop per range, the last vector's missing lanes masked off at the load (masked
  // loads cost what plain ones do and never fault), so a range costs one loop exit and no
  // separate remainder branch: ranges are short, and their branches are what mispredicts.
  __m512d qx[Q], qy[Q], qz[Q];
  for (std::size_t q = 0; q < Q; ++q) {
    qx[q] = reinterpret_cast<__m512d>(queries[q]->ux);
    qy[q] = reinterpret_cast<__m512d>(queries[q]->uy);
    qz[q] = reinterpret_cast<__m512d>(queries[q]->uz);
  }
  const __m512d two = _mm512_set1_pd(2.0);
  for (std::size_t r = 0; r < range_count; ++r) {
    const std::size_t end = ranges[r].end;
    auto test = [&](std::size_t j, __mmask8 live) {
      const __m512d x = _mm512_maskz_loadu_pd(live, src.x + j), y = _mm512_maskz_loadu_pd(live, src.y + j),
                    z = _mm512_maskz_loadu_pd(live, src.z + j);
      const __m512d cs = _mm512_mask_loadu_pd(two, live, src.cos_support + j);
      for (std::size_t q = 0; q < Q; ++q) {
        const __m512d d = _mm512_fmadd_pd(qz[q], z, _mm512_fmadd_pd(qy[q], y, _mm512_mul_pd(qx[q], x)));
        queries[q]->buf.append(_mm512_cmp_pd_mask(_mm512_abs_pd(d), cs, _CMP_GT_OQ), j);
      }
    };
    auto flush = [&] {
      for (std::size_t q = 0; q < Q; ++q) queries[q]->flush_if_full(src);
    };
    std::size_t j = ranges[r].begin;
    for (; j + 4 * lanes <= end; j += 4 * lanes) {  // four vectors per flush test
      test(j, 0xFF);
      test(j + lanes, 0xFF);
      test(j + 2 * lanes, 0xFF);
      test(j + 3 * lanes, 0xFF);
      flush();
    }
    for (; j < end; j += lanes) {
      const std::size_t left = end - j;
      test(j, static_cast<__mmask8>(left >= lanes ? 0xFFu : (1u << left) - 1u));
      flush();
    }
  }
#else
  static_assert(Q == 1, "only the AVX-512 set shares pass 1 between queries (see `functions`)");
  QuerySums<Shape, Gradient>& qs = *queries[0];
  for (std::size_t r = 0; r < range_count; ++r) {
    const std::size_t end = ranges[r].end;
    std::size_t j = ranges[r].begin;
    for (; j + lanes <= end; j += lanes) {
      qs.buf.append(support_mask(src.x + j, src.y + j, src.z + j, src.cos_support + j, qs.ux, qs.uy, qs.uz), j);
      qs.flush_if_full(src);
    }
    if (j < end) {
      // The remainder: lanes past the range never pass (cos_support = 2 > |d|), with the same
      // vector arithmetic as full lanes, so a pair's fate never depends on its position.
      alignas(64) double px[lanes] = {}, py[lanes] = {}, pz[lanes] = {}, pcs[lanes];
      for (std::size_t l = 0; l < lanes; ++l) {
        const bool real = j + l < end;
        px[l] = real ? src.x[j + l] : 0.0;
        py[l] = real ? src.y[j + l] : 0.0;
        pz[l] = real ? src.z[j + l] : 0.0;
        pcs[l] = real ? src.cos_support[j + l] : 2.0;
      }
      qs.buf.append(support_mask(px, py, pz, pcs, qs.ux, qs.uy, qs.uz), j);
      qs.flush_if_full(src);
    }
  }
#endif
}

template <class Shape, bool Gradient>
void accumulate(const Sources& src, const SlotRange* ranges, std::size_t range_count, double ux, double uy,
                double uz, Sums& out) noexcept {
  QuerySums<Shape, Gradient> a;
  a.set_query(ux, uy, uz);
  QuerySums<Shape, Gradient>* queries[1] = {&a};
  filter_ranges(src, ranges, range_count, queries);
  a.finish(src, out);
}

template <class Shape, bool Gradient>
void accumulate_pair(const Sources& src, const SlotRange* ranges, std::size_t range_count, const double* u,
                     const double* v, Sums& out_u, Sums& out_v) noexcept {
  // Two named locals, not an array: a version over an array of queries (with a k-way merge of
  // their ranges) measured no faster than single queries at N = 10⁴ for two of them, and 1.6×
  // slower for four.
  QuerySums<Shape, Gradient> a, b;
  a.set_query(u[0], u[1], u[2]);
  b.set_query(v[0], v[1], v[2]);
  QuerySums<Shape, Gradient>* queries[2] = {&a, &b};
  filter_ranges(src, ranges, range_count, queries);
  a.finish(src, out_u);
  b.finish(src, out_v);
}

template <class Shape>
constexpr ShapeFunctions shape_functions() {
#if KINSPH_PAIR_LANES == 8
  return {&accumulate<Shape, false>, &accumulate<Shape, true>, &accumulate_pair<Shape, false>,
          &accumulate_pair<Shape, true>};
#else
  // With 2 or 4 lanes pass 2 dominates, and sharing pass 1 measured 11–13 % slower (SSE2,
  // N = 10³ and 10⁴): these sets take every query alone.
  return {&accumulate<Shape, false>, &accumulate<Shape, true>, nullptr, nullptr};
#endif
}

inline constexpr RangeFunctions functions = {shape_functions<CuspShape>(), shape_functions<SplineShape>(),
                                             shape_functions<WendlandShape>(), nullptr};
