// SphOptions::source_cap: in a peaked state the sums take runs of the locality order as merged
// sources where a fixed width holds many more neighbours than the cap. Checked: with a cap above
// every count nothing is merged and the run is the plain one, bitwise; in uniaxial elongation (the
// peaked case of the time-to-accuracy grid) it merges, and the merged run's error against the
// oracle stays within the estimate of the merge's own change of smoothing; 1 and 2 threads agree
// bitwise; bad settings are refused by name.
#include <doctest/doctest.h>

#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/flow.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/io/sph_checkpoint.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tests/invalid_argument_support.hpp"

using namespace kinsph;

namespace {

const DoiModel elongation{7.5, Flow::elongation(2.0)};

SphOptions fixed_widths(std::size_t N, double neighbours, double cap) {
  SphOptions o;
  o.N = N;
  o.H = std::sqrt(neighbours / (2.0 * static_cast<double>(N)));
  o.kernel = KernelKind::wendland;
  o.width = WidthMode::fixed;
  o.integrator = IntegratorKind::euler;
  o.auto_step = true;
  o.init = "fibonacci";
  o.source_cap = cap;
  return o;
}

std::vector<Eigen::Matrix3d> trajectory(const SphOptions& o, double t_end) {
  SphSolver s(elongation, o);
  s.on_warning = {};
  return sample_second_moments(s, t_end);
}

}  // namespace

TEST_CASE("source_cap above every neighbour count merges nothing: the plain run, bitwise") {
  // N = 500 at 200 neighbours peaks near 2000 neighbours per particle; with a cap of 1e5 no run
  // has two particles, and the solver then takes the plain sums.
  const auto plain = trajectory(fixed_widths(500, 200, 0.0), 1.0);
  const auto capped = trajectory(fixed_widths(500, 200, 1e5), 1.0);
  CHECK(rms_uu_error(capped, plain) == 0.0);
}

TEST_CASE("source_cap in uniaxial elongation: merges, the oracle's error as without it, 1 and 2 threads bitwise") {
  // A merged source of k particles replaces their spread about its centre, ≈ k·s²/6 for a compact
  // run at spacing s, by a point: where it merges, `count` sources share the support's area
  // π(2H)², so s² = 4πH²/count and k = count/cap give k·s²/6 = (2π/3)H²/cap — against the
  // kernel's own ⟨chord²⟩ = (5/9) sin²H ≈ 0.56 H², a change of the smoothing by ≈ 3.8/cap = 2.5 %
  // at cap 150 where it merges (an estimate: a run along the locality order may be less compact).
  // The run's error here is mostly that smoothing bias (H² ∝ 1/N), so asked: within 6 % of the
  // plain run's error (0.9 % measured here, t ≤ 3; 1.7 % to t = 6: time_to_accuracy with the
  // grid's options, elongation, N = 1000, wendland:fixed+cap150:lagged:200 against
  // wendland:fixed:lagged:200).
  SpectralOptions so;
  so.L = 32;
  so.tol = 1e-10;
  SpectralSolver oracle_solver(elongation, so);
  const double t_end = 3.0;
  const auto oracle = sample_second_moments(oracle_solver, t_end);
  const double plain = rms_uu_error(trajectory(fixed_widths(1000, 200, 0.0), t_end), oracle);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  SphSolver s(elongation, fixed_widths(1000, 200, 150.0));
  s.on_warning = {};
  const auto two = sample_second_moments(s, t_end);
  omp_set_num_threads(1);
  const auto one = trajectory(fixed_widths(1000, 200, 150.0), t_end);
  omp_set_num_threads(threads);
  const double merged = rms_uu_error(two, oracle);
  MESSAGE("RMS errors, N = 1000, 200 neighbours: plain " << plain << ", source cap 150 " << merged);
  CHECK(merged < 1.06 * plain);
  CHECK(rms_uu_error(one, two) == 0.0);
  // And it did merge: at t = 3 the peak holds ~2000 neighbours per particle, so most particles
  // sit in runs of ~13 (fewer than a third of N sources is asked; 93 measured).
  MESSAGE("sources at t = 3: " << s.source_count() << " for N = 1000");
  CHECK(s.source_count() < 1000 / 3);
  SphSolver plain_solver(elongation, fixed_widths(1000, 200, 0.0));
  plain_solver.on_warning = {};
  plain_solver.advance_to(0.1);
  CHECK(plain_solver.source_count() == 1000);
}

TEST_CASE("source_cap is part of a checkpoint's signature, and absent when off") {
  // A restore into a solver with another cap would change the right-hand side silently.
  const std::string plain = io::sph_signature(SphSolver(elongation, fixed_widths(300, 100, 0.0)));
  const std::string capped = io::sph_signature(SphSolver(elongation, fixed_widths(300, 100, 150.0)));
  CHECK(plain.find("source-cap") == std::string::npos);
  CHECK(capped.find(";source-cap=") != std::string::npos);
  CHECK(capped.substr(0, plain.size()) == plain);
}

TEST_CASE("source_cap: bad values and adaptive widths are refused by name") {
  auto parameter_of = [](const SphOptions& o) { return kinsph_test::parameter_of([&] { o.validate(); }); };
  CHECK(parameter_of(fixed_widths(500, 200, -1.0)) == "source_cap");
  CHECK(parameter_of(fixed_widths(500, 200, NAN)) == "source_cap");
  CHECK(parameter_of(fixed_widths(500, 200, 0.5)) == "source_cap");  // below one neighbour
  SphOptions adaptive = fixed_widths(500, 200, 100.0);
  adaptive.width = WidthMode::adaptive;
  CHECK(parameter_of(adaptive) == "source_cap");
  SphOptions cusp = fixed_widths(500, 200, 100.0);
  cusp.kernel = KernelKind::cusp;
  CHECK(parameter_of(cusp) == "source_cap");
  SphOptions error_controlled = fixed_widths(500, 200, 100.0);
  error_controlled.integrator = IntegratorKind::adaptive;
  CHECK(parameter_of(error_controlled) == "source_cap");
  CHECK(parameter_of(fixed_widths(500, 200, 100.0)) == "none");
  CHECK(parameter_of(fixed_widths(500, 200, 0.0)) == "none");
}
