// kinsph.SPH, kinsph.Spectral, kinsph.BD: the three methods behind the one Solver interface, each
// with the same Python methods (run, advance_to, second_moment, stress, ...).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <functional>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/solvers/stress.hpp"
#include "python/src/bound_solver.hpp"
#include "python/src/run_result.hpp"

namespace kinsph::python {
namespace {

PolymerStress stress_now(const Solver& s, const DoiModel& model) {
  return polymer_stress(s.second_moment(), s.fourth_moment(), model.U, model.flow.kappa(s.time()));
}

Eigen::Matrix3d stress_part(const Solver& s, const DoiModel& model, const std::string& part) {
  const PolymerStress p = stress_now(s, model);
  if (part == "total") return p.total();
  if (part == "elastic") return p.elastic;
  if (part == "viscous") return p.viscous;
  throw_invalid("part", part, "one of total, elastic, viscous");
}

std::vector<double> density_at(const Solver& s, const py::handle& points) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  if (!a || a.ndim() != 2 || a.shape(1) != 3)
    throw_invalid("points", a ? "an array of " + std::to_string(a.ndim()) + " dimensions or width != 3" : "not an array",
                  "an (n, 3) array of unit vectors");
  std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto kk = static_cast<py::ssize_t>(k);
    p[k] = Eigen::Vector3d(a.at(kk, 0), a.at(kk, 1), a.at(kk, 2));
  }
  py::gil_scoped_release release;
  return s.density_at(p);
}

/// What every method offers, bound once for each.
template <class S>
void def_solver_methods(py::class_<BoundSolver<S>>& c) {
  using B = BoundSolver<S>;
  c.def_property_readonly("method", [](const B& b) { return b.solver.method(); }, "sph, sph-pair, spectral or bd.")
      .def_property_readonly("time", [](const B& b) { return b.solver.time(); }, "The current time t (units 1/D_r).")
      .def_property_readonly("steps", [](const B& b) { return b.solver.steps(); }, "Time steps taken so far.")
      .def_property_readonly("U", [](const B& b) { return b.model.U; }, "The nematic strength U.")
      .def_property_readonly("flow", [](const B& b) { return b.model.flow; }, "The flow kappa(t).")
      .def(
          "advance_to",
          [](B& b, double t) {
            b.check_no_views();
            py::gil_scoped_release release;
            b.solver.advance_to(t);
          },
          py::arg("t"),
          "Advance to time t exactly (the last step is shortened to land on it). The GIL is released\n"
          "meanwhile. InvalidArgument for a t before the current time; RuntimeFailure if the run diverges.")
      .def(
          "run",
          [](B& b, double t_end, double every) {
            b.check_no_views();
            RunRecorder recorder(b.model);
            {
              py::gil_scoped_release release;
              run_observed(b.solver, t_end, every, recorder);
            }
            return recorder.result();
          },
          py::arg("t_end"), py::arg("every") = 0.1,
          "Run from the current time to t_end, observing now and at every output time (k * every from\n"
          "the start, the last clipped to t_end: the schedule of `kinsph run --every`). Returns a RunResult\n"
          "(t, uu, S, director, stress, stress_viscous as NumPy arrays). The GIL is released meanwhile.")
      .def(
          "second_moment", [](const B& b) { return b.solver.second_moment(); },
          "<uu> now, a (3, 3) float64 array (for SPH the kernel estimate of the paper's Eq. 10).")
      .def(
          "fourth_moment", [](const B& b) { return b.solver.fourth_moment(); },
          "<uuuu> now as a (9, 9) float64 array, entry (3a+b, 3c+d) = <u_a u_b u_c u_d>.")
      .def(
          "stress", [](const B& b, const std::string& part) { return stress_part(b.solver, b.model, part); },
          py::arg("part") = "total",
          "The polymer stress sigma/(nu kT) now, (3, 3): part = total (elastic + viscous), elastic or viscous\n"
          "(the Doi/Maier-Saupe form of solvers/stress.hpp, with U and kappa at the current time).")
      .def(
          "order_parameter", [](const B& b) { return scalar_order_parameter(b.solver.second_moment()); },
          "The scalar order parameter S = sqrt(3/2 S:S) of S = <uu> - I/3, now.")
      .def(
          "director", [](const B& b) { return kinsph::director(b.solver.second_moment()); },
          "The director now: the unit leading eigenvector of <uu>, (3,), largest |component| positive.")
      .def(
          "density_at", [](const B& b, const py::object& points) { return py::array(py::cast(density_at(b.solver, points))); },
          py::arg("points"), "psi at the rows of an (n, 3) array of unit vectors, as an (n,) array.")
      .def("__repr__", [](const B& b) {
        return "<kinsph." + b.solver.method() + " solver, t = " + std::to_string(b.solver.time()) + ">";
      });
}

