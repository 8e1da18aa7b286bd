// kinsph.extrapolate: runs at several N extrapolated in N (solvers/accuracy/richardson.hpp), on the
// (n, 3, 3) ⟨uu⟩ arrays that Solver.run returns — so a Python user combines runs as
// `kinsph extrapolate` does, with the library's weights.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/richardson.hpp"
#include "python/src/bindings.hpp"

namespace kinsph::python {
namespace {

std::vector<Eigen::Matrix3d> unstack_3x3(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                                         const char* parameter) {
  if (a.ndim() != 3 || a.shape(1) != 3 || a.shape(2) != 3)
    throw_invalid(parameter, "an array of " + std::to_string(a.ndim()) + " dimensions", "an (n, 3, 3) array");
  const auto r = a.unchecked<3>();
  std::vector<Eigen::Matrix3d> out(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t k = 0; k < a.shape(0); ++k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[static_cast<std::size_t>(k)](i, j) = r(k, i, j);
  return out;
}

py::array_t<double> extrapolate(const std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>>& uu,
                                const std::vector<double>& N, const std::string& model) {
  // The checks of extrapolate_runs, under this function's own argument names (uu, N, model).
  const ExtrapolationModel m = extrapolation_model_names.parse(model);
  if (uu.size() != N.size())
    throw_invalid("N", std::to_string(N.size()) + " values", "one per run (" + std::to_string(uu.size()) + " runs)");
  if (uu.size() != 2 && uu.size() != 3) throw_invalid("uu", std::to_string(uu.size()) + " runs", "2 or 3 runs");
  if ((uu.size() == 2) != (m == ExtrapolationModel::pair))
    throw_invalid("model", model, uu.size() == 2 ? "\"pair\" for two runs" : "\"quadratic\" or \"log\" for three runs");
  std::vector<std::vector<Eigen::Matrix3d>> runs;
  for (const auto& a : uu) runs.push_back(unstack_3x3(a, "uu"));
  return stack_3x3(extrapolate_runs(runs, N, m));
}

}  // namespace

void bind_extrapolation(py::module_& m) {
  m.def("extrapolate", &extrapolate, py::arg("uu"), py::arg("N"), py::kw_only(), py::arg("model") = "quadratic",
        "The <uu> trajectories uu[k] ((n, 3, 3) arrays, as Solver.run(...).uu) of runs at N[0] < N[1] (< N[2])\n"
        "extrapolated in N, as (n, 3, 3): two runs in 1/N (model \"pair\"), three in 1/N and 1/N^2\n"
        "(\"quadratic\", Romberg) or in (a + b ln N)/N (\"log\"). With fixed Wendland widths at one\n"
        "neighbour count (H^2 ~ 1/N) the quadratic model removes the kernel's H^2 and H^4 bias\n"
        "(docs/benchmarks.md). Raises InvalidArgument naming the bad argument.");
}

}  // namespace kinsph::python
