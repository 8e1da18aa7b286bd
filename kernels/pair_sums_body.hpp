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
// Per candidate (pass 1): 4 loads, u·u_j (AVX2, AVX-512: 1 mul, 2 FMA, in two different orders;
// SSE2: 3 mul, 2 add — search/pair_predicate.hpp), |·| and a compare against cos(2h_j) — the
// mask — then a compaction of the kept lanes (AVX-512: register compresses; AVX2: vpermd
// through a 16-entry permutation table; both: masked loads for a range's last vector, four
// vectors per loop test). A query alone (AVX-512, AVX2) left-packs the kept candidates' positions
// and {1/h_j, w_j} themselves into pass 2's arrays, and skips a vector that keeps nothing; the
// particle sums take queries in groups of pair_sums::group_size store neighbours, so the 4 loads
// of a candidate serve the whole group's support tests, and one compaction keeps the union of
// the group's slots, each tagged with the queries it belongs to; SSE2 and NEON keep slots too.
// Per kept pair (pass 2, full vectors; on the group path over the group's union, the other
// queries' lanes weighted 0): 5 loads, gathered by slot where pass 1 kept slots ({1/h_j, w_j}
// side by side; on the group path once per group, not per query), u·u_j again for the sign
// fold (3 FMA, 2 bit ops), chord (3 FMA + 3 FMA); cusp/spline: θ/h from c and c² (the degree-19 polynomial of
// fast_math.hpp in c², AVX-512 and SSE2 by Estrin, ≈ 24 FMA/mul on a chain 5 deep; AVX2 by Horner
// in c⁴, 19 FMA on a chain 10 deep, for its 16 registers; beside √c²), sin θ =
// √(c² − c⁴/4) and one division for w_j/(h_j sin θ), the shape (≈ 5 FMA, spline 2 blends),
// then 5 accumulations. Wendland C2 and C4: no angle polynomial, no second sqrt, no division.
// The kept pairs of all of a query's ranges share one buffer, so pass 2 runs on full vectors.
// Checked in the assembly (objdump -dr of pair_sums.cpp.o, GCC 12 -O3): the kept-pair loop
// (inlined at each of its call sites) issues 2 vsqrtpd zmm and one vdivpd zmm per 8 pairs, keeps
// its accumulators in registers; the function calls nothing (no libm, no memset).
// bench/kept_loop_ops.py counts that loop's vector arithmetic per set (docs/benchmarks.md).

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
#if defined(__aarch64__)
  return reinterpret_cast<Vec>(vsqrtq_f64(reinterpret_cast<float64x2_t>(v)));  // fsqrt v.2d
#elif KINSPH_PAIR_LANES == 8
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

