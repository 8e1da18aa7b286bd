#pragma once
// The checks of option values that the option table (option_table.cpp) attaches to each option:
// each says what is wrong with a value, in the words every error about it uses, or "" if it is
// allowed. The same check runs on a value from the command line (as a CLI11 validator) and on one
// from a TOML config file, so that a bad value reads the same wherever it came from.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/option_table.hpp"

namespace kinsph::cli {

/// Which ends of a real interval belong to it.
enum class Ends { closed, open_low, open_high, open };

ValueCheck any_value();
/// "true", "false", "1" or "0" (a flag's value in a config file).
ValueCheck boolean();
/// A finite real in [lo, hi], with the ends `ends` makes open excluded.
ValueCheck real_in(double lo, double hi, Ends ends);
ValueCheck integer_in(std::int64_t lo, std::int64_t hi);
ValueCheck even_integer_in(std::int64_t lo, std::int64_t hi);
/// One of `names` (the enums' name tables, core/name_table.hpp, or a command's own list).
ValueCheck one_of(std::vector<std::string> names);
/// `word` itself, or a value `otherwise` allows.
ValueCheck word_or(std::string word, ValueCheck otherwise);
/// `count` comma-separated finite numbers.
ValueCheck numbers(std::size_t count);

/// The shortest text that reads back as v (0.6, not 0.59999999999999998): a value as written.
std::string text_of(double v);
/// Parse a finite double from the whole string (no trailing characters; a leading + allowed).
std::optional<double> parse_real(const std::string& text);
/// Parse an integer from the whole string.
std::optional<std::int64_t> parse_integer(const std::string& text);
/// The comma-separated finite numbers of `text`; nullopt if an entry is not one.
std::optional<std::vector<double>> parse_reals(const std::string& text);

}  // namespace kinsph::cli
