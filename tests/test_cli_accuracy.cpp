// `kinsph run --accuracy E`: the command takes exactly the resolution the library's error model
// chooses (kinsph::choose_resolution, tested against the oracle on held-out flows in
// test_accuracy_preset), says it in one line, records it in the summary, lets explicit options
// override it, and refuses what the models do not cover.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "kinsph/core/flow.hpp"
#include "kinsph/solvers/accuracy/resolution.hpp"
#include "tests/cli_support.hpp"

namespace {

const std::string kScratch = std::string(KINSPH_BINARY_DIR) + "/tests/cli_accuracy_scratch";

kinsph_test::CliResult run(const std::string& args) { return kinsph_test::run_kinsph(kScratch, args); }

nlohmann::json summary() { return nlohmann::json::parse(kinsph_test::slurp(kScratch + "/s.json")); }

// `command` succeeds and its output starts with one line that begins with `choice`.
void check_choice_line(const std::string& command, const std::string& choice) {
  const auto r = run(command + " --summary " + kScratch + "/s.json");
  REQUIRE(r.status == 0);
  CHECK(r.out.find(choice) == 0);
  CHECK(kinsph_test::count_lines(r.out.substr(0, r.out.find('\n') + 1)) == 1);
}

}  // namespace

TEST_CASE("--accuracy with --method spectral runs the library's L and tol and records them") {
  const kinsph::DoiModel model{4.0, kinsph::Flow::shear(1.0)};
  const auto expected = kinsph::choose_resolution(kinsph::Method::spectral, model, 2.0, 1e-6);
  check_choice_line("run --method spectral --flow shear --U 4 --Pe 1 --t-end 2 --accuracy 1e-6",
                    "accuracy 1e-06: spectral L = ");
  const auto j = summary();
  CHECK(j["parameters"]["L"].get<double>() == expected.spectral.L);
  CHECK(j["parameters"]["accuracy"].get<double>() == 1e-6);
  CHECK(j["accuracy_predicted_rms_error"].get<double>() == doctest::Approx(expected.predicted_rms_error).epsilon(1e-12).scale(0));
}

TEST_CASE("--accuracy with --method bd chooses N and dt; an explicit --N overrides the preset's") {
  const kinsph::DoiModel model{4.0, kinsph::Flow::shear(1.0)};
  const auto expected = kinsph::choose_resolution(kinsph::Method::bd, model, 0.5, 3e-2);
  REQUIRE(run("run --method bd --flow shear --U 4 --Pe 1 --t-end 0.5 --accuracy 3e-2 --quiet --summary " + kScratch +
              "/s.json")
              .status == 0);
  CHECK(summary()["parameters"]["N"].get<double>() == static_cast<double>(expected.bd.N));
  CHECK(summary()["parameters"]["dt"].get<double>() == doctest::Approx(expected.bd.dt).epsilon(1e-12));
  REQUIRE(run("run --method bd --flow shear --U 4 --Pe 1 --t-end 0.5 --accuracy 3e-2 --N 2000 --quiet --summary " +
              kScratch + "/s.json")
              .status == 0);
  CHECK(summary()["parameters"]["N"].get<double>() == 2000.0);
}

TEST_CASE("--accuracy with --method sph fills N, H, kernel, widths, pilot, integrator, step and start") {
  // Deterministic (Fibonacci start, no noise): the command's choice is the library's, exactly.
  const kinsph::DoiModel model{4.0, kinsph::Flow::shear(1.0)};
  const auto expected = kinsph::choose_resolution(kinsph::Method::sph, model, 0.5, 1e-2);
  check_choice_line("run --method sph --flow shear --U 4 --Pe 1 --t-end 0.5 --accuracy 1e-2",
                    "accuracy 0.01: sph N = " + std::to_string(expected.sph.N) + ", ");
  auto j = summary();
  CHECK(j["parameters"]["N"].get<double>() == static_cast<double>(expected.sph.N));
  CHECK(j["parameters"]["H"].get<double>() == doctest::Approx(expected.sph.H).epsilon(1e-12));
  CHECK(j["parameters"]["kernel"] == "wendland");
  CHECK(j["parameters"]["width"] == "adaptive");
  CHECK(j["parameters"]["pilot"] == "bingham");
  CHECK(j["parameters"]["integrator"] == "rkc");
  CHECK(j["parameters"]["dt"].get<double>() == doctest::Approx(expected.sph.dt).epsilon(1e-12));
  CHECK(j["parameters"]["init"] == "fibonacci");
  CHECK(j["parameters"]["accuracy"].get<double>() == 1e-2);
  CHECK(j["accuracy_predicted_rms_error"].get<double>() == doctest::Approx(expected.predicted_rms_error).epsilon(1e-12).scale(0));
  // An explicit --N stands, and the width and RKC2's step follow it (2NH² = 100 neighbours,
  // sph_preset_step); an explicit --kernel stands too.
  REQUIRE(run("run --method sph --flow shear --U 4 --Pe 1 --t-end 0.5 --accuracy 1e-2 --N 600 --kernel cusp --quiet "
              "--summary " + kScratch + "/s.json")
              .status == 0);
  j = summary();
  CHECK(j["parameters"]["N"].get<double>() == 600.0);
  CHECK(j["parameters"]["H"].get<double>() == doctest::Approx(std::sqrt(100.0 / 1200.0)).epsilon(1e-12));
  CHECK(j["parameters"]["dt"].get<double>() ==
        doctest::Approx(kinsph::sph_preset_step(600, kinsph::sph_step_rate(model, 0.5), expected.sph_step_scale))
            .epsilon(1e-12));
  CHECK(j["parameters"]["kernel"] == "cusp");
}

