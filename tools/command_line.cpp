#include "tools/command_line.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <vector>

#include "kinsph/version.hpp"

namespace kinsph::cli {

namespace {

const char* const kDefaultNote = "With no options, `kinsph run` runs the paper's Fig. 5 case and prints S beside the exact value.";

/// The help of a command, or of kinsph, from the command and option tables.
class TableHelp final : public CLI::FormatterBase {
 public:
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const override {
    std::string out = std::string("kinsph ") + version_string + "\nusage:\n";
    if (!app->get_parent()) {
      for (const auto& c : command_table()) out += std::string("  kinsph ") + c.name + " " + c.usage + "\n";
      return out + "  kinsph --version\nEach command's options: kinsph COMMAND --help.\n" + kDefaultNote + "\n";
    }
    const std::string name = app->get_name();
    for (const auto& c : command_table())
      if (name == c.name) out += std::string("  kinsph ") + c.name + " " + c.usage + "\n";
    out += "options:\n";
    for (const OptionSpec* spec : options_of(name)) out += "  " + option_help(*spec, name) + "\n";
    out += "  --help, -h: this help\n";
    for (const auto& c : command_table())
      if (name == c.name && *c.notes) out += std::string(c.notes) + "\n";
    return out;
  }
};

/// The entry's check as a CLI11 validator: its message is the part after "option --NAME: ".
CLI::Validator validator(const OptionSpec& spec) {
  return CLI::Validator(
      [&spec](std::string& value) -> std::string {
        // CLI11 takes the next argument as the value whatever it is; "--N --quiet" lacks one.
        if (value.rfind("--", 0) == 0) return "needs a value, not " + value + " (allowed: --" + spec.name + " VALUE or --" + spec.name + "=VALUE)";
        const std::string problem = spec.check(value);
        return problem.empty() ? problem : problem + " (allowed: " + spec.allowed + ")";
      },
      "", spec.name);
}

/// "--NAME" from a CLI11 message "--NAME: ...".
std::string option_named_in(const std::string& message) { return message.substr(0, message.find(':')); }

void build(CLI::App& app) {
  app.formatter(std::make_shared<TableHelp>());
  app.set_help_flag("-h,--help", "this help");
  app.add_flag("--version")->description("the version");
  app.require_subcommand(0, 1);
  app.allow_extras();
  for (const auto& c : command_table()) {
    CLI::App* sub = app.add_subcommand(c.name, c.usage);
    sub->allow_extras();  // refused below, with the nearest known name
    for (const OptionSpec* spec : options_of(c.name)) {
      if (spec->flag) {
        sub->add_flag("--" + spec->name)->description(spec->meaning);
        continue;
      }
      sub->add_option("--" + spec->name, spec->meaning)
          ->type_name("VALUE")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)  // twice is refused below, naming both values
          ->check(validator(*spec));
    }
  }
  app.add_subcommand("help", "this help");
  app.add_subcommand("version", "the version");
}

/// The parsed subcommand's values: the config file first, the command line over it. The refusal
/// of an option that does not apply (refuse_inapplicable, read from the same table) is the
/// commands' and not CLI11's excludes/needs: it turns on the values of --method, --flow,
/// --integrator and --width, which may come from the config file or a checkpoint, not on which
/// options are present on the command line.
Options collect(const CLI::App& sub) {
  const std::string command = sub.get_name();
  Options o(options_of(command));
  std::vector<std::pair<std::string, std::string>> given;
  for (const OptionSpec* spec : options_of(command)) {
    const CLI::Option* opt = sub.get_option("--" + spec->name);
    if (!opt->count()) continue;
    const auto& results = opt->results();
    if (spec->flag) {
      given.emplace_back(spec->name, results.empty() ? "true" : results.back());
      continue;
    }
    if (results.size() > 1)
      throw UsageError{"option --" + spec->name + ": given twice, '" + results[0] + "' and '" + results[1] +
                       "' (allowed: once on the command line; a config file's value is overridden)"};
    given.emplace_back(spec->name, results.front());
  }
  for (const auto& [name, value] : given)
    if (name == "config") o.read_toml(value);
  for (const auto& arg : sub.remaining()) {
    if (arg.rfind("--", 0) == 0 && arg.size() > 2) o.refuse_unknown(arg.substr(2, arg.find('=') - 2), "command line");
    if (command != "reproduce" || arg.rfind("-", 0) == 0)
      throw UsageError{"unexpected argument '" + arg + "': options are written --name value"};
    o.names.push_back(arg);
  }
  for (const auto& [name, value] : given) o.set_given(name, value);
  return o;
}

}  // namespace

std::optional<CommandLine> parse_command_line(int argc, char** argv) {
  CLI::App app{"", "kinsph"};
  build(app);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) args.emplace_back("run");
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    const auto chosen = app.get_subcommands();
    std::fputs((chosen.empty() ? app.help() : chosen.front()->help()).c_str(), stdout);
    return std::nullopt;
  } catch (const CLI::ValidationError& e) {
    throw UsageError{"option " + std::string(e.what())};
  } catch (const CLI::ArgumentMismatch& e) {
    const std::string name = option_named_in(e.what());
    throw UsageError{"option " + name + " needs a value (allowed: " + name + " VALUE or " + name + "=VALUE)"};
  } catch (const CLI::ParseError& e) {
    throw UsageError{e.what()};
  }
  const auto chosen = app.get_subcommands();
  const std::string command = chosen.empty() ? "" : chosen.front()->get_name();
  if (app.get_option("--version")->count() || command == "version") {
    std::printf("kinsph %s\n", version_string);
    return std::nullopt;
  }
  if (command == "help") {
    std::fputs(app.help().c_str(), stdout);
    return std::nullopt;
  }
  if (command.empty()) {
    std::string allowed;
    for (const auto& c : command_table()) allowed += std::string(c.name) + ", ";
    throw UsageError{"unknown command '" + app.remaining().front() + "' (allowed: " + allowed + "help, --version)"};
  }
  if (const auto stray = app.remaining(); !stray.empty())  // after "--": the subcommand's parse ended there
    throw UsageError{"unexpected argument '" + stray.front() + "': options are written --name value"};
  return CommandLine{command, collect(*chosen.front())};
}

}  // namespace kinsph::cli
