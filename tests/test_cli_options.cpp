// Every option of kinsph is honest: one that the chosen method, flow, integrator or width rule
// does not use is refused (not recorded as if used), an option given twice is refused, the
// summary records each method's real defaults, and every sub-command answers --help and -h.
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "kinsph/version.hpp"
#include "tests/cli_support.hpp"

namespace {

using kinsph_test::count_lines;

const std::string kScratch = std::string(KINSPH_BINARY_DIR) + "/tests/cli_options_scratch";

kinsph_test::CliResult run(const std::string& args) { return kinsph_test::run_kinsph(kScratch, args); }

}  // namespace

TEST_CASE("an option that does not apply is an error naming it and why") {
  struct Case {
    std::string args, option;
  };
  const std::vector<Case> cases = {
      {"--method spectral --N 1000", "--N"},      {"--method spectral --kernel spline", "--kernel"},
      {"--method sph --L 30", "--L"},             {"--method bd --H 0.3", "--H"},
      {"--flow rest --Pe 3", "--Pe"},             {"--integrator euler --tol 1e-3", "--tol"},
      {"--width fixed --pilot lagged", "--pilot"}, {"--N 100 --N 200", "--N"},
      {"--method bd --dt auto", "--dt"},          {"--method spectral --init fibonacci", "--init"},
      {"--width adaptive --source-cap 100", "--source-cap"}, {"--method bd --source-cap 100", "--source-cap"},
      {"--integrator rkc", "--dt"},
  };
  for (const auto& c : cases) {
    const auto r = run("run --t-end 0.01 --quiet " + c.args);
    INFO(c.args << " -> " << r.status << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err.find(c.option) != std::string::npos);
    CHECK(r.err.find("allowed") != std::string::npos);
  }
}

// The environment's cap on the pair sums' instruction set (kernels/instruction_set_cap.hpp) is
// checked like an option: a value that names no set stops the run with one line.
TEST_CASE("KINSPH_ISA naming no instruction set is an error naming the variable and the allowed sets") {
  REQUIRE(setenv("KINSPH_ISA", "avx3", 1) == 0);
  const auto r = run("run --t-end 0.01 --quiet");
  unsetenv("KINSPH_ISA");
  INFO(r.status << ": " << r.err);
  CHECK(r.status == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.err.find("KINSPH_ISA = avx3 is invalid") != std::string::npos);
  CHECK(r.err.find("allowed") != std::string::npos);
  CHECK(r.err.find("the instruction sets this CPU runs") != std::string::npos);
}

TEST_CASE("the summary records the parameters used, with the method's own defaults") {
  const std::string json = kScratch + "/bd.json";
  REQUIRE(run("run --method bd --N 2000 --t-end 0.01 --quiet --summary " + json).status == 0);
  const auto j = nlohmann::json::parse(kinsph_test::slurp(json));
  const auto& p = j["parameters"];
  CHECK(p["N"] == 2000);
  CHECK(p["dt"] == doctest::Approx(0.001));  // BrownianOptions' step, not SPH's
  CHECK(j["steps"] == 10);                    // 0.01 / 0.001
  for (const char* sph_only : {"H", "kernel", "width", "search", "integrator", "pilot", "tol"})
    CHECK_MESSAGE(!p.contains(sph_only), sph_only);
  CHECK(j["kinsph_version"] == kinsph::version_string);

  const std::string rest = kScratch + "/rest.json";
  REQUIRE(run("run --flow rest --t-end 0.1 --quiet --summary " + rest).status == 0);
  const auto r = nlohmann::json::parse(kinsph_test::slurp(rest));
  CHECK_FALSE(r["parameters"].contains("Pe"));
  CHECK_FALSE(r["parameters"].contains("tol"));  // Euler has no tolerance
}

TEST_CASE("every sub-command answers --help and -h with its own usage; --version prints the version") {
  for (const char* command : {"run", "exact", "compare", "reproduce", "converge", "couette", "extrapolate"})
    for (const char* flag : {"--help", "-h"}) {
      const auto r = run(std::string(command) + " " + flag);
      INFO(command << " " << flag << ": " << r.err);
      CHECK(r.status == 0);
      CHECK(r.err.empty());
      CHECK(r.out.find(std::string("kinsph ") + command) != std::string::npos);
    }
  const auto help = run("run --help");
  // The choices in the usage come from the same tables that parse them.
  for (const char* choice : {"cusp|spline|wendland|wendland-c4", "euler|heun|rk4|adaptive", "previous|fixed|lagged"})
    CHECK_MESSAGE(help.out.find(choice) != std::string::npos, choice);
  // Each option with its meaning, allowed values and each method's own default (the structs').
  CHECK(help.out.find("--N: particles (sph) or rods (bd)\n      allowed: an integer in [1, 2^31]; default: sph 289, bd 100000") !=
        std::string::npos);
  CHECK(help.out.find("--dt [1/D_r]") != std::string::npos);
  // The range in the help is the one an error states.
  const auto bad = run("run --H 2 --quiet");
  CHECK(bad.err.find("allowed: a number in (0, pi/4 = 0.785398...]") != std::string::npos);
  CHECK(help.out.find("allowed: a number in (0, pi/4 = 0.785398...]") != std::string::npos);
  const auto version = run("--version");
  CHECK(version.status == 0);
  CHECK(version.out == std::string("kinsph ") + kinsph::version_string + "\n");
}

