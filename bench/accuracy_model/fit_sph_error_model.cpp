// Measures the SPH preset's error model (solvers/accuracy/sph_resolution.hpp, docs/accuracy.md)
// against the spectral oracle (L = 32, tol 1e-10).
//   fit_sph_error_model levels N_max CASE...  the pilot's runs N = 250, 500, … ≤ N_max: each
//       run's true RMS error, the difference d_k to the next run and, from the third run on, the
//       preset's estimate of that run's error as if it were the finest pilot run (the last
//       difference's rate, the clamped smallest rate p so far, e = d·2^(−p)/(1 − 2^(−p))) and
//       the ratios of e and of e + sph_floor to the true error;
//   fit_sph_error_model pairs N_max CASE...   the pair preset's pilot: pairs (N, 2N) at N = 250,
//       500, … ≤ N_max, each pair's true error, the difference D_k to the next pair and the
//       estimate of a pair's error from the difference before it with the rate clamped to at most
//       1, 1.5 and 2, and the true error less the estimate at 1;
//   fit_sph_error_model check E CASE...       the preset's choice at target E (its form, N, the
//       step's θ and dt, 0 for --dt auto), its run's true error and the wall seconds of the
//       pilot and of the run.
// CASEs: the time-to-accuracy grid's flows (elongation, shear, planar, mixed: the fit) and the
// held-out ones (shear2, shear6, planar5, mixed17; mixed6, biaxial, elongation2) and strongly
// ordered fast shear (shear8 to t = 2, shear8-t6 to t = 6: U = 8, Pe = 21), and the grid's
// tumbling shear (U = 6, Pe = 3 to t = 8, as shear6 to t = 4).
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/flow.hpp"
#include "kinsph/solvers/accuracy/extrapolated_sph_solver.hpp"
#include "kinsph/solvers/accuracy/richardson.hpp"
#include "kinsph/solvers/accuracy/sph_resolution.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/spectral/spectral_solver.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"

