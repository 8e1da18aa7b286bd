#include "kinsph/search/width_classes.hpp"

#include <algorithm>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/parallel_threshold.hpp"

namespace kinsph::search_detail {

void validate_for_search(const ParticleStore& store) {
  for (std::size_t j = 0; j < store.size(); ++j) {
    if (!(std::isfinite(store.x[j]) && std::isfinite(store.y[j]) && std::isfinite(store.z[j])))
      throw_invalid("position", j, "finite coordinates for every particle");
    const double c = store.cos_support()[j];
    if (!(c >= 0.0 && c <= 1.0)) throw_invalid("cos_support", c, "[0, 1], i.e. 0 < h <= pi/4");
  }
}

void classify_widths(const ParticleStore& store, WidthClasses& wc) {
  const std::size_t n = store.size();
  wc.count = 0;
  wc.reach.fill(0.0);
  wc.class_of.resize(n);
  if (n == 0) return;
  const auto count = static_cast<std::ptrdiff_t>(n);
  const bool threaded = n >= light_loop_parallel_from;
  double widest = 0.0;  // a max: the same for any thread count
  if (threaded) {
#pragma omp parallel for schedule(static) reduction(max : widest)
    for (std::ptrdiff_t j = 0; j < count; ++j) widest = std::max(widest, padded_chord_reach(store.cos_support()[j]));
  } else {
    for (std::ptrdiff_t j = 0; j < count; ++j) widest = std::max(widest, padded_chord_reach(store.cos_support()[j]));
  }
  for_each_index(count, threaded, [&](std::ptrdiff_t j) {
    const double r = padded_chord_reach(store.cos_support()[j]);
    // frexp gives (widest/r)² = m·2^e with m in [0.5, 1): floor(log2((widest/r)²)) = e − 1,
    // identically on every machine (no log2 rounding at class boundaries).
    int e = 0;
    const double ratio = widest / r;
    std::frexp(ratio * ratio, &e);
    wc.class_of[j] = static_cast<std::uint8_t>(std::clamp(e - 1, 0, max_width_classes - 1));
  });
  // A class's reach is its member with the smallest cos(2h): padded_chord_reach is monotone
  // (correctly rounded operations keep the order), so this is exactly the largest member reach
  // without a third square root per particle.
  std::array<double, max_width_classes> min_cos;
  min_cos.fill(2.0);
  for (std::size_t j = 0; j < n; ++j) {
    const int k = wc.class_of[j];
    min_cos[k] = std::min(min_cos[k], store.cos_support()[j]);
    wc.count = std::max(wc.count, k + 1);
  }
  for (int k = 0; k < wc.count; ++k)
    if (min_cos[k] <= 1.0) wc.reach[k] = padded_chord_reach(min_cos[k]);
}

}  // namespace kinsph::search_detail