/// θ/h from the chord c, its square c², (c²)² and 1/h: (c/h)·(1 + c²·G(c²/4)/4), the polynomial
/// and grouping of fast_math's geodesic_from_short_chord. G waits only for c², not for √(c²),
/// so the square root runs beside Estrin's tree (depth 5) and joins at the last multiply-add.
[[gnu::always_inline]] inline Vec angle_over_width(Vec c, Vec c2, Vec c2_sq, Vec inv_scale) noexcept {
  constexpr const double* a = fast_math_detail::chord_sq_angle_poly.c;  // a[k]: coefficient of (c²)^k
  const Vec x = c2, x2 = c2_sq;
#if KINSPH_PAIR_LANES == 4
  // AVX2 (16 vector registers): Horner in x² over the pairs a_2k + a_2k+1·x, 19 FMA on a chain
  // 10 deep. Estrin's tree (below) holds ten partial sums live and made GCC spill the
  // accumulators on every iteration; out-of-order execution overlaps the longer chain with the
  // next pairs' instead.
  Vec g = a[18] + a[19] * x;
  for (int k = 8; k >= 0; --k) g = (a[2 * k] + a[2 * k + 1] * x) + g * x2;
#else
  const Vec x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
  Vec e[10];
  for (int k = 0; k < 10; ++k) e[k] = a[2 * k] + a[2 * k + 1] * x;
  const Vec f0 = e[0] + e[1] * x2, f1 = e[2] + e[3] * x2, f2 = e[4] + e[5] * x2, f3 = e[6] + e[7] * x2,
            f4 = e[8] + e[9] * x2;
  const Vec g = ((f0 + f1 * x4) + (f2 + f3 * x4) * x8) + f4 * x16;
#endif
  const Vec ci = c * inv_scale;
  return ci + (ci * x) * g;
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

// The chordal shapes take q = c/sin h_j and give K(q) and the gradient factor −K'(q)/q, which
// the pair's gradient weight w_j·(1/sin²h_j)·(−K'(q)/q) needs (no 1/c singularity).
struct WendlandShape {
  static constexpr bool angular = false;
  // K = (1 − q/2)⁴(1 + 2q), −K'/q = 5(1 − q/2)³.
  static void eval(Vec q, Vec& k, Vec& minus_dk_over_q) noexcept {
    const Vec r = 1.0 - 0.5 * q;
    const Vec r3 = r * r * r;
    k = r3 * r * (1.0 + 2.0 * q);
    minus_dk_over_q = 5.0 * r3;
  }
};

struct WendlandC4Shape {
  static constexpr bool angular = false;
  // K = (1 − q/2)⁶(1 + 3q + 35q²/12), −K'/q = (14/3)(1 + 5q/2)(1 − q/2)⁵.
  static void eval(Vec q, Vec& k, Vec& minus_dk_over_q) noexcept {
    const Vec r = 1.0 - 0.5 * q;
    const Vec r2 = r * r;
    const Vec r5 = r2 * r2 * r;
    k = r5 * r * (1.0 + q * (3.0 + (35.0 / 12.0) * q));
    minus_dk_over_q = r5 * ((14.0 / 3.0) + (35.0 / 3.0) * q);
  }
};

struct Accumulators {
  Vec psi{}, tx{}, ty{}, tz{}, radial{};
};

/// u·u_j against cos(2h_j) for one vector of candidates already loaded: the support mask.
[[gnu::always_inline]] inline Mask support_of(Vec x, Vec y, Vec z, Vec cos_support, Vec ux, Vec uy, Vec uz) noexcept {
  const Vec d = ux * x + uy * y + uz * z;
  return vabs(d) > cos_support;
}
/// The same from the candidates' arrays.
[[gnu::always_inline]] inline Mask support_mask(const double* x, const double* y, const double* z,
                                                const double* cos_support, Vec ux, Vec uy, Vec uz) noexcept {
  return support_of(load(x), load(y), load(z), load(cos_support), ux, uy, uz);
}

#if KINSPH_PAIR_LANES == 8
/// The same test on AVX-512, for candidates already loaded, straight into a mask register.
[[gnu::always_inline]] inline __mmask8 support_keep(Vec ux, Vec uy, Vec uz, __m512d x, __m512d y, __m512d z,
                                                   __m512d cos_support) noexcept {
  const __m512d d = _mm512_fmadd_pd(reinterpret_cast<__m512d>(uz), z,
                                    _mm512_fmadd_pd(reinterpret_cast<__m512d>(uy), y,
                                                    _mm512_mul_pd(reinterpret_cast<__m512d>(ux), x)));
  return _mm512_cmp_pd_mask(_mm512_abs_pd(d), cos_support, _CMP_GT_OQ);
}
#endif

#if KINSPH_PAIR_LANES == 4
// AVX2 has no compress instruction: a table of the 16 permutations (one per 4-lane mask) that
// move the kept 64-bit lanes to the front, as pairs of 32-bit lanes for vpermd, then one plain
// store. (The lane-by-lane form, one store and one dependent count update per lane, cost more
// than the support test itself.) The count of kept lanes comes from the table too: the AVX2
// target does not imply popcnt.
struct LeftPackTable {
  alignas(32) std::int32_t perm[16][8];
  std::uint8_t kept[16];
};
/// The table for lanes that hold slots j + order[l] (order: a permutation of 0…3) in lane l.
constexpr LeftPackTable make_left_pack(const int (&order)[4]) {
  LeftPackTable t{};
  for (unsigned m = 0; m < 16; ++m) {
    int out = 0;
    for (int slot = 0; slot < 4; ++slot) {
      if (!((m >> slot) & 1u)) continue;
      int l = 0;
      while (order[l] != slot) ++l;
      t.perm[m][2 * out] = 2 * l, t.perm[m][2 * out + 1] = 2 * l + 1, ++out;
    }
    t.kept[m] = static_cast<std::uint8_t>(out);
    for (; out < 4; ++out) t.perm[m][2 * out] = 0, t.perm[m][2 * out + 1] = 1;  // beyond the count: unread
  }
  return t;
}
inline constexpr int in_order[4] = {0, 1, 2, 3};
inline constexpr LeftPackTable left_pack = make_left_pack(in_order);
// The {1/h_j, w_j} pairs of 4 slots, loaded as two vectors and split by unpacklo/unpackhi, hold
// the slots in the order 0, 2, 1, 3: this table left-packs them in slot order all the same.
inline constexpr int unpacked_order[4] = {0, 2, 1, 3};
inline constexpr LeftPackTable left_pack_unpacked = make_left_pack(unpacked_order);
inline unsigned lane_bits(Mask m) noexcept {
  return static_cast<unsigned>(_mm256_movemask_pd(reinterpret_cast<__m256d>(m)));
}
inline Mask first_slots(std::size_t j) noexcept { return Mask{0, 1, 2, 3} + static_cast<long long>(j); }
/// Append the lanes of `slots` set in `keep` to idx[count...].
[[gnu::always_inline]] inline void compact_slots(Mask keep, Mask slots, std::int64_t* idx, std::size_t& count) noexcept {
  const unsigned bits = lane_bits(keep);
  const __m256i perm = _mm256_load_si256(reinterpret_cast<const __m256i*>(left_pack.perm[bits]));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(idx + count),
                      _mm256_permutevar8x32_epi32(reinterpret_cast<__m256i>(slots), perm));
  count += left_pack.kept[bits];
}
#elif KINSPH_PAIR_LANES == 2
/// Append the slots j + l of the lanes l set in `keep` to idx[count...] (branch-free; may write
/// up to `lanes` entries past the new count, which the buffers leave room for).
[[gnu::always_inline]] inline void compact(Mask keep, std::size_t j, std::int64_t* idx, std::size_t& count) noexcept {
#if defined(__aarch64__)
  // NEON has no movemask: the lanes of a mask are 0 or all ones, so bit 0 of each is the flag.
  const unsigned bits = static_cast<unsigned>(keep[0] & 1) | static_cast<unsigned>(keep[1] & 1) << 1;
#else
  const unsigned bits = static_cast<unsigned>(_mm_movemask_pd(reinterpret_cast<__m128d>(keep)));
#endif
  for (std::size_t l = 0; l < lanes; ++l) {
    idx[count] = static_cast<std::int64_t>(j + l);
    count += (bits >> l) & 1u;
  }
}
#endif

