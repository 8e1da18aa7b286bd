// kinsph closure-error: a closure scored a priori along a trajectory of the kinetic theory. The
// trajectory (spectral oracle by default, or SPH / BD) supplies the true ⟨uu⟩ and ⟨uuuu⟩ at every
// output time; each closure's ⟨uuuu⟩(⟨uu⟩) is compared with the true one, and so are the rate
// d⟨uu⟩/dt and the stress they give (solvers/closure/closure_error.hpp). Writes the errors over
// time as CSV and prints each closure's largest errors and when they occur.
#include <omp.h>

#include <cstdio>
#include <fstream>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/closure/closure_error.hpp"
#include "kinsph/solvers/closure/closure_kind.hpp"
#include "tools/commands.hpp"
#include "tools/run_output.hpp"
#include "tools/output_paths.hpp"
#include "tools/solver_factory.hpp"

namespace kinsph::cli {

namespace {

struct Scored {
  std::unique_ptr<Closure> closure;
  std::vector<ClosureError> errors;  // per output time
};

class ErrorRecorder final : public Observer {
 public:
  ErrorRecorder(std::vector<Scored>& scored, const DoiModel& model) : scored_(scored), model_(model) {}
  void observe(const Solver& s) override {
    t.push_back(s.time());
    const Eigen::Matrix3d uu = s.second_moment();
    S.push_back(scalar_order_parameter(uu));
    const FourthMoment uuuu = s.fourth_moment();
    for (auto& c : scored_) c.errors.push_back(closure_error(*c.closure, uu, uuuu, model_.U, model_.flow.kappa(s.time())));
  }
  std::vector<double> t, S;

 private:
  std::vector<Scored>& scored_;
  DoiModel model_;
};

}  // namespace

int closure_error_command(Options& o) {
  check_output_paths(given_outputs(o, {"out", "summary"}));  // before the trajectory is computed, not after
  const std::string method = o.choice("method", "spectral", {"spectral", "sph", "bd"});
  const std::string which = o.text("closure");  // a closure's name or all (its table entry)
  o.set("method", method);
  o.set("closure", which);
  apply_defaults(o, method);
  if (o.given("threads")) omp_set_num_threads(static_cast<int>(o.integer("threads", 1)));
  const double t_end = o.real("t-end", 10);
  const double every = o.real("every", 0.1);
  const DoiModel model = make_model(o);

  std::vector<Scored> scored;
  for (ClosureKind k : all_closure_kinds())
    if (which == "all" || which == closure_name(k)) scored.push_back({make_closure(k), {}});
  std::unique_ptr<Solver> solver;
  try {
    solver = make_solver(o, model, method);
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --" + e.parameter() + ": " + e.what()};
  }
  ErrorRecorder recorder(scored, model);
  run_observed(*solver, t_end, every, recorder);

  if (o.given("out")) {
    std::ofstream out(o.text("out", ""));
    if (!out) throw UsageError{"option --out: cannot open '" + o.text("out", "") + "' for writing"};
    out.precision(15);
    out << "t,S";
    for (const auto& c : scored)
      for (const char* q : {"uuuu_error_", "rate_error_", "stress_error_"}) out << ',' << q << c.closure->name();
    out << '\n';
    for (std::size_t k = 0; k < recorder.t.size(); ++k) {
      out << recorder.t[k] << ',' << recorder.S[k];
      for (const auto& c : scored) out << ',' << c.errors[k].fourth_moment << ',' << c.errors[k].rate << ',' << c.errors[k].stress;
      out << '\n';
    }
  }
  RunSummary summary;
  summary.method = "closure-error along " + method;
  summary.steps = solver->steps();
  summary.t_final = solver->time();
  summary.uu_final = solver->second_moment();
  summary.S_final = scalar_order_parameter(*summary.uu_final);
  summary.parameters = resolved_parameters(o);
  if (!o.flag("quiet")) std::printf("closure errors along the %s trajectory, t in [0, %g]:\n  %-13s %12s %12s %12s %8s\n",
                                    method.c_str(), t_end, "closure", "max |uuuu|", "max rate", "max stress", "at t");
  for (const auto& c : scored) {
    ClosureError worst;
    double t_worst = 0;
    for (std::size_t k = 0; k < c.errors.size(); ++k) {
      worst.fourth_moment = std::max(worst.fourth_moment, c.errors[k].fourth_moment);
      worst.stress = std::max(worst.stress, c.errors[k].stress);
      if (c.errors[k].rate > worst.rate) {
        worst.rate = c.errors[k].rate;
        t_worst = recorder.t[k];
      }
    }
    const std::string n = c.closure->name();
    summary.extra["uuuu_error_max_" + n] = worst.fourth_moment;
    summary.extra["rate_error_max_" + n] = worst.rate;
    summary.extra["stress_error_max_" + n] = worst.stress;
    if (!o.flag("quiet"))
      std::printf("  %-13s %12.3e %12.3e %12.3e %8.3g\n", n.c_str(), worst.fourth_moment, worst.rate, worst.stress, t_worst);
  }
  if (o.given("summary")) write_summary_json(o.text("summary", ""), summary);
  return 0;
}

}  // namespace kinsph::cli
