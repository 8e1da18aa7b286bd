#include "kinsph/solvers/sph/sph_options.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "kinsph/core/errors.hpp"

namespace kinsph {

WidthMode parse_width_mode(std::string_view name) { return width_names.parse(name); }
const char* to_string(WidthMode mode) { return width_names.name(mode); }
MeanFieldSource parse_mean_field(std::string_view name) { return mean_field_names.parse(name); }
const char* to_string(MeanFieldSource source) { return mean_field_names.name(source); }
PilotWidths parse_pilot_widths(std::string_view name) { return pilot_names.parse(name); }
const char* to_string(PilotWidths pilot) { return pilot_names.name(pilot); }

void SphOptions::validate() const {
  constexpr double h_max = std::numbers::pi / 4;
  if (N < 1 || N > (std::size_t{1} << 31)) throw_invalid("N", N, "an integer in [1, 2^31]");
  if (!(H > 0.0 && H <= h_max)) throw_invalid("H", H, "a number in (0, pi/4 = 0.7853981633974483]");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw_invalid("dt", dt, "a finite number > 0");
  if (!(step_safety > 0.0 && step_safety <= 1.0)) throw_invalid("step_safety", step_safety, "a number in (0, 1]");
  if (step_multiple > (1u << 20)) throw_invalid("step_multiple", step_multiple, "an integer in [0, 2^20]");
  if (!(tol > 0.0) || !std::isfinite(tol)) throw_invalid("tol", tol, "a finite number > 0");
  if (!(source_cap == 0.0 || (source_cap >= 1.0 && std::isfinite(source_cap))))
    throw_invalid("source_cap", source_cap, "0 (off) or a neighbour count >= 1");
  if (source_cap > 0.0) {
    if (width != WidthMode::fixed)
      throw_invalid("source_cap", source_cap, "0 with adaptive widths (merging needs one fixed width)");
    // The cusp's slope does not vanish at its centre: a particle would be pushed off the merged
    // source it belongs to, by a force whose direction is set by its run, not by ψ.
    if (kernel == KernelKind::cusp)
      throw_invalid("source_cap", source_cap, "0 with the cusp kernel (merging needs a kernel smooth at its centre: spline, wendland, wendland-c4)");
    // The runs are rebuilt at every evaluation, so the right-hand side jumps by the merge's own
    // error between stages: an error-controlled step would chase those jumps.
    if (integrator == IntegratorKind::adaptive)
      throw_invalid("source_cap", source_cap, "0 with --integrator adaptive (a fixed-step integrator)");
  }
  // Its stages, not its step, follow the widths: a step bound to the widths would make it Euler's
  // at s stages' cost.
  if (integrator == IntegratorKind::rkc && auto_step)
    throw_invalid("dt", "auto", "a fixed step with --integrator rkc (the stages follow the stable step)");
  if (is_aligned(parse_initial_state(init)))
    throw_invalid("init", init, "for SPH one of " + initial_state_names.allowed_if([](InitialState s) { return !is_aligned(s); }, ", ") +
                                    " (an aligned state is a delta, with no kernel density)");
}

}  // namespace kinsph