/// The full kernel evaluation for one vector of kept pairs (contiguous buffers, packed or gathered).
/// `weight` is w_j, or 0 in lanes that are not this query's pairs (padding, the group path's
/// pairs of the other queries), which then add nothing.
template <class Shape, bool Gradient>
[[gnu::always_inline]] inline void kept_step(const double* x, const double* y, const double* z,
                                             const double* inv_scale, Vec weight, Vec ux, Vec uy, Vec uz,
                                             Accumulators& acc) noexcept {
  const Vec xj = load(x), yj = load(y), zj = load(z);
  const Vec sign = unit_sign(ux * xj + uy * yj + uz * zj);
  const Vec ex = ux - sign * xj;
  const Vec ey = uy - sign * yj;
  const Vec ez = uz - sign * zj;
  const Vec c2 = (ex * ex + ey * ey) + ez * ez;
  const Vec c = vsqrt(c2);
  Vec k, g{};
  if constexpr (Shape::angular) {
    const Vec c2_sq = c2 * c2;
    // sin θ = c·cos(θ/2) = √(c² − (c²)²/4): its root and the division by it are issued here,
    // beside the polynomial, so that their latency overlaps its. (Replacing both by the 14-bit
    // reciprocal square root and two Newton steps measured 4 % slower: the divider is not what
    // binds.)
    Vec grad_scale{};
    if constexpr (Gradient) {
      const Mask apart = c2 > 0.0;
      const Vec sin_theta = vsqrt(select(apart, c2 - 0.25 * c2_sq, splat(1.0)));
      grad_scale = select(apart, weight * load(inv_scale) / sin_theta, Vec{});
    }
    const Vec q = angle_over_width(c, c2, c2_sq, load(inv_scale));
    Vec minus_dk;
    Shape::eval(q, k, minus_dk);
    if constexpr (Gradient) g = grad_scale * minus_dk;
  } else {
    const Vec inv_sin = load(inv_scale);
    const Vec q = c * inv_sin;
    Vec minus_dk_over_q;
    Shape::eval(q, k, minus_dk_over_q);
    if constexpr (Gradient) g = (weight * (inv_sin * inv_sin)) * minus_dk_over_q;
  }
  acc.psi += weight * k;
  if constexpr (Gradient) {
    acc.tx += g * ex;
    acc.ty += g * ey;
    acc.tz += g * ez;
    acc.radial += g * c2;
  }
}

