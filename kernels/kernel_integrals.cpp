#include "kinsph/kernels/kernel_integrals.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "kinsph/core/errors.hpp"

// Derivation (θ from the kernel's centre n, φ the azimuth about n, dA = sinθ dθ dφ).
//
// Every moment needed is ∫ K f(cosθ) dA for a polynomial f, and the azimuth contributes 2π
// (or a known factor for the transverse components). Write f(cosθ) sinθ as a sum of sin(ωθ),
// ω ∈ {1, 3, 5}, using sin³θ = (3 sinθ − sin3θ)/4, sin⁵θ = (10 sinθ − 5 sin3θ + sin5θ)/16,
// cos²θ sinθ = (sinθ + sin3θ)/4, cos⁴θ sinθ = (2 sinθ + 3 sin3θ + sin5θ)/16,
// P₄(cosθ) sinθ = (−sinθ − (15/2) sin3θ + (35/2) sin5θ)/64.
//
// Cusp and spline (θ = h x, K piecewise cubic in x on [0, 2]):
//   ∫_0^{2h} K(θ/h) sin(ωθ) dθ = h G(ωh),  G(b) = ∫_0^2 K(x) sin(bx) dx.
// Closed form: integrating by parts four times (P''' is constant on each piece),
//   ∫ P sin(bx) dx = −P cos(bx)/b + P' sin(bx)/b² + P'' cos(bx)/b³ − P''' sin(bx)/b⁴,
// summed over the pieces' ends. For the cusp (1 − x/2)³ this is G(b) = 1/b − 3/(2b³) + 3 sin 2b/(4b⁴).
// These terms are O(b⁻³) while G = O(b), and a weight whose sin-combination vanishes to order
// θ^(2m+1) cancels further, so the relative loss grows like h^-(2m+4) (h⁻⁸ for sin⁵θ).
// Series: sin(ωhx) = Σ_k (−1)^k (ωhx)^(2k+1)/(2k+1)!, so for a weight Σ_ω a_ω sin(ωθ)
//   ∫ K(θ/h) Σ a_ω sin(ωθ) dθ = h Σ_k (−1)^k C_k h^(2k+1) M_(2k+1) / (2k+1)!,
//   C_k = Σ_ω a_ω ω^(2k+1) (the vanishing leading C_k are exactly 0 in floating point: small
//   integers), M_m = ∫_0^2 K(x) x^m dx in closed form without cancellation:
//   cusp:   M_m = 6·2^(m+1) / ((m+1)(m+2)(m+3)(m+4))               (a Beta integral),
//   spline: M_m = (m²/4 + 5m/2 + 33/4)/((m+1)(m+3)(m+4)) + J_(3,m)/4,
//           J_(n,m) = ∫_1^2 (2−x)^n x^m dx = (1 + m J_(n+1,m−1))/(n+1), J_(n,0) = 1/(n+1)  (positive terms).
// The series converges for all h, but its terms grow like (10h)^m/m!, so it is used only for
// h < kernel_series_switch_width = 0.8: measured against 32-digit quadrature, the series holds
// ≲ 2e-15 relative below it and the closed form ≲ 1.3e-14 above it (the closed form is still
// 3e-13 off for ⟨sin⁴θ⟩ at h = 0.5, the series 1e-12 off for ⟨P₄⟩ at h = π/2).
//
// Wendland (chord c = 2 sin(θ/2) = q sin h): on the sphere cosθ = 1 − c²/2, so dA = c dc dφ and
// with y = c² = q² sin²h, cosθ = 1 − y/2, sin²θ = y − y²/4:
//   ∫ K f(cosθ) dA = 2π sin²h Σ_j f_j sin^(2j)h M^W_(2j+1),  f(1 − y/2) = Σ_j f_j y^j,
//   M^W_m = ∫_0^2 (1 − q/2)⁴(1 + 2q) q^m dq = 24·2^(m+1) m!/(m+5)! · (1 + 4(m+1)/(m+6)),
// so A = 2π sin²h M^W_1 = (4π/7) sin²h, and every moment is a short polynomial in sin²h.
// Wendland C4, K = (1 − q/2)⁶(1 + 3q + 35q²/12), by the same Beta integrals:
//   M^W4_m = 720·2^(m+1) m!/(m+7)! · (1 + 6(m+1)/(m+8) + (35/3)(m+1)(m+2)/((m+8)(m+9))),
// A = (4π/9) sin²h.
//
// Fourth-moment coefficients from the components in the frame (n, e1, e2):
//   T_nnnn = a + 6b + 3c = μ4,  T_nn11 = b + c = ⟨cos²θ sin²θ⟩/2,  T_1111 = 3c = (3/8)⟨sin⁴θ⟩,
// hence c = ⟨sin⁴θ⟩/8, b = ⟨sin²θ (4 − 5 sin²θ)⟩/8, a = ⟨P₄(cosθ)⟩; each is integrated from its
// own weight so that none is formed by subtracting nearly equal numbers.

