#include "kinsph/solvers/sph/integrator_kind.hpp"

#include <string>

#include "kinsph/core/errors.hpp"

namespace kinsph {

IntegratorKind parse_integrator_kind(std::string_view name) { return integrator_names.parse(name); }
const char* to_string(IntegratorKind kind) { return integrator_names.name(kind); }

int order_of(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::euler: return 1;
    case IntegratorKind::heun: return 2;
    case IntegratorKind::rk4: return 4;
    case IntegratorKind::adaptive: return 3;
    case IntegratorKind::rkc: return 2;
  }
  return 0;
}

double real_stability_limit(IntegratorKind kind) {
  // Real-axis extent of the stability regions of the explicit Runge–Kutta polynomials:
  // 1+z (2), 1+z+z²/2 (2), the RK4 quartic (2.7853), Bogacki–Shampine's cubic (2.5127).
  switch (kind) {
    case IntegratorKind::euler: return 2.0;
    case IntegratorKind::heun: return 2.0;
    case IntegratorKind::rk4: return 2.785293563405282;
    case IntegratorKind::adaptive: return 2.512745326618;
    case IntegratorKind::rkc: return 53.0 / 27.0;  // two stages, (1 + w0)/w0 at w0 = 27/26; s stages reach ≈ 0.653 s²
  }
  return 2.0;
}

}  // namespace kinsph
