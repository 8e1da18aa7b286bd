#pragma once
// Checkpoint and restart of `kinsph run` (docs/robustness.md): --checkpoint FILE writes the full
// state every --checkpoint-every T (at the first output time at or after each multiple), at the
// end, and — when the run diverges — the last good state; --restart FILE continues such a run
// bitwise, with the checkpoint's parameters (only --t-end and the output options may change).
#include <optional>
#include <set>
#include <string>

#include "kinsph/solvers/io/checkpoint_file.hpp"
#include "kinsph/solvers/io/output_clock.hpp"
#include "kinsph/solvers/solver.hpp"
#include "tools/options.hpp"

namespace kinsph::cli {

/// With --restart FILE: read and verify the checkpoint and give every parameter it records to
/// `options` (an option given again must have the recorded value unless it is one that may
/// change on a restart). UsageError naming --restart if the file is refused.
std::optional<io::CheckpointData> load_restart(Options& options);

/// Restore a solver built from the restored options, and the output clock. UsageError on mismatch.
void restore_run(Solver& solver, const io::CheckpointData& data, io::OutputClock& clock);

/// Whether the CSV at `path` holds `rows` data rows of which the last is the restored solver's
/// state: its t and S as the solver has them (to the CSV's 15 significant digits).
bool continues_csv(const std::string& path, std::uint64_t rows, const Solver& solver);

/// Keep the header and the first `rows` data rows of the CSV at `path` (a restarted run then
/// appends the rest). Returns false, leaving the file alone, if it does not hold them all.
bool keep_csv_rows(const std::string& path, std::uint64_t rows);

class CheckpointWriter final : public Observer {
 public:
  /// `parameters`: every option that rebuilds the solver. `clock`: the run's output clock.
  CheckpointWriter(std::string path, double every, std::map<std::string, std::string> parameters,
                   const io::OutputClock& clock, const io::CheckpointData* restarted_from);
  /// Writes when the observation is due.
  void observe(const Solver& solver) override;
  /// Writes now (end of run, last good state); `status` is recorded ("ok", "failed").
  void write(const Solver& solver, const std::string& status);
  const std::string& path() const noexcept { return path_; }
  /// Whether a write failed (then the run's error is that failure, and no retry is made).
  bool failed() const noexcept { return failed_; }

 private:
  std::string path_;
  double every_;
  std::map<std::string, std::string> parameters_;
  const io::OutputClock& clock_;
  double last_written_;
  int writes_ = 0;
  bool failed_ = false;
  int stall_at_ = 0;  // KINSPH_TEST_STALL_CHECKPOINT: the write that stalls half-way (tests)
};

}  // namespace kinsph::cli
