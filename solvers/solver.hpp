#pragma once
// The one interface every method (SPH, spectral Galerkin, Brownian dynamics) offers, so a run,
// an observer or a comparison never needs to know which method it drives.
#include <Eigen/Dense>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "kinsph/core/flow.hpp"
#include "kinsph/core/order_parameter.hpp"

namespace kinsph {

/// The physics shared by all methods: nematic strength U and the flow κ(t). D_r = 1.
struct DoiModel {
  double U = 0.0;
  Flow flow;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string method() const = 0;
  virtual double time() const = 0;
  /// Time steps taken so far (accepted steps for adaptive integrators).
  virtual std::uint64_t steps() const = 0;
  /// Advance until time() == t_target exactly (the last step is shortened to land on it, or the
  /// interval is cut into equal steps: SPH with SphOptions::step_multiple ≥ 1).
  virtual void advance_to(double t_target) = 0;
  virtual Eigen::Matrix3d second_moment() const = 0;
  virtual FourthMoment fourth_moment() const = 0;
  /// ψ at arbitrary unit vectors (for ψ(θ) profiles and pictures).
  virtual std::vector<double> density_at(std::span<const Eigen::Vector3d> points) const = 0;
};

/// Receives the state at t = 0 and at every output time.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void observe(const Solver& solver) = 0;
};

/// Drive a solver from its current time to t_end, calling the observer at the start and every
/// `every` (output times are k·every from the start, the last one clipped to t_end).
void run_observed(Solver& solver, double t_end, double every, Observer& observer);

}  // namespace kinsph
