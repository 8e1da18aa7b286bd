// kinsph — command-line front end: the commands of the command table (option_table.hpp), parsed by
// CLI11 (command_line.cpp). Errors: one line on stderr, exit 2 for bad input, 1 for a failed run.
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "kinsph/core/errors.hpp"
#include "kinsph/kernels/pair_sums.hpp"
#include "tools/command_line.hpp"
#include "tools/commands.hpp"

int main(int argc, char** argv) {
  using namespace kinsph::cli;
  static const std::map<std::string, int (*)(Options&)> commands = {
      {"run", run_command},         {"exact", exact_command},       {"compare", compare_command},
      {"reproduce", reproduce_command}, {"converge", converge_command}, {"couette", couette_command},
      {"closure-error", closure_error_command}, {"extrapolate", extrapolate_command}};
  try {
    auto line = parse_command_line(argc, argv);
    if (!line) return 0;  // the help or the version, printed
    // KINSPH_ISA (the pair sums' instruction-set cap) is read here, before any command, so a bad
    // value is refused as itself — not as an error of whichever option built the first solver.
    kinsph::pair_sums::best_range_functions();
    return commands.at(line->command)(line->options);
  } catch (const UsageError& e) {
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
