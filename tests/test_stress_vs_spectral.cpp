// The Doi stress from each method's moments: SPH against the spectral oracle in shear, and the
// exact limits (no viscous stress at rest, no elastic stress in the isotropic state) for every method.
#include <doctest/doctest.h>

#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/stress.hpp"

using namespace kinsph;

namespace {

PolymerStress stress_of(const Solver& s, const DoiModel& m) {
  return polymer_stress(s.second_moment(), s.fourth_moment(), m.U, m.flow.kappa(s.time()));
}

}  // namespace

TEST_CASE("SPH stress in shear (U = 4, Pe = 1) within 2% of the spectral oracle") {
  // The paper's Fig. 8 flow. With its H = 0.42 (N = 1250, Dt = 0.05) the cusp-kernel bias puts
  // the steady stress 3.8% (Frobenius) off the oracle (docs/benchmarks.md, "Batched ensembles"),
  // independent of dt. The bias scales as H²: at H = 0.3 it is (0.3/0.42)² · 3.8% ≈ 1.9%, so this
  // cheaper run (N = 2000 keeps the variance small, t ≤ 1.5 keeps it to seconds) must be within 2%.
  // Before t = 1 the stress is still small and its relative error is dominated by N₂.
  const DoiModel model{4.0, Flow::shear(1.0)};
  SphOptions o;
  o.N = 2000;
  o.H = 0.3;
  o.dt = 0.02;
  SphSolver sph(model, o);
  sph.on_warning = {};
  SpectralOptions so;
  so.L = 24;  // U = 4, Pe = 1 is smooth: L = 24 against 32 agrees to ~1e-9 in the moments
  SpectralSolver spectral(model, so);
  for (double t : {1.0, 1.5}) {
    CAPTURE(t);
    sph.advance_to(t);
    spectral.advance_to(t);
    const Eigen::Matrix3d a = stress_of(sph, model).total(), b = stress_of(spectral, model).total();
    CHECK((a - b).norm() / b.norm() < 0.02);
    CHECK(a(0, 1) == doctest::Approx(b(0, 1)).epsilon(0.02).scale(0));
    // Sign conventions: shear along y with gradient x gives σ_xy > 0 and N1 = σ_yy − σ_xx > 0.
    CHECK(b(0, 1) > 0.0);
    CHECK(b(1, 1) - b(0, 0) > 0.0);
  }
}

TEST_CASE("at Pe = 0 the viscous stress is exactly zero for every method") {
  const DoiModel model{6.0, Flow::rest()};
  SphOptions o;
  o.N = 300;
  SphSolver sph(model, o);
  sph.on_warning = {};
  SpectralOptions so;
  so.L = 12;
  so.perturb = 0.05;  // an anisotropic ψ, so a zero viscous stress is not the isotropic one
  SpectralSolver spectral(model, so);
  BrownianOptions bo;
  bo.N = 5000;
  BrownianSolver bd(model, bo);
  for (Solver* s : std::initializer_list<Solver*>{&sph, &spectral, &bd}) {
    s->advance_to(0.1);
    const auto st = stress_of(*s, model);
    CHECK(st.viscous.norm() == 0.0);
    CHECK(st.elastic.norm() > 0.0);
  }
}

TEST_CASE("the isotropic state carries no elastic stress (spectral exactly; SPH to its sampling error)") {
  const DoiModel model{4.0, Flow::rest()};
  SpectralOptions so;
  so.L = 12;
  SpectralSolver spectral(model, so);
  // ψ = 1/(4π) exactly: moments exact to round-off; 3·(1 + U)·ε-sized terms.
  CHECK(stress_of(spectral, model).elastic.norm() < 1e-13);
  // Fibonacci points are quasi-uniform: their kernel estimate of ⟨uu⟩ − I/3 falls like N^(-3/2)
  // (8.8e-5 at N = 500, 1.0e-5 at N = 2000), and near isotropy |σ_e| ≤ 3(1 + U)|⟨uu⟩ − I/3| to
  // first order: ≤ 1.5e-4 here. A random start (sampling error ~N^(-1/2): |σ_e| ≈ 4e-3 at
  // N = 2000) fails that bound by a factor 27.
  SphOptions o;
  o.N = 2000;
  o.init = "fibonacci";
  SphSolver sph(model, o);
  sph.on_warning = {};
  CHECK(stress_of(sph, model).elastic.norm() < 1.5e-4);
}
