// Time to accuracy: SPH, Brownian dynamics and the spectral solver at coarse L scored against the
// spectral oracle over a grid of their parameters, isotropic start:
//   elongation: U = 7.5, Pe = 2, t ∈ [0, 6];        shear: U = 4, Pe = 1, t ∈ [0, 10];
//   planar:     U = 6, κ = diag(0, −3, 3), t ≤ 6;    mixed: U = 3, κ = [[.5,1,0],[2,−1,0],[0,0,.5]], t ≤ 6;
//   biaxial:    U = 3, κ = diag(1.5, 1.5, −3), t ≤ 6 (ψ a girdle round the z axis);
//   tumbling:   shear U = 6, Pe = 3, t ≤ 8 (the director tumbles: an error that is mostly phase).
// error = RMS over the samples t = 0, 0.1, …, t_end of ‖⟨uu⟩ − ⟨uu⟩_oracle‖_F (one realisation,
// no time averaging); cost = wall seconds of the whole run (construction included) with the
// threads given, and the process CPU seconds beside it (robust against a loaded machine).
// The oracle (L = 32, tol 1e-10: ⟨uu⟩ to ≲1e-9, spectral_solver.hpp) is run once per case.
//
// Writes <out>/runs_<case>.csv (every run), <out>/pareto_<case>.csv (each method's Pareto front:
// no other run of the method is both cheaper and more accurate) and prints, per case, the cheapest
// run of each method that reaches each error level.
//
// Usage: time_to_accuracy --help (the options, below).
// H of an SPH run is chosen from its neighbour count: a particle sees ≈ 2 N H² real + ghost sources.
// Fixed-step SPH runs take dt = fraction × SphSolver::stable_step() of the start; in the CSV an
// adaptive run's dt column holds −tol.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinsph/solvers/accuracy/richardson.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"

