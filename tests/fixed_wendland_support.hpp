#pragma once
// The setting of the extrapolation tests (test_richardson, test_cli_extrapolate): the mixed flow
// with strain and rotation (U = 3, a weakly ordered state the fixed widths resolve everywhere),
// its spectral oracle, and SPH with fixed Wendland widths from the Fibonacci start — the
// configuration whose error is a series in H² ∝ 1/N at a fixed neighbour count.
#include <Eigen/Dense>
#include <cstddef>
#include <vector>

#include "kinsph/core/flow.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

namespace kinsph_test {

inline kinsph::DoiModel mixed_flow() {
  return {3.0, kinsph::Flow((Eigen::Matrix3d() << 0.5, 1, 0, 2, -1, 0, 0, 0, 0.5).finished())};
}

/// ⟨uu⟩ of the spectral solver at L = 24 (converged to ≲ 1e-9 on this flow) at the sample times.
inline std::vector<Eigen::Matrix3d> spectral_oracle(const kinsph::DoiModel& model, double t_end) {
  kinsph::SpectralOptions so;
  so.L = 24;
  so.tol = 1e-10;
  kinsph::SpectralSolver oracle(model, so);
  return kinsph::sample_second_moments(oracle, t_end);
}

/// N particles at the fixed width H, a Wendland kernel (C2 unless told), Fibonacci start; the step
/// rule is the caller's.
inline kinsph::SphOptions fixed_wendland(std::size_t N, double H, kinsph::IntegratorKind integrator,
                                         kinsph::KernelKind kernel = kinsph::KernelKind::wendland) {
  kinsph::SphOptions o;
  o.N = N;
  o.H = H;
  o.kernel = kernel;
  o.width = kinsph::WidthMode::fixed;
  o.integrator = integrator;
  o.init = "fibonacci";
  return o;
}

/// ⟨uu⟩ of an SPH run at the sample times, its warnings silenced.
inline std::vector<Eigen::Matrix3d> sph_trajectory(const kinsph::DoiModel& model, const kinsph::SphOptions& o,
                                                   double t_end) {
  kinsph::SphSolver s(model, o);
  s.on_warning = {};
  return kinsph::sample_second_moments(s, t_end);
}

}  // namespace kinsph_test
