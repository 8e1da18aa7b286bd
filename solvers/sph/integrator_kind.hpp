#pragma once
#include <string_view>

#include "kinsph/core/name_table.hpp"

namespace kinsph {

/// Time integrators of the SPH driver. Orders (global, in dt): Euler 1, Heun 2, RK4 4;
/// `adaptive` is Bogacki–Shampine 3(2) with local error control (order 3, FSAL); `rkc` is the
/// second-order Runge–Kutta–Chebyshev method (order 2) at a fixed step, with as many stages as the
/// step needs for stability (solvers/sph/chebyshev_stages.hpp).
enum class IntegratorKind { euler, heun, rk4, adaptive, rkc };

inline constexpr NameTable<IntegratorKind, 5> integrator_names{
    "integrator",
    {{{IntegratorKind::euler, "euler"}, {IntegratorKind::heun, "heun"}, {IntegratorKind::rk4, "rk4"},
      {IntegratorKind::adaptive, "adaptive"}, {IntegratorKind::rkc, "rkc"}}}};

IntegratorKind parse_integrator_kind(std::string_view name);  // InvalidArgument("integrator")
const char* to_string(IntegratorKind kind);
/// Order of accuracy in dt of the global error.
int order_of(IntegratorKind kind);
/// Half-width of the real-axis stability interval of the method (|1 + z + …| ≤ 1 for z ∈ [−r, 0]).
double real_stability_limit(IntegratorKind kind);

}  // namespace kinsph