namespace {

using namespace kinsph;

struct Case {
  std::string name;
  DoiModel model;
  double t_end;
};

constexpr double sample_every = accuracy_sample_every;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> out;
  for (const auto& item : split(s)) out.push_back(std::stod(item));
  return out;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// ⟨uu⟩ at the sample times (uu_error.hpp); `make` builds the solver (inside the timed region).
std::vector<Eigen::Matrix3d> trajectory(const std::function<std::unique_ptr<Solver>()>& make, double t_end) {
  std::unique_ptr<Solver> s = make();
  return sample_second_moments(*s, t_end, sample_every);
}

struct Run {
  std::string method, integrator = "-", init, pilot = "-";
  std::string kernel = "-", width = "-";
  std::size_t N = 0;
  double H = 0, neighbours = 0, dt = 0;
  double wall = 0, cpu = 0, error = NAN;
  std::string status = "ok";
  // SPH with --sph-step auto: "limit" (full steps at the limit, the last before an output
  // shortened: SphOptions::step_multiple 0, the default) or, for a pair or triple, "ratio" (equal
  // steps with multiples 1, 2, 4: the runs' step counts in the ratio of their N).
  std::string steps = "-";
};

void print_run(const Run& r) {
  std::fprintf(stderr, "  %-4s N=%-7zu H=%-7.4f dt=%-7g %-6s %-9s %-8s %-8s err=%.3e wall=%.2fs cpu=%.2fs %s\n",
               r.method.c_str(), r.N, r.H, r.dt, r.integrator.c_str(), r.init.c_str(), r.kernel.c_str(),
               r.width.c_str(), r.error, r.wall, r.cpu, r.status.c_str());
}

// Runs and scores one trajectory; returns it (empty if the run failed).
std::vector<Eigen::Matrix3d> timed(Run& r, const std::function<std::unique_ptr<Solver>()>& make, double t_end,
                                   const std::vector<Eigen::Matrix3d>& oracle) {
  const double c0 = cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  std::vector<Eigen::Matrix3d> uu;
  try {
    uu = trajectory(make, t_end);
    r.error = rms_uu_error(uu, oracle);
  } catch (const std::exception& e) {
    r.status = "failed";  // divergence of a too-large step: not a point of the front
    uu.clear();
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.cpu = cpu_seconds() - c0;
  print_run(r);
  return uu;
}

// Runs of `method` that no other run of it beats in both cost (wall) and error, by cost.
std::vector<Run> pareto_front(const std::vector<Run>& runs, const std::string& method) {
  std::vector<Run> ok;
  for (const auto& r : runs)
    if (r.method == method && r.status == "ok" && std::isfinite(r.error)) ok.push_back(r);
  std::sort(ok.begin(), ok.end(), [](const Run& a, const Run& b) { return a.wall < b.wall; });
  std::vector<Run> front;
  double best = INFINITY;
  for (const auto& r : ok)
    if (r.error < best) {
      front.push_back(r);
      best = r.error;
    }
  return front;
}

// The wall time at which BD's front (pareto_front's order: time up, error down) reaches `level`,
// by a power law between the two runs around it. BD's N is continuous, its cost ∝ N and its error
// ≈ C/√N between them, so this is the time of a run one could make; the grid's discrete N leave
// its cheapest run that reaches a level with a margin (10⁵ rods at 2.5e-3 for 3e-3 in elongation)
// that the cheapest-run columns count as cost. (SPH's front joins different configurations —
// kernels, step rules, forms — so between its points there is no run to interpolate: SPH's side
// stays its cheapest measured run.) `at_most` where BD's first point is already below the level;
// NaN where the level is never reached.
double front_time_at(const std::vector<Run>& front, double level, bool& at_most) {
  at_most = false;
  if (front.empty() || front.back().error > level) return NAN;
  if (front.front().error <= level) {
    at_most = true;
    return front.front().wall;
  }
  std::size_t k = 1;
  while (front[k].error > level) ++k;
  const Run &a = front[k - 1], &b = front[k];
  const double f = std::log(level / a.error) / std::log(b.error / a.error);
  return a.wall * std::pow(b.wall / a.wall, f);
}

void write_runs(const std::string& path, const std::vector<Run>& runs) {
  std::ofstream out(path);
  out.precision(8);
  out << "method,N,H,neighbours,dt,integrator,init,wall_s,cpu_s,uu_error_rms,status,pilot,kernel,width,steps\n";
  for (const auto& r : runs)
    out << r.method << ',' << r.N << ',' << r.H << ',' << r.neighbours << ',' << r.dt << ',' << r.integrator << ','
        << r.init << ',' << r.wall << ',' << r.cpu << ',' << r.error << ',' << r.status << ',' << r.pilot << ','
        << r.kernel << ',' << r.width << ',' << r.steps << '\n';
}

struct Grid {
  std::vector<double> sph_N{300, 1000, 3000}, sph_neighbours{30, 60};
  // Fixed-step integrators: dt = fraction × the driver's stable-step estimate at t = 0 (the
  // Brownian term is stiff, limit ∝ h_min²); adaptive: its tolerances.
  std::vector<double> sph_dt_fraction{0.5, 0.2}, sph_tol{1e-3, 1e-4}, sph_rkc_dt{0.05, 0.1};
  std::vector<std::string> sph_integrators{"euler", "heun"}, sph_init{"fibonacci"}, sph_pilot{"previous"},
      sph_width{"adaptive"}, sph_kernel{"cusp"};
  std::vector<double> bd_N{1000, 10000, 100000}, bd_dt{0.01, 0.003};
  std::vector<double> spectral_L;  // e.g. 6,8,12,16 (even)
  std::vector<std::string> sph_configs;  // kernel:width:pilot triples, instead of the product
  std::vector<double> levels{1e-2, 3e-3, 1e-3};
  // > 1: each SPH run is also run at this many times its N (same neighbour count and step
  // fraction) and the pair's Richardson extrapolation in 1/N is scored as method "sph-rx", its
  // cost the sum of both runs (solvers/accuracy/richardson.hpp). Every (N, 2N, 4N) among the
  // SPH runs (grid N and pairs' fine runs alike) is also scored twice, its cost the sum of the three runs:
  // "sph-rx3", richardson_extrapolate_quadratic (a/N + b/N²: fixed widths' H² and H⁴), and
  // "sph-rxlog", richardson_extrapolate_log ((a + b ln N)/N: a slow power of N).
  double sph_richardson = 0;
  // "initial": dt = fraction × the stable-step estimate at t = 0, fixed for the run (with adaptive
  // widths that can be far past the limit once ψ sharpens); "auto": fraction × the estimate at
  // the current widths before every step (SphOptions::auto_step).
  std::string sph_step = "initial";
  // With "auto" steps, "on": the runs of a pair take SphOptions::step_multiple 1 and the ratio
  // (where it is an integer) and a triple's runs 1, 2, 4, so the runs of each keep their step
  // counts in the ratio of their N and the time error extrapolates with the bias (runs of their
  // own); "off": the default step rule (multiple 0) for every run, whose full steps are in that
  // ratio; "both": every pair and triple both ways.
  std::string sph_step_multiples = "both";
};

// The SPH (kernel, width, pilot, neighbour counts, integrators) combinations: --sph-configs if
// given (each kernel:width:pilot[:n1/n2/...[:i1/i2/...]], the counts defaulting to
// --sph-neighbours and the integrators to --sph-integrators), else the product of --sph-kernel,
// --sph-width and --sph-pilot at --sph-neighbours with --sph-integrators.
struct SphConfig {
  std::string kernel, width, pilot;
  std::vector<double> neighbours;
  std::vector<std::string> integrators;
};

std::vector<SphConfig> sph_configs(const Grid& g) {
  std::vector<SphConfig> out;
  if (!g.sph_configs.empty()) {
    for (const auto& c : g.sph_configs) {
      std::vector<std::string> parts;
      std::stringstream ss(c);
      for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
      if (parts.size() < 3 || parts.size() > 5)
        throw std::invalid_argument("--sph-configs: " + c + " is not kernel:width:pilot[:n1/n2/...[:i1/i2/...]]");
      SphConfig k{parts[0], parts[1], parts[2], g.sph_neighbours, g.sph_integrators};
      if (parts.size() == 5) {
        k.integrators.clear();
        std::stringstream names(parts[4]);
        for (std::string i; std::getline(names, i, '/');) k.integrators.push_back(i);
      }
      if (parts.size() >= 4) {
        k.neighbours.clear();
        std::stringstream counts(parts[3]);
        for (std::string n; std::getline(counts, n, '/');) k.neighbours.push_back(std::stod(n));
      }
      out.push_back(k);
    }
    return out;
  }
  for (const auto& pilot : g.sph_pilot)
    for (const auto& width : g.sph_width)
      for (const auto& kernel : g.sph_kernel) out.push_back({kernel, width, pilot, g.sph_neighbours, g.sph_integrators});
  return out;
}

// How an SPH row of the level table was made, from its method name.
const char* sph_form(const std::string& method) {
  if (method == "sph-rx") return "extrapolated pair, ";
  if (method == "sph-rx3") return "extrapolated (N, 2N, 4N) in 1/N, 1/N^2, ";
  if (method == "sph-rxlog") return "extrapolated (N, 2N, 4N) in (a + b ln N)/N, ";
  return "";
}

void run_case(const Case& c, const Grid& g, const std::string& out_dir) {
  std::fprintf(stderr, "%s: U = %g, t_end = %g\n", c.name.c_str(), c.model.U, c.t_end);
  SpectralOptions so;
  so.L = 32;
  so.tol = 1e-10;
  const auto oracle = trajectory([&] { return std::make_unique<SpectralSolver>(c.model, so); }, c.t_end);

  std::vector<Run> runs;
  // Every SPH run by configuration, then by (N, step multiple): a run that serves as a grid point
  // and as a pair's run (multiple 0) is made once, its timing kept.
  std::map<std::string, std::map<std::pair<double, std::uint32_t>, std::pair<Run, std::vector<Eigen::Matrix3d>>>> sph_runs;
  for (const double Nd : g.sph_N)
    for (const auto& [kernel, width, pilot, neighbour_list, integrators] : sph_configs(g))
    for (const double nb : neighbour_list)
      for (const auto& integrator : integrators)
        for (const double knob : integrator == "adaptive" ? g.sph_tol : integrator == "rkc" ? g.sph_rkc_dt : g.sph_dt_fraction)
          for (const auto& init : g.sph_init) {
           // One run of this configuration at n_run particles and step multiple m (0, the default
           // rule, unless the runs have a step rule to choose: auto steps of a fixed-step
           // integrator); a run already made is reused, with its time.
           const bool step_rule = g.sph_step == "auto" && integrator != "adaptive" && integrator != "rkc";
           char numbers[64];  // %.17g: every distinct neighbour count and step fraction or tolerance
           std::snprintf(numbers, sizeof numbers, "%.17g:%.17g", nb, knob);
           auto& made = sph_runs[kernel + ":" + width + ":" + pilot + ":" + numbers + ":" + integrator + ":" + init];
           auto run_at = [&](double n_run, std::uint32_t m) -> const std::pair<Run, std::vector<Eigen::Matrix3d>>& {
            if (!step_rule) m = 0;
            if (const auto it = made.find({n_run, m}); it != made.end()) return it->second;
            Run r;
            r.method = "sph";
            r.N = static_cast<std::size_t>(n_run);
            r.neighbours = nb;
            r.H = std::min(0.75, std::sqrt(nb / (2.0 * n_run)));
            r.integrator = integrator;
            r.init = init;
            SphOptions o;
            o.N = r.N;
            o.H = r.H;
            o.integrator = parse_integrator_kind(integrator);
            o.init = init;
            o.pilot = parse_pilot_widths(pilot);
            // A width "fixed+capK": fixed widths with SphOptions::source_cap = K (kinsph run --source-cap K).
            const std::size_t plus = width.find("+cap");
            o.width = parse_width_mode(width.substr(0, plus));
            if (plus != std::string::npos) o.source_cap = std::stod(width.substr(plus + 4));
            o.kernel = parse_kernel_kind(kernel);
            r.kernel = kernel;
            r.pilot = pilot;
            r.width = width;
            if (o.integrator == IntegratorKind::rkc) {
              o.dt = knob;  // a fixed step; the stages follow the widths
              r.dt = knob;
            } else if (o.integrator == IntegratorKind::adaptive) {
              o.tol = knob;
              o.dt = 1e-3;  // first trial step only
              r.dt = -knob;  // recorded as −tol: the CSV's dt column of an adaptive run
            } else if (g.sph_step == "auto") {
              // The step follows the widths: knob × the stable-step estimate before every step.
              o.auto_step = true;
              o.step_safety = knob;
              o.step_multiple = m;
              o.dt = knob * SphSolver(c.model, o).stable_step();  // the first step; recorded as t = 0's
              r.dt = o.dt;
              r.steps = m == 0 ? "limit" : "ratio";  // the rule of a fixed-step integrator
            } else {
              o.dt = knob * SphSolver(c.model, o).stable_step();  // probe, outside the timed region
              r.dt = o.dt;
            }
            auto uu = timed(r,
                            [&] {
                              auto s = std::make_unique<SphSolver>(c.model, o);
                              s->on_warning = {};
                              return s;
                            },
                            c.t_end, oracle);
            return made.try_emplace({n_run, m}, r, std::move(uu)).first->second;
           };
           // The grid point itself (the default step rule); its pair with the run at ratio × N, at
           // the default rule or with multiples 1 and ratio (SphOptions::step_multiple); and, where
           // the grid also has 2N, the triple (N, 2N, 4N), at the default rule or with 1, 2, 4.
           runs.push_back(run_at(Nd, 0).first);
           if (!(g.sph_richardson > 1)) continue;
           const double ratio = g.sph_richardson;
           // Step counts in ratio need a step rule and a whole ratio of N.
           const bool ratio_allowed = step_rule && ratio == std::floor(ratio);
           std::vector<bool> step_ratios;
           if (g.sph_step_multiples != "on" || !ratio_allowed) step_ratios.push_back(false);
           if (g.sph_step_multiples != "off" && ratio_allowed) step_ratios.push_back(true);
           for (const bool in_ratio : step_ratios) {
             const auto multiple = [&](double k) { return static_cast<std::uint32_t>(in_ratio ? k : 0); };
             const auto& [coarse_run, coarse] = run_at(Nd, multiple(1));
             const auto& [fine_run, fine] = run_at(Nd * ratio, multiple(ratio));
             Run x = fine_run;
             x.method = "sph-rx";
             x.N = coarse_run.N;  // the pair is named by its coarse run: N and N·ratio
             x.H = coarse_run.H;
             x.dt = coarse_run.dt;
             x.wall = coarse_run.wall + fine_run.wall;
             x.cpu = coarse_run.cpu + fine_run.cpu;
             if (step_rule) x.steps = in_ratio ? "ratio" : "limit";
             if (coarse.empty() || fine.empty()) {
               x.status = "failed";
               x.error = NAN;  // not the fine run's
             } else {
               x.status = "ok";
               x.error = rms_uu_error(richardson_extrapolate(coarse, Nd, fine, Nd * ratio), oracle);
             }
             print_run(x);
             runs.push_back(x);
             if (ratio != 2 || std::find(g.sph_N.begin(), g.sph_N.end(), 2 * Nd) == g.sph_N.end()) continue;
             const auto& [finest_run, finest] = run_at(4 * Nd, multiple(4));
             for (const bool quadratic : {true, false}) {
               Run y = coarse_run;
               y.method = quadratic ? "sph-rx3" : "sph-rxlog";  // named by its coarse run: N, 2N and 4N
               y.wall = coarse_run.wall + fine_run.wall + finest_run.wall;
               y.cpu = coarse_run.cpu + fine_run.cpu + finest_run.cpu;
               y.steps = x.steps;
               if (coarse.empty() || fine.empty() || finest.empty()) {
                 y.status = "failed";
                 y.error = NAN;
               } else {
                 y.error = rms_uu_error(quadratic ? richardson_extrapolate_quadratic(coarse, Nd, fine, 2 * Nd, finest, 4 * Nd)
                                                  : richardson_extrapolate_log(coarse, Nd, fine, 2 * Nd, finest, 4 * Nd),
                                        oracle);
               }
               print_run(y);
               runs.push_back(y);
             }
           }
          }
  // The reference row: the spectral solver at coarser L against the L = 32 oracle.
  for (const double L : g.spectral_L) {
    Run r;
    r.method = "spectral";
    r.N = static_cast<std::size_t>(L);  // the CSV's N column holds L for spectral runs
    r.init = "isotropic";
    SpectralOptions o;
    o.L = static_cast<int>(L);
    o.tol = 1e-10;
    timed(r, [&] { return std::make_unique<SpectralSolver>(c.model, o); }, c.t_end, oracle);
    runs.push_back(r);
  }
  for (const double Nd : g.bd_N)
    for (const double dt : g.bd_dt) {
      Run r;
      r.method = "bd";
      r.N = static_cast<std::size_t>(Nd);
      r.dt = dt;
      r.init = "isotropic";
      BrownianOptions o;
      o.N = r.N;
      o.dt = dt;
      timed(r, [&] { return std::make_unique<BrownianSolver>(c.model, o); }, c.t_end, oracle);
      runs.push_back(r);
    }

  write_runs(out_dir + "/runs_" + c.name + ".csv", runs);
  std::vector<Run> fronts;
  for (const char* m : {"sph", "sph-rx", "sph-rx3", "sph-rxlog", "bd", "spectral"})
    for (const auto& r : pareto_front(runs, m)) fronts.push_back(r);
  // SPH's front over all its forms (plain, pair, triples): the one the slope criterion reads.
  std::vector<Run> sph_all;
  for (const auto& r : runs)
    if (r.method.rfind("sph", 0) == 0) {
      sph_all.push_back(r);
      sph_all.back().method = "sph-all";
    }
  for (const auto& r : pareto_front(sph_all, "sph-all")) fronts.push_back(r);
  write_runs(out_dir + "/pareto_" + c.name + ".csv", fronts);

  std::vector<Run> bd_front;
  for (const auto& r : fronts)
    if (r.method == "bd") bd_front.push_back(r);
  std::printf("| %s | level | SPH wall s (cpu s) | SPH run | BD wall s (cpu s) | BD run | BD/SPH (wall) | BD's front at "
              "the level: s, BD/SPH |\n",
              c.name.c_str());
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const double level : g.levels) {
    const Run* best[2] = {nullptr, nullptr};
    // SPH's column: the cheapest of a plain run, an extrapolated pair (sph-rx) and a triple.
    for (const auto& r : fronts) {
      if (r.method == "spectral" || r.method == "sph-all") continue;  // spectral: its own lines below the table
      const int m = r.method == "bd" ? 1 : 0;
      if (r.error <= level && (best[m] == nullptr || r.wall < best[m]->wall)) best[m] = &r;
    }
    char cell[2][2][200];
    for (int m = 0; m < 2; ++m) {
      if (best[m]) {
        std::snprintf(cell[m][0], sizeof cell[m][0], "%.3g (%.3g)", best[m]->wall, best[m]->cpu);
        if (m == 0)
          std::snprintf(cell[m][1], sizeof cell[m][1], "%sN=%zu H=%.3g dt=%g %s, %s, %s widths, pilot %s%s",
                        sph_form(best[m]->method), best[m]->N, best[m]->H, best[m]->dt,
                        best[m]->integrator.c_str(), best[m]->kernel.c_str(), best[m]->width.c_str(),
                        best[m]->pilot.c_str(),
                        best[m]->steps == "ratio" && best[m]->method != "sph" ? ", steps in ratio" : "");
        else
          std::snprintf(cell[m][1], sizeof cell[m][1], "N=%zu dt=%g", best[m]->N, best[m]->dt);
      } else {
        std::snprintf(cell[m][0], sizeof cell[m][0], "not reached");
        std::snprintf(cell[m][1], sizeof cell[m][1], "-");
      }
    }
    char ratio[32] = "-";
    if (best[0] && best[1]) std::snprintf(ratio, sizeof ratio, "%.3g", best[1]->wall / best[0]->wall);
    // BD's front read at the level (interpolated in N) against SPH's cheapest run.
    bool at_most = false;
    const double t_bd = front_time_at(bd_front, level, at_most);
    char on_front[64] = "-";
    if (!std::isnan(t_bd) && best[0])
      std::snprintf(on_front, sizeof on_front, "%s%.3g, %s%.3g", at_most ? "<=" : "", t_bd, at_most ? "<=" : "",
                    t_bd / best[0]->wall);
    else if (!std::isnan(t_bd))
      std::snprintf(on_front, sizeof on_front, "%s%.3g, -", at_most ? "<=" : "", t_bd);
    std::printf("| | %.0e | %s | %s | %s | %s | %s | %s |\n", level, cell[0][0], cell[0][1], cell[1][0], cell[1][1],
                ratio, on_front);
  }
  // The slope of log error against log wall seconds along each front (least squares): BD's
  // statistical error gives −½; a deterministic scheme of order p in h at cost ∝ h^(−q) gives −p/q.
  for (const char* m : {"sph", "sph-rx", "sph-rx3", "sph-rxlog", "sph-all", "bd"}) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& r : fronts)
      if (r.method == m) {
        const double x = std::log(r.wall), y = std::log(r.error);
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
    if (n >= 2)
      std::printf("front slope %s: %.2f (%g points)\n", m, (n * sxy - sx * sy) / (n * sxx - sx * sx), n);
  }
  for (const auto& r : runs)
    if (r.method == "spectral")
      std::printf("reference: spectral L = %zu: error %.2e in %.3g s (cpu %.3g s)\n", r.N, r.error, r.wall, r.cpu);
  std::fflush(stdout);
}

