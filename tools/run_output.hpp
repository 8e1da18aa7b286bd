#pragma once
// What `kinsph run` writes while a solver runs: the CSV of moments, a progress bar on a
// terminal, and the JSON summary. Rows are flushed as they come so a run that fails loses nothing.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string>

#include "kinsph/solvers/solver.hpp"

namespace kinsph::cli {

/// t,S,uu_xx,uu_xy,uu_xz,uu_yy,uu_yz,uu_zz,n_x,n_y,n_z — one row per observation.
/// Given the run's model, the polymer stress follows (solvers/stress.hpp, units νkT, at the row's t):
/// sigma_xx,sigma_xy,sigma_xz,sigma_yy,sigma_yz,sigma_zz (elastic + viscous), then the viscous
/// part alone, sigma_v_xx … sigma_v_zz.
class CsvObserver final : public Observer {
 public:
  explicit CsvObserver(const std::string& path);   // throws UsageError if the file cannot be opened
  /// append: add rows to an existing file (no header), as a restarted run does.
  CsvObserver(const std::string& path, bool append);
  CsvObserver(const std::string& path, bool append, const DoiModel& model);
  void observe(const Solver& solver) override;

 private:
  std::ofstream out_;
  std::string path_;
  std::optional<DoiModel> model_;  // set: write the stress columns
};

/// A one-line progress bar on stderr (a terminal), redrawn in place at each observation: the
/// line is cleared before each draw so no character of a longer one is left behind, and
/// warn() prints a warning on a line of its own, the bar drawn again below it.
class ProgressBar final : public Observer {
 public:
  /// `label` heads the line (e.g. "sph", "oracle").
  ProgressBar(double t_start, double t_end, std::string label = "");
  ~ProgressBar() override;
  void observe(const Solver& solver) override;
  /// Draw the bar at time t, with `detail` after it (e.g. "S = 0.87").
  void draw(double t, const std::string& detail);
  void warn(const std::string& message);

 private:
  double t_start_, t_end_;
  std::string label_, last_;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
};

/// Fans one observation out to several observers, and remembers the last ⟨uu⟩.
class ObserverList final : public Observer {
 public:
  void add(Observer* o) { list_.push_back(o); }
  void observe(const Solver& solver) override {
    for (auto* o : list_) o->observe(solver);
  }

 private:
  std::vector<Observer*> list_;
};

/// What a command writes with --summary. A field left empty is omitted from the JSON: no
/// placeholder zeros for what a method has no value of (N of the spectral method, the S of a
/// Couette gap, whose nodes each have their own).
struct RunSummary {
  std::string method, status = "ok", error;
  std::optional<double> S_final, wall_seconds, t_final;
  std::optional<Eigen::Matrix3d> uu_final;
  std::optional<std::uint64_t> steps;
  std::optional<std::size_t> N;
  std::map<std::string, std::string> parameters;   // every parameter used, as text
  std::map<std::string, double> extra;             // e.g. S_exact
};

/// JSON of the summary, with the kinsph version (kinsph/version.hpp).
/// A pair run's (ExtrapolatedSphSolver) fine N and coarse steps into the summary's extras
/// (its N and steps are the coarse N and the fine run's steps); nothing for another solver.
void add_pair_extras(RunSummary& summary, const Solver& solver);
void write_summary_json(const std::string& path, const RunSummary& summary);

}  // namespace kinsph::cli
