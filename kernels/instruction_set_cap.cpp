#include "kinsph/kernels/instruction_set_cap.hpp"

#include <string>
#include <string_view>

#include "kinsph/core/errors.hpp"

namespace kinsph::pair_sums {

std::size_t capped_set(std::span<const char* const> sets, std::span<const bool> runs, const char* cap) {
  std::size_t first = 0;
  if (cap != nullptr && *cap != '\0') {
    while (first < sets.size() && std::string_view(sets[first]) != cap) ++first;
    if (first == sets.size() || !runs[first]) {
      std::string allowed;
      for (std::size_t k = sets.size(); k-- > 0;) {  // narrowest first
        if (!runs[k]) continue;
        if (!allowed.empty()) allowed += ", ";
        allowed += sets[k];
      }
      throw_invalid(instruction_set_variable, cap, allowed + " (the instruction sets this CPU runs)");
    }
  }
  while (first + 1 < sets.size() && !runs[first]) ++first;
  return first;
}

}  // namespace kinsph::pair_sums
