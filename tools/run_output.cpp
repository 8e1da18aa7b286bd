#include "tools/run_output.hpp"

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/stress.hpp"
#include "kinsph/version.hpp"
#include "tools/options.hpp"
#include "tools/value_checks.hpp"

namespace kinsph::cli {

CsvObserver::CsvObserver(const std::string& path) : CsvObserver(path, false) {}

CsvObserver::CsvObserver(const std::string& path, bool append)
    : out_(path, append ? std::ios::app : std::ios::trunc), path_(path) {
  if (!out_) throw UsageError{"option --out: cannot open '" + path + "' for writing"};
  if (!append) out_ << "t,S,uu_xx,uu_xy,uu_xz,uu_yy,uu_yz,uu_zz,n_x,n_y,n_z\n";
  out_.precision(15);
}

CsvObserver::CsvObserver(const std::string& path, bool append, const DoiModel& model)
    : out_(path, append ? std::ios::app : std::ios::trunc), path_(path), model_(model) {
  if (!out_) throw UsageError{"option --out: cannot open '" + path + "' for writing"};
  if (!append) {
    out_ << "t,S,uu_xx,uu_xy,uu_xz,uu_yy,uu_yz,uu_zz,n_x,n_y,n_z";
    for (const char* part : {"sigma_", "sigma_v_"})
      for (const char* c : {"xx", "xy", "xz", "yy", "yz", "zz"}) out_ << ',' << part << c;
    out_ << '\n';
  }
  out_.precision(15);
}

void CsvObserver::observe(const Solver& solver) {
  const Eigen::Matrix3d uu = solver.second_moment();
  const Eigen::Vector3d n = director(uu);
  out_ << solver.time() << ',' << scalar_order_parameter(uu) << ',' << uu(0, 0) << ',' << uu(0, 1) << ',' << uu(0, 2)
       << ',' << uu(1, 1) << ',' << uu(1, 2) << ',' << uu(2, 2) << ',' << n(0) << ',' << n(1) << ',' << n(2);
  if (model_) {
    const PolymerStress s = polymer_stress(uu, solver.fourth_moment(), model_->U, model_->flow.kappa(solver.time()));
    for (const Eigen::Matrix3d& m : {s.total(), s.viscous})
      out_ << ',' << m(0, 0) << ',' << m(0, 1) << ',' << m(0, 2) << ',' << m(1, 1) << ',' << m(1, 2) << ',' << m(2, 2);
  }
  out_ << '\n';
  out_.flush();
}

ProgressBar::ProgressBar(double t_start, double t_end, std::string label)
    : t_start_(t_start), t_end_(t_end), label_(std::move(label)), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::cerr << '\n';
}

void ProgressBar::observe(const Solver& solver) {
  char detail[32];
  std::snprintf(detail, sizeof detail, "S = %.5f", scalar_order_parameter(solver.second_moment()));
  draw(solver.time(), detail);
}

void ProgressBar::draw(double t, const std::string& detail) {
  const double span = t_end_ - t_start_;
  const double f = span > 0 ? std::clamp((t - t_start_) / span, 0.0, 1.0) : 1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int width = 30;
  const int filled = static_cast<int>(f * width);
  char line[200];
  std::snprintf(line, sizeof line, "%s%s[%-*s] %3.0f%%  t = %.3g / %.3g  %s  %.1fs elapsed, ~%.0fs left",
                label_.c_str(), label_.empty() ? "" : " ", width, std::string(filled, '#').c_str(), 100 * f, t, t_end_,
                detail.c_str(), elapsed, f > 0 ? elapsed * (1 - f) / f : 0.0);
  last_ = line;
  std::cerr << "\r\033[K" << line << std::flush;  // \033[K: clear to the end of the line
  drawn_ = true;
}

void ProgressBar::warn(const std::string& message) {
  if (drawn_) std::cerr << "\r\033[K";
  std::cerr << "kinsph: warning: " << message << '\n';
  if (drawn_) std::cerr << last_ << std::flush;
}

namespace {
// Numbers stay numbers; a non-finite one (a diverged run) is JSON's null.
nlohmann::ordered_json json_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
}  // namespace

void add_pair_extras(RunSummary& summary, const Solver& solver) {
  if (const auto* pair = dynamic_cast<const ExtrapolatedSphSolver*>(&solver)) {
    summary.extra["N_fine"] = static_cast<double>(pair->fine().options().N);
    summary.extra["steps_coarse"] = static_cast<double>(pair->coarse().steps());
  }
}

void write_summary_json(const std::string& path, const RunSummary& s) {
  nlohmann::ordered_json j;
  j["kinsph_version"] = version_string;
  j["method"] = s.method;
  j["status"] = s.status;
  if (!s.error.empty()) j["error"] = s.error;
  if (s.N) j["N"] = *s.N;
  if (s.steps) j["steps"] = *s.steps;
  if (s.t_final) j["t_final"] = json_number(*s.t_final);
  if (s.wall_seconds) j["wall_seconds"] = json_number(*s.wall_seconds);
  if (s.S_final) j["S_final"] = json_number(*s.S_final);
  if (s.uu_final) {
    auto& uu = j["uu_final"] = nlohmann::ordered_json::array();  // row-major
    for (int k = 0; k < 9; ++k) uu.push_back(json_number((*s.uu_final)(k / 3, k % 3)));
  }
  for (const auto& [k, v] : s.extra) j[k] = json_number(v);
  auto& p = j["parameters"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : s.parameters) {
    const auto number = parse_real(v);
    if (number && k != "kappa")
      p[k] = *number;
    else
      p[k] = v;
  }
  // Write to a temporary file and rename, so a reader never sees half a summary.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw UsageError{"option --summary: cannot open '" + path + "' for writing"};
    out << j.dump(2) << '\n';
    if (!out) throw UsageError{"option --summary: writing '" + path + "' failed"};
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw UsageError{"option --summary: cannot rename onto '" + path + "'"};
}

}  // namespace kinsph::cli