TEST_CASE("reproduce without gnuplot: says so, writes the CSVs, and exits 4, not 3 (a failed check)") {
  const std::string dir = kScratch + "/nognuplot";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(kScratch);
  const std::string out = kScratch + "/nognuplot.out";
  // PATH without gnuplot (the shell std::system starts is /bin/sh, by its full path).
  const int raw = std::system(("env PATH=/nonexistent " + kinsph_test::kBinary + " reproduce fig4 --out-dir " + dir +
                               " >" + out + " 2>&1").c_str());
  REQUIRE(WIFEXITED(raw));
  CHECK(WEXITSTATUS(raw) == 4);
  const std::string text = kinsph_test::slurp(out);
  CHECK(text.find("gnuplot is missing") != std::string::npos);
  CHECK(text.find("0 check(s) failed") != std::string::npos);
  CHECK(std::filesystem::exists(dir + "/fig4.csv"));
  CHECK_FALSE(std::filesystem::exists(dir + "/fig4.png"));
}

TEST_CASE("TOML: errors name the file and line, echo the value as written, suggest the nearest key") {
  std::filesystem::create_directories(kScratch);
  const auto write = [](const std::string& name, const std::string& text) {
    const std::string path = kScratch + "/" + name;
    std::ofstream(path) << text;
    return path;
  };
  const auto range = run("run --quiet --config " + write("range.toml", "N = 100\n\nH = 0.9\n"));
  CHECK(range.status == 2);
  CHECK(count_lines(range.err) == 1);
  CHECK(range.err.find("line 3") != std::string::npos);
  CHECK(range.err.find("value 0.9 ") != std::string::npos);  // not 0.90000000000000002

  const auto typo = run("run --quiet --config " + write("typo.toml", "kernal = \"cusp\"\n"));
  CHECK(typo.status == 2);
  CHECK(typo.err.find("did you mean --kernel?") != std::string::npos);

  const auto table = run("run --quiet --config " + write("table.toml", "[run]\nN = 100\n"));
  CHECK(table.status == 2);
  CHECK(count_lines(table.err) == 1);
  CHECK(table.err.find("[run]") != std::string::npos);
  CHECK(table.err.find("line 1") != std::string::npos);
}

TEST_CASE("every example TOML file of examples/ runs") {
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(KINSPH_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".toml") continue;
    ++seen;
    const auto r = run("run --config " + entry.path().string() + " --t-end 0.05 --quiet");
    INFO(entry.path() << ": " << r.err);
    CHECK(r.status == 0);
  }
  CHECK(seen >= 3);
}

namespace {

/// The option names a command's --help lists ("  --NAME ...: meaning"), flags apart.
std::vector<std::pair<std::string, bool>> listed_options(const std::string& command) {
  std::vector<std::pair<std::string, bool>> names;
  std::istringstream help(run(command + " --help").out);
  std::string line, next;
  std::getline(help, line);
  while (std::getline(help, next)) {
    if (line.rfind("  --", 0) == 0 && line.rfind("  --help", 0) != 0) {
      const std::string name = line.substr(4, line.find_first_of(" :", 4) - 4);
      names.emplace_back(name, next.find("allowed: a flag") != std::string::npos);
    }
    line = next;
  }
  return names;
}

}  // namespace

TEST_CASE("every option a command's --help lists is one its parser takes, with a value") {
  // The help and the parser are both built from the option table: an option in the help that the
  // parser lacked would be "unknown", one the parser took without a value would not say so.
  for (const char* command : {"run", "exact", "compare", "reproduce", "converge", "couette", "closure-error",
                              "extrapolate"}) {
    const auto names = listed_options(command);
    CHECK_MESSAGE(names.size() >= 2, command);
    for (const auto& [name, flag] : names) {
      if (flag) continue;
      INFO(command << " --" << name);
      const auto missing = run(std::string(command) + " --" + name);
      CHECK(missing.status == 2);
      CHECK(count_lines(missing.err) == 1);
      CHECK(missing.err.find("option --" + name + " needs a value") != std::string::npos);
    }
  }
}

TEST_CASE("a value is checked the same way from the command line and from a TOML file") {
  std::filesystem::create_directories(kScratch);
  const std::string cfg = kScratch + "/same_check.toml";
  for (const auto& [option, value, toml] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"H", "0.9", "H = 0.9"}, {"N", "2.5", "N = 2.5"}, {"kernel", "gauss", "kernel = \"gauss\""},
           {"L", "7", "L = 7"}, {"dt", "-1", "dt = -1"}}) {
    std::ofstream(cfg) << toml << "\n";
    const auto cli = run("run --quiet --" + option + " " + value);
    const auto file = run("run --quiet --config " + cfg);
    INFO(option << ": " << cli.err << file.err);
    REQUIRE(cli.status == 2);
    REQUIRE(file.status == 2);
    // "option --H: value 0.9 is out of range (...)" and "option --H (config file F, line 1): value 0.9 ..."
    const std::string cli_what = cli.err.substr(cli.err.find(": ", cli.err.find("option --")) + 2);
    const std::string file_what = file.err.substr(file.err.find("): ") + 3);
    CHECK(cli_what == file_what);
    CHECK(file.err.find("line 1") != std::string::npos);
  }
}