// Candidates are taken in batches across all of a query's ranges: pass 1 tests the support of
// every candidate (3 FMA and a compare) and appends the kept candidates to one buffer (a query
// alone on AVX-512 and AVX2: their sources themselves; otherwise their slots); when it holds
// `batch`, pass 2 gathers the slots' sources where it has slots and evaluates the kernel over
// the contiguous buffers, in full vectors. A cell-list query visits dozens of short ranges (a
// few cells each, 10–50 candidates, a third of them kept), so taking ranges one by one would spend most of pass 2
// on padding lanes and on per-range horizontal sums; here a query pads at most one vector and
// sums its lanes once. The order of the pairs is fixed by the ranges, not by the thread.
inline constexpr std::size_t batch = 512;

// The group sums tag each kept slot with the queries that keep it: bit 62 − q for query q.
inline constexpr std::int64_t query_tag(std::size_t q) noexcept { return std::int64_t{1} << (62 - q); }
inline constexpr std::int64_t slot_bits = query_tag(group_size - 1) - 1;
static_assert(group_size >= 2 && group_size <= 8, "one tag bit per query, below bit 63; slots keep 55 bits or more");

/// The kept pairs of a query or group awaiting pass 2: their slots (where pass 1 keeps slots), and
/// the source arrays pass 2 reads. Room for `batch` plus five vectors: up to four appends between
/// flush tests once the count is just under `batch`, each of which may write a whole vector past
/// it (and the zero padding after the last partial vector). The count lives in filter_ranges' local variable while
/// pass 1 runs: as a member it was stored and reloaded on every vector, since the compaction's
/// vector store may alias it.
struct KeptBuffer {
  static constexpr std::size_t capacity = batch + 5 * lanes;
  alignas(64) std::int64_t idx[capacity];
  alignas(64) double x[capacity], y[capacity], z[capacity], inv[capacity], w[capacity];
  std::size_t count = 0;

  /// Gathers the sources of idx[from, to) into the arrays.
  [[gnu::always_inline]] void gather(const Sources& src, std::size_t from, std::size_t to) noexcept {
    for (std::size_t k = from; k < to; ++k) {
      const auto s = static_cast<std::size_t>(idx[k] & slot_bits);
      x[k] = src.x[s], y[k] = src.y[s], z[k] = src.z[s];
      inv[k] = src.scale_weight[2 * s], w[k] = src.scale_weight[2 * s + 1];
    }
  }
  /// Zero positions, weights and slots (untagged) in the last vector's empty lanes, which then add
  /// nothing. The buffers have room past any final count, so one zero vector per array does it
  /// (no memset). Returns the padded count.
  [[gnu::always_inline]] std::size_t pad() noexcept {
    const Vec zero{};
    for (double* a : {x, y, z, inv, w}) __builtin_memcpy(a + count, &zero, sizeof zero);
    __builtin_memcpy(idx + count, &zero, sizeof zero);
    return (count + lanes - 1) / lanes * lanes;
  }
  /// Gathers all `count` kept sources and pads them to whole vectors.
  [[gnu::always_inline]] std::size_t gather_padded(const Sources& src) noexcept {
    gather(src, 0, count);
    return pad();
  }
  /// Moves entries [from, count) to the front: the slots, or with `sources` (pass 1 packed the
  /// sources, and wrote no slots) the source arrays.
  [[gnu::always_inline]] void move_tail(std::size_t from, std::size_t& n, bool sources) noexcept {
    if (!sources)
      for (std::size_t k = from; k < n; ++k) idx[k - from] = idx[k];
    else
      for (double* a : {x, y, z, inv, w})
        for (std::size_t k = from; k < n; ++k) a[k - from] = a[k];
    n -= from;
  }
};

/// A query's lane accumulators added to its sums, the lanes in a fixed order.
template <bool Gradient>
[[gnu::always_inline]] inline void add_lanes(const Accumulators& acc, std::size_t kept, Sums& out) noexcept {
  out.psi += horizontal_sum(acc.psi);
  out.pairs += static_cast<double>(kept);
  if constexpr (Gradient) {
    out.tx += horizontal_sum(acc.tx);
    out.ty += horizontal_sum(acc.ty);
    out.tz += horizontal_sum(acc.tz);
    out.radial += horizontal_sum(acc.radial);
  }
}

