// kinsph destroys nothing: a restart continues the VTK series and the CSV it belongs to, refuses
// to run backwards or into another run's CSV, two outputs may not be one file, and every output
// path is checked before any compute.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using kinsph_test::count_lines;

const std::string kScratch = std::string(KINSPH_BINARY_DIR) + "/tests/cli_outputs_scratch";
const std::string kCase = "--N 60 --every 0.25 --quiet";

kinsph_test::CliResult run(const std::string& args) { return kinsph_test::run_kinsph(kScratch, args); }
std::string at(const std::string& name) { return kScratch + "/" + name; }

void fresh(const std::string& name) {
  fs::remove_all(at(name));
  fs::create_directories(kScratch);
}

}  // namespace

TEST_CASE("a restart continues the VTK numbering and keeps the first frames") {
  fresh("vtk");
  REQUIRE(run("run " + kCase + " --t-end 0.5 --vtk " + at("vtk") + " --checkpoint " + at("vtk.ckpt")).status == 0);
  const std::string frame0 = kinsph_test::slurp(at("vtk/particles_0000.vtk"));
  REQUIRE(!frame0.empty());
  // --vtk is a recorded parameter: the restart writes into the same folder without being told.
  const auto more = run("run --restart " + at("vtk.ckpt") + " --t-end 1 --quiet");
  REQUIRE_MESSAGE(more.status == 0, more.err);
  CHECK(kinsph_test::slurp(at("vtk/particles_0000.vtk")) == frame0);
  // Frames 0-2 at t = 0, 0.25, 0.5 from the first run; 3 and 4 at t = 0.75, 1 from the restart.
  for (int k = 0; k <= 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "vtk/particles_%04d.vtk", k);
    INFO(name);
    REQUIRE(fs::exists(at(name)));
  }
  CHECK_FALSE(fs::exists(at("vtk/particles_0005.vtk")));
  const std::string last = kinsph_test::slurp(at("vtk/particles_0004.vtk"));
  CHECK(last.find("\n1\n") != std::string::npos);  // the TIME field of frame 4 is t = 1
}

TEST_CASE("a restart to a --t-end before the checkpoint is refused and the CSV is kept") {
  fresh("back.csv");
  REQUIRE(run("run " + kCase + " --t-end 1 --out " + at("back.csv") + " --checkpoint " + at("back.ckpt")).status == 0);
  const std::string csv = kinsph_test::slurp(at("back.csv"));
  const auto r = run("run --restart " + at("back.ckpt") + " --t-end 0.5 --out " + at("back.csv") + " --quiet");
  CHECK(r.status == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.err.find("--t-end") != std::string::npos);
  CHECK(kinsph_test::slurp(at("back.csv")) == csv);
}

TEST_CASE("two outputs that are one file are refused before anything runs") {
  for (const std::string& pair : {"--out " + at("same.txt") + " --summary " + at("same.txt"),
                                  "--out " + at("c.ckpt") + " --checkpoint " + kScratch + "/./c.ckpt"}) {
    const auto r = run("run " + kCase + " --t-end 0.25 " + pair);
    INFO(pair << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err.find("both write") != std::string::npos);
  }
}

TEST_CASE("a restart into another run's CSV is refused unless --force") {
  fresh("mine.csv");
  REQUIRE(run("run " + kCase + " --t-end 0.5 --checkpoint " + at("mine.ckpt") + " --out " + at("mine.csv")).status == 0);
  REQUIRE(run("run " + kCase + " --seed 7 --t-end 1 --out " + at("theirs.csv")).status == 0);
  const std::string theirs = kinsph_test::slurp(at("theirs.csv"));
  const auto refused = run("run --restart " + at("mine.ckpt") + " --t-end 1 --out " + at("theirs.csv") + " --quiet");
  CHECK(refused.status == 2);
  CHECK(refused.err.find("--force") != std::string::npos);
  CHECK(kinsph_test::slurp(at("theirs.csv")) == theirs);
  const auto forced = run("run --restart " + at("mine.ckpt") + " --t-end 1 --out " + at("theirs.csv") + " --force --quiet");
  CHECK(forced.status == 0);
  CHECK(kinsph_test::slurp(at("theirs.csv")) != theirs);
  // Its own CSV it continues, as before.
  const auto own = run("run --restart " + at("mine.ckpt") + " --t-end 1 --out " + at("mine.csv") + " --quiet");
  CHECK_MESSAGE(own.status == 0, own.err);
}

TEST_CASE("an unwritable output fails at once, with one line, before any compute") {
  const std::string missing = at("no/such/folder/file"), rows = at("rows.csv");
  for (const std::string& args :
       {"run --N 60 --t-end 1 --out " + rows + " --summary " + missing,
        "run --N 60 --t-end 1 --out " + rows + " --checkpoint " + missing,
        "compare --N 60 --t-end 0.5 --oracle-L 8 --out " + missing, "exact --profile " + missing}) {
    fs::remove(rows);
    const auto r = run(args);
    INFO(args << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err.find("cannot write") != std::string::npos);
    CHECK_FALSE(fs::exists(rows));  // refused before the first row was computed
  }
}

TEST_CASE("a checkpoint write that fails mid-run: one message, non-zero exit, the last good checkpoint and CSV kept") {
  // The tests run as root, whom permissions do not stop; a folder does. The writer writes FILE.tmp
  // and renames it onto FILE, so a folder FILE.tmp makes every write fail (open: EISDIR) while the
  // up-front check of --checkpoint FILE, an existing writable file, passes.
  for (const char* name : {"fail.csv", "fail.ckpt", "fail.ckpt.tmp", "whole.csv"}) fresh(name);
  REQUIRE(run("run " + kCase + " --t-end 1 --out " + at("whole.csv")).status == 0);
  REQUIRE(run("run " + kCase + " --t-end 0.5 --out " + at("fail.csv") + " --checkpoint " + at("fail.ckpt")).status == 0);
  const std::string good = kinsph_test::slurp(at("fail.ckpt")), rows = kinsph_test::slurp(at("fail.csv"));
  REQUIRE(!good.empty());
  fs::create_directory(at("fail.ckpt.tmp"));
  // Restarted at t = 0.5, the run computes to t = 0.75, where its first checkpoint write fails.
  const auto r = run("run --restart " + at("fail.ckpt") + " --t-end 1 --out " + at("fail.csv") + " --checkpoint " +
                     at("fail.ckpt") + " --checkpoint-every 0.25 --quiet");
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.err.find("fail.ckpt.tmp") != std::string::npos);
  CHECK(kinsph_test::slurp(at("fail.ckpt")) == good);
  const std::string after = kinsph_test::slurp(at("fail.csv"));
  CHECK(after.compare(0, rows.size(), rows) == 0);  // the rows up to the checkpoint, untouched
  CHECK(after.back() == '\n');                      // and no half-written row after them
  // The kept checkpoint still restarts: once the obstacle is gone the run ends as if never interrupted.
  fs::remove(at("fail.ckpt.tmp"));
  const auto resumed = run("run --restart " + at("fail.ckpt") + " --t-end 1 --out " + at("fail.csv") + " --quiet");
  REQUIRE_MESSAGE(resumed.status == 0, resumed.err);
  CHECK(kinsph_test::slurp(at("fail.csv")) == kinsph_test::slurp(at("whole.csv")));
}
