// kinsph reproduce / converge / run --vtk, run as the binary: a smoke test of the smallest figure
// (Fig. 4: three runs of 129 particles), the convergence tool's arithmetic read back from its
// CSV, and the VTK series (one file per output time, identical for 1 and 2 threads).
#include <doctest/doctest.h>

#include "tests/cli_support.hpp"
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kScratch = std::string(KINSPH_BINARY_DIR) + "/tests/reproduce_cli_scratch";

using Result = kinsph_test::CliResult;
using kinsph_test::slurp;

Result run(const std::string& args) { return kinsph_test::run_kinsph(kScratch, args); }

std::vector<std::vector<double>> read_csv(const std::string& path, std::string* header = nullptr) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("reproduce fig4: CSV, PNG and three passing steady-S checks") {
  const std::string dir = kScratch + "/fig4";
  std::filesystem::remove_all(dir);
  const Result r = run("reproduce fig4 --out-dir " + dir + " --threads 2");
  INFO(r.out, r.err);
  REQUIRE(r.status == 0);
  CHECK(count(r.out, "CHECK pass") == 3);
  std::string header;
  const auto rows = read_csv(dir + "/fig4.csv", &header);
  CHECK(header == "t,S_H0.6,S_H0.55,S_H0.5,S_exact");
  REQUIRE(rows.size() == 51);  // t = 0, 0.06, …, 3
  CHECK(rows.front()[0] == 0.0);
  CHECK(rows.back()[0] == doctest::Approx(3.0));
  // The exact column is the U = 7.5, Pe = 2 steady state of method.md.
  CHECK(rows.back()[4] == doctest::Approx(0.877625452621740).epsilon(1e-9));
  // A random isotropic start has S of order N^(-1/2), and the steady state is approached.
  CHECK(rows.front()[1] < 0.2);
  CHECK(std::abs(rows.back()[1] - rows.back()[4]) < 0.01 * rows.back()[4]);
  CHECK(std::filesystem::file_size(dir + "/fig4.png") > 1000);
  CHECK(std::filesystem::exists(dir + "/fig4.gp"));
  CHECK(slurp(dir + "/reproduce_summary.txt").find("CHECK pass") != std::string::npos);
}

TEST_CASE("reproduce rejects unknown figures and missing names with one line, exit 2") {
  for (const char* args : {"reproduce fig3", "reproduce", "reproduce fig4 --bogus 1"}) {
    const Result r = run(args);
    INFO(args, r.err);
    CHECK(r.status == 2);
    CHECK(count(r.err, "\n") == 1);
  }
}

TEST_CASE("converge: each level's estimate is 3.414 (q1 - q2), N2 = round(2^(9/4) N1), H2 = H1 (N1/N2)^(1/9)") {
  const std::string csv = kScratch + "/levels.csv";
  const Result r = run("converge --N 20 --H 0.7 --t-end 0.3 --dt 0.03 --target 1e-9 --max-N 500 --oracle-L 16 --out " + csv);
  INFO(r.out, r.err);
  CHECK(r.status == 1);  // the target is out of reach below --max-N: "not converged"
  CHECK(r.out.find("not converged") != std::string::npos);
  const auto rows = read_csv(csv);
  REQUIRE(rows.size() == 2);  // 20 → 95 → 452; 2150 > 500
  CHECK(rows[0][0] == 20);
  CHECK(rows[0][3] == 95);
  CHECK(rows[1][0] == 95);
  CHECK(rows[1][3] == 452);
  for (const auto& row : rows) {
    CHECK(row[4] == doctest::Approx(row[1] * std::pow(row[0] / row[3], 1.0 / 9.0)).epsilon(1e-9));
    CHECK(row[6] == doctest::Approx(3.414213562373095 * (row[2] - row[5])).epsilon(1e-9));
    // true errors of both runs differ by the difference of the runs (same oracle).
    CHECK(row[7] - row[8] == doctest::Approx(row[2] - row[5]).epsilon(1e-6));
  }
  CHECK(rows[1][2] == doctest::Approx(rows[0][5]).epsilon(1e-12));  // the N2 run is reused as next N1
  const Result loose = run("converge --N 20 --H 0.7 --t-end 0.3 --dt 0.03 --target 1 --oracle-L 16");
  CHECK(loose.status == 0);
  CHECK(loose.out.find("converged at N = 20") != std::string::npos);
}

TEST_CASE("run --vtk: one legacy VTK file per output time, the same for 1 and 2 threads") {
  std::string first[3];
  for (int threads : {1, 2}) {
    const std::string dir = kScratch + "/vtk" + std::to_string(threads);
    std::filesystem::remove_all(dir);
    const Result r = run("run --N 60 --t-end 0.2 --every 0.1 --dt 0.02 --quiet --vtk " + dir + " --threads " +
                         std::to_string(threads));
    INFO(r.err);
    REQUIRE(r.status == 0);
    for (int k = 0; k < 3; ++k) {
      const std::string text = slurp(dir + "/particles_000" + std::to_string(k) + ".vtk");
      REQUIRE(!text.empty());
      CHECK(text.find("POINTS 60 double") != std::string::npos);
      CHECK(text.find("SCALARS psi double 1") != std::string::npos);
      CHECK(text.find("SCALARS h double 1") != std::string::npos);
      if (threads == 1)
        first[k] = text;
      else
        CHECK(text == first[k]);  // fixed reduction order: bitwise the same
    }
    CHECK_FALSE(std::filesystem::exists(dir + "/particles_0003.vtk"));
  }
  const Result bad = run("run --method spectral --vtk " + kScratch + "/vtkx");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("--vtk") != std::string::npos);
}
