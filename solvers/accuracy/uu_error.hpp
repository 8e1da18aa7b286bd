#pragma once
// The accuracy measure of the time-to-accuracy grid, the --accuracy preset and `compare`:
// ⟨uu⟩ sampled at t = 0, every, 2·every, …, t_end, and the RMS over those samples of
// ‖⟨uu⟩ − ⟨uu⟩_reference‖_F (one realisation, no time averaging).
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "kinsph/solvers/solver.hpp"

namespace kinsph {

/// The error measure's output spacing (docs/benchmarks.md, time to accuracy).
inline constexpr double accuracy_sample_every = 0.1;

/// The sample times: t = 0 and then k·every up to t_end, round(t_end/every) + 1 of them, the last
/// one t_end exactly. InvalidArgument("t_end") unless finite ≥ 0, ("every") unless finite > 0.
std::vector<double> sample_times(double t_end, double every = accuracy_sample_every);

/// ⟨uu⟩ at the sample_times(t_end, every), advancing `solver` from time 0. InvalidArgument as
/// sample_times, and ("time") unless the solver is at t = 0.
std::vector<Eigen::Matrix3d> sample_second_moments(Solver& solver, double t_end,
                                                   double every = accuracy_sample_every);

/// sqrt(mean_k ‖a_k − b_k‖_F²). InvalidArgument("samples") if the sizes differ or are zero.
double rms_uu_error(std::span<const Eigen::Matrix3d> a, std::span<const Eigen::Matrix3d> b);

}  // namespace kinsph
