#pragma once
// Which smoothing kernel a run uses. The cusp kernel (paper Eq. 13) is the default: its slope
// does not vanish at the centre, which keeps particles from clustering (paper §5.1).
#include <string_view>

#include "kinsph/core/name_table.hpp"

namespace kinsph {

enum class KernelKind { cusp, spline, wendland, wendland_c4 };

inline constexpr NameTable<KernelKind, 4> kernel_names{"kernel",
                                                      {{{KernelKind::cusp, "cusp"},
                                                        {KernelKind::spline, "spline"},
                                                        {KernelKind::wendland, "wendland"},
                                                        {KernelKind::wendland_c4, "wendland-c4"}}}};

/// Wendland C2 and C4 take q = chord / sin h; cusp and spline q = θ/h.
constexpr bool is_chordal(KernelKind kind) noexcept {
  return kind == KernelKind::wendland || kind == KernelKind::wendland_c4;
}

/// "cusp" | "spline" | "wendland" | "wendland-c4"; anything else throws InvalidArgument("kernel").
KernelKind parse_kernel_kind(std::string_view name);
const char* to_string(KernelKind kind);

}  // namespace kinsph