// The custom case's and the command's own defaults.
constexpr double kCustomU = 4.0, kCustomTEnd = 10.0;
constexpr int kThreads = 2;

// The defaults in brackets are read from a default Grid and the constants above, so the text
// cannot drift from them.
std::string joined(const std::vector<double>& v) {
  std::string out;
  char number[32];
  for (double x : v) {
    std::snprintf(number, sizeof number, "%g", x);
    out += (out.empty() ? "" : ",") + std::string(number);
  }
  return out.empty() ? "none" : out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : ",") + x;
  return out.empty() ? "none" : out;
}

std::string usage() {
  const Grid g;
  char richardson[16], custom[80];
  std::snprintf(richardson, sizeof richardson, "%g", g.sph_richardson);
  std::snprintf(custom, sizeof custom, "--U [%g], ", kCustomU);
  const std::string t_end = std::to_string(static_cast<int>(kCustomTEnd)), threads = std::to_string(kThreads);
  return std::string("usage: time_to_accuracy [OPTIONS]   (lists are comma-separated; defaults in brackets)\n") +
         "  --case C                  elongation|shear|planar|mixed|biaxial|tumbling|all [all], or custom:\n"
         "                            " + custom + "--kappa k11,k12,...,k33 (9 numbers, row-major, traceless) [shear 1], --t-end [" +
         t_end + "]\n"
         "  --out DIR                 CSVs runs_<case>.csv and pareto_<case>.csv [.]\n"
         "  --threads T               OpenMP threads of every run [" + threads + "]\n"
         "  --levels L,...            error levels of the printed table [" + joined(g.levels) + "]\n"
         "  -h, --help                this text\n"
         "SPH (every combination of the lists, or --sph-configs):\n"
         "  --sph-N N,...             particles [" + joined(g.sph_N) + "]\n"
         "  --sph-neighbours K,...    2NH^2, which sets H [" + joined(g.sph_neighbours) + "]\n"
         "  --sph-integrators I,...   euler|heun|rk4|adaptive|rkc [" + joined(g.sph_integrators) + "]\n"
         "  --sph-dt-fraction F,...   the step as a share of the stable step, fixed-step integrators but rkc [" +
         joined(g.sph_dt_fraction) + "]\n"
         "  --sph-tol T,...           local error tolerances of adaptive [" + joined(g.sph_tol) + "]\n"
         "  --sph-rkc-dt D,...        rkc's fixed steps [" + joined(g.sph_rkc_dt) + "]\n"
         "  --sph-step initial|auto   that share of the start's stable step, or of the current one before every step [" +
         g.sph_step + "]\n"
         "  --sph-init I,...          fibonacci|isotropic [" + joined(g.sph_init) + "]\n"
         "  --sph-pilot P,...         previous|fixed|lagged|bingham [" + joined(g.sph_pilot) + "]\n"
         "  --sph-width W,...         adaptive|fixed [" + joined(g.sph_width) + "]\n"
         "  --sph-kernel K,...        cusp|spline|wendland|wendland-c4 [" + joined(g.sph_kernel) + "]\n"
         "  --sph-richardson R        > 1: each run also at R N, the pair extrapolated in 1/N; with R = 2, where\n"
         "                            --sph-N holds 2N too, the triple (N, 2N, 4N) as well [" + richardson + ": off]\n"
         "  --sph-step-multiples M    with --sph-step auto, a whole R and a fixed-step integrator but rkc: the runs\n"
         "                            of a pair or triple in equal steps whose counts are in the ratio of N (on),\n"
         "                            at the default step rule (off), or both [" + g.sph_step_multiples + "]\n"
         "  --sph-configs C,...       kernel:width:pilot[:n1/n2/...[:i1/i2/...]] instead of the product (the\n"
         "                            neighbour counts and integrators of that configuration); a width fixed+capK\n"
         "                            merges sources above K neighbours (SphOptions::source_cap)\n"
         "BD and spectral:\n"
         "  --bd-N N,... [" + joined(g.bd_N) + "]   --bd-dt D,... [" + joined(g.bd_dt) +
         "]   --spectral-L L,... (even) [" + joined(g.spectral_L) + "]\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Grid g;
    Case custom{"custom", DoiModel{kCustomU, Flow::shear(1.0)}, kCustomTEnd};
    std::string which = "all", out_dir = ".";
    int threads = kThreads;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        std::fputs(usage().c_str(), stdout);
        return 0;
      }
      if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value (--help lists them)");
      const std::string v = argv[++i];
      if (a == "--case") which = v;
      else if (a == "--out") out_dir = v;
      else if (a == "--threads") threads = std::stoi(v);
      else if (a == "--sph-N") g.sph_N = numbers(v);
      else if (a == "--sph-neighbours") g.sph_neighbours = numbers(v);
      else if (a == "--sph-dt-fraction") g.sph_dt_fraction = numbers(v);
      else if (a == "--sph-tol") g.sph_tol = numbers(v);
      else if (a == "--sph-rkc-dt") g.sph_rkc_dt = numbers(v);
      else if (a == "--sph-integrators") g.sph_integrators = split(v);
      else if (a == "--sph-init") g.sph_init = split(v);
      else if (a == "--sph-pilot") g.sph_pilot = split(v);
      else if (a == "--sph-width") g.sph_width = split(v);
      else if (a == "--sph-kernel") g.sph_kernel = split(v);
      else if (a == "--sph-richardson") g.sph_richardson = std::stod(v);
      else if (a == "--sph-step-multiples") {
        if (v != "on" && v != "off" && v != "both")
          throw std::invalid_argument("--sph-step-multiples must be on, off or both");
        g.sph_step_multiples = v;
      }
      else if (a == "--sph-step") {
        if (v != "initial" && v != "auto") throw std::invalid_argument("--sph-step must be initial or auto");
        g.sph_step = v;
      }
      else if (a == "--U") custom.model.U = std::stod(v);
      else if (a == "--t-end") custom.t_end = std::stod(v);
      else if (a == "--kappa") {
        const auto k = numbers(v);
        if (k.size() != 9) throw std::invalid_argument("--kappa needs 9 numbers");
        Eigen::Matrix3d m;
        for (int r = 0; r < 3; ++r)
          for (int q = 0; q < 3; ++q) m(r, q) = k[3 * r + q];
        custom.model.flow = Flow(m);
      }
      else if (a == "--bd-N") g.bd_N = numbers(v);
      else if (a == "--bd-dt") g.bd_dt = numbers(v);
      else if (a == "--spectral-L") g.spectral_L = numbers(v);
      else if (a == "--sph-configs") g.sph_configs = split(v);
      else if (a == "--levels") g.levels = numbers(v);
      else throw std::invalid_argument("unknown option " + a + " (--help lists them)");
    }
    if (which != "all" && which != "elongation" && which != "shear" && which != "planar" && which != "mixed" &&
        which != "biaxial" && which != "tumbling" && which != "custom")
      throw std::invalid_argument(
          "--case must be elongation, shear, planar, mixed, biaxial, tumbling, custom (--U, --kappa, --t-end) or all");
    omp_set_num_threads(threads);
    std::filesystem::create_directories(out_dir);
    // The paper's two kinds of flow, then planar elongation, a κ with both strain and rotation, a
    // biaxial elongation (the rods spread round a great circle, not peaked) and a tumbling shear.
    const Eigen::Matrix3d mixed = (Eigen::Matrix3d() << 0.5, 1, 0, 2, -1, 0, 0, 0, 0.5).finished();
    const Eigen::Matrix3d biaxial = Eigen::Vector3d(1.5, 1.5, -3).asDiagonal();
    const Case cases[] = {{"elongation", DoiModel{7.5, Flow::elongation(2.0)}, 6.0},
                          {"shear", DoiModel{4.0, Flow::shear(1.0)}, 10.0},
                          {"planar", DoiModel{6.0, Flow::planar_elongation(3.0)}, 6.0},
                          {"mixed", DoiModel{3.0, Flow(mixed)}, 6.0},
                          {"biaxial", DoiModel{3.0, Flow(biaxial)}, 6.0},
                          {"tumbling", DoiModel{6.0, Flow::shear(3.0)}, 8.0}};
    for (const auto& c : cases)
      if (which == "all" || which == c.name) run_case(c, g, out_dir);
    if (which == "custom") run_case(custom, g, out_dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "time_to_accuracy: error: %s\n", e.what());
    return 2;
  }
}
