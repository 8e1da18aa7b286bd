#pragma once
// A solver as Python holds it: the C++ solver, the model it was built with (for the stress at
// any time, which needs U and κ(t)), and a count of the NumPy views onto its particle arrays.
// The SPH search reorders the particles into fresh buffers at a step, so a view may not
// outlive a step: advance_to refuses to move while one is alive (instead of leaving it dangling).
#include <stdexcept>
#include <string>

#include "kinsph/solvers/solver.hpp"

namespace kinsph::python {

template <class S>
struct BoundSolver {
  template <class Options>
  BoundSolver(const DoiModel& m, const Options& options) : model(m), solver(m, options) {}

  void check_no_views() const {
    if (live_views > 0)
      throw std::runtime_error(std::to_string(live_views) +
                               " NumPy view(s) of this solver's particle arrays are alive, and the next step moves the "
                               "particles into new buffers: take copies (numpy.array(view)) and delete the views first");
  }

  DoiModel model;
  S solver;
  int live_views = 0;
};

}  // namespace kinsph::python