/// Builds a solver of kind S from U, the flow and the method's option keywords.
template <class S, class Options>
auto make_bound() {
  return py::init([](double U, const Flow& flow, const py::kwargs& kw) {
    return new BoundSolver<S>(DoiModel{U, flow}, options_from<Options>(kw));
  });
}

// A capsule is the base of each view: it holds the solver object (so the view keeps it alive)
// and releases the solver's count of live views when NumPy frees the last array on it.
struct ViewLease {
  py::object owner;
  BoundSolver<SphSolver>* bound;
};

// `field`: a public array (&ParticleStore::x) or a read-only accessor (&ParticleStore::h).
template <class Field>
py::array particle_view(py::object self, Field field) {
  auto& b = self.cast<BoundSolver<SphSolver>&>();
  const AlignedVector<double>& v = std::invoke(field, b.solver.particles());
  auto* lease = new ViewLease{self, &b};
  ++b.live_views;
  py::capsule base(lease, [](void* p) {
    auto* l = static_cast<ViewLease*>(p);
    --l->bound->live_views;
    delete l;
  });
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size())}, {py::ssize_t{sizeof(double)}}, v.data(),
              base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}


void bind_sph(py::module_& m) {
  using B = BoundSolver<SphSolver>;
  py::class_<B> c(m, "SPH",
                  "SPH(*, U=7.5, flow=Flow.elongation(2.0), quiet=False, **options): smoothed particle hydrodynamics\n"
                  "on the unit sphere (Chaubal et al. 1997), N particles with kernel density estimates. options are\n"
                  "those of SphOptions: N=289, H=0.6, width='adaptive', kernel='cusp', search='cells',\n"
                  "integrator='euler', dt=0.03, tol=1e-6, seed=1, init='isotropic', mean_field='kernel',\n"
                  "pilot='previous', source_cap=0 (the CLI's defaults: the paper's Fig. 5 case). Driver warnings (a step above\n"
                  "the stable limit) come as RuntimeWarning unless quiet.\n\n"
                  "The particles are x, y, z (positions on the unit sphere), h (kernel widths) and psi (density\n"
                  "estimates): read-only NumPy views without copies, in the solver's current slot order. A view\n"
                  "keeps the solver alive; while one exists the solver refuses to advance (a step moves the\n"
                  "particles into new buffers), so copy what you keep: numpy.array(sph.x).");
  c.def(py::init([](double U, const Flow& flow, bool quiet, const py::kwargs& kw) {
          auto* b = new B(DoiModel{U, flow}, options_from<SphOptions>(kw));
          b->solver.on_warning = warning_sink(quiet);
          return b;
        }),
        py::kw_only(), py::arg("U") = 7.5, py::arg("flow") = Flow::elongation(2.0), py::arg("quiet") = false);
  def_solver_methods(c);
  c.def_property_readonly("options", [](const B& b) { return b.solver.options(); }, "The SphOptions in use.")
      .def_property_readonly("N", [](const B& b) { return b.solver.particles().size(); }, "Number of particles.")
      .def_property_readonly("stable_step", [](const B& b) { return b.solver.stable_step(); },
                             "Largest stable fixed step for the current widths (solvers/sph/stable_step.hpp).")
      .def_property_readonly("x", [](py::object self) { return particle_view(self, &ParticleStore::x); }, "Read-only view: x of each particle.")
      .def_property_readonly("y", [](py::object self) { return particle_view(self, &ParticleStore::y); }, "Read-only view: y of each particle.")
      .def_property_readonly("z", [](py::object self) { return particle_view(self, &ParticleStore::z); }, "Read-only view: z of each particle.")
      .def_property_readonly("h", [](py::object self) { return particle_view(self, &ParticleStore::h); }, "Read-only view: kernel width h of each particle (geodesic; support 2h).")
      .def_property_readonly("psi", [](py::object self) { return particle_view(self, &ParticleStore::psi); }, "Read-only view: density estimate psi at each particle (last evaluation).")
      .def_property_readonly("live_views", [](const B& b) { return b.live_views; }, "How many particle views are alive.");
}

