// Figs. 8–12: simple shear, scored against the converged spectral oracle (no exact solution).
#include <cmath>
#include <sstream>
#include <utility>

#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tools/plot_gnuplot.hpp"
#include "tools/plot_sphere.hpp"
#include "tools/reproduce/reproduce_figures.hpp"
#include "tools/reproduce/reproduce_regime.hpp"
#include "tools/vtk_writer.hpp"

namespace kinsph::cli {

namespace {

struct ShearRun {
  std::size_t N;
  double H;
  WidthMode width = WidthMode::adaptive;
  std::string style;
  bool converged = false;  // the run the paper calls converged: gated at 3% of the oracle
};

struct ShearCase {
  std::string name, title;
  double U, Pe, dt, t_end, every;
  int L_start;
  std::vector<ShearRun> runs;
  IntegratorKind integrator = IntegratorKind::euler;
  /// Whether the runs marked `converged` are held to 3% of the oracle (a failed run then fails).
  bool gated = true;
};

/// The same runs (N, H, widths) with the time-stepping error removed: classical RK4 (order 4)
/// at step `dt`, so what remains against the oracle is the SPH estimate's own error.
ShearCase time_converged(ShearCase c, double dt) {
  char suffix[96];
  std::snprintf(suffix, sizeof suffix, " - RK4, Dt = %g", dt);
  c.name += "_rk4";
  c.title += suffix;
  c.dt = dt;
  c.integrator = IntegratorKind::rk4;
  c.gated = true;
  return c;
}

std::string run_label(const ShearRun& r) {
  char b[96];
  std::snprintf(b, sizeof b, "SPH, N = %zu, H = %.3g%s", r.N, r.H, r.width == WidthMode::fixed ? " (fixed)" : "");
  return b;
}

/// Snapshots of the particles on the sphere at chosen times (orthographic view down the
/// vorticity axis z, so the shear plane x–y is the picture plane).
class SphereSnapshots final : public Observer {
 public:
  SphereSnapshots(FigureContext& ctx, std::string stem, std::vector<double> times)
      : ctx_(ctx), stem_(std::move(stem)), times_(std::move(times)) {}
  void observe(const Solver& solver) override {
    for (double t : times_) {
      if (std::abs(solver.time() - t) > 1e-9) continue;
      const auto& sph = dynamic_cast<const SphSolver&>(solver);
      const auto psi = density_at_particles(solver, sph.particles());
      const auto view = orthographic_view(sph.particles(), psi, make_view_frame({0, 0, 1}, {0, 1, 0}));
      char name[96];
      std::snprintf(name, sizeof name, "%s_t%g.csv", stem_.c_str(), t);
      write_projection_csv(ctx_.path(name), view);
      files_.push_back(name);
      char title[64];
      std::snprintf(title, sizeof title, "t = %g", t);
      titles_.push_back(title);
      for (double p : psi) psi_max_ = std::max(psi_max_, p);
    }
  }
  void render(const std::string& png) {
    ctx_.render_script(stem_ + ".gp", sphere_panels_script(png, files_, titles_,
                                                           "view down the vorticity axis z: x right (gradient), "
                                                           "y up (flow); colour: SPH density psi at the particle",
                                                           psi_max_, 2));
  }

