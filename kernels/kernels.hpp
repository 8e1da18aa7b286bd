#pragma once
// Public header of the kernels module: kernel shapes, their exact sphere integrals, and (appended
// by their owners) the density, gradient and moment sums built on them.
#include "kernels/cusp_kernel.hpp"
#include "kernels/kernel_integrals.hpp"
#include "kernels/kernel_kind.hpp"
#include "kernels/spline_kernel.hpp"
#include "kernels/wendland_kernel.hpp"
#include "kernels/adaptive_width.hpp"
#include "kernels/density_reference.hpp"
#include "kernels/density_sum.hpp"
#include "kernels/fast_math.hpp"
#include "kernels/moments.hpp"
#include "kernels/pair_sums.hpp"
