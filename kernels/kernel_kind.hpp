#pragma once
// Which smoothing kernel a run uses. The cusp kernel (paper Eq. 13) is the default: its slope
// does not vanish at the centre, which keeps particles from clustering (paper §5.1).
#include <string_view>

namespace kinsph {

enum class KernelKind { cusp, spline, wendland };

/// "cusp" | "spline" | "wendland"; anything else throws InvalidArgument("kernel").
KernelKind parse_kernel_kind(std::string_view name);
const char* to_string(KernelKind kind);

}  // namespace kinsph
