// kinsph compare: one case run by a method (SPH or BD) and by the spectral oracle on the same
// output times; prints the error in S and in ⟨uu⟩ over the trajectory and writes both side by side.
// For an oscillating ⟨uu⟩_xx (wagging in shear) it also prints both periods: there the error over
// a long run is mostly phase drift, and the period says how fast it accumulates.
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <tuple>
#include <cstdio>
#include <fstream>

#include "kinsph/core/errors.hpp"
#include "tools/commands.hpp"
#include "tools/option_table.hpp"
#include "tools/output_paths.hpp"
#include "tools/reproduce/reproduce_regime.hpp"
#include "tools/run_output.hpp"
#include "tools/solver_factory.hpp"

namespace kinsph::cli {

namespace {

class Recorder final : public Observer {
 public:
  void observe(const Solver& s) override {
    t.push_back(s.time());
    uu.push_back(s.second_moment());
  }
  std::vector<double> t;
  std::vector<Eigen::Matrix3d> uu;
};

struct ErrorStats {
  double max = 0, rms = 0, final = 0;
};

ErrorStats stats(const std::vector<double>& t, const std::vector<double>& e, double from) {
  ErrorStats s;
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (t[k] < from - 1e-12) continue;
    s.max = std::max(s.max, std::abs(e[k]));
    sum += e[k] * e[k];
    ++n;
  }
  s.rms = n ? std::sqrt(sum / n) : 0.0;
  s.final = e.empty() ? 0.0 : std::abs(e.back());
  return s;
}

}  // namespace

