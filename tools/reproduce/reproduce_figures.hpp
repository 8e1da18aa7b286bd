#pragma once
// `kinsph reproduce`: one function per figure of the paper (§6). Each runs the paper's case,
// writes figN.csv and figN.png (gnuplot) into the output directory, and reports its numbers and
// checks through the context, so the command can print them and keep a summary file.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "kinsph/solvers/solver.hpp"
#include "tools/plot_gnuplot.hpp"
#include "tools/reproduce/reproduce_runner.hpp"

namespace kinsph::cli {

class FigureContext {
 public:
  FigureContext(std::string out_dir, std::FILE* summary, bool draw = true)
      : out_dir_(std::move(out_dir)), summary_(summary), draw_(draw) {}
  const std::string& out_dir() const { return out_dir_; }
  std::string path(const std::string& name) const { return out_dir_ + "/" + name; }
  /// A line for stdout and the summary file.
  void note(const char* format, ...) __attribute__((format(printf, 2, 3)));
  /// A pass/fail line; failures are counted for the exit status.
  void check(bool pass, const char* format, ...) __attribute__((format(printf, 3, 4)));
  int failures() const { return failures_; }
  /// Pictures not drawn: a missing or failing gnuplot is no failed check (the CSVs are written).
  int plot_failures() const { return plot_failures_; }
  /// Draw a plot; a gnuplot failure is reported once per plot (the CSV remains) and counted
  /// apart from the checks. Without gnuplot (said once, by the command) nothing is tried.
  void render(const LinePlot& plot);
  void render_script(const std::string& script_name, const std::string& script);
  /// The converged spectral oracle of a shear case, computed once per (U, Pe, t_end, every).
  const Trajectory& shear_oracle(const DoiModel& model, double Pe, double t_end, double every, int L_start);

 private:
  std::string out_dir_;
  std::FILE* summary_;
  void count_picture(bool drawn, const std::string& error);
  bool draw_ = true;
  int failures_ = 0, plot_failures_ = 0;
  std::map<std::string, Trajectory> oracles_;
};

/// Write a CSV: header names, then one row per index of the (equal-length) columns.
void write_columns(const std::string& path, const std::vector<std::string>& header,
                   const std::vector<std::vector<double>>& columns);

void figure_4_or_5(FigureContext& ctx, int figure);   // S(t), elongation, N 129 or 289
void figure_6(FigureContext& ctx);                    // steady S vs H, fit H_opt ≈ k/N^c
void figure_7(FigureContext& ctx);                    // ψ(θ), U 8, Pe 0.2
void figure_8(FigureContext& ctx);                    // shear U 4, Pe 1: N and H separately
void figure_9(FigureContext& ctx);                    // shear U 4, Pe 1: H ∝ empirical law
void figure_10_11(FigureContext& ctx, bool fixed, bool adaptive);  // shear U 8, Pe 21
void figure_11_converged(FigureContext& ctx);         // Fig. 11's case: Wendland, Bingham pilot, (N, 2N) pair
void figure_12(FigureContext& ctx);                   // shear U 8, Pe 100

}  // namespace kinsph::cli