void bind_sph_pair(py::module_& m) {
  using B = BoundSolver<ExtrapolatedSphSolver>;
  py::class_<B> c(m, "SPHPair",
                  "SPHPair(*, U=7.5, flow=Flow.elongation(2.0), quiet=False, **options): SPH at N and 2N side by\n"
                  "side (kinsph run --pair), every quantity their extrapolation in 1/N, 2 X(2N) - X(N). options are\n"
                  "the coarse run's, as for SPH; the fine run has 2N particles, H / sqrt(2), twice the step multiple\n"
                  "with auto_step (0 taken as 1) or half a fixed dt. The start is init='fibonacci' (the default here;\n"
                  "a sampled one would give both runs the same first N samples: InvalidArgument). Warnings name the\n"
                  "run's N.");
  c.def(py::init([](double U, const Flow& flow, bool quiet, const py::kwargs& kw) {
          SphOptions o = options_from<SphOptions>(kw);
          if (!kw.contains("init")) o.init = "fibonacci";  // the only start a pair takes (as --pair)
          auto* b = new B(DoiModel{U, flow}, o);
          b->solver.set_on_warning(warning_sink(quiet));
          return b;
        }),
        py::kw_only(), py::arg("U") = 7.5, py::arg("flow") = Flow::elongation(2.0), py::arg("quiet") = false);
  def_solver_methods(c);
  c.def_property_readonly("coarse_options", [](const B& b) { return b.solver.coarse().options(); },
                          "The SphOptions of the run at N.")
      .def_property_readonly("fine_options", [](const B& b) { return b.solver.fine().options(); },
                             "The SphOptions of the run at 2N.")
      .def_property_readonly("coarse_steps", [](const B& b) { return b.solver.coarse().steps(); },
                             "Steps of the run at N (steps is the run at 2N's).");
}

void bind_spectral(py::module_& m) {
  using B = BoundSolver<SpectralSolver>;
  py::class_<B> c(m, "Spectral",
                  "Spectral(*, U=7.5, flow=Flow.elongation(2.0), **options): the spherical-harmonic Galerkin oracle\n"
                  "(even degrees <= L, RODAS4 with error control). options are those of SpectralOptions: L=24,\n"
                  "tol=1e-10, init='isotropic', perturb=0.");
  c.def(make_bound<SpectralSolver, SpectralOptions>(), py::kw_only(), py::arg("U") = 7.5,
        py::arg("flow") = Flow::elongation(2.0));
  def_solver_methods(c);
  c.def_property_readonly("options", [](const B& b) { return b.solver.options(); }, "The SpectralOptions in use.")
      .def(
          "coefficients", [](const B& b) { return Eigen::VectorXd(b.solver.coefficients()); },
          "A copy of the real spherical-harmonic coefficients c_i (psi = sum c_i Y_i, solvers/spectral/real_harmonics.hpp).");
}

void bind_bd(py::module_& m) {
  using B = BoundSolver<BrownianSolver>;
  py::class_<B> c(m, "BD",
                  "BD(*, U=7.5, flow=Flow.elongation(2.0), **options): Brownian dynamics of N rods in the\n"
                  "Maier-Saupe mean field (weak order 2, Philox random numbers: the same for any thread count).\n"
                  "options are those of BrownianOptions: N=100000, dt=1e-3, seed=1, init='isotropic', kde_width=0.");
  c.def(make_bound<BrownianSolver, BrownianOptions>(), py::kw_only(), py::arg("U") = 7.5,
        py::arg("flow") = Flow::elongation(2.0));
  def_solver_methods(c);
  c.def_property_readonly("options", [](const B& b) { return b.solver.options(); }, "The BrownianOptions in use.")
      .def_property_readonly("N", [](const B& b) { return b.solver.size(); }, "Number of rods.");
}

}  // namespace

std::function<void(const std::string&)> warning_sink(bool quiet) {
  if (quiet) return {};
  return [](const std::string& message) {
    py::gil_scoped_acquire gil;  // warnings come from inside advance_to
    if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) < 0) throw py::error_already_set();
  };
}

void bind_solvers(py::module_& m) {
  bind_run_result(m);
  bind_sph(m);
  bind_sph_pair(m);
  bind_spectral(m);
  bind_bd(m);
}

}  // namespace kinsph::python