int compare_command(Options& o) {
  check_output_paths(given_outputs(o, {"out", "summary"}));
  const std::string method = o.choice("method", "sph", {"sph", "bd", "closure"});
  refuse_inapplicable(o, method);
  apply_defaults(o, method);
  refuse_for_pair(o, method);
  if (o.given("threads")) omp_set_num_threads(static_cast<int>(o.integer("threads", 1)));
  const double t_end = o.real("t-end", 10);
  const double every = o.real("every", 0.1);
  const double from = o.real("from");
  const double period_from = o.real("period-from");
  const DoiModel model = make_model(o);
  double predicted = 0.0;
  if (o.given("accuracy")) {
    const std::string choice = apply_accuracy_preset(o, method, model, t_end, predicted);
    if (!o.flag("quiet")) std::printf("%s\n", choice.c_str());
  }

  // The oracle: same model and start; isotropic means exactly 1/(4π), nematic-* the exact
  // equilibrium (the particle methods sample the same distributions).
  Options oracle_options = o;
  oracle_options.set("L", o.text("oracle-L"));
  oracle_options.set("tol", o.text("oracle-tol"));
  if (o.text("init", "isotropic") == "fibonacci") oracle_options.set("init", "isotropic");
  std::unique_ptr<Solver> solver, oracle;
  try {
    solver = make_solver(o, model, method);
    oracle = make_solver(oracle_options, model, "spectral");
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --" + e.parameter() + ": " + e.what()};
  }
  Recorder a, b;
  const auto start = std::chrono::steady_clock::now();
  // One progress line per run, on a terminal.
  const bool progress = !o.flag("quiet") && isatty(STDERR_FILENO);
  for (auto [s, recorder, label] : {std::tuple{solver.get(), &a, method}, std::tuple{oracle.get(), &b, std::string("oracle")}}) {
    ObserverList observers;
    observers.add(recorder);
    std::unique_ptr<ProgressBar> bar;
    if (progress) {
      bar = std::make_unique<ProgressBar>(s->time(), t_end, label);
      observers.add(bar.get());
    }
    run_observed(*s, t_end, every, observers);
  }
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<double> dS(a.t.size()), duu(a.t.size()), dxx(a.t.size()), xx(a.t.size()), xx_oracle(a.t.size());
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    dS[k] = scalar_order_parameter(a.uu[k]) - scalar_order_parameter(b.uu[k]);
    duu[k] = (a.uu[k] - b.uu[k]).norm();
    xx[k] = a.uu[k](0, 0);
    xx_oracle[k] = b.uu[k](0, 0);
    dxx[k] = xx[k] - xx_oracle[k];
  }
  const std::vector<double> maxima = interpolated_maxima(a.t, xx, period_from);
  const std::vector<double> maxima_oracle = interpolated_maxima(b.t, xx_oracle, period_from);
  const double period = mean_period(maxima), period_oracle = mean_period(maxima_oracle);
  // A period only when both series oscillate: the maxima of a steady state's noise are no wagging.
  const bool oscillates = both_oscillate(a.t, xx, xx_oracle, period_from);
  if (o.given("out")) {
    std::ofstream out(o.text("out", ""));
    if (!out) throw UsageError{"option --out: cannot open '" + o.text("out", "") + "' for writing"};
    out.precision(15);
    out << "t,S,S_oracle,S_error,uu_error_F";
    for (const char* c : {"xx", "xy", "xz", "yy", "yz", "zz"}) out << ",uu_" << c;
    for (const char* c : {"xx", "xy", "xz", "yy", "yz", "zz"}) out << ",uu_" << c << "_oracle";
    out << '\n';
    for (std::size_t k = 0; k < a.t.size(); ++k) {
      out << a.t[k] << ',' << scalar_order_parameter(a.uu[k]) << ',' << scalar_order_parameter(b.uu[k]) << ',' << dS[k]
          << ',' << duu[k];
      for (const auto* m : {&a.uu[k], &b.uu[k]})
        out << ',' << (*m)(0, 0) << ',' << (*m)(0, 1) << ',' << (*m)(0, 2) << ',' << (*m)(1, 1) << ',' << (*m)(1, 2)
            << ',' << (*m)(2, 2);
      out << '\n';
    }
  }
  const ErrorStats eS = stats(a.t, dS, from), eU = stats(a.t, duu, from), eX = stats(a.t, dxx, from);
  const double S_oracle_final = scalar_order_parameter(b.uu.back());
  if (o.given("summary")) {
    RunSummary s;
    s.method = method + " vs spectral";
    s.N = static_cast<std::size_t>(o.integer("N", 0));
    s.wall_seconds = wall_seconds;
    s.steps = solver->steps();
    s.t_final = solver->time();
    s.uu_final = a.uu.back();
    s.S_final = scalar_order_parameter(a.uu.back());
    s.parameters = resolved_parameters(o);
    s.extra = {{"S_oracle_final", S_oracle_final}, {"S_error_max", eS.max},   {"S_error_rms", eS.rms},
               {"S_error_final", eS.final},         {"uu_error_max", eU.max}, {"uu_error_rms", eU.rms},
               {"uu_error_final", eU.final},        {"uu_xx_error_max", eX.max}, {"from", from}};
    if (o.given("accuracy")) s.extra["accuracy_predicted_rms_error"] = predicted;
    add_pair_extras(s, *solver);
    if (oscillates) {
      s.extra["period"] = period;
      s.extra["period_oracle"] = period_oracle;
      s.extra["period_maxima"] = static_cast<double>(maxima.size());
      s.extra["period_maxima_oracle"] = static_cast<double>(maxima_oracle.size());
      s.extra["period_from"] = period_from;
    }
    write_summary_json(o.text("summary", ""), s);
  }
  if (!o.flag("quiet")) {
    std::printf("%s vs spectral oracle (L = %s), t in [%g, %g]:\n", method.c_str(), o.text("oracle-L").c_str(),
                from, t_end);
    std::printf("  S error        max %.3e  rms %.3e  final %.3e  (final S %.6f vs %.6f)\n", eS.max, eS.rms, eS.final,
                scalar_order_parameter(a.uu.back()), S_oracle_final);
    std::printf("  <uu> error (F) max %.3e  rms %.3e  final %.3e\n", eU.max, eU.rms, eU.final);
    // 1/3 is where <uu>_xx starts (isotropic) and the scale its plots are read on.
    std::printf("  <uu>_xx error  max %.3e  (%.1f%% of 1/3)\n", eX.max, 300.0 * eX.max);
    if (oscillates)
      std::printf("  <uu>_xx period %.5f vs %.5f (%+.3f%%) from %zu and %zu maxima after t = %g\n", period,
                  period_oracle, 100.0 * (period / period_oracle - 1.0), maxima.size(), maxima_oracle.size(),
                  period_from);
  }
  return 0;
}

}  // namespace kinsph::cli
