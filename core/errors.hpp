#pragma once
// Typed errors of the public API. Every message names the parameter, the value and the
// allowed range, so a caller (or the CLI's one-line report) needs no other context.
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace kinsph {

class InvalidArgument : public std::invalid_argument {
 public:
  InvalidArgument(std::string parameter, const std::string& message)
      : std::invalid_argument(message), parameter_(std::move(parameter)) {}
  const std::string& parameter() const noexcept { return parameter_; }

 private:
  std::string parameter_;
};

/// Raised when a run cannot go on (a diverged state, a failed write); the state before it is kept.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class V>
[[noreturn]] void throw_invalid(std::string_view parameter, const V& value, std::string_view allowed) {
  std::ostringstream os;
  os.precision(17);
  os << parameter << " = " << value << " is invalid: allowed " << allowed;
  throw InvalidArgument(std::string(parameter), os.str());
}

}  // namespace kinsph
