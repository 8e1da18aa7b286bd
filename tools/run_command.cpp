#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/exact_elongation.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/io/output_clock.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tools/commands.hpp"
#include "tools/option_table.hpp"
#include "tools/output_paths.hpp"
#include "tools/run_checkpoint.hpp"
#include "tools/run_output.hpp"
#include "tools/solver_factory.hpp"
#include "tools/vtk_writer.hpp"

namespace kinsph::cli {

namespace {

/// S = sqrt(3/2 Q:Q) of the exact uniaxial state, the convention of scalar_order_parameter():
/// |<P2(cos theta)>|, so that an oblate branch (Pe < 0) is compared like with like.
double steady_order_parameter(const ElongationSteadyState& state) { return std::abs(state.S); }

/// Below this exact S the state is isotropic within what any run here resolves (a sample of
/// N = 10^5 rods has S ~ 1/sqrt(N) ~ 3e-3 from noise alone), and a relative difference to it
/// says nothing: only the absolute one is printed.
constexpr double kRelativeDifferenceFrom = 1e-2;

std::string describe_difference(double S, double S_exact) {
  char text[96];
  if (S_exact < kRelativeDifferenceFrom)
    std::snprintf(text, sizeof text, "difference %+.6f", S - S_exact);
  else
    std::snprintf(text, sizeof text, "difference %+.6f (%+.3f%%)", S - S_exact, 100.0 * (S - S_exact) / S_exact);
  return text;
}

}  // namespace

int run_command(Options& o) {
  // Before anything is computed: every output writable, no two the same file.
  check_output_paths(given_outputs(o, {"out", "summary", "checkpoint"}));
  refuse_inapplicable(o, o.text("method", "sph"));
  const auto restart = load_restart(o);  // the checkpoint's parameters become the options
  const std::string method = o.choice("method", "sph", {"sph", "spectral", "bd", "closure"});
  apply_defaults(o, method);
  refuse_for_pair(o, method);
  if ((o.given("checkpoint") || restart) && method != "sph")
    throw UsageError{"option --checkpoint/--restart: not available for --method " + method + " (allowed: --method sph)"};

  const bool quiet = o.flag("quiet");
  if (o.given("threads")) omp_set_num_threads(static_cast<int>(o.integer("threads", 1)));
  const double t_end = o.real("t-end", 10);
  const double every = o.real("every", 0.1);
  const DoiModel model = make_model(o);

  RunSummary summary;
  summary.method = method;
  if (o.given("accuracy")) {
    double predicted = 0.0;
    const std::string choice = apply_accuracy_preset(o, method, model, t_end, predicted);
    if (!quiet) std::printf("%s\n", choice.c_str());
    summary.extra["accuracy_predicted_rms_error"] = predicted;
  }
  summary.parameters = resolved_parameters(o);
  std::unique_ptr<Solver> solver;
  try {
    solver = make_solver(o, model, method);
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --" + e.parameter() + ": " + e.what()};
  }
  io::OutputClock clock{solver->time(), every, 0};
  if (restart) {
    restore_run(*solver, *restart, clock);
    if (t_end < solver->time())
      throw UsageError{"option --t-end: value " + o.text("t-end", "") + " is before the checkpoint's t = " +
                       std::to_string(solver->time()) + " (allowed with --restart: --t-end >= the checkpoint's t)"};
  }
  std::unique_ptr<CheckpointWriter> checkpoint;
  if (o.given("checkpoint"))
    checkpoint = std::make_unique<CheckpointWriter>(
        o.text("checkpoint", ""), o.real("checkpoint-every"),
        resolved_parameters(o), clock, restart ? &*restart : nullptr);
  if (method == "sph" || method == "bd") summary.N = static_cast<std::size_t>(o.integer("N", 0));

  ObserverList observers;
  std::unique_ptr<CsvObserver> csv;
  if (o.given("out")) {
    // A restarted run keeps the rows up to its checkpoint and appends the rest, so the file ends
    // up as the uninterrupted run's; without those rows it starts a new file at the restart.
    // A file that is not this run's up to the checkpoint is someone's result: refused, unless --force.
    const std::string path = o.text("out", "");
    const bool exists = std::filesystem::exists(path);
    const bool append = restart && exists && continues_csv(path, clock.taken + 1, *solver) &&
                        keep_csv_rows(path, clock.taken + 1);
    if (restart && exists && !append && !o.flag("force"))
      throw UsageError{"option --out: '" + path + "' does not hold this run's rows up to the checkpoint's t = " +
                       std::to_string(solver->time()) +
                       " (allowed: the CSV the checkpointed run wrote, a new path, or --force to overwrite it)"};
    csv = std::make_unique<CsvObserver>(path, append, model);  // with the stress columns
    observers.add(csv.get());
  }
  std::unique_ptr<VtkObserver> vtk;  // DIR/particles_NNNN.vtk, one per output time
  if (o.given("vtk")) {
    if (method != "sph") throw UsageError{"option --vtk: writes SPH particles (allowed only with --method sph)"};
    // A restart continues the series after the checkpoint's frame, clock.taken.
    vtk = std::make_unique<VtkObserver>(o.text("vtk", ""), restart ? static_cast<int>(clock.taken) + 1 : 0);
    observers.add(vtk.get());
  }
  std::unique_ptr<ProgressBar> bar;
  if (!quiet && isatty(STDERR_FILENO)) {
    bar = std::make_unique<ProgressBar>(solver->time(), t_end);
    observers.add(bar.get());
    // A warning goes above the bar, on a line of its own.
    set_sph_warnings(*solver, [b = bar.get()](const std::string& message) { b->warn(message); });
  }

  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  try {
    if (!restart) observers.observe(*solver);  // a restarted run has its first observation already
    if (checkpoint) observers.add(checkpoint.get());
    io::run_outputs(*solver, clock, t_end, observers);
    if (checkpoint) checkpoint->write(*solver, "ok");
  } catch (const RuntimeFailure& e) {
    summary.status = "failed";
    summary.error = e.what();
    status = 1;
    if (checkpoint && !checkpoint->failed()) {
      // The solver restored the start of the failed step: that is the last good state.
      std::ostringstream os;
      try {
        checkpoint->write(*solver, "failed");
        os << " It was written to " << checkpoint->path() << " (t = " << solver->time() << ", step "
           << solver->steps() << "); continue with --restart " << checkpoint->path() << '.';
      } catch (const RuntimeFailure& w) {
        os << " Writing the last good state failed: " << w.what();
      }
      summary.error += os.str();
    } else if (!checkpoint && !dynamic_cast<ExtrapolatedSphSolver*>(solver.get())) {
      summary.error += " (Give --checkpoint FILE to have the last good state written.)";
    }
  }
  if (bar) set_sph_warnings(*solver, {});
  bar.reset();
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A failed pair's runs stand at different times, and their combination is no state of either.
  if (status == 0 || !dynamic_cast<ExtrapolatedSphSolver*>(solver.get())) {
    summary.uu_final = solver->second_moment();
    summary.S_final = scalar_order_parameter(*summary.uu_final);
  }
  summary.steps = solver->steps();
  summary.t_final = solver->time();
  add_pair_extras(summary, *solver);

  const bool elongation = o.text("flow", "") == "elongation";
  double S_exact = 0;
  if (elongation) {
    S_exact = steady_order_parameter(elongation_steady_state(model.U, o.real("Pe", 2)));
    summary.extra["S_exact"] = S_exact;
  }
  if (o.given("summary")) write_summary_json(o.text("summary", ""), summary);
  if (status != 0) {
    std::cerr << "kinsph: error: " << summary.error << '\n';
    return status;
  }
  if (!quiet) {
    std::printf("%s  ", method.c_str());
    if (summary.N && o.flag("pair")) std::printf("pair N=%zu and %zu  ", *summary.N, 2 * *summary.N);
    else if (summary.N) std::printf("N=%zu  ", *summary.N);
    std::printf("t=%g  steps=%llu  wall=%.3fs\n", *summary.t_final, static_cast<unsigned long long>(*summary.steps),
                *summary.wall_seconds);
    if (elongation)
      std::printf("S = %.6f   exact steady S = %.6f   %s\n", *summary.S_final, S_exact,
                  describe_difference(*summary.S_final, S_exact).c_str());
    else
      std::printf("S = %.6f\n", *summary.S_final);
  }
  return 0;
}

int exact_command(Options& o) {
  if (o.given("profile")) check_output_paths({{"profile", o.text("profile", "")}});
  const double U = o.real("U");
  const double Pe = o.real("Pe");
  const auto states = elongation_steady_states(U, Pe);
  // S as `run` reports it (>= 0, order_parameter.hpp); the sign of <P2(cos theta)> about the
  // stretch axis z tells the prolate branch (+) from the oblate one (-).
  std::printf("%.15f\n", steady_order_parameter(states.front()));
  if (states.front().S < 0)
    std::fprintf(stderr, "kinsph: oblate: <P2(cos theta)> about the stretch axis z = %.12f\n", states.front().S);
  if (states.size() > 1) {
    std::fprintf(stderr, "kinsph: %zu steady branches at U = %g, Pe = %g: <P2(cos theta)> =", states.size(), U, Pe);
    for (const auto& s : states) std::fprintf(stderr, " %.12f", s.S);
    std::fprintf(stderr, " (first: the branch printed above)\n");
  }
  if (o.given("profile")) {
    const std::string path = o.text("profile", "");
    const auto points = o.integer("points");
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw UsageError{"option --profile: cannot open '" + path + "' for writing"};
    std::fprintf(f, "theta,psi\n");
    for (std::int64_t k = 0; k < points; ++k) {
      const double theta = 3.14159265358979323846 * static_cast<double>(k) / static_cast<double>(points - 1);
      std::fprintf(f, "%.15g,%.15g\n", theta, states.front().density(theta));
    }
    std::fclose(f);
  }
  return 0;
}

}  // namespace kinsph::cli
