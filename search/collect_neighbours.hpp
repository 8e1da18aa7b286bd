#pragma once
// List form of any search, built from its visitor. Internal: included by the searches' .cpp
// files only. Queries run in fixed blocks of slots whose results land in per-block buffers
// indexed by block number, so the list is bitwise the same for any thread count.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/particle_store.hpp"
#include "search/neighbour_list.hpp"
#include "search/pair_predicate.hpp"

namespace kinsph::search_detail {

template <class Search>
NeighbourList collect_neighbours(const Search& search, const ParticleStore& store) {
  constexpr std::size_t block = 256;
  const std::size_t n = store.size();
  const std::size_t blocks = (n + block - 1) / block;
  const double* x = store.x.data();
  const double* y = store.y.data();
  const double* z = store.z.data();
  const double* c = store.cos_support.data();

  NeighbourList out;
  out.offsets.assign(n + 1, 0);
  std::vector<std::vector<std::uint32_t>> block_index(blocks);
  std::vector<std::vector<std::uint8_t>> block_ghost(blocks);

#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t b = 0; b < blocks; ++b) {
    auto& bi = block_index[b];
    auto& bg = block_ghost[b];
    const std::size_t end = std::min(n, (b + 1) * block);
    for (std::size_t i = b * block; i < end; ++i) {
      const double ux = x[i], uy = y[i], uz = z[i];
      const std::size_t before = bi.size();
      search.for_each_candidate_range(ux, uy, uz, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t j = lo; j < hi; ++j) {
          const double d = unit_dot(ux, uy, uz, x[j], y[j], z[j]);
          if (in_support(d, c[j])) {
            bi.push_back(static_cast<std::uint32_t>(j));
            bg.push_back(0);
          } else if (in_support(-d, c[j])) {
            bi.push_back(static_cast<std::uint32_t>(j));
            bg.push_back(1);
          }
        }
      });
      out.offsets[i + 1] = bi.size() - before;
    }
  }

  for (std::size_t i = 0; i < n; ++i) out.offsets[i + 1] += out.offsets[i];
  out.index.resize(out.offsets[n]);
  out.ghost.resize(out.offsets[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t at = out.offsets[b * block];
    std::copy(block_index[b].begin(), block_index[b].end(), out.index.begin() + static_cast<std::ptrdiff_t>(at));
    std::copy(block_ghost[b].begin(), block_ghost[b].end(), out.ghost.begin() + static_cast<std::ptrdiff_t>(at));
  }
  return out;
}

}  // namespace kinsph::search_detail
