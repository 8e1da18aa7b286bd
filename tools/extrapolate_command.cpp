// kinsph extrapolate: SPH at N, 2N (and 4N) at one neighbour count (H² ∝ 1/N), the ⟨uu⟩
// trajectories extrapolated in N (solvers/accuracy/richardson.hpp). Why a command: with fixed
// Wendland widths the error is a·H² + b·H⁴ + a small part set by the neighbour count, so three
// runs extrapolated in 1/N and 1/N² reach errors that one run would need ~10× the particles and
// ~100× the time for (docs/benchmarks.md, time to accuracy: 3.4e-5 in under a second on the
// mixed flow). It prints each run and how far the extrapolation moves the finest one (an
// estimate of that run's error, no oracle), and writes the extrapolated trajectory.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kinsph/core/errors.hpp"
#include "kinsph/core/order_parameter.hpp"
#include "kinsph/solvers/accuracy/richardson.hpp"
#include "kinsph/solvers/accuracy/uu_error.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "tools/commands.hpp"
#include "tools/solver_factory.hpp"

namespace kinsph::cli {

namespace {

struct Level {
  double N = 0, H = 0, seconds = 0;
  std::vector<Eigen::Matrix3d> uu;
};

Level run_level(const Options& o, const DoiModel& model, double N, double H, std::int64_t step_factor, double t_end,
                double every) {
  Level level{N, H, 0, {}};
  const std::unique_ptr<Solver> solver = make_sph_solver_at(o, model, N, H, step_factor);
  const auto start = std::chrono::steady_clock::now();
  level.uu = sample_second_moments(*solver, t_end, every);
  level.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return level;
}

}  // namespace

int extrapolate_command(Options& o) {
  apply_defaults(o, "sph", "extrapolate");
  refuse_inapplicable(o, "sph");
  if (o.given("threads")) omp_set_num_threads(static_cast<int>(o.integer("threads", 1)));
  const int runs = static_cast<int>(o.integer("runs"));
  const std::string error_model = o.text("model");
  if (runs == 2 && o.given("model"))
    throw UsageError{"option --model: " + error_model + " needs --runs 3 (two runs are extrapolated in 1/N alone)"};
  const double t_end = o.real("t-end", 10), every = o.real("every", 0.1);
  const DoiModel model = make_model(o);
  const double N1 = static_cast<double>(o.integer("N", 289));
  const double H1 = o.real("H", 0.6);
  if (static_cast<double>(1LL << (runs - 1)) * N1 > static_cast<double>(1LL << 31))
    throw UsageError{"option --N: " + o.text("N", "") + " is too large for --runs " + std::to_string(runs) +
                     " (the finest run, 2^(runs-1) N, must be at most 2^31)"};
  if (o.integer("step-multiple", 1) << (runs - 1) > (std::int64_t{1} << 20))
    throw UsageError{"option --step-multiple: " + o.text("step-multiple", "") + " is too large for --runs " +
                     std::to_string(runs) + " (the finest run takes 2^(runs-1) times it, at most 2^20)"};
  const bool quiet = o.flag("quiet");
  if (!quiet)
    std::printf("extrapolate: %d SPH runs at N = %.0f x 1, 2%s with 2NH^2 = %.4g neighbours, to t = %g, %s\n", runs, N1,
                runs == 3 ? ", 4" : "", 2 * N1 * H1 * H1, t_end,
                runs == 2 ? "extrapolated in 1/N" : error_model == "log" ? "extrapolated in (a + b ln N)/N"
                                                                           : "extrapolated in 1/N and 1/N^2");
  if (!quiet && o.text("init", "") == "isotropic")
    std::printf("  note: --init isotropic draws a random start at each N, whose sampling noise is no series in 1/N "
                "and does not extrapolate (--init fibonacci is deterministic)\n");
  std::vector<Level> levels;
  for (int k = 0; k < runs; ++k) {
    const double N = N1 * static_cast<double>(1 << k);
    // With --dt auto the run at 2^k N takes 2^k times the coarse run's steps where the limits
    // halve with N (SphOptions::step_multiple), so the time error extrapolates with the bias.
    levels.push_back(run_level(o, model, N, H1 * std::sqrt(N1 / N), std::int64_t{1} << k, t_end, every));
    if (!quiet) {
      std::printf("  N = %-8.0f H = %-8.5f final S %.6f [%.2f s]", N, levels.back().H,
                  scalar_order_parameter(levels.back().uu.back()), levels.back().seconds);
      if (k > 0) std::printf("  RMS |d<uu>|_F from N = %.0f: %.3e", levels[k - 1].N, rms_uu_error(levels[k].uu, levels[k - 1].uu));
      std::printf("\n");
    }
  }
  std::vector<std::vector<Eigen::Matrix3d>> trajectories;
  std::vector<double> resolutions;
  for (const Level& level : levels) trajectories.push_back(level.uu), resolutions.push_back(level.N);
  const std::vector<Eigen::Matrix3d> x =
      extrapolate_runs(trajectories, resolutions,
                       runs == 2 ? ExtrapolationModel::pair : extrapolation_model_names.parse(error_model));
  if (!quiet)
    std::printf("extrapolated: final S %.6f; RMS |d<uu>|_F from the N = %.0f run %.3e (an estimate of that run's error)\n",
                scalar_order_parameter(x.back()), levels.back().N, rms_uu_error(x, levels.back().uu));
  if (o.given("out")) {
    const std::string path = o.text("out", "");
    std::ofstream csv(path);
    if (!csv) throw UsageError{"option --out: cannot open '" + path + "' for writing"};
    csv.precision(15);
    csv << "t,S,uu_xx,uu_xy,uu_xz,uu_yy,uu_yz,uu_zz\n";
    const std::vector<double> times = sample_times(t_end, every);  // the runs' own sample times
    for (std::size_t k = 0; k < x.size(); ++k) {
      const Eigen::Matrix3d& m = x[k];
      csv << times[k] << ',' << scalar_order_parameter(m) << ',' << m(0, 0) << ',' << m(0, 1) << ',' << m(0, 2) << ',' << m(1, 1) << ','
          << m(1, 2) << ',' << m(2, 2) << '\n';
    }
    if (!csv) throw UsageError{"option --out: writing '" + path + "' failed"};
  }
  return 0;
}

}  // namespace kinsph::cli
