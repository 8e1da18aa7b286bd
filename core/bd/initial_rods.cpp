#include "core/bd/initial_rods.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/bd/philox.hpp"
#include "core/errors.hpp"

namespace kinsph::bd {

namespace {

constexpr const char* allowed_inits =
    "\"isotropic\", \"fibonacci\", \"nematic-x\", \"nematic-y\", \"nematic-z\", \"aligned-x\", \"aligned-y\", "
    "\"aligned-z\"";

// Uniform on S² (Archimedes: z uniform on [−1, 1], azimuth uniform), from one Philox block per
// rod. The key differs from the dynamics' key (seed) in its high word, so no counter is shared.
void fill_isotropic(RodArrays& r, std::size_t n, std::uint64_t seed) {
  const auto key0 = static_cast<std::uint32_t>(seed);
  const auto key1 = static_cast<std::uint32_t>(seed >> 32) ^ 0x5EEDC0DEu;
  constexpr double two_pow_minus_64 = 0x1p-64;
  for (std::size_t i = 0; i < n; ++i) {
    const auto w = philox4x32_10({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i >> 32), 0u, 0u},
                                 {key0, key1});
    const double u1 = (static_cast<double>((std::uint64_t{w[0]} << 32) | w[1]) + 0.5) * two_pow_minus_64;
    const double u2 = (static_cast<double>((std::uint64_t{w[2]} << 32) | w[3]) + 0.5) * two_pow_minus_64;
    const double zi = 2.0 * u1 - 1.0;
    const double rho = std::sqrt(std::max(0.0, 1.0 - zi * zi));
    const double phi = 2.0 * std::numbers::pi * u2;
    r.x[i] = rho * std::cos(phi);
    r.y[i] = rho * std::sin(phi);
    r.z[i] = zi;
  }
}

// Spherical Fibonacci lattice: equal-area bands in z, golden-angle azimuths.
void fill_fibonacci(RodArrays& r, std::size_t n) {
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double zi = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
    const double rho = std::sqrt(std::max(0.0, 1.0 - zi * zi));
    const double phi = golden_angle * static_cast<double>(i);
    r.x[i] = rho * std::cos(phi);
    r.y[i] = rho * std::sin(phi);
    r.z[i] = zi;
  }
}

int axis_of(const std::string& init, const std::string& prefix) {
  if (init.size() != prefix.size() + 1 || init.compare(0, prefix.size(), prefix) != 0) return -1;
  const char a = init.back();
  return a == 'x' ? 0 : a == 'y' ? 1 : a == 'z' ? 2 : -1;
}

}  // namespace

RodArrays initial_rods(const std::string& init, std::size_t n, double U, std::uint64_t seed) {
  RodArrays r;
  r.x.assign(n, 0.0);
  r.y.assign(n, 0.0);
  r.z.assign(n, 0.0);
  if (init == "isotropic") {
    fill_isotropic(r, n, seed);
  } else if (init == "fibonacci") {
    fill_fibonacci(r, n);
  } else if (const int a = axis_of(init, "aligned-"); a >= 0) {
    AlignedVector<double>* c[3] = {&r.x, &r.y, &r.z};
    c[a]->assign(n, 1.0);
  } else if (const int b = axis_of(init, "nematic-"); b >= 0) {
    (void)U;
    throw_invalid("init", init, "(rest-nematic samples are not available yet) " + std::string(allowed_inits));
  } else {
    throw_invalid("init", init, allowed_inits);
  }
  return r;
}

}  // namespace kinsph::bd
