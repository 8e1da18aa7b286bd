// kinsph.SphOptions, SpectralOptions, BrownianOptions: the C++ option structs with keyword
// constructors. The solvers take the same keywords and build their options through these, so
// each default and each check lives once, in the library (SphOptions::validate and the solvers).
#include <pybind11/stl.h>

#include "kinsph/core/errors.hpp"
#include "kinsph/solvers/bd/brownian_solver.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_options.hpp"
#include "python/src/bindings.hpp"

namespace kinsph::python {
namespace {

// Python ints are unbounded and may be negative; the structs hold unsigned counts.
std::size_t to_count(long long n, const char* parameter) {
  if (n < 1) throw_invalid(parameter, n, "an integer >= 1");
  return static_cast<std::size_t>(n);
}
std::uint64_t to_seed(long long seed) {
  if (seed < 0) throw_invalid("seed", seed, "an integer >= 0");
  return static_cast<std::uint64_t>(seed);
}

template <class Options, class Enum>
void def_choice(py::class_<Options>& c, const char* name, Enum Options::*field, const char* doc) {
  c.def_property_readonly(name, [field](const Options& o) { return std::string(to_string(o.*field)); }, doc);
}

void bind_sph_options(py::module_& m) {
  py::class_<SphOptions> c(m, "SphOptions",
                           "Options of the SPH solver (kinsph.SPH takes the same keywords). Defaults: the paper's\n"
                           "Fig. 5 case, as `kinsph run`.");
  c.def(py::init([](long long N, double H, const std::string& width, const std::string& kernel,
                    const std::string& search, const std::string& integrator, const py::object& dt, double step_safety,
                    long long step_multiple, double tol, long long seed, const std::string& init, const std::string& mean_field,
                    const std::string& pilot, double source_cap) {
          // No `accuracy` keyword: the preset that chooses N, H and the step for a target error
          // is kinsph.choose_resolution (python/src/accuracy.cpp), which returns these options.
          SphOptions o;
          o.N = to_count(N, "N");
          o.H = H;
          o.width = parse_width_mode(width);
          o.kernel = parse_kernel_kind(kernel);
          o.search = parse_search_kind(search);
          o.integrator = parse_integrator_kind(integrator);
          // dt = "auto": step_safety × the stable-step estimate before every step (`kinsph run --dt auto`).
          if (py::isinstance<py::str>(dt)) {
            if (dt.cast<std::string>() != "auto") throw_invalid("dt", dt.cast<std::string>(), "a number > 0 or \"auto\"");
            o.auto_step = true;
          } else {
            o.dt = dt.cast<double>();
          }
          o.step_safety = step_safety;
          if (step_multiple < 0 || step_multiple > (1LL << 20))
            throw_invalid("step_multiple", step_multiple, "an integer in [0, 2^20]");
          o.step_multiple = static_cast<std::uint32_t>(step_multiple);
          o.tol = tol;
          o.seed = to_seed(seed);
          o.init = init;
          o.mean_field = parse_mean_field(mean_field);
          o.pilot = parse_pilot_widths(pilot);
          o.source_cap = source_cap;
          o.validate();
          return o;
        }),
        py::kw_only(), py::arg("N") = 289, py::arg("H") = 0.6, py::arg("width") = "adaptive",
        py::arg("kernel") = "cusp", py::arg("search") = "cells", py::arg("integrator") = "euler",
        py::arg("dt") = py::float_(0.03), py::arg("step_safety") = SphOptions{}.step_safety,
        py::arg("step_multiple") = 0, py::arg("tol") = 1e-6,
        py::arg("seed") = 1, py::arg("init") = "isotropic",
        py::arg("mean_field") = "kernel", py::arg("pilot") = "previous", py::arg("source_cap") = 0.0,
        "N particles; H the mean (adaptive) or fixed kernel width in (0, pi/4]; width adaptive|fixed;\n"
        "kernel cusp|spline|wendland|wendland-c4; search cells|projection|brute; integrator euler|heun|rk4|adaptive|rkc\n"
        "(rkc: Runge-Kutta-Chebyshev of order 2 at a fixed dt, as many stages as stability needs);\n"
        "dt the step (the first trial step of adaptive), or \"auto\": step_safety (in (0, 1]) times the\n"
        "stable-step estimate before every step, following the widths: with step_multiple 0 full steps and a\n"
        "shortened last one before each output, with m >= 1 each output interval in equal steps, a multiple of m\n"
        "in number (runs at N, 2N, 4N for kinsph.extrapolate: 1, 2, 4, so their steps keep the ratio of their N);\n"
        "tol the local error of adaptive; seed of the\n"
        "initial particles; init isotropic|fibonacci|nematic-x|nematic-y|nematic-z; mean_field\n"
        "kernel|particles (where the Maier-Saupe S comes from); pilot previous|fixed|lagged|bingham (the adaptive\n"
        "widths' pilot density); source_cap (fixed widths, not cusp, a fixed-step integrator): merge sources\n"
        "where a particle has twice this many neighbours or more (0: off; `kinsph run --source-cap`). Raises\n"
        "InvalidArgument naming the first bad one.");
  c.def_readonly("N", &SphOptions::N)
      .def_readonly("H", &SphOptions::H)
      .def_readonly("dt", &SphOptions::dt)
      .def_readonly("auto_step", &SphOptions::auto_step)
      .def_readonly("step_safety", &SphOptions::step_safety)
      .def_readonly("step_multiple", &SphOptions::step_multiple)
      .def_readonly("tol", &SphOptions::tol)
      .def_readonly("seed", &SphOptions::seed)
      .def_readonly("init", &SphOptions::init)
      .def_readonly("source_cap", &SphOptions::source_cap);
  def_choice(c, "width", &SphOptions::width, "adaptive | fixed");
  def_choice(c, "kernel", &SphOptions::kernel, "cusp | spline | wendland | wendland-c4");
  def_choice(c, "search", &SphOptions::search, "cells | projection | brute");
  def_choice(c, "integrator", &SphOptions::integrator, "euler | heun | rk4 | adaptive | rkc");
  def_choice(c, "mean_field", &SphOptions::mean_field, "kernel | particles");
  def_choice(c, "pilot", &SphOptions::pilot, "previous | fixed | lagged | bingham");
}

void bind_spectral_options(py::module_& m) {
  py::class_<SpectralOptions>(m, "SpectralOptions",
                              "Options of the spectral Galerkin oracle (kinsph.Spectral takes the same keywords).")
      .def(py::init([](int L, double tol, const std::string& init, double perturb) {
             return SpectralOptions{L, tol, init, perturb};  // checked by the solver's constructor
           }),
           py::kw_only(), py::arg("L") = 24, py::arg("tol") = 1e-10, py::arg("init") = "isotropic",
           py::arg("perturb") = 0.0,
           "L the even degree cutoff (2..64); tol the local error per coefficient (1e-14..1e-2); init\n"
           "isotropic|nematic-x|nematic-y|nematic-z; perturb a symmetry-breaking l = 2 perturbation, |perturb| <= 0.1.")
      .def_readonly("L", &SpectralOptions::L)
      .def_readonly("tol", &SpectralOptions::tol)
      .def_readonly("init", &SpectralOptions::init)
      .def_readonly("perturb", &SpectralOptions::perturb);
}

void bind_brownian_options(py::module_& m) {
  py::class_<BrownianOptions>(m, "BrownianOptions",
                              "Options of Brownian dynamics (kinsph.BD takes the same keywords).")
      .def(py::init([](long long N, double dt, long long seed, const std::string& init, double kde_width) {
             return BrownianOptions{to_count(N, "N"), dt, to_seed(seed), init, kde_width};
           }),
           py::kw_only(), py::arg("N") = 100000, py::arg("dt") = 1e-3, py::arg("seed") = 1,
           py::arg("init") = "isotropic", py::arg("kde_width") = 0.0,
           "N rods; dt the step (weak order 2); seed of the Philox streams; init\n"
           "isotropic|fibonacci|nematic-x|y|z|aligned-x|y|z; kde_width the density estimate's width (0: N^(-1/6)).")
      .def_readonly("N", &BrownianOptions::N)
      .def_readonly("dt", &BrownianOptions::dt)
      .def_readonly("seed", &BrownianOptions::seed)
      .def_readonly("init", &BrownianOptions::init)
      .def_readonly("kde_width", &BrownianOptions::kde_width);
}

}  // namespace

void bind_options(py::module_& m) {
  bind_sph_options(m);
  bind_spectral_options(m);
  bind_brownian_options(m);
}

}  // namespace kinsph::python
