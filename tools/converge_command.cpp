// kinsph converge: the paper's convergence procedure (§5.2). Runs N₁ and N₂ = 2^(9/4) N₁ with
// H scaled as N^(−1/9), estimates the error of the N₁ run as ε₁ ≈ 3.4 (q₁ − q₂), and refines
// (N₁ ← N₂) until the estimate falls below --target; beside each estimate it prints the true
// error against the spectral oracle, so the estimator itself is put to the test.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "tools/commands.hpp"
#include "tools/reproduce/reproduce_fit.hpp"
#include "tools/reproduce/reproduce_runner.hpp"
#include "tools/solver_factory.hpp"

namespace kinsph::cli {

namespace {

double quantity_at_end(Solver& solver, double t_end, Quantity q) {
  solver.advance_to(t_end);
  return quantity_of(solver.second_moment(), q);
}

double sph_quantity(const Options& o, const DoiModel& model, double N, double H, double t_end, Quantity q) {
  const std::unique_ptr<Solver> solver = make_sph_solver_at(o, model, N, H);
  return quantity_at_end(*solver, t_end, q);
}

}  // namespace

int converge_command(Options& o) {
  apply_defaults(o, "sph");
  if (o.given("threads")) omp_set_num_threads(static_cast<int>(o.integer("threads", 1)));
  const Quantity q = parse_quantity(o.text("quantity"));
  const double target = o.real("target");
  const double max_N = static_cast<double>(o.integer("max-N"));
  const double t_end = o.real("t-end", 10);
  const int oracle_L = static_cast<int>(o.integer("oracle-L"));
  const DoiModel model = make_model(o);
  double N1 = static_cast<double>(o.integer("N", 289));
  double H1 = o.real("H", 0.6);

  // The oracle from the exactly isotropic start (the SPH start is a random sample of it) or the
  // same nematic equilibrium.
  SpectralOptions so;
  so.L = oracle_L;
  so.tol = 1e-10;
  so.init = o.text("init", "isotropic") == "fibonacci" ? "isotropic" : o.text("init", "isotropic");
  SpectralSolver oracle(model, so);
  const double q_true = quantity_at_end(oracle, t_end, q);

  std::ofstream csv;
  if (o.given("out")) {
    csv.open(o.text("out", ""));
    if (!csv) throw UsageError{"option --out: cannot open '" + o.text("out", "") + "' for writing"};
    csv.precision(12);
    csv << "N1,H1,q1,N2,H2,q2,estimated_error1,true_error1,true_error2\n";
  }
  const bool quiet = o.flag("quiet");
  if (!quiet)
    std::printf("converge: %s at t = %g, oracle (spectral, L = %d) %s = %.6f, target |estimate| < %g\n"
                "%7s %8s %12s %7s %8s %12s %14s %14s %8s\n",
                to_string(q).c_str(), t_end, oracle_L, to_string(q).c_str(), q_true, target, "N1", "H1", "q(N1)", "N2",
                "H2", "q(N2)", "est. err(N1)", "true err(N1)", "est/true");
  double q1 = sph_quantity(o, model, N1, H1, t_end, q);
  int status = 1;
  while (true) {
    const double N2 = refined_count(N1), H2 = refined_width(H1, N1, N2);
    if (N2 > max_N) {
      if (!quiet) std::printf("converge: not converged: the next count %.0f exceeds --max-N %.0f\n", N2, max_N);
      break;
    }
    const double q2 = sph_quantity(o, model, N2, H2, t_end, q);
    const double estimate = estimated_error(q1, q2), truth = q1 - q_true;
    if (!quiet)
      std::printf("%7.0f %8.4f %12.6f %7.0f %8.4f %12.6f %+14.3e %+14.3e %8.2f\n", N1, H1, q1, N2, H2, q2, estimate, truth,
                  estimate / truth);
    if (csv) csv << N1 << ',' << H1 << ',' << q1 << ',' << N2 << ',' << H2 << ',' << q2 << ',' << estimate << ',' << truth
                 << ',' << q2 - q_true << '\n';
    if (std::abs(estimate) < target) {
      if (!quiet)
        std::printf("converge: converged at N = %.0f, H = %.4f: estimated error %+.3e, true error %+.3e; the N = %.0f run's "
                    "true error is %+.3e\n",
                    N1, H1, estimate, truth, N2, q2 - q_true);
      status = 0;
      break;
    }
    N1 = N2;
    H1 = H2;
    q1 = q2;
  }
  return status;
}

}  // namespace kinsph::cli
