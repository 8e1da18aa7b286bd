// `import kinsph`: the library from Python, thin over the C++ API (each call is one C++ call;
// nothing is computed here that the library does not compute for the CLI too).
#include <omp.h>

#include "kinsph/core/errors.hpp"
#include "kinsph/version.hpp"
#include "python/src/bindings.hpp"

namespace kinsph::python {
namespace {

void set_threads(int n) {
  if (n < 1) throw_invalid("threads", n, "an integer >= 1");
  omp_set_num_threads(n);
}

}  // namespace

py::array_t<double> stack_3x3(std::span<const Eigen::Matrix3d> matrices) {
  py::array_t<double> a({static_cast<py::ssize_t>(matrices.size()), py::ssize_t{3}, py::ssize_t{3}});
  auto w = a.mutable_unchecked<3>();
  for (std::size_t k = 0; k < matrices.size(); ++k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) w(static_cast<py::ssize_t>(k), i, j) = matrices[k](i, j);
  return a;
}

namespace {

}  // namespace
}  // namespace kinsph::python

PYBIND11_MODULE(kinsph, m) {
  using namespace kinsph::python;
  m.doc() =
      "kinsph: the Doi kinetic theory of rigid-rod polymers on the unit sphere, solved by smoothed\n"
      "particle hydrodynamics (SPH), with a spherical-harmonic Galerkin oracle (Spectral) and\n"
      "Brownian dynamics (BD) behind the same interface. Time is in units of 1/D_r.\n\n"
      "    import kinsph\n"
      "    sph = kinsph.SPH(U=7.5, flow=kinsph.Flow.elongation(2.0), N=289)\n"
      "    r = sph.run(10.0, every=0.1)     # r.t, r.uu (n,3,3), r.S, r.director, r.stress\n";
  m.attr("__version__") = std::to_string(KINSPH_VERSION_MAJOR) + "." + std::to_string(KINSPH_VERSION_MINOR) + "." +
                          std::to_string(KINSPH_VERSION_PATCH);
  bind_errors(m);
  bind_flows(m);
  bind_options(m);
  bind_solvers(m);
  bind_ensemble(m);
  bind_extrapolation(m);
  bind_accuracy(m);  // after the solvers: Resolution.solver returns their classes
  m.def("set_threads", &set_threads, py::arg("n"),
        "Set the number of OpenMP threads of later runs started from this Python thread (results do\n"
        "not depend on it: every reduction runs in a fixed order). Raises InvalidArgument for n < 1.");
  m.def("threads", [] { return omp_get_max_threads(); }, "The number of OpenMP threads a run would use.");
}