#if KINSPH_PAIR_LANES == 8
// The {1/h_j, w_j} pairs of 8 slots are two vectors; a range's last vector of live lanes `live`
// (always the low ones) reads the pairs of live slots: lane bits l → pair bits 2l, 2l + 1.
struct SpreadTable {
  std::uint8_t pair_bits[16];
};
inline constexpr SpreadTable spread = [] {
  SpreadTable t{};
  for (unsigned m = 0; m < 16; ++m)
    for (unsigned l = 0; l < 4; ++l)
      if ((m >> l) & 1u) t.pair_bits[m] = static_cast<std::uint8_t>(t.pair_bits[m] | (3u << (2 * l)));
  return t;
}();
#endif

/// One query's side of the sums: its kept buffer, its lane accumulators and pass 2.
/// On AVX-512 and AVX2 pass 1 left-packs the kept candidates' positions and {1/h_j, w_j} straight
/// into the arrays pass 2 reads (positions from the registers of the support test, the pairs from
/// two loads and a split): no slot list and no gather, which had taken 28 % of a single query's
/// time on AVX-512 (perf, cusp, N = 10⁴). SSE2 and NEON store slots and gather (2 lanes: pass 2
/// dominates there).
template <class Shape, bool Gradient>
struct QuerySums {
  static constexpr bool compacts_sources = lanes >= 4;
  Vec ux{}, uy{}, uz{};
  KeptBuffer buf;
  Accumulators acc;
  std::size_t kept = 0;

  void set_query(double x, double y, double z) noexcept { ux = splat(x), uy = splat(y), uz = splat(z); }

  [[gnu::always_inline]] void evaluate(std::size_t n) noexcept {  // pass 2 over buf[0, n), n a multiple of lanes
    // A local copy: GCC cannot tell the members from the buffers the loop reads, and would store
    // all five accumulators on every iteration.
    Accumulators a = acc;
    for (std::size_t k = 0; k < n; k += lanes)
      kept_step<Shape, Gradient>(buf.x + k, buf.y + k, buf.z + k, buf.inv + k, load(buf.w + k), ux, uy, uz, a);
    acc = a;
  }
  [[gnu::always_inline]] void flush_if_full(const Sources& src, std::size_t& count) noexcept {
    if (count < batch) return;
    const std::size_t full = count / lanes * lanes;
    if constexpr (!compacts_sources) buf.gather(src, 0, full);
    evaluate(full);
    kept += full;
    buf.move_tail(full, count, compacts_sources);
  }
  /// The last partial vector (padding lanes carry weight 0 and a finite position, and add
  /// nothing), then the lanes summed once, in a fixed order.
  [[gnu::always_inline]] void finish(const Sources& src, Sums& out) noexcept {
    evaluate(compacts_sources ? buf.pad() : buf.gather_padded(src));
    kept += buf.count;
    add_lanes<Gradient>(acc, kept, out);
  }
#if KINSPH_PAIR_LANES == 8
  /// Pass 1 for one vector of candidates (positions, cos 2h_j; filter_ranges loads them, `live`
  /// the lanes inside the range).
  [[gnu::always_inline]] void test(const Sources& src, std::size_t j, __m512d x, __m512d y, __m512d z, __m512d cs,
                                   __mmask8 live, std::size_t& count) noexcept {
    const __mmask8 keep = support_keep(ux, uy, uz, x, y, z, cs);
    if (keep == 0) return;
    const double* sw = src.scale_weight + 2 * j;
    const __m512d lo = _mm512_maskz_loadu_pd(spread.pair_bits[live & 15u], sw);
    const __m512d hi = _mm512_maskz_loadu_pd(spread.pair_bits[live >> 4], sw + lanes);
    const __m512i even = _mm512_set_epi64(14, 12, 10, 8, 6, 4, 2, 0), odd = _mm512_set_epi64(15, 13, 11, 9, 7, 5, 3, 1);
    // Compress in registers, then plain stores: the memory form of vcompresspd is microcoded and
    // slow on AMD Zen 4/5.
    _mm512_storeu_pd(buf.x + count, _mm512_maskz_compress_pd(keep, x));
    _mm512_storeu_pd(buf.y + count, _mm512_maskz_compress_pd(keep, y));
    _mm512_storeu_pd(buf.z + count, _mm512_maskz_compress_pd(keep, z));
    _mm512_storeu_pd(buf.inv + count, _mm512_maskz_compress_pd(keep, _mm512_permutex2var_pd(lo, even, hi)));
    _mm512_storeu_pd(buf.w + count, _mm512_maskz_compress_pd(keep, _mm512_permutex2var_pd(lo, odd, hi)));
    count += static_cast<std::size_t>(__builtin_popcount(keep));
  }
#elif KINSPH_PAIR_LANES == 4
  /// `left`: the candidates left in the range from j (≥ lanes: a full vector).
  [[gnu::always_inline]] void test(const Sources& src, std::size_t j, Vec x, Vec y, Vec z, Vec cs, std::size_t left,
                                   std::size_t& count) noexcept {
    const unsigned bits = lane_bits(support_of(x, y, z, cs, ux, uy, uz));
    if (bits == 0) return;
    const double* sw = src.scale_weight + 2 * j;
    __m256d lo, hi;
    if (left >= lanes) {
      lo = _mm256_loadu_pd(sw), hi = _mm256_loadu_pd(sw + lanes);
    } else {
      const auto n = static_cast<long long>(left);
      lo = _mm256_maskload_pd(sw, reinterpret_cast<__m256i>(Mask{0, 0, 1, 1} < n));
      hi = _mm256_maskload_pd(sw + lanes, reinterpret_cast<__m256i>(Mask{2, 2, 3, 3} < n));
    }
    const __m256i perm = _mm256_load_si256(reinterpret_cast<const __m256i*>(left_pack.perm[bits]));
    const __m256i perm_pairs = _mm256_load_si256(reinterpret_cast<const __m256i*>(left_pack_unpacked.perm[bits]));
    auto pack = [&](double* to, __m256d v, __m256i p) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(to + count),
                          _mm256_permutevar8x32_epi32(_mm256_castpd_si256(v), p));
    };
    pack(buf.x, reinterpret_cast<__m256d>(x), perm);
    pack(buf.y, reinterpret_cast<__m256d>(y), perm);
    pack(buf.z, reinterpret_cast<__m256d>(z), perm);
    pack(buf.inv, _mm256_unpacklo_pd(lo, hi), perm_pairs);  // {s0, s2, s1, s3}
    pack(buf.w, _mm256_unpackhi_pd(lo, hi), perm_pairs);
    count += left_pack.kept[bits];
  }