TEST_CASE("compare --method sph --accuracy E runs the preset's choice and measures it within E") {
  check_choice_line("compare --method sph --flow shear --U 4 --Pe 1 --t-end 0.5 --accuracy 1e-2", "accuracy 0.01: sph N = ");
  const auto j = summary();
  CHECK(j["parameters"]["pilot"] == "bingham");
  CHECK(j["accuracy_predicted_rms_error"].get<double>() <= 1e-2);
  // compare's RMS over the outputs every 0.1 from t = 0 is the preset's error measure.
  CHECK(j["uu_error_rms"].get<double>() <= 1e-2);
}

TEST_CASE("the preset's one SPH run refuses a stable-step option without an integrator, before its pilot") {
  // Its RKC2 step is fixed: --step-multiple would be ignored, --dt auto refused by rkc after the
  // pilot. At t = 10 the pilot takes seconds; these answer at once, in one line naming the option.
  const std::string base = "run --method sph --flow shear --U 4 --Pe 1 --t-end 10 --quiet --accuracy 1e-2 ";
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"--step-multiple 2", "--step-multiple"}, {"--dt auto", "--dt"}}) {
    const auto r = run(base + args);
    INFO(args << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("option " + option + ": does not apply to the --accuracy preset's one SPH run") != std::string::npos);
    CHECK(kinsph_test::count_lines(r.err) == 1);
  }
  // With an integrator whose step follows the stable-step rule they apply.
  REQUIRE(run("run --method sph --flow shear --U 4 --Pe 1 --t-end 0.5 --quiet --accuracy 1e-2 --integrator heun "
              "--step-multiple 2 --summary " + kScratch + "/s.json")
              .status == 0);
  CHECK(summary()["parameters"]["dt"] == "auto");
  CHECK(summary()["parameters"]["step-multiple"].get<double>() == 2.0);
}

TEST_CASE("below 3e-3, compare --method sph --accuracy E runs the preset's pair and measures it within E") {
  const kinsph::DoiModel model{4.0, kinsph::Flow::shear(1.0)};
  const auto expected = kinsph::choose_resolution(kinsph::Method::sph, model, 0.5, 2e-3);
  REQUIRE(expected.sph_pair);
  check_choice_line("compare --method sph --flow shear --U 4 --Pe 1 --t-end 0.5 --accuracy 2e-3",
                    "accuracy 0.002: sph pair N = " + std::to_string(expected.sph.N) + " and " +
                        std::to_string(2 * expected.sph.N) + ", ");
  const auto j = summary();
  CHECK(j["parameters"]["pair"] == "true");
  CHECK(j["parameters"]["step-multiple"].get<double>() == 1.0);
  CHECK(j["parameters"]["integrator"] == "euler");
  CHECK(j["parameters"]["H"].get<double>() == doctest::Approx(expected.sph.H).epsilon(1e-12));
  CHECK(j["uu_error_rms"].get<double>() <= 2e-3);
  CHECK(j["N_fine"].get<double>() == 2.0 * static_cast<double>(expected.sph.N));
  // An explicit --N stands, and the width follows it at the pair's neighbour count, 2NH² = 200.
  REQUIRE(run("run --method sph --flow shear --U 4 --Pe 1 --t-end 0.5 --accuracy 2e-3 --N 300 --quiet --summary " +
              kScratch + "/s.json")
              .status == 0);
  CHECK(summary()["parameters"]["N"].get<double>() == 300.0);
  CHECK(summary()["parameters"]["H"].get<double>() == doctest::Approx(std::sqrt(200.0 / 600.0)).epsilon(1e-12));
  CHECK(summary()["N_fine"].get<double>() == 600.0);
}

