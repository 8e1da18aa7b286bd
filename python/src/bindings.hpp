#pragma once
// The pieces of the Python module `kinsph`, one binding function per idea; module.cpp calls
// them in dependency order (errors first: every later binding may raise them).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Dense>
#include <functional>
#include <span>
#include <string>

namespace kinsph::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_flows(py::module_& m);
void bind_options(py::module_& m);
void bind_solvers(py::module_& m);
void bind_ensemble(py::module_& m);
void bind_extrapolation(py::module_& m);
void bind_accuracy(py::module_& m);

/// An SPH run's warnings as Python RuntimeWarnings, or none with quiet (kinsph.SPH, SPHPair,
/// Resolution.solver).
std::function<void(const std::string&)> warning_sink(bool quiet);

/// A 3×3 array-like as κ; InvalidArgument(parameter) naming the shape unless it is 3×3 and real.
Eigen::Matrix3d to_matrix3(const py::handle& value, const char* parameter);

/// Matrices as one (n, 3, 3) float64 array, row-major within each: a[k, i, j] = m[k](i, j).
py::array_t<double> stack_3x3(std::span<const Eigen::Matrix3d> matrices);

/// A method's options struct from keyword arguments, through the bound options class's own
/// constructor (one list of keywords, defaults and checks for the solver and the ensemble).
template <class Options>
Options options_from(const py::kwargs& kw) {
  return py::type::of<Options>()(**kw).template cast<Options>();
}

}  // namespace kinsph::python
