// Cost of one full SPH step (SphSolver::step: pilot density, adaptive widths, search builds,
// fused density + gradient, kernel moments, rates and the position update) on a sheared nematic
// state: U = 8, simple shear Pe = 1, started from the rest nematic along x and warmed up.
//
// Widths: H = sqrt(50/N). With the adaptive rule h² ≈ 1/(C1 ψ) at high density, so a particle
// sees 8πNψh² ≈ 2NH² ≈ 100 real + ghost sources wherever it sits: the work per particle is fixed
// and the step should cost O(N). PilotWidths::fixed runs the pilot density at
// the uniform width H, where the nematic peak holds ~20× more sources; PilotWidths::previous
// reuses the last widths (one pilot pass at ~100 neighbours); PilotWidths::lagged takes the widths
// from the previous evaluation's ψ (no pilot pass); PilotWidths::bingham from the Bingham density
// with the particles' second moment (no pass: one O(N) sweep; the --accuracy preset's pilot).
// All four are measured.
//
// Counters: particles_per_second and pair_evals_per_second (pairs inside the support of every
// kernel sum of the step, pilot included, per wall second), pairs_per_particle (main pass only),
// bytes_per_particle (heap held by the solver after a step: store, stage arrays, estimator
// constants and search scratch — there is no stored neighbour list), cpu_per_wall (process CPU
// seconds per wall second: how many cores the step actually got on this shared machine).
// Labels end with the instruction set of the pair sums; KINSPH_ISA=sse2|avx2|avx512 caps it.
//
// BM_reorder: the share of a step that permuting ψ, ∇ψ and v costs (below).
//
// BM_step_phases times the phases of one Euler evaluation through the public APIs (search
// build, DensityEstimator, apply_adaptive_widths, second_moment_estimate, and the rate/update
// loop written here as the driver writes it) on a copy of the same state.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <numbers>
#include <tuple>
#include <variant>
#include <vector>

#include "kinsph/core/particle_moment.hpp"
#include "kinsph/solvers/sph/moment_pilot.hpp"
#include "kinsph/solvers/sph/sph_solver.hpp"
#include "kinsph/kernels/adaptive_width.hpp"
#include "kinsph/kernels/density_sum.hpp"
#include "kinsph/kernels/moments.hpp"
#include "kinsph/kernels/pair_sums.hpp"
#include "kinsph/search/search.hpp"

