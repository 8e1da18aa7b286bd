#pragma once
// Explicit pair list in compressed-row form: row i holds the neighbours of particle slot i,
// in increasing slot order (every search visits its ranges in increasing order, so all
// searches produce identical rows for the same store order).
#include <cstdint>
#include <vector>

namespace kinsph {

struct NeighbourList {
  std::vector<std::uint64_t> offsets;  // size N+1; row i is [offsets[i], offsets[i+1])
  std::vector<std::uint32_t> index;    // neighbour j (store slot)
  std::vector<std::uint8_t> ghost;     // 1 if the pair is (i, ghost of j at −u_j)

  std::size_t rows() const noexcept { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t pairs() const noexcept { return index.size(); }
};

}  // namespace kinsph
