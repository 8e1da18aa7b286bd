#include "tools/option_table.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "kinsph/core/initial_states.hpp"
#include "kinsph/solvers/sph/sph_options.hpp"
#include "tools/reproduce/reproduce_regime.hpp"
#include "tools/solver_factory.hpp"
#include "tools/value_checks.hpp"

namespace kinsph::cli {

namespace {

std::string choices(const std::string& names) { return "one of " + names; }

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

template <class Table>
std::vector<std::string> names_of(const Table& table) {
  std::vector<std::string> names;
  for (const auto& [value, name] : table.entries) names.emplace_back(name);
  return names;
}

constexpr std::int64_t kTwoTo31 = std::int64_t{1} << 31;
constexpr std::int64_t kMaxSeed = std::numeric_limits<std::int64_t>::max();

std::vector<OptionSpec> make_table() {
  const auto not_aligned = [](InitialState s) { return !is_aligned(s); };
  const unsigned all_but_converge = kMethodCommands & ~kConvergeCommand;
  const unsigned all_but_couette = (kMethodCommands & ~kCouetteCommand) | kExtrapolateCommand;
  std::vector<std::string> methods;
  for (const auto& m : kMethods) methods.emplace_back(m.name);
  std::vector<std::string> closures_or_all = closure_names();
  closures_or_all.push_back("all");
  return {
      // The methods' options: the commands that run a method read them through make_model and make_solver.
      {"config", kAllMethods, "", "a readable TOML file of name = value lines", "options from a file; the command line overrides it", any_value()},
      {"method", kAllMethods, "", choices(join(methods, "|")), "the solution method", one_of(methods), all_but_converge},
      {"flow", kAllMethods, "", choices(join(flow_names(), "|")), "the velocity gradient kappa (shear: v_y = Pe x)", one_of(flow_names()), all_but_couette},
      {"kappa", kAllMethods, "D_r", "9 comma-separated finite numbers with zero trace, row-major", "kappa_ij = dv_i/dx_j of --flow custom", numbers(9), all_but_couette},
      {"U", kAllMethods, "", "a finite number in [0, 1e6]", "nematic strength of the Maier-Saupe potential", real_in(0, 1e6, Ends::closed)},
      {"Pe", kAllMethods, "D_r", "a finite number in [-1e6, 1e6]", "rate of the elongation or shear", real_in(-1e6, 1e6, Ends::closed), all_but_couette},
      {"N", kSph | kBd, "", "an integer in [1, 2^31]", "particles (sph) or rods (bd)", integer_in(1, kTwoTo31)},
      {"H", kSph, "rad", "a number in (0, pi/4 = 0.785398...]", "kernel width (the mean width with --width adaptive)", real_in(0, std::numbers::pi / 4, Ends::open_low)},
      {"width", kSph, "", choices(width_names.allowed()), "kernel widths: adaptive (paper 5.4) or all H", one_of(names_of(width_names))},
      {"kernel", kSph, "", choices(kernel_names.allowed()), "smoothing kernel", one_of(names_of(kernel_names))},
      {"search", kSph, "", choices(search_names.allowed()), "neighbour search", one_of(names_of(search_names))},
      {"integrator", kSph, "", choices(integrator_names.allowed()), "time integrator (adaptive: Bogacki-Shampine 3(2); rkc: Runge-Kutta-Chebyshev of order 2 at a fixed --dt, with the stages its stability needs)", one_of(names_of(integrator_names))},
      {"tol", kSph | kSpectral, "", "a number in (0, 1]", "local error tolerance (sph: --integrator adaptive only)", real_in(0, 1, Ends::open_low)},
      {"dt", kSph | kBd | kClosure, "1/D_r", "auto, or a finite number in (0, 1e6]", "time step; auto (sph): 0.8 x the stable step, every step", word_or("auto", real_in(0, 1e6, Ends::open_low))},
      {"t-end", kAllMethods, "1/D_r", "a finite number in [0, 1e9]", "end time", real_in(0, 1e9, Ends::closed)},
      {"every", kAllMethods, "1/D_r", "a finite number in (0, 1e9]", "output interval (output times are hit exactly)", real_in(0, 1e9, Ends::open_low), all_but_converge | kExtrapolateCommand},
      {"seed", kSph | kBd, "", "an integer in [0, 2^63 - 1]", "random seed of the initial state (bd: and of the noise)", integer_in(0, kMaxSeed)},
      {"init", kAllMethods, "", choices(initial_state_names.allowed()),
       "initial state (" + initial_state_names.allowed_if(not_aligned) + " for sph; aligned-* for bd only)", one_of(names_of(initial_state_names))},
      {"threads", kAllMethods, "", "an integer in [1, 1024]", "OpenMP threads (results do not depend on it)", integer_in(1, 1024), kSphCommands | kReproduceCommand},
      {"out", kAllMethods, "", "a writable file path", "CSV: t, S, <uu>, director, stress (README)", any_value(), kRunCommand | kCompareCommand | kClosureErrorCommand},
      {"summary", kAllMethods, "", "a writable file path", "JSON summary of the run", any_value(), all_but_converge},
      {"L", kSpectral, "", "an even integer in [2, 64]", "spherical-harmonic degree", even_integer_in(2, 64), kRunCommand | kCouetteCommand | kClosureErrorCommand},
      {"perturb", kSpectral | kClosure, "", "a number in [-0.1, 0.1]", "degree-2 perturbation of the initial density", real_in(-0.1, 0.1, Ends::closed), all_but_converge},
      {"mean-field", kSph, "", choices(mean_field_names.allowed()), "moments of the Maier-Saupe field: kernel (Eq. 10) or particles", one_of(names_of(mean_field_names))},
      {"pilot", kSph, "", choices(pilot_names.allowed()), "pilot density of adaptive widths (--width adaptive only)", one_of(names_of(pilot_names))},
      {"step-multiple", kSph, "", "an integer in [0, 2^20]", "with --dt auto: 0, full steps at the limit and a shortened last one before each output; m >= 1, each output interval in equal steps, a multiple of m in number (extrapolate's runs at N, 2N, 4N take 1, 2, 4 times m, and m = 1 if not given)", integer_in(0, 1 << 20)},
      {"source-cap", kSph, "", "0 (off) or a number in [1, 1e6]", "with --width fixed (not cusp): merge sources where a particle has 2x this many neighbours or more (peaked states)", real_in(0, 1e6, Ends::closed)},
      {"closure", kClosure, "", choices(join(closure_names(), "|")), "closure of <uuuu> in the second-moment equation", one_of(closure_names()), kMethodCommands & ~kClosureErrorCommand},
      {"accuracy", kSph | kSpectral | kBd, "", "a number in (0, 0.5] (bd: >= 1e-4; sph: >= 1e-3; isotropic start, fibonacci for sph and only fibonacci for its pair form)",
       "target RMS |d<uu>|_F over the run: picks N and dt (bd), L and tol (spectral) or N, H, kernel, widths and step (sph: one run from 3e-3 up, an (N, 2N) pair below; --pair or --pair=false asks for a form); explicit options override it", real_in(0, 0.5, Ends::open_low), kRunCommand | kCompareCommand},
      {"pair", kSph, "", "a flag (--pair=false, or false in a config file, turns it off)", "run N and 2N (H / sqrt 2, twice the step multiple or half a fixed --dt) side by side and output their extrapolation in 1/N, 2 X(2N) - X(N); fibonacci start only (the default with it)", boolean(), kRunCommand | kCompareCommand, "", true},

      // The commands' own options.
      {"quiet", kAllMethods, "", "a flag (--quiet=false, or false in a config file, turns it off)", "print nothing but errors", boolean(), kSphCommands, "", true},
      {"force", kAllMethods, "", "a flag (--force=false, or false in a config file, turns it off)", "with --restart: overwrite an --out CSV that is not this run's", boolean(), kRunCommand, "", true},
      {"vtk", kAllMethods, "", "a folder path", "SPH particles with psi, h: DIR/particles_NNNN.vtk, one per output time", any_value(), kRunCommand},
      {"checkpoint", kAllMethods, "", "a writable file path", "the full state, every --checkpoint-every, at the end and the last good state on failure (sph)", any_value(), kRunCommand},
      {"checkpoint-every", kAllMethods, "1/D_r", "a finite number in (0, 1e9]", "checkpoint interval", real_in(0, 1e9, Ends::open_low), kRunCommand, "1"},
      {"restart", kAllMethods, "", "a checkpoint written by kinsph run", "continue that run bitwise, with its parameters (only --t-end and the outputs may change)", any_value(), kRunCommand},
      {"oracle-L", kAllMethods, "", "an even integer in [2, 64]", "spherical-harmonic degree of the spectral oracle", even_integer_in(2, 64), kCompareCommand | kConvergeCommand, "32"},
      {"oracle-tol", kAllMethods, "", "a number in (0, 1]", "local error tolerance of the spectral oracle", real_in(0, 1, Ends::open_low), kCompareCommand, "1e-10"},
      {"from", kAllMethods, "1/D_r", "a finite number in [0, 1e9]", "errors are measured from this time on", real_in(0, 1e9, Ends::closed), kCompareCommand, "0"},
      {"period-from", kAllMethods, "1/D_r", "a finite number in [0, 1e9]", "wagging maxima are counted from this time on", real_in(0, 1e9, Ends::closed), kCompareCommand, text_of(kPeriodFrom)},
      {"quantity", kAllMethods, "", choices("S|uu_xx|uu_xy|uu_xz|uu_yy|uu_yz|uu_zz"), "the quantity whose error is estimated", one_of({"S", "uu_xx", "uu_xy", "uu_xz", "uu_yy", "uu_yz", "uu_zz"}), kConvergeCommand, "S"},
      {"target", kAllMethods, "", "a number in (0, 1]", "the estimated error to reach", real_in(0, 1, Ends::open_low), kConvergeCommand, "0.005"},
      {"max-N", kAllMethods, "", "an integer in [2, 2^31]", "the largest N tried", integer_in(2, kTwoTo31), kConvergeCommand, "20000"},
      {"out", kAllMethods, "", "a writable file path", "CSV: one row per pair of levels", any_value(), kConvergeCommand},
      {"runs", kAllMethods, "", "2 or 3", "runs at N, 2N (and 4N), H scaled as N^(-1/2)", integer_in(2, 3), kExtrapolateCommand, "3"},
      {"model", kAllMethods, "", choices("quadratic|log"), "error model of three runs: a/N + b/N^2, or (a + b ln N)/N", one_of({"quadratic", "log"}), kExtrapolateCommand, "quadratic"},
      {"out", kAllMethods, "", "a writable file path", "CSV of the extrapolated trajectory: t, S, <uu>", any_value(), kExtrapolateCommand},
      {"nodes", kAllMethods, "", "an integer in [1, 100000]", "material points across the gap", integer_in(1, 100000), kCouetteCommand, "16"},
      {"Re", kAllMethods, "", "a finite number in (0, 1e9]", "Reynolds number", real_in(0, 1e9, Ends::open_low), kCouetteCommand, "1"},
      {"beta", kAllMethods, "", "a number in (0, 1]", "polymer share of the viscosity", real_in(0, 1, Ends::open_low), kCouetteCommand, "0.2"},
      {"V", kAllMethods, "", "a finite number in [-1e4, 1e4]", "velocity of the moving wall", real_in(-1e4, 1e4, Ends::closed), kCouetteCommand, "4"},
      {"macro-dt", kAllMethods, "1/D_r", "a finite number in (0, 1e6]", "time step of the velocity", real_in(0, 1e6, Ends::open_low), kCouetteCommand, "0.05"},
      {"start", kAllMethods, "", choices("rest|linear"), "the velocity at t = 0", one_of({"rest", "linear"}), kCouetteCommand, "rest"},
      {"seeds", kAllMethods, "", choices("distinct|shared"), "random seeds of the nodes", one_of({"distinct", "shared"}), kCouetteCommand, "distinct"},
      {"png", kAllMethods, "", "a writable file path", "the velocity and stress profiles (gnuplot)", any_value(), kCouetteCommand},
      {"out", kAllMethods, "", "a path prefix", "PREFIX_velocity.csv and PREFIX_stress.csv", any_value(), kCouetteCommand, "couette"},
      {"closure", kAllMethods, "", choices(join(closures_or_all, "|")), "the closure scored (all: each)", one_of(closures_or_all), kClosureErrorCommand, "all"},
      {"U", kAllMethods, "", "a finite number in [0, 1e4]", "nematic strength of the Maier-Saupe potential", real_in(0, 1e4, Ends::closed), kExactCommand, "7.5"},
      {"Pe", kAllMethods, "D_r", "a finite number in [-1e4, 1e4]", "rate of the elongation", real_in(-1e4, 1e4, Ends::closed), kExactCommand, "2"},
      {"profile", kAllMethods, "", "a writable file path", "CSV of the steady density: theta, psi", any_value(), kExactCommand},
      {"points", kAllMethods, "", "an integer in [2, 1000000]", "rows of the profile", integer_in(2, 1000000), kExactCommand, "361"},
      {"out-dir", kAllMethods, "", "a writable directory path", "where the CSV, PNG and reproduce_summary.txt go", any_value(), kReproduceCommand, "."},
  };
}

}  // namespace

const std::vector<std::string>& flow_names() {
  static const std::vector<std::string> names = {"elongation", "shear", "rest", "custom"};
  return names;
}

const std::vector<CommandSpec>& command_table() {
  static const std::vector<CommandSpec> table = {
      {"run", kRunCommand, "[OPTIONS]   (with none: the paper's Fig. 5 case, S beside the exact value)",
       "Time in units of 1/D_r; S = sqrt(3/2 Q:Q) >= 0 with Q = <uu> - I/3."},
      {"exact", kExactCommand, "[OPTIONS]   (the exact steady S of elongation, and its density)", ""},
      {"compare", kCompareCommand, "[OPTIONS]   (a run, --method sph|bd|closure, beside the spectral oracle)", ""},
      {"reproduce", kReproduceCommand, "fig4|fig5|...|fig12|all [OPTIONS]   (the paper's figures: CSV + PNG)", ""},
      {"converge", kConvergeCommand, "[OPTIONS]   (SPH levels N2 = 2^(9/4) N1, H ~ N^(-1/9), error ~ 3.4 (q1 - q2))", ""},
      {"extrapolate", kExtrapolateCommand, "[OPTIONS]   (SPH at N, 2N, 4N and one neighbour count, extrapolated in N)",
       "Defaults: Wendland C4 kernel, fixed widths, Fibonacci start, N = 500, H = 0.447 (200 neighbours),\n"
       "Euler with --dt auto: the error is then a H^2 + b H^4 + a small part set by the neighbour count,\n"
       "which three runs in 1/N and 1/N^2 reduce to that part (docs/benchmarks.md, time to accuracy)."},
      {"couette", kCouetteCommand, "[OPTIONS]   (start-up of plane Couette flow, a material point at every node)", "docs/couette.md"},
      {"closure-error", kClosureErrorCommand, "[OPTIONS]   (closures of <uuuu> scored along a trajectory)", ""},
  };
  return table;
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = make_table();
  return table;
}

std::vector<const OptionSpec*> options_of(const std::string& command) {
  unsigned bit = 0;
  for (const auto& c : command_table())
    if (command == c.name) bit = c.bit;
  std::vector<const OptionSpec*> out;
  for (const auto& spec : option_table())
    if (spec.commands & bit) out.push_back(&spec);
  return out;
}

const OptionSpec& solver_option(const std::string& name) {
  for (const auto& spec : option_table())
    if (spec.name == name) return spec;  // the methods' entries come first
  throw std::out_of_range("no option --" + name + " in the option table");
}

unsigned method_bit(const std::string& method) {
  for (const auto& m : kMethods)
    if (method == m.name) return m.bit;
  return kBd;  // an unknown name: the command's choice("method") refuses it with the allowed list
}

std::string option_help(const OptionSpec& spec, const std::string& command) {
  std::string out = "--" + spec.name + (spec.unit.empty() ? "" : " [" + spec.unit + "]") + ": " + spec.meaning +
                    "\n      allowed: " + spec.allowed;
  if (!spec.fallback.empty()) return out + "; default: " + spec.fallback;
  if (!(spec.commands & kMethodCommands)) return out;
  // Each method's default, as `command` fills it in.
  std::string given;
  std::vector<std::string> values;
  for (const auto& [method, bit] : kMethods) {
    Options o(options_of(command));
    apply_defaults(o, method, command);
    if (!(spec.methods & bit) || !o.has(spec.name)) continue;
    values.push_back(o.text(spec.name, ""));
    given += (given.empty() ? "" : ", ") + std::string(method) + " " + values.back();
  }
  // One value when every method it applies to has the same default.
  const bool same = values.size() == std::size(kMethods) &&
                    std::all_of(values.begin(), values.end(), [&](const std::string& v) { return v == values[0]; });
  if (!given.empty()) out += "; default: " + (same ? values[0] : given);
  return out;
}

}  // namespace kinsph::cli