namespace {

using namespace kinsph;

struct Case {
  DoiModel model;
  double t_end;
};

std::map<std::string, Case> cases() {
  Eigen::Matrix3d mixed, strong;
  mixed << 0.5, 1, 0, 2, -1, 0, 0, 0, 0.5;
  strong << -4, 6, 0, -3, -2, 8, 0, -9, 6;  // ‖κ‖_F ≈ 17, traceless, strain and rotation
  Eigen::Matrix3d moderate, biaxial;
  moderate << -2, 3, 0, -1, -1, 2, 0, -2, 3;  // ‖κ‖_F ≈ 5.7 (test_accuracy_preset's held-out mixed κ)
  biaxial << 1.5, 0, 0, 0, 1.5, 0, 0, 0, -3;
  return {{"elongation", {{7.5, Flow::elongation(2.0)}, 6.0}}, {"shear", {{4.0, Flow::shear(1.0)}, 10.0}},
          {"planar", {{6.0, Flow::planar_elongation(3.0)}, 6.0}}, {"mixed", {{3.0, Flow(mixed)}, 6.0}},
          {"shear2", {{2.0, Flow::shear(2.0)}, 4.0}},          {"shear6", {{6.0, Flow::shear(3.0)}, 4.0}},
          {"planar5", {{5.0, Flow::planar_elongation(2.0)}, 4.0}}, {"mixed17", {{5.0, Flow(strong)}, 2.0}},
          {"shear8", {{8.0, Flow::shear(21.0)}, 2.0}}, {"shear8-t6", {{8.0, Flow::shear(21.0)}, 6.0}},
          {"mixed6", {{3.0, Flow(moderate)}, 4.0}}, {"biaxial", {{3.0, Flow(biaxial)}, 6.0}},
          {"elongation2", {{2.0, Flow::elongation(6.0)}, 3.0}},
          {"tumbling", {{6.0, Flow::shear(3.0)}, 8.0}}};
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::vector<Eigen::Matrix3d> oracle(const Case& c) {
  SpectralSolver s(c.model, SpectralOptions{32, 1e-10, "isotropic", 0.0});
  return sample_second_moments(s, c.t_end);
}

std::vector<Eigen::Matrix3d> sph_run(const Case& c, std::size_t N, double scale, double& seconds, int divisor = 1) {
  const auto t0 = std::chrono::steady_clock::now();
  SphOptions o = sph_preset_options(N, sph_step_rate(c.model, c.t_end), scale);
  o.dt /= divisor;
  SphSolver s(c.model, o);
  s.on_warning = {};
  auto uu = sample_second_moments(s, c.t_end);
  seconds = seconds_since(t0);
  return uu;
}

// θ as the preset's pilot sets it (sph_resolution.hpp): the step's error at N₀ by halving the
// step, against the difference between N₀ and 2N₀.
double probed_scale(const std::string& name, const Case& c, std::size_t N0) {
  double s = 0;
  const auto at = sph_run(c, N0, sph_step_scale, s), halved = sph_run(c, N0, sph_step_scale, s, 2),
             next = sph_run(c, 2 * N0, sph_step_scale, s);
  const double scale =
      sph_step_scale_from_probe(N0, sph_step_rate(c.model, c.t_end), sph_step_scale, at, halved, next);
  std::printf("%-10s step probe at N=%zu: e_t=%.3e d0=%.3e  theta %.3g -> %.3g\n", name.c_str(), N0,
              2.0 * rms_uu_error(at, halved), rms_uu_error(at, next), sph_step_scale, scale);
  return scale;
}

void levels(const std::string& name, const Case& c, std::size_t N_max) {
  const auto exact = oracle(c);
  std::vector<std::vector<Eigen::Matrix3d>> runs;
  std::vector<std::size_t> Ns;
  std::vector<double> secs;
  double scale = 0;  // θ, from the probe at the first N that runs
  for (std::size_t N = sph_pilot_start; N <= N_max; N *= 2) {
    double s = 0;
    try {
      if (runs.empty()) scale = probed_scale(name, c, N);
      runs.push_back(sph_run(c, N, scale, s));
    } catch (const RuntimeFailure& e) {  // the preset's pilot starts past such an N
      std::printf("%-10s N=%-6zu failed: %s\n", name.c_str(), N, e.what());
      if (runs.empty()) continue;
      break;
    }
    Ns.push_back(N);
    secs.push_back(s);
  }
  std::vector<double> d;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) d.push_back(rms_uu_error(runs[k], runs[k + 1]));
  double rate = 1.0;  // the preset's: the smallest rate of the differences so far, clamped
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const double error = rms_uu_error(runs[k], exact);
    std::printf("%-10s N=%-6zu %7.2fs  error=%.3e", name.c_str(), Ns[k], secs[k], error);
    if (k < d.size()) std::printf("  d=%.3e", d[k]);
    if (k >= 2) {
      const double local = std::log2(d[k - 2] / d[k - 1]);
      rate = std::max(sph_min_rate, std::min(rate, local));
      const double estimate = sph_finest_error(d[k - 1], rate);
      std::printf("  rate=%.2f p=%.2f  e=%.3e  e/error=%.2f  (e+floor)/error=%.2f", local, rate, estimate,
                  estimate / error, (estimate + sph_floor) / error);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

// The pair preset's pilot: the pairs (N, 2N) at N = 250, 500, … ≤ N_max as they run
// (sph_pair_preset_options, ExtrapolatedSphSolver), each pair's true error, the difference D_k to
// the next pair and the estimate of a pair's error from the difference before it with the rate
// clamped to at most 1, 1.5 and 2.
void pairs(const std::string& name, const Case& c, std::size_t N_max) {
  const auto exact = oracle(c);
  std::vector<std::vector<Eigen::Matrix3d>> P;
  std::vector<std::size_t> Ns;
  std::vector<double> secs;
  for (std::size_t N = sph_pilot_start; N <= N_max; N *= 2) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      ExtrapolatedSphSolver pair(c.model, sph_pair_preset_options(N));
      pair.set_on_warning({});
      P.push_back(sample_second_moments(pair, c.t_end));
    } catch (const RuntimeFailure& e) {
      std::printf("%-10s pair N=%-6zu failed: %s\n", name.c_str(), N, e.what());
      if (P.empty()) continue;
      break;
    }
    secs.push_back(seconds_since(t0));
    Ns.push_back(N);
  }
  std::vector<double> D;
  for (std::size_t k = 0; k + 1 < P.size(); ++k) D.push_back(rms_uu_error(P[k], P[k + 1]));
  for (std::size_t k = 0; k < P.size(); ++k) {
    const double error = rms_uu_error(P[k], exact);
    std::printf("%-10s pair N=%-6zu %7.2fs  pair error=%.3e", name.c_str(), Ns[k], secs[k], error);
    if (k < D.size()) std::printf("  D=%.3e", D[k]);
    if (k >= 1) {
      const double rate = k >= 2 ? std::log2(D[k - 2] / D[k - 1]) : 1.0;
      for (double q : {1.0, 1.5, 2.0}) {
        const double e = sph_finest_error(D[k - 1], std::min(q, rate));
        std::printf("  q<=%.1f e/error=%.2f", q, e / error);
      }
      std::printf(" (rate %.2f) true-e(q<=1)=%.2e", rate, error - sph_finest_error(D[k - 1], std::min(1.0, rate)));
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

void check(const std::string& name, const Case& c, double E) {
  const auto exact = oracle(c);
  try {
    const SphChoice choice = choose_sph_resolution(c.model, c.t_end, E);
    const auto t0 = std::chrono::steady_clock::now();
    const auto solver = make_sph_solver(c.model, choice);
    const std::vector<Eigen::Matrix3d> uu = sample_second_moments(*solver, c.t_end);
    const double s = seconds_since(t0);
    std::printf("%-10s E=%-7g %s N=%-6zu theta=%.3g dt=%.3g rate=%.2f pilot-to=%-6zu predicted=%.3e measured=%.3e pilot=%.2fs run=%.2fs %s\n",
                name.c_str(), E, choice.pair ? "pair" : "single", choice.options.N, choice.step_scale,
                choice.options.auto_step ? 0.0 : choice.options.dt, choice.rate, choice.pilot_largest_N, choice.predicted_rms_error,
                rms_uu_error(uu, exact), choice.pilot_seconds, s, rms_uu_error(uu, exact) <= E ? "ok" : "FAILS");
  } catch (const InvalidArgument& e) {
    std::printf("%-10s E=%-7g refused: %s\n", name.c_str(), E, e.what());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: fit_sph_error_model levels|pairs N_max CASE... | check E CASE...\n");
    return 2;
  }
  const std::string mode = argv[1];
  const double value = std::atof(argv[2]);
  const auto all = cases();
  for (int i = 3; i < argc; ++i) {
    const auto it = all.find(argv[i]);
    if (it == all.end()) {
      std::fprintf(stderr, "unknown case %s\n", argv[i]);
      return 2;
    }
    if (mode == "levels") levels(it->first, it->second, static_cast<std::size_t>(value));
    else if (mode == "pairs") pairs(it->first, it->second, static_cast<std::size_t>(value));
    else check(it->first, it->second, value);
  }
}
