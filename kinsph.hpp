#pragma once
// Umbrella header for users of the installed package: #include <kinsph.hpp>.
// Modules, lowest first (data flows one way): core ← search ← kernels ← driver / reference solvers.
#include "core/core.hpp"
#include "core/stress.hpp"
#include "search/search.hpp"
#include "kernels/kernels.hpp"
#include "core/driver/sph_solver.hpp"
#include "core/spectral/spectral_solver.hpp"
#include "core/bd/brownian_solver.hpp"
