#include "kinsph/solvers/sph/moment_pilot.hpp"

#include <cmath>
#include <numbers>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/parallel_threshold.hpp"
#include "kinsph/solvers/closure/bingham_inversion.hpp"

namespace kinsph {

void bingham_pilot_density(const Eigen::Matrix3d& uu, const ParticleStore& store, std::span<double> psi) {
  const std::size_t n = store.size();
  if (psi.size() != n) throw_invalid("psi.size()", static_cast<double>(psi.size()), "store.size()");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(uu);
  const BinghamFit fit = bingham_fit(eig.eigenvalues());
  const Eigen::Matrix3d B = eig.eigenvectors() * fit.b.asDiagonal() * eig.eigenvectors().transpose();
  const double log_z = fit.moments.log_normalisation;
  const double b00 = B(0, 0), b11 = B(1, 1), b22 = B(2, 2), b01 = 2 * B(0, 1), b02 = 2 * B(0, 2), b12 = 2 * B(1, 2);
  const double* x = store.x.data();
  const double* y = store.y.data();
  const double* z = store.z.data();
  double* out = psi.data();
  // The geometric mean of the Bingham density and the isotropic one (header: why ψ^(−1/4)).
  const double log_iso = std::log(0.25 / std::numbers::pi);
  for_each_index(n, n >= light_loop_parallel_from, [&](std::size_t i) {
    const double q = b00 * x[i] * x[i] + b11 * y[i] * y[i] + b22 * z[i] * z[i] + b01 * x[i] * y[i] +
                     b02 * x[i] * z[i] + b12 * y[i] * z[i];
    out[i] = std::exp(0.5 * (q - log_z + log_iso));
  });
}

}  // namespace kinsph