namespace {

using namespace kinsph;

constexpr double U_nematic = 8.0;
constexpr double Pe_shear = 1.0;
constexpr double target_neighbours = 100.0;

double width_for(std::size_t n) {
  return std::min(std::numbers::pi / 4, std::sqrt(0.5 * target_neighbours / static_cast<double>(n)));
}

std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;  // arena bytes in use + mmapped blocks
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Prepared {
  std::unique_ptr<SphSolver> solver;
  double dt = 0.0;
  double bytes_per_particle = 0.0;
};

// One solver alive at a time (a 10⁶ solver holds ~0.3 GB); the benchmarks are registered so that
// runs sharing (N, search, pilot) are consecutive, and threads vary innermost.
Prepared& prepared(std::size_t n, SearchKind search, PilotWidths pilot) {
  static std::tuple<std::size_t, SearchKind, PilotWidths> key{0, SearchKind::cells, PilotWidths::fixed};
  static Prepared cache;
  if (cache.solver && key == std::make_tuple(n, search, pilot)) return cache;
  cache.solver.reset();
  const std::size_t heap0 = heap_in_use();
  SphOptions o;
  o.N = n;
  o.H = width_for(n);
  o.search = search;
  o.pilot = pilot;
  o.init = "nematic-x";
  o.seed = 7;
  cache.solver = std::make_unique<SphSolver>(DoiModel{U_nematic, Flow::shear(Pe_shear)}, o);
  cache.solver->on_warning = {};
  cache.solver->step(1e-6);  // first evaluation: sets the drift matrix the stable step needs
  // Half the estimated stable step: a realistic Euler step for these widths.
  cache.dt = 0.5 * cache.solver->stable_step();
  for (int k = 0; k < 3; ++k) cache.solver->step(cache.dt);
  cache.bytes_per_particle = static_cast<double>(heap_in_use() - heap0) / static_cast<double>(n);
  key = {n, search, pilot};
  return cache;
}

// Benchmark argument → pilot: 0 fixed, 1 previous, 2 lagged, 3 bingham.
PilotWidths pilot_of(long arg) {
  constexpr std::array by_arg{PilotWidths::fixed, PilotWidths::previous, PilotWidths::lagged, PilotWidths::bingham};
  return by_arg.at(static_cast<std::size_t>(arg));
}

// Neither `lagged` nor `bingham` runs a pilot density pass.
bool has_pilot_pass(PilotWidths pilot) { return pilot == PilotWidths::fixed || pilot == PilotWidths::previous; }

struct PairCounts {
  std::uint64_t pilot = 0, main = 0;
};

// Pairs inside the support in one evaluation of the given state, counted on a private copy with
// the same phases as SphSolver::evaluate_rates.
PairCounts count_pairs(const SphSolver& solver) {
  ParticleStore s = solver.particles();
  const SphOptions& o = solver.options();
  AnySearch any = make_search(o.search);
  DensityEstimator est(o.kernel);
  const AdaptiveWidthRule rule(o.kernel, o.H, o.N);
  PairCounts c;
  std::visit(
      [&](auto& search) {
        if (has_pilot_pass(o.pilot)) {
          if (o.pilot == PilotWidths::fixed) s.set_uniform_width(o.H);
          search.build(s);
          est.prepare(s);
          c.pilot = est.density(search, s);
        } else if (o.pilot == PilotWidths::bingham) {
          bingham_pilot_density(particle_second_moment(s), s, s.psi);
        }
        apply_adaptive_widths(rule, s);
        search.build(s);
        est.prepare(s);
        c.main = est.density_and_gradient(search, s);
      },
      any);
  return c;
}

// The arguments both step benchmarks take — N, search (0 brute, 1 projection, 2 cells), threads,
// pilot (0 fixed, 1 previous, 2 lagged, 3 bingham) — with the thread count applied and the state
// prepared.
struct StepCase {
  std::size_t n;
  SearchKind search;
  int threads;
  PilotWidths pilot;
  Prepared& p;
};

StepCase step_case(const benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  const auto search = static_cast<SearchKind>(st.range(1));
  const int threads = static_cast<int>(st.range(2));
  const auto pilot = pilot_of(st.range(3));
  omp_set_num_threads(threads);
  return {n, search, threads, pilot, prepared(n, search, pilot)};
}

void BM_step(benchmark::State& st) {
  const auto [n, search, threads, pilot, p] = step_case(st);
  const double cpu0 = process_cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  for (auto _ : st) {
    p.solver->step(p.dt);
    benchmark::ClobberMemory();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = process_cpu_seconds() - cpu0;
  const PairCounts pairs = count_pairs(*p.solver);
  const double iters = static_cast<double>(st.iterations());
  st.counters["particles_per_second"] = benchmark::Counter(static_cast<double>(n) * iters, benchmark::Counter::kIsRate);
  st.counters["pair_evals_per_second"] =
      benchmark::Counter(static_cast<double>(pairs.pilot + pairs.main) * iters, benchmark::Counter::kIsRate);
  st.counters["pairs_per_particle"] = static_cast<double>(pairs.main) / static_cast<double>(n);
  st.counters["pilot_pairs_per_particle"] = static_cast<double>(pairs.pilot) / static_cast<double>(n);
  st.counters["bytes_per_particle"] = p.bytes_per_particle;
  st.counters["cpu_per_wall"] = cpu / wall;
  st.counters["threads"] = threads;
  st.SetLabel(std::string(to_string(search)) + "/pilot-" + to_string(pilot) + "/" +
              pair_sums::best_range_functions().instruction_set);
}

// One Euler evaluation and update split into phases, on a copy of the prepared state.
// args: those of step_case
void BM_step_phases(benchmark::State& st) {
  const auto [n, kind, threads, pilot, p] = step_case(st);
  ParticleStore s = p.solver->particles();
  const SphOptions& o = p.solver->options();
  const DoiModel& model = p.solver->model();
  const AdaptiveWidthRule rule(o.kernel, o.H, o.N);
  DensityEstimator est(o.kernel);
  AnySearch any = make_search(kind);
  using clock = std::chrono::steady_clock;
  double t_search = 0, t_pilot = 0, t_widths = 0, t_sums = 0, t_moments = 0, t_update = 0;
  const auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  std::visit(
      [&](auto& search) {
        for (auto _ : st) {
          auto t0 = clock::now();
          if (pilot == PilotWidths::fixed) s.set_uniform_width(o.H);
          if (has_pilot_pass(pilot)) search.build(s);
          auto t1 = clock::now();
          if (has_pilot_pass(pilot)) {
            est.prepare(s);
            est.density(search, s);
          } else if (pilot == PilotWidths::bingham) {
            bingham_pilot_density(particle_second_moment(s), s, s.psi);
          }
          auto t2 = clock::now();
          apply_adaptive_widths(rule, s);
          auto t3 = clock::now();
          search.build(s);
          auto t4 = clock::now();
          est.prepare(s);
          est.density_and_gradient(search, s);
          auto t5 = clock::now();
          const Eigen::Matrix3d S = second_moment_estimate(s, o.kernel) - Eigen::Matrix3d::Identity() / 3.0;
          auto t6 = clock::now();
          const Eigen::Matrix3d M = model.flow.kappa(0.0) + 3.0 * model.U * S;
          const double dt = p.dt;
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector3d u(s.x[i], s.y[i], s.z[i]);
            const Eigen::Vector3d mu = M * u;
            const double inv_psi = 1.0 / s.psi[i];
            const Eigen::Vector3d v = mu - u.dot(mu) * u - Eigen::Vector3d(s.gx[i], s.gy[i], s.gz[i]) * inv_psi;
            const Eigen::Vector3d next = (u + dt * v).normalized();
            s.x[i] = next.x();
            s.y[i] = next.y();
            s.z[i] = next.z();
          }
          auto t7 = clock::now();
          t_search += seconds(t0, t1) + seconds(t3, t4);
          t_pilot += seconds(t1, t2);
          t_widths += seconds(t2, t3);
          t_sums += seconds(t4, t5);
          t_moments += seconds(t5, t6);
          t_update += seconds(t6, t7);
          benchmark::ClobberMemory();
        }
      },
      any);
  const double iters = static_cast<double>(st.iterations());
  const double total = t_search + t_pilot + t_widths + t_sums + t_moments + t_update;
  for (const auto& [name, t] : {std::pair{"search_s", t_search}, {"pilot_sum_s", t_pilot}, {"widths_s", t_widths},
                                {"sums_s", t_sums}, {"moments_s", t_moments}, {"update_s", t_update}}) {
    st.counters[name] = t / iters;
    st.counters[std::string(name, std::string_view(name).size() - 2) + "_share"] = t / total;
  }
  st.counters["threads"] = threads;
  st.SetLabel(std::string(to_string(kind)) + "/pilot-" + to_string(pilot) + "/" + est.instruction_set());
}

// What a step would save if reorder left ψ, ∇ψ and v behind (the driver recomputes them after
// every build before reading them): the store's reorder with the permutation of a step's cell-list
// rebuild, against the gather of those 7 arrays alone, both on one thread (reorder's serial regime
// up to 2¹⁶ particles). args: N, arrays (0 all, through reorder; 1 ψ, ∇ψ, v only).
void BM_reorder(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  omp_set_num_threads(1);
  ParticleStore s = prepared(n, SearchKind::cells, PilotWidths::previous).solver->particles();
  // The permutation a rebuild applies to the stepped store: new slot k holds old slot order[k].
  std::vector<std::uint32_t> slot_of_id(n), order(n);
  for (std::size_t k = 0; k < n; ++k) slot_of_id[s.id[k]] = static_cast<std::uint32_t>(k);
  {
    ParticleStore built = s;
    CellListSearch().build(built);
    for (std::size_t k = 0; k < n; ++k) order[k] = slot_of_id[built.id[k]];
  }
  std::size_t moved = 0;
  for (std::size_t k = 0; k < n; ++k) moved += order[k] != k;
  AlignedVector<double> scratch(n);
  for (auto _ : st) {
    if (st.range(1) == 0) {
      s.reorder(order);
    } else {
      for (AlignedVector<double>* a : {&s.psi, &s.gx, &s.gy, &s.gz, &s.vx, &s.vy, &s.vz}) {
        for (std::size_t k = 0; k < n; ++k) scratch[k] = (*a)[order[k]];
        a->swap(scratch);
      }
    }
    benchmark::ClobberMemory();
  }
  st.counters["particles_per_second"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["moved_share"] = static_cast<double>(moved) / static_cast<double>(n);
  st.SetLabel(st.range(1) == 0 ? "reorder (all arrays)" : "gather psi, grad psi, v");
}

// Sizes 10²…10⁶, each search, both pilots, 1 and 2 threads. Brute force stops at 10⁴ and the
// projection search at 10⁵: on a nematic cluster its window holds most of the cluster, so it
// scales like brute force (docs/benchmarks.md, bench_search; 20 s a step at 10⁵ on this machine).
// At 10⁶ the default pilot (≈ 900 pairs per particle in the peak) runs for 2 threads only, so the
// program stays within minutes on a shared 2-core machine.
void step_cases(benchmark::internal::Benchmark* b) {
  for (long n : {100L, 1000L, 10000L, 100000L, 1000000L})
    for (long search : {0L, 1L, 2L}) {
      if ((search == 0 && n > 10000L) || (search == 1 && n > 100000L)) continue;
      for (long pilot : {0L, 1L, 2L, 3L})
        for (long threads : {1L, 2L}) {
          if (n == 1000000L && pilot == 0 && threads == 1) continue;
          if (pilot >= 2 && search != 2) continue;  // lagged, bingham: the cell list only
          b->Args({n, search, threads, pilot});
        }
    }
}

void phase_cases(benchmark::internal::Benchmark* b) {
  // 10⁴ with 1 thread too: the phase shares side by side show where the two-thread step loses.
  for (long n : {10000L, 1000000L})
    for (long pilot : {0L, 1L, 2L, 3L})
      for (long threads : {1L, 2L})
        if (n < 1000000L || threads == 2) b->Args({n, 2, threads, pilot});
}

}  // namespace

BENCHMARK(BM_step)
    ->Apply(step_cases)
    ->ArgNames({"N", "search", "threads", "pilot"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);
BENCHMARK(BM_step_phases)
    ->Apply(phase_cases)
    ->ArgNames({"N", "search", "threads", "pilot"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.2);

BENCHMARK(BM_reorder)
    ->ArgsProduct({{1000, 10000, 100000}, {0, 1}})
    ->ArgNames({"N", "arrays"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.2);

BENCHMARK_MAIN();
