// kinsph couette: start-up of plane Couette flow with a material point (SPH, spectral or BD) at
// every node across the gap (solvers/couette/couette_solver.hpp, docs/couette.md). Writes the
// velocity profile (faces) and the stress profile (nodes) at every output time as CSV, a JSON
// summary, and a PNG of both profiles through gnuplot.
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "kinsph/solvers/couette/couette_solver.hpp"
#include "kinsph/solvers/couette/ensemble_microstructure.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/core/errors.hpp"
#include "tools/commands.hpp"
#include "tools/output_paths.hpp"
#include "tools/plot_gnuplot.hpp"
#include "tools/run_output.hpp"
#include "tools/solver_factory.hpp"

namespace kinsph::cli {

namespace {

struct Profiles {
  std::vector<double> t;
  std::vector<std::vector<double>> v, sigma;  // per output time: faces, nodes
};

void write_gnuplot_png(const std::string& png, const std::vector<double>& y_faces, const std::vector<double>& y_cells,
                       const Profiles& p, const std::string& title) {
  // Script next to the picture, run there by the plots' shared renderer.
  const std::filesystem::path path(png);
  const std::string dir = path.has_parent_path() ? path.parent_path().string() : ".";
  const std::string name = path.filename().string();
  std::ostringstream gp;
  gp.precision(10);
  // Inline data blocks: the script alone reproduces the picture.
  gp << "$V << EOD\n";
  for (std::size_t k = 0; k < p.t.size(); ++k) {
    for (std::size_t i = 0; i < y_faces.size(); ++i) gp << y_faces[i] << ' ' << p.v[k][i] << '\n';
    gp << "\n\n";
  }
  gp << "EOD\n$S << EOD\n";
  for (std::size_t k = 0; k < p.t.size(); ++k) {
    for (std::size_t i = 0; i < y_cells.size(); ++i) gp << y_cells[i] << ' ' << p.sigma[k][i] << '\n';
    gp << "\n\n";
  }
  gp << "EOD\n";
  gp << "set terminal pngcairo size 1200,520 font ',11'\nset output " << gnuplot_quote(name) << "\n";
  gp << "set multiplot layout 1,2 title \"" << title << "\"\n";
  gp << "set key outside right title 't'\nset grid\nunset colorbox\n";
  gp << "array T[" << p.t.size() << "]\n";
  for (std::size_t k = 0; k < p.t.size(); ++k) gp << "T[" << k + 1 << "] = " << p.t[k] << '\n';
  gp << "set xlabel 'v_x / (d D_r)'\nset ylabel 'y / d'\n";
  gp << "plot for [k=0:" << p.t.size() - 1 << "] $V index k using 2:1 with linespoints pt 7 ps 0.5 lc palette frac "
     << "(k/" << std::max<std::size_t>(1, p.t.size() - 1) << ".0) title sprintf('%g', T[k+1])\n";
  // The t = 0 stress holds the impulsive start (the wall cell sheared at V/Δy): it would set the
  // scale of the whole panel, so the stress panel starts at the first output after it.
  const std::size_t first_stress = p.t.size() > 1 ? 1 : 0;
  gp << "set xlabel 'polymer shear stress {/Symbol s}_{xy} / ({/Symbol n}kT)'\n";
  gp << "plot for [k=" << first_stress << ":" << p.t.size() - 1 << "] $S index k using 2:1 with linespoints pt 7 ps 0.5 lc palette frac "
     << "(k/" << std::max<std::size_t>(1, p.t.size() - 1) << ".0) title sprintf('%g', T[k+1])\n";
  gp << "unset multiplot\n";
  const std::string script = png + ".gp";
  std::string error;
  if (render_with_gnuplot(dir, name + ".gp", gp.str(), error)) return;
  if (!std::filesystem::exists(script)) throw UsageError{"option --png: cannot write '" + script + "'"};
  std::cerr << "kinsph: warning: gnuplot failed or is missing; the plot script is " << script << '\n';
}

}  // namespace

int couette_command(Options& o) {
  const std::string method = o.choice("method", "sph", {"sph", "spectral", "bd", "closure"});
  apply_defaults(o, method, "couette");
  const std::string prefix = o.text("out");
  check_output_paths(
      given_outputs(o, {"summary", "png"}, {{"out", prefix + "_velocity.csv"}, {"out", prefix + "_stress.csv"}}));
  const bool quiet = o.flag("quiet");
  if (o.given("threads")) omp_set_num_threads(static_cast<int>(o.integer("threads", 1)));

  CouetteOptions c;
  const auto nodes = static_cast<std::size_t>(o.integer("nodes"));
  c.Re = o.real("Re");
  c.beta = o.real("beta");
  c.wall_velocity = o.real("V");
  c.dt = o.real("macro-dt");
  c.start = o.text("start") == "rest" ? CouetteStart::rest : CouetteStart::linear;
  const bool distinct = o.text("seeds") == "distinct";
  const double t_end = o.real("t-end", 4);
  const double every = o.real("every", 0.25);
  const double U = o.real("U", 4);
  const auto seed = o.integer("seed", 1);

  std::unique_ptr<ProgressBar> bar;  // drawn once the run starts
  // One warning for the whole gap, not one per node, above the progress line.
  auto warned = std::make_shared<std::atomic<bool>>(false);
  SolverFactory make = [&, warned](const DoiModel& model, std::size_t node) {
    Options per_node = o;
    if (distinct) per_node.set("seed", std::to_string(seed + static_cast<std::int64_t>(node)));
    auto solver = make_solver(per_node, model, method);
    if (auto* sph = dynamic_cast<SphSolver*>(solver.get()))
      sph->on_warning = [warned, &bar](const std::string& m) {
        if (warned->exchange(true)) return;
        const std::string message = m + " (first node to warn; others silent)";
        if (bar)
          bar->warn(message);
        else
          std::cerr << "kinsph: warning: " << message << '\n';
      };
    return solver;
  };
  std::unique_ptr<EnsembleMicrostructure> micro;
  std::unique_ptr<CouetteSolver> gap;
  try {
    micro = std::make_unique<EnsembleMicrostructure>(nodes, U, make);
    gap = std::make_unique<CouetteSolver>(c, *micro);
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --" + e.parameter() + ": " + e.what()};
  }

  std::ofstream vel(prefix + "_velocity.csv"), str(prefix + "_stress.csv");
  if (!vel || !str) throw UsageError{"option --out: cannot open '" + prefix + "_velocity.csv' / '_stress.csv' for writing"};
  vel.precision(15);
  str.precision(15);
  vel << "t,y,v\n";
  str << "t,y,shear_rate,sigma_xy,sigma_v_xy,N1,N2,tau_total,S\n";
  const auto y_faces = gap->face_positions(), y_cells = gap->cell_positions();
  Profiles profiles;
  auto observe = [&] {
    const auto v = gap->velocity();
    for (std::size_t i = 0; i < v.size(); ++i) vel << gap->time() << ',' << y_faces[i] << ',' << v[i] << '\n';
    const auto tau = gap->total_shear_stress();
    const auto s = gap->stresses();
    for (std::size_t n = 0; n < s.size(); ++n) {
      const Eigen::Matrix3d sig = s[n].total();
      // Micro axes: y is the flow direction, x the gradient, z the vorticity axis.
      str << gap->time() << ',' << y_cells[n] << ',' << gap->shear_rates()[n] << ',' << sig(0, 1) << ','
          << s[n].viscous(0, 1) << ',' << sig(1, 1) - sig(0, 0) << ',' << sig(0, 0) - sig(2, 2) << ',' << tau[n] << ','
          << scalar_order_parameter(micro->ensemble().local(n).second_moment()) << '\n';
    }
    vel.flush();
    str.flush();
    profiles.t.push_back(gap->time());
    profiles.v.push_back(v);
    profiles.sigma.push_back(gap->polymer_shear_stress());
  };

  const auto start = std::chrono::steady_clock::now();
  if (!quiet && isatty(2)) bar = std::make_unique<ProgressBar>(0.0, t_end, "couette");
  RunSummary summary;
  summary.method = "couette/" + method;
  summary.parameters = resolved_parameters(o);
  for (const char* unused : {"flow", "Pe"}) summary.parameters.erase(unused);  // the gap sets each node's flow
  int status = 0;
  try {
    observe();
    for (std::uint64_t k = 1;; ++k) {
      double target = static_cast<double>(k) * every;
      if (target > t_end - 1e-12 * every) target = t_end;
      if (target <= gap->time()) break;
      gap->advance_to(target);
      observe();
      if (bar) bar->draw(gap->time(), "");
      if (target == t_end) break;
    }
  } catch (const RuntimeFailure& e) {
    summary.status = "failed";
    summary.error = e.what();
    status = 1;
  }
  bar.reset();
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.t_final = gap->time();
  summary.steps = micro->ensemble().total_steps();
  if (method != "spectral" && method != "closure") summary.N = static_cast<std::size_t>(o.integer("N", 0));
  const auto tau = gap->total_shear_stress();
  summary.extra = {{"nodes", static_cast<double>(nodes)},
                   {"macro_steps", static_cast<double>(gap->steps())},
                   {"wall_shear_stress_bottom", tau.front()},
                   {"wall_shear_stress_top", tau.back()},
                   {"v_mid", gap->velocity()[nodes / 2]}};
  if (o.given("summary")) write_summary_json(o.text("summary", ""), summary);
  if (o.given("png") && !profiles.t.empty()) {
    char title[200];
    std::snprintf(title, sizeof title, "Couette start-up, %s nodes: U = %g, V = %g, Re = %g, beta = %g, %zu nodes",
                  method.c_str(), U, c.wall_velocity, c.Re, c.beta, nodes);
    write_gnuplot_png(o.text("png", ""), y_faces, y_cells, profiles, title);
  }
  if (status != 0) {
    std::cerr << "kinsph: error: " << summary.error << '\n';
    return status;
  }
  if (!quiet)
    std::printf("couette/%s  nodes=%zu  t=%g  macro steps=%llu  wall=%.3fs  tau_wall=%.6f  v(mid)=%.6f\n",
                method.c_str(), nodes, gap->time(), static_cast<unsigned long long>(gap->steps()),
                *summary.wall_seconds, tau.back(), gap->velocity()[nodes / 2]);
  return 0;
}

}  // namespace kinsph::cli
