#pragma once
// The test matrix of the search tests: distributions × sizes × width laws.
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "tests/test_search_support.hpp"

namespace kinsph::test {

enum class Dist { uniform, fibonacci, watson50, watson500 };
enum class Widths { constant, varying };

inline const char* name(Dist d) {
  switch (d) {
    case Dist::uniform: return "uniform";
    case Dist::fibonacci: return "fibonacci";
    case Dist::watson50: return "watson50";
    case Dist::watson500: return "watson500";
  }
  return "?";
}
inline const char* name(Widths w) { return w == Widths::constant ? "constant" : "varying"; }

// Watson's peak density over the isotropic one is ≈ 2κ for large κ; widths shrink by its root
// so that pair lists stay near ~60 per particle even in the sharpest cluster.
inline double peak_density_ratio(Dist d) {
  return d == Dist::watson50 ? 100.0 : d == Dist::watson500 ? 1000.0 : 1.0;
}

inline ParticleStore make_state(Dist d, std::size_t n, std::uint64_t seed) {
  switch (d) {
    case Dist::uniform: return uniform_random(n, seed);
    case Dist::fibonacci: return fibonacci(n);
    case Dist::watson50: return watson(n, 50.0, Eigen::Vector3d(1.0, 2.0, 2.0), seed);
    case Dist::watson500: return watson(n, 500.0, Eigen::Vector3d::UnitZ(), seed);
  }
  return {};
}

/// constant: one width giving ~60 pairs at the peak density (clamped to π/4).
/// varying: a factor 50 between widths: every 37th particle at 50 h_s, the rest log-uniform in
/// [h_s, 50^0.3 h_s], with h_s ≤ π/200 so the wide ones reach π/4 for the smaller N.
inline void set_widths(ParticleStore& s, Dist d, Widths w, std::uint64_t seed) {
  const double hmax = std::numbers::pi / 4.0;
  const double n = static_cast<double>(std::max<std::size_t>(1, s.size()));
  const double h_peak = std::min(hmax, std::sqrt(30.0 / (n * peak_density_ratio(d))));
  if (w == Widths::constant) {
    s.set_uniform_width(h_peak);
    return;
  }
  const double hs = std::min(hmax / 50.0, h_peak);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> unif(0.0, 0.3);
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double e = (j % 37 == 0) ? 1.0 : unif(rng);
    s.set_width(j, std::min(hmax, hs * std::pow(50.0, e)));
  }
}

}  // namespace kinsph::test
