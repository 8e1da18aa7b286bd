#include "tools/solver_factory.hpp"

#include <unistd.h>

#include <cstdio>

#include "kinsph/solvers/closure/closure_solver.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/core/initial_states.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/accuracy/resolution.hpp"
#include "kinsph/solvers/accuracy/sph_resolution.hpp"
#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tools/option_table.hpp"
#include "tools/value_checks.hpp"

namespace kinsph::cli {

namespace {

/// The value of a choice option through its enum's name table (the one list of its names).
template <class Enum, std::size_t Count>
Enum pick(const Options& o, const NameTable<Enum, Count>& table, Enum fallback) {
  const std::string name(table.parameter);
  const std::string text = o.text(name, table.name(fallback));
  try {
    return table.parse(text);
  } catch (const InvalidArgument&) {
    throw UsageError{"option --" + name + ": value '" + text + "' is not allowed (allowed: " + table.allowed() + ")"};
  }
}

// The first of the options that work on one SPH run's particles that is given, or null.
const char* particle_output_given(const Options& o) {
  for (const char* one_run : {"vtk", "checkpoint", "restart"})
    if (o.given(one_run)) return one_run;
  return nullptr;
}

}  // namespace

std::vector<std::string> closure_names() {
  std::vector<std::string> names;
  for (ClosureKind k : all_closure_kinds()) names.push_back(closure_name(k));
  return names;
}

void refuse_inapplicable(const Options& o, const std::string& method) {
  for (const auto& spec : option_table()) {
    if (!o.given(spec.name) || (spec.methods & method_bit(method))) continue;
    std::string with;
    for (const auto& [m, bit] : kMethods)
      if (spec.methods & bit) with += (with.empty() ? "--method " : ", ") + std::string(m);
    throw UsageError{"option --" + spec.name + ": does not apply to --method " + method + " (allowed with: " + with + ")"};
  }
  const std::string flow = o.text("flow", "elongation");
  if (o.given("Pe") && (flow == "rest" || flow == "custom"))
    throw UsageError{"option --Pe: does not apply to --flow " + flow + " (allowed with: --flow elongation, shear)"};
  if (method == "sph") {
    if (o.given("tol") && o.text("integrator", "") != "adaptive")
      throw UsageError{"option --tol: does not apply to --integrator " + o.text("integrator", "") +
                       ", a fixed-step method (allowed with: --integrator adaptive)"};
    if (o.given("pilot") && o.text("width", "") == "fixed")
      throw UsageError{"option --pilot: does not apply to --width fixed, which has no pilot density (allowed with: --width adaptive)"};
    if (o.given("step-multiple") && (o.text("dt", "auto") != "auto" || o.text("integrator", "") == "adaptive"))
      throw UsageError{"option --step-multiple: does not apply to " +
                       std::string(o.text("dt", "auto") != "auto" ? "a fixed --dt" : "--integrator adaptive") +
                       ", whose steps are not the stable-step rule's (allowed with: --dt auto and a fixed-step integrator)"};
    if (o.text("integrator", "") == "rkc" && o.text("dt", "auto") == "auto")
      throw UsageError{"option --integrator: rkc needs a fixed --dt, not auto (its stages, not its step, follow the "
                       "stable step; allowed with: a fixed --dt such as 0.05, or the output interval --every)"};
    if (o.given("source-cap") && o.text("width", "") == "adaptive")
      throw UsageError{"option --source-cap: does not apply to --width adaptive, whose widths already follow the density (allowed with: --width fixed)"};
  }
}

bool runs_pair(const Options& o, const std::string& method) {
  if (method != "sph") return false;
  if (o.given("pair")) return o.flag("pair");
  return o.given("accuracy") && o.real("accuracy", 1.0) < sph_pair_below;
}

void refuse_for_pair(const Options& o, const std::string& method) {
  if (!runs_pair(o, method)) return;
  const std::string why = o.given("pair") ? "--pair" : "--pair (the --accuracy preset's form below 3e-3)";
  if (const char* one_run = particle_output_given(o))
    throw UsageError{std::string("option --") + one_run + ": works on one SPH run's particles, and " + why +
                     " runs two (allowed " +
                     (o.given("pair") ? "without --pair" : "with --accuracy >= 3e-3: one run") + ")"};
  const std::string init = o.text("init", "fibonacci");
  if (o.given("init") && init != "fibonacci")
    throw UsageError{"option --init: value '" + init + "' is not allowed with " + why +
                     ", whose runs would share a sampled start's first N samples (2 X(2N) - X(N) is then the mean of the other N: sqrt(2) times the noise of the run at 2N) (allowed with --pair: fibonacci)"};
  if (o.integer("N", 0) > (std::int64_t{1} << 30))
    throw UsageError{"option --N: " + o.text("N", "") + " is too large for " + why + " (its run at 2N must have at most 2^31)"};
  if (o.given("step-multiple") && o.integer("step-multiple", 0) > (std::int64_t{1} << 19))
    throw UsageError{"option --step-multiple: " + o.text("step-multiple", "") + " is too large for " + why +
                     " (its run at 2N takes twice it, at most 2^20)"};
}

std::string apply_accuracy_preset(Options& o, const std::string& method, const DoiModel& model, double t_end,
                                  double& predicted) {
  const double target = o.real("accuracy", 0.0);
  // SPH's model is measured from the Fibonacci set, the deterministic isotropic start.
  const std::string init = o.text("init", "isotropic");
  if (init != "isotropic" && !(method == "sph" && init == "fibonacci"))
    throw UsageError{"option --accuracy: the error models are measured from an isotropic start (allowed with: --init "
                     "isotropic, or fibonacci for sph)"};
  // The one run steps by RKC2 at a step the preset chooses: a stable-step option without an
  // integrator to go with it is refused before the pilot, not after it (nor ignored).
  if (method == "sph" && !runs_pair(o, method) && !o.given("integrator")) {
    const char* stable_step = o.given("step-multiple") ? "step-multiple"
                              : o.given("dt") && o.text("dt", "") == "auto" ? "dt"
                                                                            : nullptr;
    if (stable_step != nullptr)
      throw UsageError{std::string("option --") + stable_step +
                       ": does not apply to the --accuracy preset's one SPH run, which steps by RKC2 at a fixed step it "
                       "chooses (allowed with: --integrator euler, heun or rk4, whose step follows the stable-step rule)"};
  }
  // A given --pair (true or false) asks for that form; without it the preset picks (sph_pair_below).
  const SphPresetForm form = method != "sph" || !o.given("pair") ? SphPresetForm::automatic
                             : o.flag("pair")                   ? SphPresetForm::pair
                                                                : SphPresetForm::single;
  Resolution r;
  try {
    const Method m = method_names.parse(method);
    // A pilot takes seconds on strong flows: on a terminal each of its runs is shown as it ends.
    PilotProgress progress;
    if (!o.flag("quiet") && isatty(STDERR_FILENO))
      progress = [](const std::string& line) { std::fprintf(stderr, "accuracy pilot: %s\n", line.c_str()); };
    r = choose_resolution(m, model, t_end, target, progress, form);
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --accuracy: " + std::string(e.what())};
  }
  // The preset fills in; what the user wrote stands.
  auto choose = [&o](const char* name, const std::string& value) {
    if (!o.given(name)) o.set(name, value);
  };
  if (method == "bd") {
    choose("N", std::to_string(r.bd.N));
    choose("dt", text_of(r.bd.dt));
  } else if (method == "sph") {
    choose("N", std::to_string(r.sph.N));
    if (r.sph_pair) {
      choose("pair", "true");
      choose("step-multiple", std::to_string(r.sph.step_multiple));
    }
    // The width keeps the preset's neighbour count at the N that runs, the user's or the preset's.
    const auto N = static_cast<std::size_t>(o.integer("N", 0));
    const double step_rate = sph_step_rate(model, t_end);
    choose("H", text_of(r.sph_pair ? sph_pair_preset_options(N).H : sph_preset_options(N, step_rate).H));
    choose("kernel", to_string(r.sph.kernel));
    choose("width", to_string(r.sph.width));
    if (o.text("width", "") == "adaptive") choose("pilot", to_string(r.sph.pilot));
    choose("integrator", to_string(r.sph.integrator));
    // RKC2's step (the single run's) follows the N that runs, as H does; the others' follow the
    // widths (--dt auto).
    choose("dt", o.text("integrator", "") == "rkc" ? text_of(sph_preset_step(N, step_rate, r.sph_step_scale)) : "auto");
    choose("init", r.sph.init);
  } else {
    choose("L", std::to_string(r.spectral.L));
    choose("tol", text_of(r.spectral.tol));
  }
  refuse_inapplicable(o, method);  // what the user gave beside what the preset filled in
  predicted = r.predicted_rms_error;
  return r.description;
}

DoiModel make_model(const Options& o) {
  DoiModel model;
  model.U = o.real("U", 7.5);
  const std::string flow = o.choice("flow", "elongation", flow_names());
  const double Pe = o.real("Pe", 2.0);
  if (o.has("kappa") && flow != "custom")
    throw UsageError{"option --kappa: given with --flow " + flow + " (allowed only with --flow custom)"};
  if (flow == "elongation") {
    model.flow = Flow::elongation(Pe);
  } else if (flow == "shear") {
    model.flow = Flow::shear(Pe);
  } else if (flow == "rest") {
    model.flow = Flow::rest();
  } else {
    if (!o.has("kappa")) throw UsageError{"option --kappa: missing, and --flow custom needs it (allowed: 9 comma-separated finite numbers k11,k12,...,k33 with zero trace)"};
    const auto k = o.reals("kappa", 9);
    Eigen::Matrix3d kappa;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) kappa(r, c) = k[3 * r + c];
    try {
      model.flow = Flow(kappa, "custom");
    } catch (const InvalidArgument& e) {
      throw UsageError{"option --kappa: " + std::string(e.what())};
    }
  }
  return model;
}

