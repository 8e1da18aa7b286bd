#pragma once
// SPH at N and 2N run side by side and read as one solver: every quantity is the pair's
// Richardson extrapolation in 1/N, 2·X(2N) − X(N) (richardson.hpp at p = 1). At one neighbour
// count (H² ∝ 1/N) the kernel's leading bias is c·H² ∝ 1/N, and with `--dt auto` in equal steps
// (SphOptions::step_multiple m and 2m, whose counts are exactly 2× where the limits halve with N:
// fixed widths; with adaptive widths nearly) Euler's O(dt) error is the same series, so the pair
// cancels both and leaves the next terms (H⁴, dt², and what the neighbour count sets). The start
// is the Fibonacci set: a sampled one, from one seed, would give both runs the same first N
// samples, and the pair √2 times the fine run's noise at t = 0. Why a Solver: `run`, its observers, `compare` and the --accuracy preset drive it
// like any method, and its ⟨uu⟩ trajectory is the extrapolated one.
#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "kinsph/solvers/solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

namespace kinsph {

/// The fine run's options: 2N particles, H/√2, and with auto_step twice the coarse run's step
/// multiple (a coarse multiple of 0 is taken as 1: the pair needs equal steps to keep the ratio),
/// else half its dt (dt ∝ H², as the stability limit). InvalidArgument("step_multiple") if the
/// fine multiple would pass 2^20, ("N") if 2N would pass 2^31.
SphOptions extrapolation_partner(SphOptions coarse);

class ExtrapolatedSphSolver final : public Solver {
 public:
  /// `coarse` is the run at N; the partner at 2N is extrapolation_partner(coarse) (its
  /// InvalidArgument, before either run is made). InvalidArgument("init") unless the start is
  /// fibonacci: a sampled one gives both runs the same first N samples.
  ExtrapolatedSphSolver(const DoiModel& model, const SphOptions& coarse);

  std::string method() const override { return "sph-pair"; }
  /// The time both runs have reached.
  double time() const override { return std::min(coarse_.time(), fine_.time()); }
  /// The fine run's steps (it has twice the coarse run's with auto steps).
  std::uint64_t steps() const override { return fine_.steps(); }
  /// Coarse run first, then the fine one; a RuntimeFailure names the run's N. After one the runs
  /// may stand at different times (each at the start of its failed step or at the target), so the
  /// moments then mix two times: time() is the earlier.
  void advance_to(double t_target) override;
  Eigen::Matrix3d second_moment() const override;
  FourthMoment fourth_moment() const override;
  /// 2ψ_{2N} − ψ_N: the extrapolated density (not positive everywhere where ψ is near zero).
  std::vector<double> density_at(std::span<const Eigen::Vector3d> points) const override;

  const SphSolver& coarse() const noexcept { return coarse_; }
  const SphSolver& fine() const noexcept { return fine_; }
  /// Both runs' warnings (each prefixed by its N).
  void set_on_warning(const std::function<void(const std::string&)>& on_warning);

 private:
  SphSolver coarse_, fine_;
};

/// Where an SPH run's warnings go, for an SphSolver or a pair (empty: silenced); false, and nothing
/// set, for another method. What a command that drives any Solver calls.
bool set_sph_warnings(Solver& solver, const std::function<void(const std::string&)>& on_warning);

}  // namespace kinsph
