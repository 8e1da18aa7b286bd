#pragma once
// Every option of every kinsph command, one declaration each: the commands and methods it
// applies to, its unit, the allowed values (the text of every error about it), the check of a
// value against them, and its meaning. The command-line parser (CLI11, command_line.cpp) is built
// from this table, the TOML config is checked against it, `--help` is generated from it, and
// the refusal of an option a method does not use reads it. Each method's default comes from its
// options struct (solver_factory.cpp, apply_defaults); a command option's from `fallback`.
#include <functional>
#include <string>
#include <vector>

namespace kinsph::cli {

enum MethodBits : unsigned { kSph = 1, kSpectral = 2, kBd = 4, kClosure = 8, kAllMethods = 15 };

struct MethodBit {
  const char* name;
  unsigned bit;
};
/// Every --method value with its bit, in the order the help and the errors list them.
inline constexpr MethodBit kMethods[] = {{"sph", kSph}, {"spectral", kSpectral}, {"bd", kBd}, {"closure", kClosure}};

/// Every --flow value.
const std::vector<std::string>& flow_names();

enum CommandBits : unsigned {
  kRunCommand = 1,
  kCompareCommand = 2,
  kConvergeCommand = 4,
  kCouetteCommand = 8,
  kClosureErrorCommand = 16,
  kExactCommand = 32,
  kReproduceCommand = 64,
  kExtrapolateCommand = 128,
  kMethodCommands = 31,  // the commands that run a method
  kSphCommands = kMethodCommands | kExtrapolateCommand,  // and extrapolate, which runs SPH alone
};

struct CommandSpec {
  const char* name;
  unsigned bit;
  const char* usage;  // after "kinsph NAME": what it takes and does
  const char* notes;  // printed after the options in its --help ("" for none)
};
/// Every command, in the order the help lists them.
const std::vector<CommandSpec>& command_table();

/// "" when `value` is allowed, else what is wrong with it ("value 'x' is not a finite number").
using ValueCheck = std::function<std::string(const std::string& value)>;

struct OptionSpec {
  std::string name;
  unsigned methods;     // MethodBits it applies to
  std::string unit;     // "" when dimensionless or not a number
  std::string allowed;  // the allowed values, as every error about the option states them
  std::string meaning;
  ValueCheck check;
  unsigned commands = kSphCommands;     // CommandBits of the commands that accept it
  std::string fallback = "";            // a command option's default ("" for the methods' options: apply_defaults)
  bool flag = false;                    // takes no value
};

const std::vector<OptionSpec>& option_table();
/// The options `command` accepts, in the table's order.
std::vector<const OptionSpec*> options_of(const std::string& command);
/// The entry of `name` among the methods' options; std::out_of_range if it has none.
const OptionSpec& solver_option(const std::string& name);
/// The allowed-values text of `name`.
inline const std::string& allowed_text(const std::string& name) { return solver_option(name).allowed; }
unsigned method_bit(const std::string& method);

/// The help entry of `spec` in `command`'s help: its meaning, allowed values and default (each
/// method's, for the methods' options).
std::string option_help(const OptionSpec& spec, const std::string& command);

}  // namespace kinsph::cli