#endif
};

#if KINSPH_PAIR_LANES >= 4
/// A group of queries' side of the sums when they share pass 1 (AVX-512, AVX2): one kept buffer
/// holds the union of their pairs, each slot tagged with the queries that keep it, and is gathered
/// once; pass 2 then runs over it once per query with the other queries' lanes weighted 0.
/// Store neighbours' supports overlap, but not wholly: the union of 8 holds 1.31–1.36× their
/// own pairs (Watson κ = 50, N = 10³–10⁵; of 2: 1.10×), so pass 2 evaluates that many more lanes.
/// In exchange each candidate vector is loaded, tested and compacted once for the group, and
/// each shared source gathered once instead of once per query (the gather had been a quarter of the
/// pass for single queries); measured, groups of 8 beat pairs by ≈ 15–20 % (docs/benchmarks.md).
/// Each query's pairs are summed in the union's order, a function of the index alone.
template <class Shape, bool Gradient, std::size_t Q>
struct QueryGroupSums {
  Vec qx[Q], qy[Q], qz[Q];
  KeptBuffer buf;
  Accumulators acc[Q];
  std::size_t kept[Q] = {};

  void set_queries(const double* u) noexcept {
    for (std::size_t q = 0; q < Q; ++q) qx[q] = splat(u[3 * q]), qy[q] = splat(u[3 * q + 1]), qz[q] = splat(u[3 * q + 2]);
  }

#if KINSPH_PAIR_LANES == 8
  [[gnu::always_inline]] void test(const Sources&, std::size_t j, __m512d x, __m512d y, __m512d z, __m512d cs,
                                   __mmask8, std::size_t& count) noexcept {
    __m512i tagged = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(j)), _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0));
    __mmask8 keep = 0;
    for (std::size_t q = 0; q < Q; ++q) {
      const __mmask8 k = support_keep(qx[q], qy[q], qz[q], x, y, z, cs);
      tagged = _mm512_mask_or_epi64(tagged, k, tagged, _mm512_set1_epi64(query_tag(q)));
      keep = _kor_mask8(keep, k);
    }
    _mm512_storeu_si512(buf.idx + count, _mm512_maskz_compress_epi64(keep, tagged));
    count += static_cast<std::size_t>(__builtin_popcount(keep));
  }
  /// The weights of query `tag`'s own lanes of buf[k, k + lanes), 0 in the others; counts them.
  [[gnu::always_inline]] Vec own_weights(std::size_t k, std::int64_t tag, std::size_t& count) const noexcept {
    const __mmask8 mine = _mm512_test_epi64_mask(_mm512_load_si512(buf.idx + k), _mm512_set1_epi64(tag));
    count += static_cast<std::size_t>(__builtin_popcount(mine));
    return reinterpret_cast<Vec>(_mm512_maskz_load_pd(mine, buf.w + k));
  }
