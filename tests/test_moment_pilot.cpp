// The Bingham pilot of the adaptive widths (solvers/sph/moment_pilot.hpp): √(ψ_B ψ_iso) with ψ_B
// the Bingham density of the given ⟨uu⟩. Checked by quadrature on a quasi-uniform point set,
// independently of the fit's own moment formulas: ∫ pilot²/ψ_iso dA = ∫ ψ_B dA = 1 and
// ∫ u u pilot²/ψ_iso dA = ⟨uu⟩, in a frame that is not the coordinate frame. And the driver:
// the widths are a function of the positions alone, the same at 1 and 2 threads.
#include <doctest/doctest.h>

#include <omp.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "kinsph/core/flow.hpp"
#include "kinsph/core/initial_states.hpp"
#include "kinsph/core/particle_store.hpp"
#include "kinsph/solvers/sph/moment_pilot.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

using namespace kinsph;

namespace {
constexpr double psi_iso = 0.25 / std::numbers::pi;
}

TEST_CASE("Bingham pilot: isotropic <uu> gives psi_iso everywhere") {
  ParticleStore s;
  fill_fibonacci(s, 500);
  std::vector<double> psi(s.size());
  bingham_pilot_density(Eigen::Matrix3d::Identity() / 3.0, s, psi);
  for (double p : psi) CHECK(p == doctest::Approx(psi_iso).epsilon(1e-12));
}

TEST_CASE("Bingham pilot: pilot^2/psi_iso is the Bingham density of the given <uu> (quadrature)") {
  // A nematic-like <uu> (eigenvalues 0.7, 0.2, 0.1: |b| up to ~9, peaks of width ~0.3 rad) in a
  // rotated frame. Fibonacci points, equal weights 4π/N: for this smooth integrand the rule's error
  // is far below 1e-4 at N = 40000 (its error falls like N^(-3/2) or faster on analytic functions;
  // halving N moves the results by ≲ 3e-6 here).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d uu = R * Eigen::Vector3d(0.7, 0.2, 0.1).asDiagonal() * R.transpose();
  ParticleStore s;
  fill_fibonacci(s, 40000);
  std::vector<double> pilot(s.size());
  bingham_pilot_density(uu, s, pilot);
  double mass = 0;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double psi_b = pilot[i] * pilot[i] / psi_iso;
    const Eigen::Vector3d u(s.x[i], s.y[i], s.z[i]);
    mass += psi_b;
    m += psi_b * u * u.transpose();
  }
  const double w = 4 * std::numbers::pi / static_cast<double>(s.size());
  CHECK(mass * w == doctest::Approx(1.0).epsilon(1e-4));
  CHECK((m * w - uu).norm() < 1e-4);
}

TEST_CASE("Bingham pilot widths: the same at 1 and 2 threads, and smaller where psi is larger") {
  SphOptions o;
  o.N = 600;
  o.H = 0.3;
  o.kernel = KernelKind::wendland;
  o.pilot = PilotWidths::bingham;
  o.integrator = IntegratorKind::heun;
  o.init = "fibonacci";
  o.auto_step = true;
  const DoiModel model{7.5, Flow::elongation(2.0)};
  std::vector<std::vector<double>> h;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    SphSolver sph(model, o);
    sph.on_warning = {};
    sph.advance_to(0.3);
    const ParticleStore& p = sph.particles();
    std::vector<double> by_id(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = p.h()[i];
    h.push_back(by_id);
    // Stretching along z: particles near the poles (|z| > 0.9) sit where ψ is largest, so their
    // widths are below those near the equator (|z| < 0.3).
    double pole = 0, equator = 0;
    int np = 0, ne = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (std::abs(p.z[i]) > 0.9) pole += p.h()[i], ++np;
      if (std::abs(p.z[i]) < 0.3) equator += p.h()[i], ++ne;
    }
    REQUIRE(np > 0);
    REQUIRE(ne > 0);
    CHECK(pole / np < 0.8 * (equator / ne));
  }
  CHECK(h[0] == h[1]);
}
