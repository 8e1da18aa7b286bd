#pragma once
// Public header of the kernels module: kernel shapes, their exact sphere integrals, and (appended
// by their owners) the density, gradient and moment sums built on them.
#include "kernels/cusp_kernel.hpp"
#include "kernels/kernel_integrals.hpp"
#include "kernels/kernel_kind.hpp"
#include "kernels/spline_kernel.hpp"
#include "kernels/wendland_kernel.hpp"