 private:
  FigureContext& ctx_;
  std::string stem_;
  std::vector<double> times_;
  std::vector<std::string> files_, titles_;
  double psi_max_ = 0;
};

struct ShearResult {
  std::vector<Trajectory> runs;
  Trajectory oracle;
};

ShearResult run_shear_case(FigureContext& ctx, const ShearCase& c, std::size_t snapshot_run = SIZE_MAX,
                           Observer* snapshots = nullptr) {
  const DoiModel model{c.U, Flow::shear(c.Pe)};
  ctx.note("%s: shear U = %g, Pe = %g, %s, Dt = %g, t in [0, %g], plotted <uu>_xx (x: gradient direction; paper <uu>_{1,1})",
           c.name.c_str(), c.U, c.Pe, c.integrator == IntegratorKind::euler ? "Euler (the paper's)" : "RK4", c.dt, c.t_end);
  ShearResult out;
  out.oracle = ctx.shear_oracle(model, c.Pe, c.t_end, c.every, c.L_start);
  double departure = 0;  // how far the oracle's <uu>_xx moves from its isotropic 1/3
  double scale = 0;      // the plotted curve's size
  for (const auto& m : out.oracle.uu) {
    departure = std::max(departure, std::abs(m(0, 0) - 1.0 / 3.0));
    scale = std::max(scale, std::abs(m(0, 0)));
  }
  const std::vector<double> oracle_xx = quantity_series(out.oracle, Quantity::uu_xx);
  const double period_oracle = mean_period(interpolated_maxima(out.oracle.t, oracle_xx, kPeriodFrom));
  std::vector<std::vector<double>> cols = {out.oracle.t};
  std::vector<std::string> header = {"t"};
  LinePlot plot{c.name + ".csv", c.name + ".png", c.title, "t  (D_r t)", "<uu>_{xx}", {}, {"set key right top"}};
  for (std::size_t k = 0; k < c.runs.size(); ++k) {
    const ShearRun& r = c.runs[k];
    SphOptions o = paper_sph_options(r.N, r.H, c.dt, r.width);
    o.integrator = c.integrator;
    const bool gated = r.converged && c.gated;
    Trajectory traj;
    try {
      traj = run_sph(model, o, c.t_end, c.every, k == snapshot_run ? snapshots : nullptr);
    } catch (const RuntimeFailure& e) {
      if (gated)
        ctx.check(false, "%s %s: the run failed: %s", c.name.c_str(), run_label(r).c_str(), e.what());
      else
        ctx.note("  %s %s: DIVERGED: %s", c.name.c_str(), run_label(r).c_str(), e.what());
      traj.t = out.oracle.t;
      traj.uu.assign(out.oracle.t.size(), Eigen::Matrix3d::Constant(std::nan("")));
      cols.push_back(quantity_series(traj, Quantity::uu_xx));
      header.push_back("uu_xx_N" + std::to_string(r.N) + "_H" + std::to_string(r.H).substr(0, 5) + "_diverged");
      out.runs.push_back(std::move(traj));
      continue;
    }
    // "Within 3% of the oracle" is read as on the paper's plots: the largest deviation over the
    // trajectory against the size of the plotted curve (max |oracle|); the pointwise relative
    // error is printed too, but it blows up where <uu>_xx dips towards 0 at high Pe.
    const double abs_err = max_difference(traj, out.oracle, Quantity::uu_xx);
    const double scale_err = abs_err / scale;
    const double rel_err = max_relative_difference(traj, out.oracle, Quantity::uu_xx);
    const double final_err = std::abs(traj.uu.back()(0, 0) - out.oracle.uu.back()(0, 0)) / std::abs(out.oracle.uu.back()(0, 0));
    // Where both oscillate, the period error says how fast the phase drift that dominates a long
    // run's error builds up (maxima after the start-up, as `kinsph compare` finds them).
    std::vector<double> xx = quantity_series(traj, Quantity::uu_xx);
    const double period = mean_period(interpolated_maxima(traj.t, xx, kPeriodFrom));
    char wag[96] = "";
    if (period > 0 && period_oracle > 0)
      std::snprintf(wag, sizeof wag, "; <uu>_xx period %+.2f%%", 100 * (period / period_oracle - 1));
    char line[640];
    std::snprintf(line, sizeof line,
                  "%s %-34s: max |d<uu>_xx| = %.4f = %.2f%% of max <uu>_xx (%.3f); pointwise relative max %.2f%%, final "
                  "%.2f%%; against the departure from 1/3 (%.3f): %.1f%%%s [%.1f s]",
                  c.name.c_str(), run_label(r).c_str(), abs_err, 100 * scale_err, scale, 100 * rel_err, 100 * final_err,
                  departure, 100 * abs_err / departure, wag, traj.wall_seconds);
    if (gated)
      ctx.check(scale_err <= 0.03, "%s (limit 3%%)", line);
    else
      ctx.note("  %s", line);
    if (!traj.warning.empty()) ctx.note("    driver warning: %s", traj.warning.c_str());
    cols.push_back(std::move(xx));
    header.push_back("uu_xx_N" + std::to_string(r.N) + "_H" + std::to_string(r.H).substr(0, 5));
    plot.curves.push_back({run_label(r), static_cast<int>(k) + 2, r.style});
    out.runs.push_back(std::move(traj));
  }
  cols.push_back(oracle_xx);
  header.push_back("uu_xx_oracle");
  plot.curves.push_back({"spectral oracle", static_cast<int>(c.runs.size()) + 2, reference_style()});
  write_columns(ctx.path(c.name + ".csv"), header, cols);
  ctx.render(plot);
  return out;
}

/// The in-plane director angle of the oracle and of one SPH run, with the regime named.
void director_history(FigureContext& ctx, const std::string& stem, const ShearCase& c, const Trajectory& oracle,
                      const Trajectory& sph, const ShearRun& run) {
  std::vector<double> a_oracle, a_sph, S_oracle, S_sph;
  for (std::size_t k = 0; k < oracle.t.size(); ++k) {
    a_oracle.push_back(director_angle_degrees(oracle.uu[k]));
    a_sph.push_back(director_angle_degrees(sph.uu[k]));
    S_oracle.push_back(scalar_order_parameter(oracle.uu[k]));
    S_sph.push_back(scalar_order_parameter(sph.uu[k]));
  }
  const double t_from = 0.5 * c.t_end;
  const std::string regime = shear_regime(oracle.t, a_oracle, t_from), regime_sph = shear_regime(sph.t, a_sph, t_from);
  double lo = 1e9, hi = -1e9;
  for (std::size_t k = 0; k < oracle.t.size(); ++k)
    if (oracle.t[k] >= t_from) lo = std::min(lo, a_oracle[k]), hi = std::max(hi, a_oracle[k]);
  ctx.note("  regime at U = %g, Pe = %g: oracle %s (director angle from the gradient axis x in [%.1f, %.1f] deg for t >= %g), "
           "%s: %s",
           c.U, c.Pe, regime.c_str(), lo, hi, t_from, run_label(run).c_str(), regime_sph.c_str());
  write_columns(ctx.path(stem + ".csv"), {"t", "angle_oracle_deg", "angle_sph_deg", "S_oracle", "S_sph"},
                {oracle.t, a_oracle, a_sph, S_oracle, S_sph});
  char title[160];
  std::snprintf(title, sizeof title, "Director angle in the shear plane, U = %g, Pe = %g (oracle: %s)", c.U, c.Pe,
                regime.c_str());
  LinePlot plot{stem + ".csv", stem + ".png", title, "t  (D_r t)", "angle of n from the gradient axis x (deg)",
                {{"spectral oracle", 2, reference_style()}, {run_label(run), 3, simulation_style(0)}},
                {"set key right bottom", "set yrange [0:180]", "set ytics 30"}};
  ctx.render(plot);
}

}  // namespace

void figure_8(FigureContext& ctx) {
  ShearCase c{"fig8", "Fig. 8: shear, N and H changed separately (U = 4, Pe = 1, Dt = 0.05)", 4, 1, 0.05, 10, 0.1, 16,
              {{1250, 0.42, WidthMode::adaptive, simulation_style(0), true},
               {801, 0.6, WidthMode::adaptive, simulation_style(1), true},
               {289, 0.42, WidthMode::adaptive, simulation_style(4), false}}};
  run_shear_case(ctx, c);
}

void figure_9(FigureContext& ctx) {
  ShearCase c{"fig9", "Fig. 9: shear, H from the empirical law H = 0.734/N^{0.022} (U = 4, Pe = 1, Dt = 0.05)", 4, 1, 0.05,
              10, 0.1, 16,
              {{801, 0.6, WidthMode::adaptive, simulation_style(0), true},
               {513, 0.605, WidthMode::adaptive, simulation_style(1), false},
               {289, 0.613, WidthMode::adaptive, simulation_style(2), false},
               {129, 0.624, WidthMode::adaptive, simulation_style(4), false}}};
  run_shear_case(ctx, c);
}

void figure_10_11(FigureContext& ctx, bool fixed, bool adaptive) {
  const std::size_t Ns[] = {289, 513, 801, 1153};
  const int styles[] = {0, 4, 1, 2};  // solid, dotted, dashed, dash-dot as in the paper
  // errors[pass][variant][k]: pass 0 fixed, 1 adaptive; variant 0 Euler (paper), 1 RK4.
  std::vector<double> errors[2][2];
  for (int pass = 0; pass < 2; ++pass) {
    const bool is_fixed = pass == 0;
    if ((is_fixed && !fixed) || (!is_fixed && !adaptive)) continue;
    ShearCase paper{is_fixed ? "fig10" : "fig11",
                    is_fixed ? "Fig. 10: shear, fixed width H = 0.15 (U = 8, Pe = 21, Dt = 0.025)"
                             : "Fig. 11: shear, adaptive width H = 0.354 (U = 8, Pe = 21, Dt = 0.025)",
                    8, 21, 0.025, 8, 0.05, 24, {}};
    // At Pe Dt = 0.525 Euler's own error swamps the SPH error (see docs/reproduction.md): the
    // paper's runs are shown as they are, and gated only once the time error is removed.
    paper.gated = false;
    for (int k = 0; k < 4; ++k)
      paper.runs.push_back({Ns[k], is_fixed ? 0.15 : 0.354, is_fixed ? WidthMode::fixed : WidthMode::adaptive,
                            simulation_style(styles[k]), !is_fixed && Ns[k] == 1153});
    const ShearCase rk4 = time_converged(paper, paper.dt);
    SphereSnapshots snapshots(ctx, "fig11_sphere", {0, 0.5, 2, 8});
    for (int variant = 0; variant < 2; ++variant) {
      const ShearCase& c = variant == 0 ? paper : rk4;
      const bool pictures = !is_fixed && variant == 1;
      const ShearResult result = run_shear_case(ctx, c, pictures ? 2 : SIZE_MAX, &snapshots);
      for (const auto& traj : result.runs)
        errors[pass][variant].push_back(max_difference(traj, result.oracle, Quantity::uu_xx));
      if (pictures) {
        snapshots.render("fig11_sphere.png");
        director_history(ctx, "fig11_director", c, result.oracle, result.runs.back(), c.runs.back());
      }
    }
  }
  // The paper's configuration does not reach 3% (docs/reproduction.md); this one does.
  if (adaptive) figure_11_converged(ctx);
  if (!(fixed && adaptive)) return;
  std::vector<double> counts;
  for (std::size_t N : Ns) counts.push_back(static_cast<double>(N));
  ctx.note("fig10 vs fig11: max over t of |<uu>_xx - oracle| against N:");
  ctx.note("     N   fixed H=0.15 Euler   adaptive H=0.354 Euler   fixed H=0.15 RK4   adaptive H=0.354 RK4");
  for (int k = 0; k < 4; ++k)
    ctx.note("  %4zu   %18.4f   %22.4f   %16.4f   %20.4f", Ns[k], errors[0][0][k], errors[1][0][k], errors[0][1][k],
             errors[1][1][k]);
  // Converging: the adaptive error falls with N and ends well below the fixed-width one (the
  // paper: fixed H = 0.15 "has still not converged" above 1000 points). Judged on the RK4 runs,
  // where the SPH error is not hidden under Euler's.
  const auto& fa = errors[0][1];
  const auto& aa = errors[1][1];
  ctx.check(aa[3] < aa[0] && aa[3] < 0.5 * fa[3],
            "fig10/11 (RK4): adaptive error falls from %.4f (N = 289) to %.4f (N = 1153), below half the fixed-width "
            "error %.4f at N = 1153",
            aa[0], aa[3], fa[3]);
  write_columns(ctx.path("fig10_11_errors.csv"),
                {"N", "err_fixed_euler", "err_adaptive_euler", "err_fixed_rk4", "err_adaptive_rk4"},
                {counts, errors[0][0], errors[1][0], errors[0][1], errors[1][1]});
  LinePlot plot{"fig10_11_errors.csv", "fig10_11_errors.png",
                "Figs. 10 vs 11: error against the oracle, U = 8, Pe = 21, Dt = 0.025", "N (particles)",
                "max_t |<uu>_{xx} - oracle|",
                {{"fixed H = 0.15, Euler (Fig. 10)", 2, "linespoints lw 2 dt 2 pt 6 lc rgb '#d62728'"},
                 {"adaptive H = 0.354, Euler (Fig. 11)", 3, "linespoints lw 2 dt 2 pt 4 lc rgb '#1f77b4'"},
                 {"fixed H = 0.15, RK4", 4, "linespoints lw 2 pt 7 lc rgb '#d62728'"},
                 {"adaptive H = 0.354, RK4", 5, "linespoints lw 2 pt 5 lc rgb '#1f77b4'"}},
                {"set logscale xy", "set key right top", "set xrange [250:1400]", "set yrange [0.008:1]",
                 "set xtics (289, 513, 801, 1153)"}};
  ctx.render(plot);
}

void figure_12(FigureContext& ctx) {
  ShearCase c{"fig12", "Fig. 12: high-Pe shear (U = 8, Pe = 100, Dt = 0.025)", 8, 100, 0.025, 4, 0.025, 32,
              {{1000, 0.354, WidthMode::adaptive, simulation_style(0), true},
               {500, 0.354, WidthMode::adaptive, simulation_style(4), false},
               {500, 0.25, WidthMode::adaptive, "lines lw 2 dt (4,4) lc rgb '#2ca02c'", false},
               {1000, 0.25, WidthMode::adaptive, "lines lw 2 dt (12,6) lc rgb '#9467bd'", false},
               {1500, 0.25, WidthMode::adaptive, simulation_style(2), true}}};
  // Pe Dt = 2.5: an Euler step turns a rod by up to ~2.5 rad, which the driver's divergence guard
  // refuses (it is shown, not gated); RK4 at Dt/4 is the time-converged reference.
  c.gated = false;
  run_shear_case(ctx, c);
  const ShearCase rk4 = time_converged(c, c.dt / 4);
  const ShearResult result = run_shear_case(ctx, rk4);
  director_history(ctx, "fig12_director", rk4, result.oracle, result.runs.back(), rk4.runs.back());
}

}  // namespace kinsph::cli
