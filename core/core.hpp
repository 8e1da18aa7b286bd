#pragma once
// Public header of the core module: particle store, geometry, initial states, flows, the
// solver interface and exact solutions.
#include "core/aligned_vector.hpp"
#include "core/errors.hpp"
#include "core/exact_elongation.hpp"
#include "core/flow.hpp"
#include "core/geometry.hpp"
#include "core/initial_states.hpp"
#include "core/order_parameter.hpp"
#include "core/particle_moment.hpp"
#include "core/particle_store.hpp"
#include "core/solver.hpp"
#include "core/watson.hpp"
