#include "kinsph/solvers/accuracy/sph_resolution.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/bd_error_model.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

namespace kinsph {

namespace {

// What the two presets share: the Wendland kernel, adaptive widths from the Bingham pilot at K
// neighbours, the Fibonacci start.
SphOptions preset_widths(std::size_t N, double neighbours) {
  SphOptions o;
  o.N = N;
  o.H = std::min(std::numbers::pi / 4, std::sqrt(neighbours / (2.0 * static_cast<double>(N))));
  o.width = WidthMode::adaptive;
  o.pilot = PilotWidths::bingham;
  o.kernel = KernelKind::wendland;
  o.init = "fibonacci";  // the deterministic isotropic start: no sampling noise in ⟨uu⟩(0)
  return o;
}

}  // namespace

double sph_step_rate(const DoiModel& model, double t_end) { return bd_time_error_rate(model, t_end); }

double sph_preset_step(std::size_t N, double rate, double scale) {
  if (!(rate > 0.0) || !std::isfinite(rate)) throw_invalid("rate", rate, "a finite number > 0");
  if (!(scale > 0.0) || !std::isfinite(scale)) throw_invalid("scale", scale, "a finite number > 0");
  constexpr double interval = accuracy_sample_every;  // the steps land on the error's samples
  const double largest = scale / (rate * std::sqrt(static_cast<double>(N) / 1000.0));
  return interval / std::ceil(interval / largest * (1.0 - 1e-12));
}

double sph_effective_step_scale(std::size_t N, double rate, double dt) {
  return rate * dt * std::sqrt(static_cast<double>(N) / 1000.0);
}

double sph_probed_step_scale(double scale, double effective_scale, double step_error, double first_difference) {
  // RKC2's error ∝ θ², from the θ the probe ran at; never past the nominal scale.
  const double allowed = sph_step_share * first_difference;
  const double factor = step_error > 0.0 ? std::max(0.125, std::sqrt(allowed / step_error)) : HUGE_VAL;
  return std::min(scale, effective_scale * factor);
}

double sph_step_scale_from_probe(std::size_t N0, double rate, double scale, const std::vector<Eigen::Matrix3d>& at,
                                 const std::vector<Eigen::Matrix3d>& halved, const std::vector<Eigen::Matrix3d>& next) {
  // 2·RMS‖X(dt) − X(dt/2)‖ bounds X(dt)'s step error for any order ≥ 1.
  return sph_probed_step_scale(scale, sph_effective_step_scale(N0, rate, sph_preset_step(N0, rate, scale)),
                               2.0 * rms_uu_error(at, halved), rms_uu_error(at, next));
}

SphOptions sph_preset_options(std::size_t N, double rate, double scale) {
  SphOptions o = preset_widths(N, sph_preset_neighbours);
  // RKC2: its stages, not its step, follow the widths' stable step (∝ h_min²), so the step is
  // the accuracy's; at dt ∝ N^(−½) its O(dt²) error falls with N as the smoothing bias does.
  o.integrator = IntegratorKind::rkc;
  o.auto_step = false;
  o.dt = sph_preset_step(N, rate, scale);
  return o;
}

SphOptions sph_pair_preset_options(std::size_t N) {
  SphOptions o = preset_widths(N, sph_pair_neighbours);
  // Euler: its O(dt) error at dt ∝ h² is a term in 1/N, which the pair cancels with the bias.
  o.integrator = IntegratorKind::euler;
  o.auto_step = true;  // `--dt auto`: the default share of the stable step, before every step
  o.step_multiple = 1;
  return o;
}

std::unique_ptr<Solver> make_sph_solver(const DoiModel& model, const SphChoice& choice) {
  std::unique_ptr<Solver> solver;
  if (choice.pair) solver = std::make_unique<ExtrapolatedSphSolver>(model, choice.options);
  else solver = std::make_unique<SphSolver>(model, choice.options);
  set_sph_warnings(*solver, {});
  return solver;
}

double sph_finest_error(double last_difference, double rate) {
  return last_difference * std::pow(2.0, -rate) / (1 - std::pow(2.0, -rate));
}

namespace {

// What differs between the single-run preset and the pair preset: the part that does not fall
// with N, the pilot's cap, and whether a level (and the choice) is one run or a pair.
struct PilotPlan {
  double floor;
  std::size_t max_pilot;
  bool pair;
};

SphChoice choice_at(std::size_t N, bool pair, double step_rate, double step_scale) {
  SphChoice c;
  c.options = pair ? sph_pair_preset_options(N) : sph_preset_options(N, step_rate, step_scale);
  c.pair = pair;
  c.step_scale = step_scale;
  return c;
}

// The pilot of docs/accuracy.md on levels N₀·2^k, each the configuration the choice would run at
// that N (a pair's level: the pair as it runs, multiples 1 and 2; a chain sharing runs, N₀·2^k at
// multiple 2^k, would give every pair the step counts of the coarsest run's rounding, finer than
// the chosen pair's where the output interval bounds the steps).
SphChoice choose_by_pilot(const DoiModel& model, double t_end, double target_rms_error, const PilotPlan& plan,
                          const PilotProgress& progress) {
  const double step_rate = sph_step_rate(model, t_end);
  double step_scale = sph_step_scale;
  // step_divisor 2: the probe of the single run's step error, the same run at half its step.
  const auto run_level = [&](std::size_t N, int step_divisor) {
    SphChoice c = choice_at(N, plan.pair, step_rate, step_scale);
    c.options.dt /= step_divisor;
    return sample_second_moments(*make_sph_solver(model, c), t_end);
  };
  const auto start = std::chrono::steady_clock::now();
  // What is left for the part that falls with N.
  const double planned = target_rms_error / sph_safety - plan.floor;
  const char* what = plan.pair ? "SPH pair preset" : "SPH preset";
  const auto level = [&](std::size_t N, int step_divisor = 1) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto tell = [&](const char* how) {
      if (!progress) return;
      char line[160], step[40] = "";
      if (!plan.pair)
        std::snprintf(step, sizeof step, ", dt = %.3g%s", sph_preset_step(N, step_rate, step_scale) / step_divisor,
                      step_divisor > 1 ? " (the step's probe)" : "");
      std::snprintf(line, sizeof line, "sph %sN = %zu%s%s%s: %.2f s", plan.pair ? "pair " : "", N,
                    plan.pair ? (" and " + std::to_string(2 * N)).c_str() : "", step, how,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      progress(line);
    };
    try {
      auto uu = run_level(N, step_divisor);
      tell("");
      return uu;
    } catch (const RuntimeFailure&) {
      tell(" (failed)");
      throw;
    }
  };
  // A strong flow can blow up the coarsest runs (shear U = 8, Pe = 21 at N = 250: the first step
  // moves a particle by more than π/2): the pilot then starts at the first N that runs, and the
  // choice is never below it. A failure after that is the flow's, not the resolution's.
  std::vector<std::vector<Eigen::Matrix3d>> runs;
  std::size_t first = sph_pilot_start;
  for (;; first *= 2) {
    try {
      runs.push_back(level(first));
      break;
    } catch (const RuntimeFailure& e) {
      if (4 * first >= plan.max_pilot)  // three levels from the start must fit under the pilot's cap
        throw_invalid("flow", model.flow.name(),
                      std::string("a flow the ") + what + "'s configuration runs at some N <= " +
                          std::to_string(plan.max_pilot / 4) + " (" + e.what() + ")");
    }
  }
  std::size_t finest = first;
  const auto refine = [&] {
    try {
      runs.push_back(level(finest *= 2));
    } catch (const RuntimeFailure& e) {
      throw_invalid("flow", model.flow.name(),
                    std::string("a flow the ") + what + "'s configuration runs at N = " + std::to_string(finest) + " (" +
                        e.what() + ")");
    }
  };
  refine();
  if (!plan.pair) {
    // The step's error at the first level, by halving the step (sph_step_share), sets θ once
    // (sph_probed_step_scale).
    const auto at_first = [&](int step_divisor) {
      try {
        return level(first, step_divisor);
      } catch (const RuntimeFailure& e) {
        throw_invalid("flow", model.flow.name(),
                      std::string("a flow the ") + what + "'s configuration runs at N = " + std::to_string(first) +
                          (step_divisor > 1 ? " and half its step (" : " (") + e.what() + ")");
      }
    };
    const double scale = sph_step_scale_from_probe(first, step_rate, step_scale, runs[0], at_first(2), runs[1]);
    // A level runs again where its step changes.
    const bool first_changed = sph_preset_step(first, step_rate, scale) != sph_preset_step(first, step_rate, step_scale);
    const bool second_changed =
        sph_preset_step(2 * first, step_rate, scale) != sph_preset_step(2 * first, step_rate, step_scale);
    step_scale = scale;
    if (first_changed) runs[0] = at_first(1);
    if (second_changed) {
      runs.pop_back();
      finest = first;
      refine();
    }
  }
  refine();
  for (;;) {
    std::vector<double> differences;  // between levels j and j + 1
    for (std::size_t j = 0; j + 1 < runs.size(); ++j) differences.push_back(rms_uu_error(runs[j], runs[j + 1]));
    double rate = 1.0;
    for (std::size_t j = 1; j < differences.size(); ++j)
      rate = std::min(rate, std::log2(differences[j - 1] / std::max(differences[j], 1e-300)));
    rate = std::max(rate, sph_min_rate);
    // The finest level's own error: the geometric tail after the last difference.
    const double finest_error = sph_finest_error(differences.back(), rate);
    const double needed = static_cast<double>(finest) * std::pow(finest_error / planned, 1 / rate);
    const auto choice = [&](std::size_t N, double falling_part) {
      SphChoice c = choice_at(N, plan.pair, step_rate, step_scale);
      c.rate = rate;
      c.predicted_rms_error = falling_part + plan.floor;
      c.pilot_largest_N = finest;
      c.pilot_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return c;
    };
    if (finest_error <= planned) {
      // Within the pilot no rate is assumed: level j's error is at most d_j + d_{j+1} + … +
      // e(finest) (the triangle inequality of the RMS norm), a bound that also holds where the
      // coarse levels converge faster than p (which extrapolating back with p would
      // under-estimate). Between the two levels around the plan, the bound is interpolated at its
      // own rate.
      std::vector<double> bound(runs.size(), finest_error);
      for (std::size_t j = runs.size() - 1; j-- > 0;) bound[j] = differences[j] + bound[j + 1];
      std::size_t j = 0;
      while (bound[j] > planned) ++j;
      if (j == 0) return choice(first, bound[0]);
      const double N_lo = static_cast<double>(first << (j - 1));
      const double local_rate = std::log2(bound[j - 1] / bound[j]);
      const double N = std::min(2 * N_lo, std::ceil(N_lo * std::pow(bound[j - 1] / planned, 1 / local_rate)));
      return choice(static_cast<std::size_t>(N), bound[j - 1] * std::pow(N_lo / N, local_rate));
    }
    // One doubling past the finest pilot level is extrapolated at p; beyond that the pilot goes on.
    if (needed <= 2.0 * static_cast<double>(finest)) {
      const double N = std::ceil(needed);
      return choice(static_cast<std::size_t>(N), finest_error * std::pow(static_cast<double>(finest) / N, rate));
    }
    if (2 * finest > plan.max_pilot)
      throw_invalid("target_rms_error", target_rms_error,
                    std::string("an error the ") + what + " reaches with N <= " + std::to_string(2 * plan.max_pilot) +
                        " on this flow (its pilot to N = " + std::to_string(finest) + " estimates N = " +
                        std::to_string(std::lround(needed)) + "; try a larger target)");
    refine();
  }
}

}  // namespace

SphChoice choose_sph_resolution(const DoiModel& model, double t_end, double target_rms_error,
                                const PilotProgress& progress, SphPresetForm form) {
  if (!(target_rms_error >= sph_pair_min_target && target_rms_error <= 0.5))
    throw_invalid("target_rms_error", target_rms_error,
                  "[1e-3, 0.5] for the SPH method (below 1e-3 the pairs it needs pass the largest the fit measured, "
                  "(4000, 8000))");
  if (form == SphPresetForm::single && target_rms_error < sph_min_target)
    throw_invalid("target_rms_error", target_rms_error,
                  "[3e-3, 0.5] for one SPH run (below 3e-3 its part that does not fall with N, up to 1e-3, takes most "
                  "of the target; a pair reaches 1e-3)");
  if (!(t_end > 0 && t_end <= 1000)) throw_invalid("t_end", t_end, "(0, 1000]");
  static_assert(sph_pair_below >= sph_min_target, "the automatic form runs one run only where its model holds");
  const bool pair = form == SphPresetForm::pair || (form == SphPresetForm::automatic && target_rms_error < sph_pair_below);
  const PilotPlan plan = pair ? PilotPlan{sph_pair_floor, sph_pair_max_pilot, true} : PilotPlan{sph_floor, sph_max_pilot, false};
  return choose_by_pilot(model, t_end, target_rms_error, plan, progress);
}

}  // namespace kinsph
