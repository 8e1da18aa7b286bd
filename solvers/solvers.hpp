#pragma once
// Public header of the solvers module: everything above the kernels. The Solver interface and
// the polymer stress, the SPH driver (Eq. 5), the spectral Galerkin oracle, Brownian dynamics,
// closure models of the second-moment equation, ensembles of material points, the micro-macro
// Couette solver and checkpoint files.
#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/closure/bingham_closure.hpp"
#include "kinsph/solvers/closure/bingham_inversion.hpp"
#include "kinsph/solvers/closure/closure_error.hpp"
#include "kinsph/solvers/closure/closure_solver.hpp"
#include "kinsph/solvers/closure/hinch_leal_closures.hpp"
#include "kinsph/solvers/closure/hybrid_closure.hpp"
#include "kinsph/solvers/closure/ibof_closure.hpp"
#include "kinsph/solvers/closure/orf_closure.hpp"
#include "kinsph/solvers/closure/quadratic_closure.hpp"
#include "kinsph/solvers/couette/couette_solver.hpp"
#include "kinsph/solvers/couette/ensemble_microstructure.hpp"
#include "kinsph/solvers/ensemble/ensemble.hpp"
#include "kinsph/solvers/ensemble/solver_factories.hpp"
#include "kinsph/solvers/io/sph_checkpoint.hpp"
#include "kinsph/solvers/solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/solvers/stress.hpp"
// The --accuracy preset: a method's resolution from its measured error model, and the error measure.
#include "kinsph/solvers/accuracy/bd_error_model.hpp"
#include "kinsph/solvers/accuracy/bd_resolution.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/accuracy/resolution.hpp"
#include "kinsph/solvers/accuracy/richardson.hpp"
#include "kinsph/solvers/accuracy/spectral_resolution.hpp"
#include "kinsph/solvers/accuracy/sph_resolution.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
