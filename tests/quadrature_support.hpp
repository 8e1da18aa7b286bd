#pragma once
// An independent quadrature for tests: adaptive Gauss–Kronrod (7, 15). A panel is accepted when
// |K15 − G7| ≤ abs_tol (halved per split) or when that difference is down to rounding (≤ 64 eps
// of the panel's ∫|f|), else bisected. |K15 − G7| estimates the G7 error; K15 (exact to degree
// 22) is far more accurate than that on smooth integrands.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

namespace kinsph_test {

inline double gauss_kronrod(const std::function<double(double)>& f, double a, double b, double abs_tol, int depth = 0) {
  static constexpr std::array<double, 8> x{0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                         0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                         0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                         0.207784955007898467600689403773245, 0.0};
  static constexpr std::array<double, 8> wk{0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  static constexpr std::array<double, 4> wg{0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                            0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
  const double c = 0.5 * (a + b), r = 0.5 * (b - a);
  const double fc = f(c);
  double k = wk[7] * fc, g = wg[3] * fc, k_abs = wk[7] * std::abs(fc);
  for (int i = 0; i < 7; ++i) {
    const double f1 = f(c - r * x[i]), f2 = f(c + r * x[i]);
    k += wk[i] * (f1 + f2);
    k_abs += wk[i] * (std::abs(f1) + std::abs(f2));
    if (i % 2 == 1) g += wg[i / 2] * (f1 + f2);
  }
  k *= r;
  g *= r;
  k_abs *= r;
  if (std::abs(k - g) <= std::max(abs_tol, 64 * std::numeric_limits<double>::epsilon() * k_abs) || depth >= 40) return k;
  return gauss_kronrod(f, a, c, 0.5 * abs_tol, depth + 1) + gauss_kronrod(f, c, b, 0.5 * abs_tol, depth + 1);
}

}  // namespace kinsph_test
