#include "tools/run_checkpoint.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/io/sph_checkpoint.hpp"

namespace kinsph::cli {

namespace {

// Options that do not change the trajectory: not recorded, and free to differ on a restart.
const std::set<std::string> kFreeOnRestart = {"t-end", "out",  "summary", "checkpoint", "checkpoint-every",
                                              "restart", "threads", "quiet", "config", "force"};
constexpr const char* kParameter = "param.";

}  // namespace

std::optional<io::CheckpointData> load_restart(Options& o) {
  if (!o.given("restart")) return std::nullopt;
  const std::string path = o.text("restart", "");
  io::CheckpointData data;
  try {
    data = io::read_checkpoint(path);
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --restart: " + std::string(e.what())};
  }
  std::map<std::string, std::string> recorded;
  for (const auto& [key, value] : data.text)
    if (key.rfind(kParameter, 0) == 0) recorded[key.substr(std::char_traits<char>::length(kParameter))] = value;
  if (recorded.empty()) throw UsageError{"option --restart: checkpoint '" + path + "' records no run parameters (allowed: a checkpoint written by kinsph run)"};
  for (const auto& [name, value] : o.values()) {
    if (kFreeOnRestart.count(name) || !o.given(name)) continue;
    const auto it = recorded.find(name);
    if (it == recorded.end() || it->second != value)
      throw UsageError{"option --" + name + ": value '" + value + "' differs from the checkpoint's '" +
                       (it == recorded.end() ? std::string("(unset)") : it->second) +
                       "' (allowed with --restart: --t-end, --out, --summary, --checkpoint, --checkpoint-every, "
                       "--threads, --quiet, --force)"};
  }
  for (const auto& [name, value] : recorded)
    if (!o.given(name)) o.set(name, value);
  return data;
}

void restore_run(Solver& solver, const io::CheckpointData& data, io::OutputClock& clock) {
  auto* sph = dynamic_cast<SphSolver*>(&solver);
  if (!sph) throw UsageError{"option --restart: only --method sph can be restarted"};
  try {
    io::restore_sph_state(*sph, data);
    clock.t0 = data.real_at("clock.t0");
    clock.every = data.real_at("clock.every");
    clock.taken = data.integer_at("clock.taken");
  } catch (const InvalidArgument& e) {
    throw UsageError{"option --restart: " + std::string(e.what())};
  }
}

bool continues_csv(const std::string& path, std::uint64_t rows, const Solver& solver) {
  std::ifstream in(path);
  std::string line, last;
  for (std::uint64_t k = 0; k <= rows; ++k) {
    if (!std::getline(in, line)) return false;
    last = line;
  }
  std::stringstream row(last);
  double t = 0, S = 0;
  char comma = 0;
  if (!(row >> t >> comma >> S) || comma != ',') return false;
  // 15 significant digits: a relative 1e-14 is the printing's rounding, never another run's value.
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-14 * std::max(1.0, std::abs(b)); };
  return same(t, solver.time()) && same(S, scalar_order_parameter(solver.second_moment()));
}

bool keep_csv_rows(const std::string& path, std::uint64_t rows) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string kept, line;
  for (std::uint64_t k = 0; k <= rows; ++k) {  // the header and `rows` rows, each ending in '\n'
    if (!std::getline(in, line) || in.eof()) return false;
    kept += line;
    kept += '\n';
  }
  in.close();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << kept;
  return static_cast<bool>(out);
}

CheckpointWriter::CheckpointWriter(std::string path, double every, std::map<std::string, std::string> parameters,
                                   const io::OutputClock& clock, const io::CheckpointData* restarted_from)
    : path_(std::move(path)), every_(every), parameters_(std::move(parameters)), clock_(clock),
      last_written_(clock.t0) {
  // t-end is recorded (a restart without --t-end runs to the original end) but may change.
  for (const auto& name : kFreeOnRestart)
    if (name != "t-end") parameters_.erase(name);
  if (restarted_from) {
    const auto it = restarted_from->reals.find("run.last_checkpoint");
    if (it != restarted_from->reals.end() && it->second.size() == 1) last_written_ = it->second[0];
  }
  if (const char* stall = std::getenv("KINSPH_TEST_STALL_CHECKPOINT")) stall_at_ = std::atoi(stall);
}

void CheckpointWriter::observe(const Solver& solver) {
  // Due at the first observation at or after last + every (a relative 1e-9 absorbs the rounding
  // of output times computed as t0 + k·every).
  if (solver.time() >= last_written_ + every_ * (1.0 - 1e-9)) write(solver, "ok");
}

void CheckpointWriter::write(const Solver& solver, const std::string& status) {
  const auto* sph = dynamic_cast<const SphSolver*>(&solver);
  if (!sph) throw UsageError{"option --checkpoint: only --method sph writes checkpoints"};
  if (status == "ok" && writes_ > 0 && solver.time() == last_written_) return;  // this state is on disk already
  io::CheckpointData data;
  data.text["kinsph.method"] = solver.method();
  data.text["run.status"] = status;
  for (const auto& [name, value] : parameters_) data.text[kParameter + name] = value;
  data.reals["clock.t0"] = {clock_.t0};
  data.reals["clock.every"] = {clock_.every};
  data.integers["clock.taken"] = {clock_.taken};
  data.reals["run.last_checkpoint"] = {solver.time()};
  io::put_sph_state(*sph, data);
  io::PartialWriteHook hook;
  if (++writes_ == stall_at_) {
    hook = [this](const std::string&) {
      std::ofstream(path_ + ".stalled") << "stalled\n";
      for (;;) ::pause();  // wait here, half-written, for the test's SIGKILL
    };
  }
  try {
    io::write_checkpoint(path_, data, hook);
  } catch (...) {
    failed_ = true;
    throw;
  }
  last_written_ = solver.time();
}

}  // namespace kinsph::cli
