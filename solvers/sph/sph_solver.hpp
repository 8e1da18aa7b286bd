#pragma once
// The thin SPH driver: owns a particle store and advances Eq. 5 with the search, kernel-sum and
// moment modules. Everything heavy lives in those modules; this file only sequences them.
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "kinsph/core/aligned_vector.hpp"
#include "kinsph/solvers/sph/sph_options.hpp"
#include "kinsph/core/particle_store.hpp"
#include "kinsph/solvers/solver.hpp"
#include "kinsph/kernels/adaptive_width.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/search/search.hpp"

namespace kinsph {

/// Everything of an SphSolver that evolves during a run (for checkpoints): a solver built with
/// the same model and options that restores it continues bitwise as the original would.
struct SphState {
  ParticleStore store;  // slot order, ids, positions, widths and the last estimates, as they are
  double t = 0.0;
  std::uint64_t steps = 0, rejected = 0;
  double dt_next = 0.0;  // the adaptive integrator's next trial step
  bool fsal_valid = false, warned_step = false;
  Eigen::Matrix3d drift_matrix = Eigen::Matrix3d::Zero();
  std::vector<AlignedVector<double>> kx, ky, kz;  // stage rates by particle id (FSAL: stage 0)
};

class SphSolver final : public Solver {
 public:
  SphSolver(DoiModel model, SphOptions options);

  std::string method() const override { return "sph"; }
  double time() const override { return t_; }
  std::uint64_t steps() const override { return steps_; }
  void advance_to(double t_target) override;
  Eigen::Matrix3d second_moment() const override;
  FourthMoment fourth_moment() const override;
  std::vector<double> density_at(std::span<const Eigen::Vector3d> points) const override;

  /// One step of size dt with the configured fixed-step integrator (adaptive: one attempt loop;
  /// with options().auto_step, a step of at most dt).
  void step(double dt);

  const ParticleStore& particles() const noexcept { return store_; }
  /// Sources of the last evaluation's sums: N, or fewer where SphOptions::source_cap merged them.
  std::size_t source_count() const noexcept { return source_count_; }
  const SphOptions& options() const noexcept { return options_; }
  const DoiModel& model() const noexcept { return model_; }
  /// Largest stable fixed step for the current widths (see solvers/sph/stable_step.hpp).
  double stable_step() const;
  /// Step size the adaptive integrator will try next.
  double next_step_size() const noexcept { return dt_next_; }
  /// Rejected steps of the adaptive integrator so far.
  std::uint64_t rejected_steps() const noexcept { return rejected_; }
  /// Stages of the last `rkc` step (0 before one): the fewest that its stability needed.
  int chebyshev_stages() const noexcept { return chebyshev_stages_; }

  SphState state() const;
  /// Replace the evolving state. InvalidArgument("state.<field>") unless it fits these options
  /// (sizes, stage count, ids a permutation, unit positions, widths in (0, pi/4], finite time).
  void restore(const SphState& state);

  /// Receives warnings (default: one line on stderr). Set to {} to silence.
  std::function<void(const std::string&)> on_warning;

 private:
  void evaluate_rates(double t);                 // store.v* at the store's positions
  void save_rates(int stage);                    // store.v* → k_[stage] (by particle id)
  void save_start();                             // positions and widths → start arrays (by id)
  void restore_start();
  // u0 + dt Σ w_s k_s, normalised; with save_stage ≥ 0, save_rates(save_stage) first, in the same loop
  void set_stage_positions(double dt, std::span<const double> weights, int save_stage = -1);
  void check_state(double dt) const;             // divergence guard; throws RuntimeFailure
  void maybe_warn_step(double dt);
  /// The step to take after the first rate evaluation: dt_max, or with options().auto_step one of
  /// the equal steps (at most step_safety × stable_step() at the widths and drift just evaluated,
  /// a multiple of step_multiple in number) that cut dt_max, the remainder to the target.
  double choose_step(double dt_max);
  double step_fixed(double dt_max);  // returns the step taken
  void step_adaptive(double t_limit);
  void chebyshev_step(double dt);   // IntegratorKind::rkc: Runge–Kutta–Chebyshev, stages from the stable step
  double stable_step_of(IntegratorKind integrator) const;  // stable_step() as if for that integrator
  int chebyshev_stages_ = 0;        // of the last rkc step
  Eigen::Matrix3d mean_field_moment() const;

  DoiModel model_;
  SphOptions options_;
  ParticleStore store_;
  AnySearch search_;
  DensityEstimator estimator_;
  std::optional<AdaptiveWidthRule> width_rule_;
  double t_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t rejected_ = 0;
  double dt_next_ = 0.0;
  double planned_dt_ = 0.0, planned_target_ = 0.0;  // choose_step's equal steps of an interval
  bool fsal_valid_ = false;
  bool warned_step_ = false;
  Eigen::Matrix3d drift_matrix_ = Eigen::Matrix3d::Zero();
  // Stage rates and the step's starting state, indexed by particle id (the search reorders slots).
  std::vector<AlignedVector<double>> kx_, ky_, kz_;
  AlignedVector<double> ux0_, uy0_, uz0_, h0_;
  ParticleStore merged_;                      // merged sources (source_cap)
  CellListSearch merged_search_;
  std::vector<double> merged_mass_, merged_factor_;  // members per run; their mass factors in build order
  std::vector<double> run_x_, run_y_, run_z_;         // the runs' positions, in run order
  LocalityOrder locality_;                            // the query points' order, buffers kept
  std::vector<Eigen::Vector3d> query_points_, query_gradient_;
  bool merged_density_and_gradient();  // false (nothing written) where no run merges
  std::size_t source_count_ = 0;
};

}  // namespace kinsph
