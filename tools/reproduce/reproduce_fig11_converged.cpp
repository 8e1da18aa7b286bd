// Fig. 11's case (shear, U = 8, Pe = 21) with a configuration that converges to the oracle: the
// Wendland kernel, adaptive widths from the Bingham pilot (h ∝ ψ^(−1/4)), the step following the
// widths, RK4, Fibonacci start, at a fixed neighbour count; runs at N = 2000, 4000, 8000.
// docs/reproduction.md ("Fig. 11 at 3 %") has the grid this was chosen from: the single runs'
// error falls as N^(−0.6…−0.75) (16.1, 10.5, 6.3, 3.7 % at N = 2000 … 16000), so the (N, 2N) pair
// in 1/N leaves a share of it, and the pairs' own error halves with each doubling (6.05, 3.14,
// 1.69 %). An error c·N^(−p) with p near 1 is (a + b ln N)/N to first order in 1 − p, and the
// three runs extrapolated under that model (richardson_extrapolate_log, weights 1, −4, 4) leave
// the square of the share the pair leaves: that curve is the one gated at 3 %. The (4000, 8000)
// pair is drawn and printed beside it.
#include <string>

#include "kinsph/solvers/accuracy/richardson.hpp"
#include "kinsph/solvers/accuracy/sph_resolution.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "tools/plot_gnuplot.hpp"
#include "tools/reproduce/reproduce_figures.hpp"
#include "tools/reproduce/reproduce_regime.hpp"

namespace kinsph::cli {

namespace {

constexpr double kU = 8, kPe = 21, kTEnd = 8, kEvery = 0.05;
constexpr int kOracleLStart = 24;         // as fig11's oracle, so the context computes it once
constexpr std::size_t kCoarseN = 2000;    // the runs 2000, 4000, 8000

// The --accuracy preset's widths (sph_preset_neighbours = 100 neighbours), with RK4 at the step
// that follows them.
SphOptions converged_options(std::size_t N) {
  SphOptions s = sph_preset_options(N, sph_step_rate({kU, Flow::shear(kPe)}, kTEnd));
  s.integrator = IntegratorKind::rk4;
  s.auto_step = true;
  return s;
}

struct Scores {
  double max_xx = 0;  // max_t |Δ⟨uu⟩_xx| / (1/3): the paper's "within 3 %" as fig11 reads it
  double rms_F = 0;   // RMS over the output times of ‖Δ⟨uu⟩‖_F
  double period = 0;  // relative error of the ⟨uu⟩_xx wagging period (0 if either has none)
};

Scores score(const Trajectory& run, const Trajectory& oracle) {
  Scores s;
  s.max_xx = 3.0 * max_difference(run, oracle, Quantity::uu_xx);
  s.rms_F = rms_uu_error(run.uu, oracle.uu);
  const double p = mean_period(interpolated_maxima(oracle.t, quantity_series(run, Quantity::uu_xx), kPeriodFrom));
  const double p_oracle = mean_period(interpolated_maxima(oracle.t, quantity_series(oracle, Quantity::uu_xx), kPeriodFrom));
  if (p > 0 && p_oracle > 0) s.period = p / p_oracle - 1;
  return s;
}

}  // namespace

void figure_11_converged(FigureContext& ctx) {
  const DoiModel model{kU, Flow::shear(kPe)};
  const Trajectory& oracle = ctx.shear_oracle(model, kPe, kTEnd, kEvery, kOracleLStart);
  const std::size_t Ns[] = {kCoarseN, 2 * kCoarseN, 4 * kCoarseN};
  ctx.note("fig11_converged: shear U = %g, Pe = %g, t in [0, %g]: Wendland kernel, adaptive widths from the Bingham "
           "pilot, %g neighbours (2NH^2), RK4 with the step following the widths (0.8 x stable), Fibonacci start; "
           "N = %zu, %zu and %zu, extrapolated with the error (a + b ln N)/N",
           kU, kPe, kTEnd, sph_preset_neighbours, Ns[0], Ns[1], Ns[2]);
  Trajectory runs[3];
  for (int k = 0; k < 3; ++k) {
    runs[k] = run_sph(model, converged_options(Ns[k]), kTEnd, kEvery);
    const Scores s = score(runs[k], oracle);
    ctx.note("  fig11_converged SPH, N = %zu, H = %.4f: max |d<uu>_xx| = %.2f%% of 1/3, RMS |d<uu>|_F = %.2e, <uu>_xx "
             "period %+.2f%% [%.1f s]",
             Ns[k], converged_options(Ns[k]).H, 100 * s.max_xx, s.rms_F, 100 * s.period, runs[k].wall_seconds);
    if (!runs[k].warning.empty()) ctx.note("    driver warning: %s", runs[k].warning.c_str());
  }
  const auto n = [&](int k) { return static_cast<double>(Ns[k]); };
  Trajectory pair, triple;
  pair.t = triple.t = oracle.t;
  pair.uu = richardson_extrapolate(runs[1].uu, n(1), runs[2].uu, n(2));
  triple.uu = richardson_extrapolate_log(runs[0].uu, n(0), runs[1].uu, n(1), runs[2].uu, n(2));
  const Scores sp = score(pair, oracle);
  ctx.note("  fig11_converged pair (%zu, %zu) extrapolated in 1/N: max |d<uu>_xx| = %.2f%% of 1/3, RMS |d<uu>|_F = "
           "%.2e, <uu>_xx period %+.2f%%",
           Ns[1], Ns[2], 100 * sp.max_xx, sp.rms_F, 100 * sp.period);
  const Scores s = score(triple, oracle);
  ctx.check(s.max_xx <= 0.03,
            "fig11_converged (%zu, %zu, %zu) extrapolated with (a + b ln N)/N: max |d<uu>_xx| = %.2f%% of 1/3 (limit "
            "3%%), RMS |d<uu>|_F = %.2e, <uu>_xx period %+.2f%%",
            Ns[0], Ns[1], Ns[2], 100 * s.max_xx, s.rms_F, 100 * s.period);

  const std::string label[3] = {std::to_string(Ns[0]), std::to_string(Ns[1]), std::to_string(Ns[2])};
  write_columns(ctx.path("fig11_converged.csv"),
                {"t", "uu_xx_N" + label[0], "uu_xx_N" + label[1], "uu_xx_N" + label[2], "uu_xx_pair",
                 "uu_xx_extrapolated", "uu_xx_oracle"},
                {oracle.t, quantity_series(runs[0], Quantity::uu_xx), quantity_series(runs[1], Quantity::uu_xx),
                 quantity_series(runs[2], Quantity::uu_xx), quantity_series(pair, Quantity::uu_xx),
                 quantity_series(triple, Quantity::uu_xx), quantity_series(oracle, Quantity::uu_xx)});
  LinePlot plot{"fig11_converged.csv", "fig11_converged.png",
                "Fig. 11 case: Wendland, Bingham pilot, 100 neighbours, RK4, runs extrapolated in N (U = 8, Pe = 21)",
                "t  (D_r t)", "<uu>_{xx}",
                {{"SPH, N = " + label[0], 2, simulation_style(5)},
                 {"SPH, N = " + label[2], 4, simulation_style(4)},
                 {"pair (" + label[1] + ", " + label[2] + ") extrapolated in 1/N", 5, simulation_style(1)},
                 {"(" + label[0] + ", " + label[1] + ", " + label[2] + ") extrapolated, (a + b ln N)/N", 6,
                  simulation_style(0)},
                 {"spectral oracle", 7, reference_style()}},
                {"set key right top"}};
  ctx.render(plot);
}

}  // namespace kinsph::cli
