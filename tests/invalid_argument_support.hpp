#pragma once
// The tests of argument checks ask which parameter an InvalidArgument names: one helper for all.
#include <string>

#include "kinsph/core/errors.hpp"

namespace kinsph_test {

/// The parameter() of the InvalidArgument that `call` throws, or "none" if it throws nothing.
template <class Call>
std::string parameter_of(Call&& call) {
  try {
    call();
  } catch (const kinsph::InvalidArgument& e) {
    return e.parameter();
  }
  return "none";
}

}  // namespace kinsph_test
