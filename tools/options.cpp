#include "tools/options.hpp"

#include <algorithm>
#include <sstream>
#include <toml++/toml.h>

#include "tools/value_checks.hpp"

namespace kinsph::cli {

namespace {
std::string quoted(const std::string& s) { return "'" + s + "'"; }
}  // namespace

Options::Options(std::vector<const OptionSpec*> specs) : specs_(std::move(specs)) {}

std::string nearest_name(const std::string& name, const std::set<std::string>& known) {
  // Levenshtein distance, one row at a time.
  const auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diagonal = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_distance = 3;  // more than two edits away is no typo
  for (const auto& k : known)
    if (const std::size_t d = distance(name, k); d < best_distance) {
      best = k;
      best_distance = d;
    }
  return best;
}

const OptionSpec* Options::spec(const std::string& name) const {
  for (const OptionSpec* s : specs_)
    if (s->name == name) return s;
  // A value a command sets for a solver it builds (compare's oracle: --L) is checked by the methods' entry.
  for (const auto& s : option_table())
    if (s.name == name) return &s;
  return nullptr;
}

void Options::refuse_unknown(const std::string& name, const std::string& source) const {
  std::set<std::string> known;
  for (const OptionSpec* s : specs_) known.insert(s->name);
  const std::string near = nearest_name(name, known);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "--" : ", --") + k;
  throw UsageError{"unknown option --" + name + " (" + source + ")" + (near.empty() ? "" : "; did you mean --" + near + "?") +
                   " allowed: " + list};
}

void Options::check(const std::string& name, const std::string& value) const {
  const OptionSpec* s = spec(name);
  if (!s) return;
  if (const std::string problem = s->check(value); !problem.empty()) fail(name, problem + " (allowed: " + s->allowed + ")");
}

void Options::fail(const std::string& name, const std::string& what) const {
  const auto it = origin_.find(name);
  throw UsageError{"option --" + name + (it == origin_.end() ? "" : " (" + it->second + ")") + ": " + what};
}

void Options::set_given(const std::string& name, const std::string& value) {
  origin_.erase(name);  // the command line overrides the file
  check(name, value);
  values_[name] = value;
  defaulted_.erase(name);
}

// The config file is read with toml++, not CLI11's config reader: CLI11 2.1's reader reports
// neither the line of a bad value nor the nearest valid key, and takes a [run] table for a
// subcommand's section instead of refusing it.
void Options::read_toml(const std::string& path) {
  toml::table table;
  try {
    table = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "option --config: cannot read " << quoted(path) << ": " << e.description() << " (line "
       << e.source().begin.line << "; allowed: a readable TOML file of option = value lines)";
    throw UsageError{os.str()};
  }
  std::set<std::string> known;
  for (const OptionSpec* s : specs_) known.insert(s->name);
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    const std::string where = "config file " + path + ", line " + std::to_string(node.source().begin.line);
    std::string value;
    if (auto s = node.value<std::string>(); s && node.is_string()) {
      value = *s;
    } else if (node.is_integer()) {
      value = std::to_string(*node.value<std::int64_t>());
    } else if (node.is_floating_point()) {
      value = text_of(*node.value<double>());  // 0.3 stays "0.3": the value as written
    } else if (node.is_boolean()) {
      value = *node.value<bool>() ? "true" : "false";
    } else if (const auto* arr = node.as_array()) {
      for (std::size_t k = 0; k < arr->size(); ++k) {
        const auto v = (*arr)[k].value<double>();
        if (!v) throw UsageError{"option " + name + " (" + where + "): array entries must be numbers (allowed: [1, 0, ...])"};
        if (k) value += ',';
        value += text_of(*v);
      }
    } else if (node.is_table()) {
      throw UsageError{"config file " + path + ", line " + std::to_string(node.source().begin.line) + ": table [" +
                       name + "] is not read; options go at the top level (allowed: name = value lines, e.g. N = 289)"};
    } else {
      throw UsageError{"option " + name + " (" + where + "): unsupported value type (allowed: a string, number, boolean or array of numbers)"};
    }
    if (!known.count(name)) refuse_unknown(name, where);
    origin_[name] = where;
    check(name, value);
    values_[name] = value;
  }
}

bool Options::flag(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return false;
  if (it->second == "true" || it->second == "1") return true;
  if (it->second == "false" || it->second == "0") return false;
  fail(name, "value " + quoted(it->second) + " is not a boolean (allowed: true, false)");
}

std::string Options::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string Options::text(const std::string& name) const {
  const OptionSpec* s = spec(name);
  return text(name, s ? s->fallback : "");
}

std::string Options::choice(const std::string& name, const std::string& fallback,
                            const std::vector<std::string>& allowed) const {
  const std::string v = text(name, fallback);
  for (const auto& a : allowed)
    if (v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
  fail(name, "value " + quoted(v) + " is not allowed (allowed: " + list + ")");
}

double Options::real(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  check(name, it->second);
  const auto v = parse_real(it->second);
  if (!v) fail(name, "value " + quoted(it->second) + " is not a finite number");
  return *v;
}

double Options::real(const std::string& name) const {
  const OptionSpec* s = spec(name);
  return real(name, s ? parse_real(s->fallback).value_or(0.0) : 0.0);
}

std::int64_t Options::integer(const std::string& name, std::int64_t fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  check(name, it->second);
  const auto v = parse_integer(it->second);
  if (!v) fail(name, "value " + quoted(it->second) + " is not an integer");
  return *v;
}

std::int64_t Options::integer(const std::string& name) const {
  const OptionSpec* s = spec(name);
  return integer(name, s ? parse_integer(s->fallback).value_or(0) : 0);
}

std::vector<double> Options::reals(const std::string& name, std::size_t count) const {
  const std::string s = text(name, "");
  const auto v = parse_reals(s);
  if (!v) fail(name, "value " + quoted(s) + " has an entry that is not a finite number (allowed: " + std::to_string(count) +
                         " comma-separated finite numbers)");
  if (v->size() != count)
    fail(name, std::to_string(v->size()) + " numbers given (allowed: exactly " + std::to_string(count) +
                   " comma-separated finite numbers, row-major)");
  return *v;
}

}  // namespace kinsph::cli