#else
  // AVX2: the masks are vectors, the tags ORed into the slots by lane, and the union of the
  // group's kept lanes left-packed through the permutation table.
  [[gnu::always_inline]] void test(const Sources&, std::size_t j, Vec x, Vec y, Vec z, Vec cs, std::size_t,
                                   std::size_t& count) noexcept {
    Mask tagged = first_slots(j), keep{};
    for (std::size_t q = 0; q < Q; ++q) {
      const Mask k = support_of(x, y, z, cs, qx[q], qy[q], qz[q]);
      tagged |= k & query_tag(q);
      keep |= k;
    }
    compact_slots(keep, tagged, buf.idx, count);
  }
  [[gnu::always_inline]] Vec own_weights(std::size_t k, std::int64_t tag, std::size_t& count) const noexcept {
    Mask slots;
    __builtin_memcpy(&slots, buf.idx + k, sizeof slots);
    const Mask mine = (slots & tag) != 0;
    count += left_pack.kept[lane_bits(mine)];
    return select(mine, load(buf.w + k), Vec{});
  }
#endif

  [[gnu::always_inline]] void evaluate(std::size_t n) noexcept {
    for (std::size_t q = 0; q < Q; ++q) {
      Accumulators a = acc[q];  // a local copy, as in QuerySums::evaluate
      std::size_t mine_count = 0;
      for (std::size_t k = 0; k < n; k += lanes) {
        const Vec w = own_weights(k, query_tag(q), mine_count);
        kept_step<Shape, Gradient>(buf.x + k, buf.y + k, buf.z + k, buf.inv + k, w, qx[q], qy[q], qz[q], a);
      }
      acc[q] = a;
      kept[q] += mine_count;
    }
  }
  [[gnu::always_inline]] void flush_if_full(const Sources& src, std::size_t& count) noexcept {
    if (count < batch) return;
    const std::size_t full = count / lanes * lanes;
    buf.gather(src, 0, full);
    evaluate(full);
    buf.move_tail(full, count, false);
  }
  [[gnu::always_inline]] void finish(const Sources& src, Sums* out) noexcept {
    evaluate(buf.gather_padded(src));  // the padding's untagged slots are no query's
    for (std::size_t q = 0; q < Q; ++q) add_lanes<Gradient>(acc[q], kept[q], out[q]);
  }
};
#endif