namespace kinsph {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

void check_width(double h) {
  if (!(h > 0.0 && h <= 0.5 * std::numbers::pi)) throw_invalid("h", h, "0 < h <= pi/2");
}

// A weight f(cosθ) sinθ = a1 sinθ + a3 sin3θ + a5 sin5θ.
struct SineWeight {
  double a1, a3, a5;
};
constexpr SineWeight weight_one{1.0, 0.0, 0.0};                             // 1
constexpr SineWeight weight_cos2{0.25, 0.25, 0.0};                          // cos²θ
constexpr SineWeight weight_sin2{0.75, -0.25, 0.0};                         // sin²θ
constexpr SineWeight weight_cos4{0.125, 0.1875, 0.0625};                    // cos⁴θ
constexpr SineWeight weight_p4{-1.0 / 64, -7.5 / 64, 17.5 / 64};            // P₄(cosθ)
constexpr SineWeight weight_b{-2.0 / 128, 9.0 / 128, -5.0 / 128};           // sin²θ(4 − 5 sin²θ)/8
constexpr SineWeight weight_c{10.0 / 128, -5.0 / 128, 1.0 / 128};           // sin⁴θ/8

struct CubicPiece {
  double lo, hi;
  double c0, c1, c2, c3;  // P(x) = c0 + c1 x + c2 x² + c3 x³
};
constexpr CubicPiece cusp_pieces[] = {{0.0, 2.0, 1.0, -1.5, 0.75, -0.125}};
constexpr CubicPiece spline_pieces[] = {{0.0, 1.0, 1.0, 0.0, -1.5, 0.75},
                                        {1.0, 2.0, 2.0, -3.0, 1.5, -0.25}};

// ∫ P(x) sin(bx) dx at x (antiderivative by four integrations by parts).
double sine_antiderivative(const CubicPiece& p, double b, double x) {
  const double p0 = p.c0 + x * (p.c1 + x * (p.c2 + x * p.c3));
  const double p1 = p.c1 + x * (2.0 * p.c2 + 3.0 * x * p.c3);
  const double p2 = 2.0 * p.c2 + 6.0 * x * p.c3;
  const double p3 = 6.0 * p.c3;
  const double s = std::sin(b * x), co = std::cos(b * x);
  const double ib = 1.0 / b;
  return ib * (-p0 * co + ib * (p1 * s + ib * (p2 * co - ib * p3 * s)));
}

template <std::size_t N>
double sine_transform(const CubicPiece (&pieces)[N], double b) {
  double g = 0.0;
  for (const auto& p : pieces) g += sine_antiderivative(p, b, p.hi) - sine_antiderivative(p, b, p.lo);
  return g;
}

double cusp_power_moment(int m) {
  const double d = m;
  return 6.0 * std::ldexp(1.0, m + 1) / ((d + 1) * (d + 2) * (d + 3) * (d + 4));
}

double spline_power_moment(int m) {
  const double d = m;
  const double inner = (0.25 * d * d + 2.5 * d + 8.25) / ((d + 1) * (d + 3) * (d + 4));
  double j = 1.0 / (4.0 + d);  // J_(3+m, 0)
  for (int k = 1; k <= m; ++k) j = (1.0 + k * j) / (4.0 + d - k);
  return inner + 0.25 * j;
}

constexpr int max_series_terms = 80;
using OddMoments = std::array<double, max_series_terms>;  // M_(2k+1), k = 0..79

template <class PowerMoment>
OddMoments odd_moment_table(PowerMoment power_moment) {
  OddMoments t{};
  for (int k = 0; k < max_series_terms; ++k) t[k] = power_moment(2 * k + 1);
  return t;
}

const OddMoments& odd_moments(KernelKind kind) {
  static const OddMoments cusp = odd_moment_table(cusp_power_moment);
  static const OddMoments spline = odd_moment_table(spline_power_moment);
  return kind == KernelKind::cusp ? cusp : spline;
}

// ∫_0^{2h} K(θ/h) w(θ) dθ for each weight, from the three sine transforms G(h), G(3h), G(5h).
template <std::size_t W>
std::array<double, W> closed_integrals(KernelKind kind, const std::array<SineWeight, W>& weights, double h) {
  const auto transform = [&](double b) {
    return kind == KernelKind::cusp ? sine_transform(cusp_pieces, b) : sine_transform(spline_pieces, b);
  };
  bool need3 = false, need5 = false;
  for (const auto& w : weights) {
    need3 = need3 || w.a3 != 0.0;
    need5 = need5 || w.a5 != 0.0;
  }
  const double g1 = transform(h), g3 = need3 ? transform(3 * h) : 0.0, g5 = need5 ? transform(5 * h) : 0.0;
  std::array<double, W> out{};
  for (std::size_t i = 0; i < W; ++i) out[i] = h * (weights[i].a1 * g1 + weights[i].a3 * g3 + weights[i].a5 * g5);
  return out;
}

// The same by the power series, all weights in one pass over k.
template <std::size_t W>
std::array<double, W> series_integrals(KernelKind kind, const std::array<SineWeight, W>& weights, double h) {
  const OddMoments& moments = odd_moments(kind);
  const double h2 = h * h;
  double term = h;                // h^(2k+1)/(2k+1)!
  double pow3 = 3.0, pow5 = 5.0;  // ω^(2k+1)
  std::array<double, W> sum{};
  for (int k = 0; k < max_series_terms; ++k) {
    const double scale = (k % 2 == 0 ? term : -term) * moments[k];
    bool converged = k >= 3;
    for (std::size_t i = 0; i < W; ++i) {
      const SineWeight& w = weights[i];
      sum[i] += (w.a1 + w.a3 * pow3 + w.a5 * pow5) * scale;
      // C_k can vanish for small k, so convergence is judged on the bound Σ|a_ω| ω^(2k+1).
      const double bound = std::abs(scale) * (std::abs(w.a1) + std::abs(w.a3) * pow3 + std::abs(w.a5) * pow5);
      converged = converged && bound <= 1e-18 * std::abs(sum[i]);
    }
    if (converged) break;
    term *= h2 / ((2.0 * k + 2) * (2.0 * k + 3));
    pow3 *= 9.0;
    pow5 *= 25.0;
  }
  for (double& x : sum) x *= h;
  return sum;
}

// ∫_0^{2h} K(θ/h) w(θ) dθ for the cusp or spline kernel, for each weight.
template <std::size_t W>
std::array<double, W> polar_integrals(KernelKind kind, const std::array<SineWeight, W>& weights, double h) {
  return h < kernel_series_switch_width ? series_integrals(kind, weights, h) : closed_integrals(kind, weights, h);
}

double wendland_power_moment(KernelKind kind, int m) {
  const double d = m;
  if (kind == KernelKind::wendland_c4) {
    // 720·2^(m+1) m!/(m+7)! (1 + 6(m+1)/(m+8) + (35/3)(m+1)(m+2)/((m+8)(m+9)))
    const double beta = 720.0 / ((d + 1) * (d + 2) * (d + 3) * (d + 4) * (d + 5) * (d + 6) * (d + 7));
    return std::ldexp(beta, m + 1) *
           (1.0 + 6.0 * (d + 1) / (d + 8) + (35.0 / 3.0) * (d + 1) * (d + 2) / ((d + 8) * (d + 9)));
  }
  // 24·2^(m+1) m!/(m+5)! (1 + 4(m+1)/(m+6))
  const double beta = 24.0 / ((d + 1) * (d + 2) * (d + 3) * (d + 4) * (d + 5));
  return std::ldexp(beta, m + 1) * (1.0 + 4.0 * (d + 1) / (d + 6));
}

// The odd power moments M_1, M_3, …, M_9 that the averages below use, per Wendland kernel: the
// same numbers as wendland_power_moment, computed once. Adaptive widths take every particle's
// moments at every evaluation, and recomputing these (two ldexp calls each) there took 18 % of a
// tumbling run's samples at N = 2000, all on the calling thread (perf).
constexpr std::size_t wendland_table_terms = 5;
using WendlandOddMoments = std::array<double, wendland_table_terms>;
const WendlandOddMoments& wendland_odd_moments(KernelKind kind) {
  static const auto table = [](KernelKind k) {
    WendlandOddMoments t{};
    for (std::size_t j = 0; j < wendland_table_terms; ++j) t[j] = wendland_power_moment(k, 2 * static_cast<int>(j) + 1);
    return t;
  };
  static const WendlandOddMoments c2 = table(KernelKind::wendland), c4 = table(KernelKind::wendland_c4);
  return kind == KernelKind::wendland_c4 ? c4 : c2;
}

// ⟨f⟩ for a Wendland kernel, f given by its coefficients in y = chord².
template <std::size_t N>
double wendland_average(KernelKind kind, const double (&f)[N], double s2) {
  static_assert(N <= wendland_table_terms);
  const WendlandOddMoments& moment = wendland_odd_moments(kind);
  double sum = 0.0, sj = 1.0;
  for (std::size_t j = 0; j < N; ++j, sj *= s2) sum += f[j] * sj * moment[j];
  return sum / moment[0];
}

double wendland_normalisation(KernelKind kind, double s2) { return two_pi * s2 * wendland_odd_moments(kind)[0]; }

KernelMoments wendland_moments(KernelKind kind, double h) {
  const double s = std::sin(h), s2 = s * s;
  // f(cosθ) as polynomials in y, cosθ = 1 − y/2, sin²θ = y − y²/4.
  constexpr double cos2[] = {1.0, -1.0, 0.25};
  constexpr double sin2[] = {0.0, 1.0, -0.25};
  constexpr double cos4[] = {1.0, -2.0, 1.5, -0.5, 0.0625};
  constexpr double p4[] = {1.0, -5.0, 45.0 / 8, -35.0 / 16, 35.0 / 128};
  constexpr double b[] = {0.0, 0.5, -0.75, 5.0 / 16, -5.0 / 128};
  constexpr double c[] = {0.0, 0.0, 0.125, -0.0625, 1.0 / 128};
  KernelMoments m{};
  m.normalisation = wendland_normalisation(kind, s2);
  m.alpha = wendland_average(kind, cos2, s2);
  m.beta = 0.5 * wendland_average(kind, sin2, s2);
  m.mu4 = wendland_average(kind, cos4, s2);
  m.fourth = {wendland_average(kind, p4, s2), wendland_average(kind, b, s2), wendland_average(kind, c, s2)};
  return m;
}

KernelMoments polar_moments(KernelKind kind, double h) {
  static constexpr std::array<SineWeight, 7> weights{weight_one, weight_cos2, weight_sin2, weight_cos4,
                                                     weight_p4,  weight_b,    weight_c};
  const std::array<double, 7> v = polar_integrals(kind, weights, h);
  const double mass = v[0];
  KernelMoments m{};
  m.normalisation = two_pi * mass;
  m.alpha = v[1] / mass;
  m.beta = 0.5 * v[2] / mass;
  m.mu4 = v[3] / mass;
  m.fourth = {v[4] / mass, v[5] / mass, v[6] / mass};
  return m;
}

SecondMoments polar_second_moments(KernelKind kind, double h) {
  static constexpr std::array<SineWeight, 3> weights{weight_one, weight_cos2, weight_sin2};
  const std::array<double, 3> v = polar_integrals(kind, weights, h);
  return {v[1] / v[0], 0.5 * v[2] / v[0]};
}

}  // namespace

