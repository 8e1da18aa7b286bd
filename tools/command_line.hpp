#pragma once
// The kinsph command line, parsed by CLI11: one subcommand per command of the command table and,
// under each, one option per entry of the option table that the command accepts (option_table.hpp),
// with that entry's check as its validator. `--help`/`-h` of each subcommand is generated from
// the same entries.
#include <optional>
#include <string>

#include "tools/options.hpp"

namespace kinsph::cli {

struct CommandLine {
  std::string command;
  Options options;
};

/// The command and its options; nullopt when the help or the version was asked for (and printed).
/// UsageError (one line) for anything the command does not accept.
std::optional<CommandLine> parse_command_line(int argc, char** argv);

}  // namespace kinsph::cli