TEST_CASE("what a pair cannot do is refused before anything runs, naming the option") {
  // --vtk and --checkpoint need one run's particles, a sampled start gives both runs the same
  // first N samples, and a given --pair that is not the preset's choice would run under another
  // run's error model. The pilot takes seconds at t = 10; these answer at once.
  const std::string base = "run --method sph --flow shear --U 4 --Pe 1 --t-end 10 --quiet ";
  std::filesystem::create_directories(kScratch);
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"--accuracy 2e-3 --vtk " + kScratch + "/vtk", "--vtk"},
           {"--accuracy 2e-3 --checkpoint " + kScratch + "/c.ckpt", "--checkpoint"},
           {"--pair --checkpoint " + kScratch + "/c.ckpt", "--checkpoint"},
           {"--pair --init isotropic", "--init"},
           {"--accuracy 1e-3 --init nematic-z", "--init"},
           // --pair=false asks for one run, whose model starts at 3e-3 (a config file's pair = false too).
           {"--accuracy 2e-3 --pair=false", "--accuracy"}}) {
    const auto r = run(base + args);
    INFO(args << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("option " + option) != std::string::npos);
    CHECK(kinsph_test::count_lines(r.err) == 1);
  }
  // "Before anything runs": on the strong mixed κ the pilot itself refuses 1e-3 (naming --accuracy),
  // so a refusal naming the other option can only have come first.
  const std::string strong = "run --method sph --flow custom --kappa=-4,6,0,-3,-2,8,0,-9,6 --U 5 --t-end 2 --quiet ";
  CHECK(run(strong + "--accuracy 1e-3").err.find("option --accuracy") != std::string::npos);
  CHECK(run(strong + "--accuracy 1e-3 --vtk " + kScratch + "/vtk").err.find("option --vtk") != std::string::npos);
  // At 3e-3, where the preset runs one, a given --pair asks for the pair alone: on this flow its
  // refusal, not a run of the other form.
  CHECK(run(strong + "--accuracy 3e-3 --pair").err.find("the SPH pair preset reaches") != std::string::npos);
  // --pair alone starts from the Fibonacci set, the deterministic start.
  REQUIRE(run("run --method sph --flow shear --U 4 --Pe 1 --t-end 0.2 --N 200 --pair --quiet --summary " + kScratch +
              "/s.json")
              .status == 0);
  CHECK(summary()["parameters"]["init"] == "fibonacci");
  CHECK(summary()["N_fine"].get<double>() == 400.0);
}

TEST_CASE("from 3e-3 up the preset runs one SPH run, whose particles --vtk writes") {
  // Below 3e-3 --vtk is refused (the case above): the preset's pair has two runs' particles.
  std::filesystem::create_directories(kScratch);
  std::filesystem::remove_all(kScratch + "/vtk1");
  const auto one = run("run --method sph --flow shear --U 4 --Pe 1 --t-end 0.3 --accuracy 3e-3 --vtk " + kScratch +
                       "/vtk1 --summary " + kScratch + "/s.json");
  INFO(one.err);
  REQUIRE(one.status == 0);
  CHECK(one.out.find("accuracy 0.003: sph N = ") == 0);
  CHECK(one.err.empty());
  CHECK_FALSE(summary().contains("N_fine"));
  CHECK(summary()["parameters"]["integrator"] == "rkc");
  CHECK(std::filesystem::exists(kScratch + "/vtk1/particles_0000.vtk"));
}

TEST_CASE("--accuracy is refused, in one line naming it, where no error model covers the run") {
  for (const std::string args : {"--method sph --accuracy 9e-4", "--method sph --accuracy 1e-2 --init nematic-z",
                                 "--method spectral --accuracy 1e-7 --init nematic-z --U 6",
                                 "--method spectral --accuracy 2", "--method closure --accuracy 1e-2"}) {
    const auto r = run("run --t-end 0.1 --quiet " + args);
    INFO(args << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("--accuracy") != std::string::npos);
    CHECK(kinsph_test::count_lines(r.err) == 1);
  }
}