/// Pass 1 over a query's candidate ranges: the support test of every candidate, the kept ones
/// appended to `sums`' buffer (QuerySums, or on AVX-512 and AVX2 QueryGroupSums for a group),
/// which runs pass 2 whenever that buffer is full.
template <class Sink>
[[gnu::always_inline]] inline void filter_ranges(const Sources& src, const SlotRange* ranges, std::size_t range_count,
                                                 Sink& sums) noexcept {
  std::size_t count = sums.buf.count;
#if KINSPH_PAIR_LANES == 8
  // AVX-512: one loop per range, the last vector's missing lanes masked off at the load (masked
  // loads cost what plain ones do and never fault), so a range costs one loop exit and no
  // separate remainder branch: ranges are short, and their branches are what mispredicts.
  const __m512d two = _mm512_set1_pd(2.0);
  for (std::size_t r = 0; r < range_count; ++r) {
    const std::size_t end = ranges[r].end;
    auto test = [&](std::size_t j, __mmask8 live) {
      const __m512d x = _mm512_maskz_loadu_pd(live, src.x + j), y = _mm512_maskz_loadu_pd(live, src.y + j),
                    z = _mm512_maskz_loadu_pd(live, src.z + j);
      const __m512d cs = _mm512_mask_loadu_pd(two, live, src.cos_support + j);
      sums.test(src, j, x, y, z, cs, live, count);
    };
    std::size_t j = ranges[r].begin;
    for (; j + 4 * lanes <= end; j += 4 * lanes) {  // four vectors per flush test
      test(j, 0xFF);
      test(j + lanes, 0xFF);
      test(j + 2 * lanes, 0xFF);
      test(j + 3 * lanes, 0xFF);
      sums.flush_if_full(src, count);
    }
    for (; j < end; j += lanes) {
      const std::size_t left = end - j;
      test(j, static_cast<__mmask8>(left >= lanes ? 0xFFu : (1u << left) - 1u));
      sums.flush_if_full(src, count);
    }
  }
#elif KINSPH_PAIR_LANES == 4
  // AVX2: the same loop shape, the range's last vector read by masked loads (vmaskmovpd never
  // faults on the lanes it skips and zeroes them: u·0 = 0 is never above cos 2h = 0).
  for (std::size_t r = 0; r < range_count; ++r) {
    const std::size_t end = ranges[r].end;
    auto test = [&](std::size_t j) {
      sums.test(src, j, load(src.x + j), load(src.y + j), load(src.z + j), load(src.cos_support + j), lanes, count);
    };
    std::size_t j = ranges[r].begin;
    for (; j + 4 * lanes <= end; j += 4 * lanes) {  // four vectors per flush test
      test(j);
      test(j + lanes);
      test(j + 2 * lanes);
      test(j + 3 * lanes);
      sums.flush_if_full(src, count);
    }
    for (; j < end; j += lanes) {
      const auto live = reinterpret_cast<__m256i>(Mask{0, 1, 2, 3} < static_cast<long long>(end - j));
      auto masked = [&](const double* p) { return reinterpret_cast<Vec>(_mm256_maskload_pd(p + j, live)); };
      sums.test(src, j, masked(src.x), masked(src.y), masked(src.z), masked(src.cos_support), end - j, count);
      sums.flush_if_full(src, count);
    }
  }
#else
  auto& qs = sums;
  for (std::size_t r = 0; r < range_count; ++r) {
    const std::size_t end = ranges[r].end;
    std::size_t j = ranges[r].begin;
    for (; j + lanes <= end; j += lanes) {
      compact(support_mask(src.x + j, src.y + j, src.z + j, src.cos_support + j, qs.ux, qs.uy, qs.uz), j, qs.buf.idx,
              count);
      qs.flush_if_full(src, count);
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
      compact(support_mask(px, py, pz, pcs, qs.ux, qs.uy, qs.uz), j, qs.buf.idx, count);
      qs.flush_if_full(src, count);
    }
  }
#endif
  sums.buf.count = count;
}

template <class Shape, bool Gradient>
void accumulate(const Sources& src, const SlotRange* ranges, std::size_t range_count, double ux, double uy,
                double uz, Sums& out) noexcept {
  QuerySums<Shape, Gradient> a;
  a.set_query(ux, uy, uz);
  filter_ranges(src, ranges, range_count, a);
  a.finish(src, out);
}

#if KINSPH_PAIR_LANES >= 4
template <class Shape, bool Gradient>
void accumulate_group(const Sources& src, const SlotRange* ranges, std::size_t range_count, const double* u,
                      Sums* out) noexcept {
  QueryGroupSums<Shape, Gradient, group_size> g;
  g.set_queries(u);
  filter_ranges(src, ranges, range_count, g);
  g.finish(src, out);
}
#endif

template <class Shape>
constexpr ShapeFunctions shape_functions() {
#if KINSPH_PAIR_LANES >= 4
  return {&accumulate<Shape, false>, &accumulate<Shape, true>, &accumulate_group<Shape, false>,
          &accumulate_group<Shape, true>};
#else
  // SSE2 takes every query alone: with 2 lanes pass 2 dominates (an earlier form that shared
  // pass 1 between two queries measured 11–13 % slower on SSE2, N = 10³ and 10⁴).
  return {&accumulate<Shape, false>, &accumulate<Shape, true>, nullptr, nullptr};
#endif
}

inline constexpr RangeFunctions functions = {shape_functions<CuspShape>(), shape_functions<SplineShape>(),
                                             shape_functions<WendlandShape>(), shape_functions<WendlandC4Shape>(),
                                             nullptr};