std::unique_ptr<Solver> make_solver(const Options& o, const DoiModel& model, const std::string& method) {
  // Defaults are the options structs' own; only --dt auto is the command's (below).
  const std::string init(initial_state_names.name(pick(o, initial_state_names, InitialState::isotropic)));
  if (method == "sph") {
    SphOptions s;
    s.N = static_cast<std::size_t>(o.integer("N", static_cast<std::int64_t>(s.N)));
    s.H = o.real("H", s.H);
    s.width = pick(o, width_names, s.width);
    s.kernel = pick(o, kernel_names, s.kernel);
    s.search = pick(o, search_names, s.search);
    s.integrator = pick(o, integrator_names, s.integrator);
    // `auto` (the command's default): a safety factor times the stable-step estimate, before every step.
    s.auto_step = o.text("dt", "auto") == "auto";
    if (!s.auto_step) s.dt = o.real("dt", s.dt);
    s.tol = o.real("tol", s.tol);
    s.mean_field = pick(o, mean_field_names, s.mean_field);
    s.pilot = pick(o, pilot_names, s.pilot);
    s.source_cap = o.real("source-cap", s.source_cap);
    s.step_multiple = static_cast<std::uint32_t>(o.integer("step-multiple", s.step_multiple));
    s.seed = static_cast<std::uint64_t>(o.integer("seed", static_cast<std::int64_t>(s.seed)));
    s.init = init;
    if (o.flag("pair")) return std::make_unique<ExtrapolatedSphSolver>(model, s);
    return std::make_unique<SphSolver>(model, s);
  }
  if (method == "spectral") {
    SpectralOptions s;
    s.L = static_cast<int>(o.integer("L", s.L));
    s.tol = o.real("tol", s.tol);
    s.init = init;
    s.perturb = o.real("perturb", s.perturb);
    return std::make_unique<SpectralSolver>(model, s);
  }
  if (method == "closure") {
    ClosureOptions c;
    c.closure = parse_closure_kind(o.choice("closure", closure_name(c.closure), closure_names()));
    if (o.text("dt", "") == "auto")
      throw UsageError{"option --dt: value 'auto' has no stability estimate for --method closure (allowed: a number in (0, 1])"};
    c.dt = o.real("dt", c.dt);
    if (c.dt > 1.0) throw UsageError{"option --dt: value " + o.text("dt", "") + " is out of range for --method closure (allowed: a number in (0, 1])"};
    if (init == "fibonacci") throw UsageError{"option --init: value 'fibonacci' has no meaning for --method closure (allowed: isotropic|nematic-x|nematic-y|nematic-z)"};
    c.init = init;
    c.perturb = o.real("perturb", c.perturb);
    return std::make_unique<ClosureSolver>(model, c);
  }
  BrownianOptions b;
  b.N = static_cast<std::size_t>(o.integer("N", static_cast<std::int64_t>(b.N)));
  if (o.text("dt", "") == "auto")
    throw UsageError{"option --dt: value 'auto' has no stability estimate for --method bd (allowed: a finite number in (0, 1e6])"};
  b.dt = o.real("dt", b.dt);
  b.seed = static_cast<std::uint64_t>(o.integer("seed", static_cast<std::int64_t>(b.seed)));
  b.init = init;
  return std::make_unique<BrownianSolver>(model, b);
}

