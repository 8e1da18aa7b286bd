#include "tools/value_checks.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace kinsph::cli {

namespace {
std::string quoted(const std::string& s) { return "'" + s + "'"; }
}  // namespace

std::string text_of(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::optional<double> parse_real(const std::string& text) {
  double v = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_integer(const std::string& text) {
  std::int64_t v = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
  return v;
}

std::optional<std::vector<double>> parse_reals(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    const auto v = parse_real(item);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

ValueCheck any_value() {
  return [](const std::string&) { return std::string(); };
}

ValueCheck boolean() {
  return [](const std::string& v) {
    return v == "true" || v == "false" || v == "1" || v == "0" ? std::string() : "value " + quoted(v) + " is not a boolean";
  };
}

ValueCheck real_in(double lo, double hi, Ends ends) {
  return [=](const std::string& text) {
    const auto v = parse_real(text);
    if (!v) return "value " + quoted(text) + " is not a finite number";
    const bool lo_open = ends == Ends::open_low || ends == Ends::open;
    const bool hi_open = ends == Ends::open_high || ends == Ends::open;
    const bool below = lo_open ? !(*v > lo) : !(*v >= lo);
    const bool above = hi_open ? !(*v < hi) : !(*v <= hi);
    return below || above ? "value " + text + " is out of range" : std::string();
  };
}

ValueCheck integer_in(std::int64_t lo, std::int64_t hi) {
  return [=](const std::string& text) {
    const auto v = parse_integer(text);
    if (!v) return "value " + quoted(text) + " is not an integer";
    return *v < lo || *v > hi ? "value " + text + " is out of range" : std::string();
  };
}

ValueCheck even_integer_in(std::int64_t lo, std::int64_t hi) {
  return [in_range = integer_in(lo, hi)](const std::string& text) {
    if (std::string problem = in_range(text); !problem.empty()) return problem;
    return *parse_integer(text) % 2 ? "value " + text + " is odd" : std::string();
  };
}

ValueCheck one_of(std::vector<std::string> names) {
  return [names = std::move(names)](const std::string& v) {
    for (const auto& n : names)
      if (v == n) return std::string();
    return "value " + quoted(v) + " is not allowed";
  };
}

ValueCheck word_or(std::string word, ValueCheck otherwise) {
  return [word = std::move(word), otherwise = std::move(otherwise)](const std::string& v) {
    return v == word ? std::string() : otherwise(v);
  };
}

ValueCheck numbers(std::size_t count) {
  return [count](const std::string& text) {
    const auto v = parse_reals(text);
    if (!v) return "value " + quoted(text) + " has an entry that is not a finite number";
    return v->size() != count ? std::to_string(v->size()) + " numbers given" : std::string();
  };
}

}  // namespace kinsph::cli
