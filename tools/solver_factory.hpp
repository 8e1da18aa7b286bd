#pragma once
// Turns validated options into a model and a solver of the chosen method, so `run` (and the
// comparisons built on it) share one reading of every option.
#include <cstdint>
#include <memory>

#include "kinsph/solvers/solver.hpp"
#include "tools/options.hpp"

namespace kinsph::cli {

/// The --closure values, in the library's order.
std::vector<std::string> closure_names();
/// UsageError for a given option that `method` (or the chosen flow, integrator, width rule) does
/// not use: accepted silently, it would be recorded in the summary as if it had been.
void refuse_inapplicable(const Options& options, const std::string& method);
DoiModel make_model(const Options& options);
/// Whether `method` runs an SPH pair (ExtrapolatedSphSolver): --pair, or --accuracy below 3e-3
/// without --pair (the preset's choice there).
bool runs_pair(const Options& options, const std::string& method);
/// UsageError, before anything runs, for what a pair cannot do: one run's particles (--vtk,
/// --checkpoint, --restart), a sampled --init, a --step-multiple its fine run would take past 2^20.
void refuse_for_pair(const Options& options, const std::string& method);
/// --accuracy E: the method's resolution from its error model (kinsph::choose_resolution), written
/// into every option of it the user did not give. Returns the one-line description of the choice
/// and sets `predicted` to the model's RMS error.
std::string apply_accuracy_preset(Options& options, const std::string& method, const DoiModel& model, double t_end,
                                  double& predicted);
std::unique_ptr<Solver> make_solver(const Options& options, const DoiModel& model, const std::string& method);
/// An SPH solver for `options` at N particles and width H (the rest as given), its warnings
/// silenced: for the commands that run SPH at several resolutions (converge, extrapolate); with
/// step_factor ≥ 1 its step multiple (SphOptions::step_multiple) is step_factor × --step-multiple
/// (1 if not given), with 0 as given. A bad value is a UsageError naming the option and the N.
std::unique_ptr<Solver> make_sph_solver_at(Options options, const DoiModel& model, double N, double H,
                                           std::int64_t step_factor = 0);
/// Fill in every option of `method` that was not given (the single table of defaults), with
/// `command`'s own where it has them (couette: the gap's case).
void apply_defaults(Options& options, const std::string& method, const std::string& command = "run");
/// Every parameter the solver uses (after apply_defaults), for the summary.
std::map<std::string, std::string> resolved_parameters(const Options& options);

}  // namespace kinsph::cli