std::unique_ptr<Solver> make_sph_solver_at(Options o, const DoiModel& model, double N, double H, std::int64_t step_factor) {
  o.set("N", std::to_string(static_cast<long long>(N)));
  if (step_factor > 0) o.set("step-multiple", std::to_string(step_factor * o.integer("step-multiple", 1)));
  char h[32];
  std::snprintf(h, sizeof h, "%.17g", H);  // the width exactly, as the level's arithmetic gave it
  o.set("H", h);
  std::unique_ptr<Solver> solver;
  try {
    solver = make_solver(o, model, "sph");
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --" + e.parameter() + ": " + e.what() + " (at N = " + o.text("N", "") + ")"};
  }
  set_sph_warnings(*solver, {});
  return solver;
}

void apply_defaults(Options& o, const std::string& method, const std::string& command) {
  if (command == "couette") {
    // The gap's defaults: the paper's shear case (U = 4) at nominal Pe 4, elastic enough to show.
    for (const auto& [k, v] : std::vector<std::pair<const char*, const char*>>{
             {"U", "4"}, {"t-end", "4"}, {"every", "0.25"}, {"dt", method == "bd" ? "0.002" : "0.025"},
             {"integrator", "euler"}, {"N", method == "bd" ? "20000" : "300"}, {"H", "0.5"}, {"L", "16"}})
      o.set_default(k, v);
  }
  if (command == "extrapolate") {
    // The configuration whose error has the structure the extrapolation removes: fixed Wendland
    // widths at 200 neighbours (2NH²) from a deterministic start (a random one's noise is not a
    // series in 1/N); the C4 kernel, whose pairs and triples leave 2–6× less than the C2 kernel's
    // in weakly ordered flows (docs/benchmarks.md, "SPH convergence", 5.).
    for (const auto& [k, v] : std::vector<std::pair<const char*, const char*>>{
             {"kernel", "wendland-c4"}, {"width", "fixed"}, {"init", "fibonacci"}, {"N", "500"}, {"H", "0.4472135955"}})
      o.set_default(k, v);
  }
  // Each method's defaults, written as text from its options struct so that the summary records
  // exactly what the solver uses. The command's own: the paper's Fig. 5 case (elongation, U 7.5,
  // Pe 2, t_end 10, every 0.1) and, for SPH, --dt auto.
  std::vector<std::pair<std::string, std::string>> d = {
      {"method", "sph"}, {"flow", "elongation"}, {"U", "7.5"}, {"t-end", "10"}, {"every", "0.1"},
      // A pair's runs from one seed share their first N samples (ExtrapolatedSphSolver).
      {"init", method == "sph" && o.flag("pair") ? "fibonacci" : "isotropic"}};
  const std::string flow = o.text("flow", "elongation");
  if (flow == "elongation" || flow == "shear") d.push_back({"Pe", "2"});
  if (method == "sph") {
    const SphOptions s;
    d.insert(d.end(), {{"N", std::to_string(s.N)}, {"H", text_of(s.H)}, {"width", to_string(s.width)},
                       {"kernel", to_string(s.kernel)}, {"search", to_string(s.search)},
                       {"integrator", to_string(s.integrator)}, {"dt", "auto"},
                       {"mean-field", to_string(s.mean_field)}, {"seed", std::to_string(s.seed)}});
    if (o.text("integrator", to_string(s.integrator)) == std::string("adaptive")) d.push_back({"tol", text_of(s.tol)});
    if (o.text("width", to_string(s.width)) == std::string("adaptive")) d.push_back({"pilot", to_string(s.pilot)});
    else d.push_back({"source-cap", text_of(s.source_cap)});
  } else if (method == "spectral") {
    const SpectralOptions s;
    d.insert(d.end(), {{"L", std::to_string(s.L)}, {"tol", text_of(s.tol)}, {"perturb", text_of(s.perturb)}});
  } else if (method == "closure") {
    const ClosureOptions c;
    d.insert(d.end(), {{"closure", closure_name(c.closure)}, {"dt", text_of(c.dt)}, {"perturb", text_of(c.perturb)}});
  } else {
    const BrownianOptions b;
    d.insert(d.end(), {{"N", std::to_string(b.N)}, {"dt", text_of(b.dt)}, {"seed", std::to_string(b.seed)}});
  }
  for (const auto& [k, v] : d) o.set_default(k, v);
}

std::map<std::string, std::string> resolved_parameters(const Options& o) {
  std::map<std::string, std::string> p = o.values();
  p.erase("out");
  p.erase("summary");
  return p;
}

}  // namespace kinsph::cli