SecondMoments kernel_second_moments(KernelKind kind, double h) {
  check_width(h);
  if (is_chordal(kind)) {
    const KernelMoments m = wendland_moments(kind, h);
    return {m.alpha, m.beta};
  }
  return polar_second_moments(kind, h);
}

KernelMoments kernel_moments(KernelKind kind, double h) {
  check_width(h);
  return is_chordal(kind) ? wendland_moments(kind, h) : polar_moments(kind, h);
}

double kernel_normalisation(KernelKind kind, double h) {
  check_width(h);
  if (is_chordal(kind)) {
    const double s = std::sin(h);
    return wendland_normalisation(kind, s * s);
  }
  return two_pi * polar_integrals(kind, std::array<SineWeight, 1>{weight_one}, h)[0];
}

double kernel_second_moment(KernelKind kind, double h) { return kernel_second_moments(kind, h).alpha; }
double kernel_transverse_second_moment(KernelKind kind, double h) { return kernel_second_moments(kind, h).beta; }
double kernel_fourth_moment(KernelKind kind, double h) { return kernel_moments(kind, h).mu4; }
AxisymmetricFourthMoment kernel_fourth_moment_coefficients(KernelKind kind, double h) {
  return kernel_moments(kind, h).fourth;
}

FourthMoment axisymmetric_fourth_moment(const AxisymmetricFourthMoment& k, const Eigen::Vector3d& n) {
  FourthMoment t;
  const auto d = [](int i, int j) { return i == j ? 1.0 : 0.0; };
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        for (int e = 0; e < 3; ++e) {
          const double sym_dnn = d(a, b) * n[c] * n[e] + d(a, c) * n[b] * n[e] + d(a, e) * n[b] * n[c] +
                                 d(b, c) * n[a] * n[e] + d(b, e) * n[a] * n[c] + d(c, e) * n[a] * n[b];
          const double sym_dd = d(a, b) * d(c, e) + d(a, c) * d(b, e) + d(a, e) * d(b, c);
          t(3 * a + b, 3 * c + e) = k.a * n[a] * n[b] * n[c] * n[e] + k.b * sym_dnn + k.c * sym_dd;
        }
  return t;
}

}  // namespace kinsph
