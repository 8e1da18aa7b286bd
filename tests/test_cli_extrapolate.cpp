// `kinsph extrapolate`: its CSV is the library's extrapolation of the same three SPH runs
// (richardson_extrapolate_quadratic of SphSolver runs with the command's defaults), that
// extrapolation is closer to the spectral oracle than its finest run by the factor the H⁴ term
// allows, and bad input is refused by name.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "kinsph/solvers/accuracy/richardson.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tests/cli_support.hpp"
#include "tests/fixed_wendland_support.hpp"

namespace {

const std::string kScratch = std::string(KINSPH_BINARY_DIR) + "/tests/cli_extrapolate_scratch";

kinsph_test::CliResult run(const std::string& args) { return kinsph_test::run_kinsph(kScratch, args); }

// The ⟨uu⟩ columns of the command's CSV, row by row.
std::vector<Eigen::Matrix3d> read_uu(const std::string& path) {
  std::istringstream in(kinsph_test::slurp(path));
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "t,S,uu_xx,uu_xy,uu_xz,uu_yy,uu_yz,uu_zz");
  std::vector<Eigen::Matrix3d> out;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 8);
    Eigen::Matrix3d m;
    m << v[2], v[3], v[4], v[3], v[5], v[6], v[4], v[6], v[7];
    out.push_back(m);
  }
  return out;
}

}  // namespace

TEST_CASE("extrapolate: the library's triple of the same runs, and closer to the oracle than the finest run") {
  using namespace kinsph;
  // The mixed flow of test_richardson, to t = 3, at the command's defaults: fixed widths of the
  // Wendland C4 kernel, N = 500, H = 0.4472135955 (200 neighbours), Fibonacci start, Euler with
  // --dt auto, the runs' step counts in the ratio 1 : 2 : 4 (SphOptions::step_multiple).
  const DoiModel model = kinsph_test::mixed_flow();
  const double t_end = 3.0, H1 = 0.4472135955;
  const std::string csv = kScratch + "/x.csv";
  const auto r = run("extrapolate --flow custom --kappa 0.5,1,0,2,-1,0,0,0,0.5 --U 3 --t-end 3 --threads 2 --out " + csv);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("extrapolate: 3 SPH runs at N = 500 x 1, 2, 4 with 2NH^2 = 200 neighbours") == 0);
  CHECK(kinsph_test::count_lines(r.out) == 5);  // the header, a line per run, the result
  const auto cli = read_uu(csv);

  std::vector<std::vector<Eigen::Matrix3d>> runs;
  for (const double N : {500.0, 1000.0, 2000.0}) {
    // H as the command scales it: H₁·√(N₁/N), bit for bit.
    SphOptions o = kinsph_test::fixed_wendland(static_cast<std::size_t>(N), H1 * std::sqrt(500.0 / N),
                                               IntegratorKind::euler, KernelKind::wendland_c4);
    o.auto_step = true;
    o.step_multiple = static_cast<std::uint32_t>(N / 500);  // the command's: steps 1, 2, 4 × the coarse run's
    runs.push_back(kinsph_test::sph_trajectory(model, o, t_end));
  }
  const auto library = richardson_extrapolate_quadratic(runs[0], 500, runs[1], 1000, runs[2], 2000);
  REQUIRE(cli.size() == library.size());
  // The CSV's 15 significant digits: the same numbers to their rounding (the runs are deterministic).
  CHECK(rms_uu_error(cli, library) < 1e-13);

  const auto oracle = kinsph_test::spectral_oracle(model, t_end);
  const double e_fine = rms_uu_error(runs[2], oracle), e_x = rms_uu_error(cli, oracle);
  MESSAGE("RMS errors: N = 2000 " << e_fine << ", extrapolated " << e_x);
  // The finest run's error is mostly the H² bias and Euler's O(dt) term, both ∝ 1/N (it halves
  // per doubling: docs/benchmarks.md), which the triple removes with the H⁴ term, leaving the
  // neighbour-count part and O(1/N³). Asked: 3× (measured 12.3×). The
  // neighbour-count part at 200 neighbours (below the 6.8e-5 of the C4 pair (2000, 4000) in
  // docs/benchmarks.md) is under 4 % of the finest run's error here, so the bound fails only if the
  // triple stops removing the 1/N and 1/N² terms.
  CHECK(e_x < e_fine / 3);
}

TEST_CASE("extrapolate: bad input names the option, the value and what is allowed") {
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"--runs 4", "--runs"}, {"--runs 2 --model log", "--model"}, {"--model cubic", "--model"},
           {"--N 0", "--N"}, {"--width fixed --pilot bingham", "--pilot"},
           {"--step-multiple -1", "--step-multiple"}, {"--step-multiple 1048576", "--step-multiple"},
           {"--step-multiple 2 --dt 0.01", "--step-multiple"}}) {
    const auto r = run("extrapolate --t-end 0.1 " + args);
    INFO(args << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(kinsph_test::count_lines(r.err) == 1);
    CHECK(r.err.find(option) != std::string::npos);
  }
}
