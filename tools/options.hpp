#pragma once
// The option values of one kinsph command, from the command line (parsed by CLI11,
// command_line.cpp) and a TOML config file. Every value, from either source, is checked by its
// option's entry of the option table on the way in, so a bad value is reported the same way
// wherever it came from: one line naming the option, the value and the allowed range.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tools/option_table.hpp"

namespace kinsph::cli {

/// A usage error: printed as one line, exit status 2.
struct UsageError {
  std::string message;
};

class Options {
 public:
  /// `specs`: the options this command accepts (option_table.hpp, options_of).
  explicit Options(std::vector<const OptionSpec*> specs);

  /// Read `name = value` lines of a TOML file; each value checked, its origin kept for errors.
  void read_toml(const std::string& path);
  /// A value from the command line: checked, and overriding the config file's.
  void set_given(const std::string& name, const std::string& value);
  /// The error for an option this command does not know, with the nearest known name.
  [[noreturn]] void refuse_unknown(const std::string& name, const std::string& source) const;

  /// Give `name` a value unless one was given (defaults do not count as "given" for has()).
  void set_default(const std::string& name, const std::string& value) {
    if (values_.emplace(name, value).second) defaulted_.insert(name);
  }
  bool given(const std::string& name) const { return values_.count(name) != 0 && !defaulted_.count(name); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  bool flag(const std::string& name) const;
  std::string text(const std::string& name, const std::string& fallback) const;
  /// The value, or the option's own default (its table entry's fallback).
  std::string text(const std::string& name) const;
  /// One of `allowed`: a command's narrower choice than the option's table entry.
  std::string choice(const std::string& name, const std::string& fallback, const std::vector<std::string>& allowed) const;
  /// The value as a number, checked against the option's table entry; `fallback` if not given.
  double real(const std::string& name, double fallback) const;
  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name, std::int64_t fallback) const;
  std::int64_t integer(const std::string& name) const;
  /// `count` comma-separated finite numbers, row-major.
  std::vector<double> reals(const std::string& name, std::size_t count) const;
  /// Override a value (as if given on the command line).
  void set(const std::string& name, const std::string& value) {
    values_[name] = value;
    defaulted_.erase(name);
    origin_.erase(name);
  }
  /// name → value as given (for the run summary).
  const std::map<std::string, std::string>& values() const { return values_; }
  /// Arguments that are not options (reproduce's figure names), in order.
  std::vector<std::string> names;

 private:
  const OptionSpec* spec(const std::string& name) const;
  /// Check `value` against the entry of `name`; UsageError if it is not allowed.
  void check(const std::string& name, const std::string& value) const;
  /// A bad value's error: "option --NAME: <what>", with the config file and line it came from.
  [[noreturn]] void fail(const std::string& name, const std::string& what) const;
  std::vector<const OptionSpec*> specs_;
  std::set<std::string> defaulted_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::string> origin_;  // name → "config file F, line N" for values read from TOML
};

/// The known name nearest to `name` (edit distance at most 2), or "" if none is that close.
std::string nearest_name(const std::string& name, const std::set<std::string>& known);

}  // namespace kinsph::cli
