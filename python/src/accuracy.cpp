// kinsph.choose_resolution: the --accuracy preset (solvers/accuracy/resolution.hpp) from Python —
// a method's options for a target RMS <uu> error over a run, and the solver they describe, from
// the same library call as `kinsph run --accuracy`.
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/accuracy/resolution.hpp"
#include "python/src/bindings.hpp"
#include "python/src/bound_solver.hpp"

namespace kinsph::python {
namespace {

// The choice and the model it was made for: solver() builds that model's solver.
struct BoundResolution {
  DoiModel model;
  Resolution resolution;
};

BoundResolution choose(const std::string& method, double accuracy, double U, const Flow& flow, double t_end,
                       const py::object& pair, const py::object& progress) {
  const Method m = method_names.parse(method);
  SphPresetForm form = SphPresetForm::automatic;
  if (!pair.is_none()) {
    // A Python or NumPy bool; not any object with a truth value (pair=1 is likely a slip).
    const std::string type = py::str(py::type::of(pair).attr("__name__"));
    if (!py::isinstance<py::bool_>(pair) && type != "bool_")
      throw_invalid("pair", py::str(pair).cast<std::string>(), "None, True or False");
    const bool as_pair = pair.cast<bool>();
    if (m != Method::sph) throw_invalid("pair", as_pair ? "True" : "False", "None unless method is \"sph\"");
    form = as_pair ? SphPresetForm::pair : SphPresetForm::single;
  }
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw_invalid("progress", py::str(progress).cast<std::string>(), "None or a callable taking one str");
  PilotProgress tell;
  if (!progress.is_none())
    // The handle, not a py::object: the std::function may be copied where the GIL is released,
    // and the caller's argument keeps the callable alive for the call.
    tell = [callable = progress.ptr()](const std::string& line) {
      py::gil_scoped_acquire gil;  // the pilot runs with the GIL released
      py::handle{callable}(line);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C between pilot runs
    };
  BoundResolution b{DoiModel{U, flow}, {}};
  try {
    py::gil_scoped_release release;
    b.resolution = choose_resolution(m, b.model, t_end, accuracy, tell, form);
  } catch (const InvalidArgument& e) {
    // The library names the target target_rms_error; here it is the keyword accuracy.
    if (e.parameter() != "target_rms_error") throw;
    throw_invalid("accuracy", e.value(), e.allowed());
  }
  return b;
}

py::object options_of(const Resolution& r) {
  switch (r.method) {
    case Method::sph: return py::cast(r.sph);
    case Method::spectral: return py::cast(r.spectral);
    case Method::bd: return py::cast(r.bd);
  }
  return py::none();
}

// The bound solver of the method (kinsph.SPH, SPHPair, Spectral or BD), as make_solver builds it.
py::object solver_of(const BoundResolution& b, bool quiet) {
  const Resolution& r = b.resolution;
  switch (r.method) {
    case Method::bd: return py::cast(new BoundSolver<BrownianSolver>(b.model, r.bd), py::return_value_policy::take_ownership);
    case Method::spectral:
      return py::cast(new BoundSolver<SpectralSolver>(b.model, r.spectral), py::return_value_policy::take_ownership);
    case Method::sph:
      if (r.sph_pair) {
        auto* s = new BoundSolver<ExtrapolatedSphSolver>(b.model, r.sph);
        s->solver.set_on_warning(warning_sink(quiet));
        return py::cast(s, py::return_value_policy::take_ownership);
      } else {
        auto* s = new BoundSolver<SphSolver>(b.model, r.sph);
        s->solver.on_warning = warning_sink(quiet);
        return py::cast(s, py::return_value_policy::take_ownership);
      }
  }
  return py::none();
}

}  // namespace

void bind_accuracy(py::module_& m) {
  py::class_<BoundResolution>(m, "Resolution",
                              "A method's resolution for a target RMS <uu> error (kinsph.choose_resolution).")
      .def_property_readonly("method", [](const BoundResolution& b) { return method_names.name(b.resolution.method); },
                             "sph, spectral or bd.")
      .def_property_readonly("options", [](const BoundResolution& b) { return options_of(b.resolution); },
                             "The method's options (SphOptions, SpectralOptions or BrownianOptions); with pair, the\n"
                             "coarse run's.")
      .def_property_readonly("pair", [](const BoundResolution& b) { return b.resolution.sph_pair; },
                             "True where SPH runs an (N, 2N) pair extrapolated in 1/N (kinsph.SPHPair).")
      .def_property_readonly("predicted_rms_error", [](const BoundResolution& b) { return b.resolution.predicted_rms_error; },
                             "The error model's prediction, at most the target over the method's safety factor.")
      .def_property_readonly("description", [](const BoundResolution& b) { return b.resolution.description; },
                             "The choice in one line, as `kinsph run --accuracy` prints it.")
      .def("solver", &solver_of, py::kw_only(), py::arg("quiet") = false,
           "A new solver of the choice at t = 0: kinsph.SPH, SPHPair, Spectral or BD, with the model it was\n"
           "chosen for. SPH's driver warnings come as RuntimeWarning unless quiet, as with kinsph.SPH.")
      .def("__repr__", [](const BoundResolution& b) { return "<kinsph.Resolution " + b.resolution.description + ">"; });
  m.def("choose_resolution", &choose, py::arg("method"), py::arg("accuracy"), py::kw_only(), py::arg("U") = 7.5,
        py::arg("flow") = Flow::elongation(2.0), py::arg("t_end") = 10.0, py::arg("pair") = py::none(),
        py::arg("progress") = py::none(),
        "The resolution of method (\"sph\", \"spectral\" or \"bd\") whose RMS over t = 0, 0.1, ..., t_end of\n"
        "||<uu> - <uu>_exact||_F is at most accuracy from an isotropic start, from the measured error models\n"
        "of docs/accuracy.md (`kinsph run --accuracy`): BD N and dt from a short pilot; spectral L; SPH one\n"
        "run (RKC2, Bingham-pilot widths) from 3e-3 up, an (N, 2N) pair below, down to 1e-3, from a pilot on\n"
        "this flow. pair=True or False asks SPH for one form. progress, a callable, hears each run of the SPH\n"
        "and spectral pilots as it ends (one str; BD's pilot is one short run and reports none). The GIL is\n"
        "released meanwhile. Returns a Resolution; .solver() builds its solver. Raises InvalidArgument naming\n"
        "the bad argument (method, accuracy or t_end outside a method's model, pair, progress).");
}

}  // namespace kinsph::python
