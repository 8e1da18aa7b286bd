#include "kinsph/solvers/accuracy/resolution.hpp"

#include <cstdio>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/bd_resolution.hpp"
#include "kinsph/solvers/accuracy/spectral_resolution.hpp"
#include "kinsph/solvers/accuracy/sph_resolution.hpp"

namespace kinsph {

namespace {

std::string format(const char* pattern, auto... values) {
  char line[400];
  std::snprintf(line, sizeof line, pattern, values...);
  return line;
}

}  // namespace

Resolution choose_resolution(Method method, const DoiModel& model, double t_end, double target_rms_error,
                             const PilotProgress& progress, SphPresetForm sph_form) {
  Resolution r;
  r.method = method;
  switch (method) {
    case Method::bd: {
      const BdChoice c = choose_bd_resolution(model, t_end, target_rms_error);
      r.bd = c.options;
      r.predicted_rms_error = c.predicted_rms_error;
      r.description = format(
          "accuracy %g: bd N = %zu, dt = %.3g (predicted RMS <uu> error %.2g; pilot C_s = %.3g, A = %.3g, rate %.3g, "
          "%.2f s)",
          target_rms_error, c.options.N, c.options.dt, c.predicted_rms_error, c.statistical_constant, c.amplification,
          c.rate,
          c.pilot_seconds);
      return r;
    }
    case Method::spectral: {
      const SpectralChoice c = choose_spectral_resolution(model, t_end, target_rms_error, progress);
      r.spectral = c.options;
      r.predicted_rms_error = c.estimated_rms_error;
      r.description = format(
          "accuracy %g: spectral L = %d, tol = %.2g (RMS <uu> difference to L + 4: %.2g; pilot %.2f s)",
          target_rms_error, c.options.L, c.options.tol, c.estimated_rms_error, c.pilot_seconds);
      return r;
    }
    case Method::sph: {
      const SphChoice c = choose_sph_resolution(model, t_end, target_rms_error, progress, sph_form);
      r.sph = c.options;
      r.sph_pair = c.pair;
      r.sph_step_scale = c.step_scale;
      r.predicted_rms_error = c.predicted_rms_error;
      const SphOptions& o = c.options;
      // The single run's step is fixed (RKC2 at sph_preset_step), the pair's follows the widths.
      const std::string step = o.auto_step ? format("dt auto x %g%s", o.step_safety, c.pair ? " in equal steps" : "")
                                           : format("dt %.4g", o.dt);
      r.description = format(
          "accuracy %g: sph %sN = %zu%s, H = %.3g, %s kernel, %s widths, %s pilot, %s, %s, %s start "
          "(predicted RMS <uu> error %.2g; pilot to %sN = %zu, rate %.2f, %.2f s)",
          target_rms_error, c.pair ? "pair " : "", o.N, c.pair ? (" and " + std::to_string(2 * o.N)).c_str() : "", o.H,
          to_string(o.kernel), to_string(o.width), to_string(o.pilot), to_string(o.integrator), step.c_str(),
          o.init.c_str(), c.predicted_rms_error, c.pair ? "the pair at " : "", c.pilot_largest_N, c.rate, c.pilot_seconds);
      return r;
    }
  }
  throw_invalid("method", static_cast<int>(method), "sph, spectral or bd");
}

std::unique_ptr<Solver> make_solver(const Resolution& r, const DoiModel& model) {
  switch (r.method) {
    case Method::bd: return std::make_unique<BrownianSolver>(model, r.bd);
    case Method::spectral: return std::make_unique<SpectralSolver>(model, r.spectral);
    case Method::sph: {
      SphChoice c;
      c.options = r.sph;
      c.pair = r.sph_pair;
      return make_sph_solver(model, c);
    }
  }
  throw_invalid("method", static_cast<int>(r.method), "sph, spectral or bd");
}

}  // namespace kinsph
