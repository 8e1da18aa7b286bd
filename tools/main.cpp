// kinsph — command-line front end. Sub-commands: run, exact. Errors: one line on stderr, exit 2.
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include <map>
#include <string>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/initial_states.hpp"
#include "kinsph/solvers/sph/sph_options.hpp"
#include "kinsph/version.hpp"
#include "tools/commands.hpp"
#include "tools/option_table.hpp"
#include "tools/options.hpp"

namespace {

using namespace kinsph;

/// Each sub-command's usage; the choices come from the enums' name tables (core/name_table.hpp).
std::map<std::string, std::string> usages() {
  const SphOptions sph;
  const std::string choices = "[--width " + width_names.allowed() + "] [--kernel " + kernel_names.allowed() +
                              "]\n             [--search " + search_names.allowed() + "] [--integrator " +
                              integrator_names.allowed() + "] [--tol 1e-6 (adaptive)]\n             [--init " +
                              initial_state_names.allowed_if([](InitialState s) { return !is_aligned(s); }) +
                              "]\n             [--mean-field " + mean_field_names.allowed() + "] [--pilot " +
                              pilot_names.allowed() + " (adaptive widths)]\n";
  return {
      {"run",
       "kinsph run [--config FILE.toml] [--method sph|spectral|bd|closure] [--flow elongation|shear|rest|custom]\n"
       "             [--kappa \"k11,k12,k13,k21,k22,k23,k31,k32,k33\" (custom)] [--U 7.5] [--Pe 2 (elongation, shear)]\n"
       "             [--N " + std::to_string(sph.N) + " (sph; bd 100000)] [--H 0.6 (sph)] " + choices +
       "             [--dt auto|STEP (sph: auto = 0.8 x the stable step; bd 0.001)] [--t-end 10] [--every 0.1] [--seed 1]\n"
       "             [--vtk DIR (SPH particles with psi, h: DIR/particles_NNNN.vtk)]\n"
       "             [--checkpoint FILE [--checkpoint-every T]] [--restart FILE [--t-end T] [--force]]\n"
       "             [--L 24 (spectral)] [--perturb EPS (spectral)] [--threads N] [--out run.csv] [--summary run.json] [--quiet]\n"
       "  Time in units of 1/D_r; S = sqrt(3/2 Q:Q) >= 0 with Q = <uu> - I/3.\n"},
      {"exact", "kinsph exact --U 7.5 --Pe 2 [--profile psi.csv] [--points 361]\n"},
      {"compare",
       "kinsph compare [run options, --method sph|bd|closure] [--oracle-L 32] [--oracle-tol 1e-10] [--from T] [--period-from 0.5]\n"
       "                 [--out side-by-side.csv] [--summary errors.json]\n"},
      {"reproduce", "kinsph reproduce fig4|fig5|...|fig12|all [--out-dir DIR] [--threads N]   (the paper's figures: CSV + PNG)\n"},
      {"converge",
       "kinsph converge [run options] [--quantity S|uu_xx|uu_xy|...] [--target 0.005] [--max-N 20000]\n"
       "                  [--oracle-L 32] [--out levels.csv]   (N2 = 2^(9/4) N1, H ~ N^(-1/9), error ~ 3.4 (q1 - q2))\n"},
      {"couette",
       "kinsph couette [--method sph|spectral|bd|closure] [--nodes 16] [--Re 1] [--beta 0.2] [--V 4] [--U 4]\n"
       "                 [--macro-dt 0.05] [--start rest|linear] [--seeds distinct|shared] [method options]\n"
       "                 [--t-end 4] [--every 0.25] [--out PREFIX] [--png profiles.png] [--summary s.json]\n"
       "                 (start-up of plane Couette flow, a material point at every node; docs/couette.md)\n"},
  };
}

void print_usage(const std::string& command) {
  const auto all = usages();
  std::printf("kinsph %s\nusage:\n", version_string);
  for (const auto& [name, text] : all)
    if (command.empty() || name == command) std::printf("  %s", text.c_str());
  if (command == "run" || command == "compare" || command == "converge" || command == "couette")
    std::printf("options of the methods:\n%s", kinsph::cli::solver_options_help().c_str());
  if (command.empty()) std::printf("With no options, `kinsph run` runs the paper's Fig. 5 case and prints S beside the exact value.\n");
}

bool asks_for_help(int argc, char** argv) {
  for (int k = 2; k < argc; ++k)
    if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const char* cmd = argc > 1 ? argv[1] : "run";
  if (std::strcmp(cmd, "--version") == 0 || std::strcmp(cmd, "version") == 0) {
    std::printf("kinsph %s\n", kinsph::version_string);
    return 0;
  }
  if (usages().count(cmd) && asks_for_help(argc, argv)) {
    print_usage(cmd);
    return 0;
  }
  try {
    if (std::strcmp(cmd, "run") == 0) return kinsph::cli::run_command(argc, argv);
    if (std::strcmp(cmd, "exact") == 0) return kinsph::cli::exact_command(argc, argv);
    if (std::strcmp(cmd, "compare") == 0) return kinsph::cli::compare_command(argc, argv);
    if (std::strcmp(cmd, "reproduce") == 0) return kinsph::cli::reproduce_command(argc, argv);
    if (std::strcmp(cmd, "converge") == 0) return kinsph::cli::converge_command(argc, argv);
    if (std::strcmp(cmd, "couette") == 0) return kinsph::cli::couette_command(argc, argv);
    if (std::strcmp(cmd, "closure-error") == 0) return kinsph::cli::closure_error_command(argc, argv);
    if (std::strcmp(cmd, "help") == 0 || std::strcmp(cmd, "--help") == 0 || std::strcmp(cmd, "-h") == 0) {
      print_usage("");
      return 0;
    }
    std::cerr << "kinsph: error: unknown command '" << cmd << "' (allowed: run, exact, compare, reproduce, converge, couette, closure-error, help, --version)\n";
    return 2;
  } catch (const kinsph::cli::UsageError& e) {
    std::cerr << "kinsph: error: " << e.message << '\n';
    return 2;
  } catch (const kinsph::InvalidArgument& e) {
    std::cerr << "kinsph: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "kinsph: error: " << e.what() << '\n';
    return 1;
  }
}
