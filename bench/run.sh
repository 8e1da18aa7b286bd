#!/usr/bin/env bash
# Reproduce every number and figure of docs/benchmarks.md on this machine.
#
#   bench/run.sh [BUILD_DIR] [RESULTS_DIR]
#
# Builds the Google Benchmark programs (bench/bench_*.cpp) and the time-to-accuracy driver in
# BUILD_DIR (default build-bench-run), runs every program with 5 repetitions (medians are what the
# docs quote) into RESULTS_DIR (default bench-results: <program>.txt and .json, machine.txt), then
# the time-to-accuracy grid, whose Pareto plots and CSVs go to docs/figures/pareto_*.
# Environment: JOBS (build parallelism, default 2), BENCHES (space-separated subset of programs,
# default all), SKIP_TTA=1 (no time-to-accuracy grid), TTA_GRID (replaces the grid options of the
# time-to-accuracy driver, e.g. for a quick check), FIGURES (default docs/figures),
# TTA_OMP_WAIT_POLICY (default passive, see below).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-bench-run}
results=${2:-$root/bench-results}
figures=${FIGURES:-$root/docs/figures}
jobs=${JOBS:-2}
mkdir -p "$results" "$figures"

benches=${BENCHES:-$(cd "$root/bench" && ls bench_*.cpp | sed 's/\.cpp$//' | tr '\n' ' ')}
# bench_highway exists only where Google Highway (libhwy-dev) is installed (bench/CMakeLists.txt).
if [[ -z ${BENCHES:-} && ! -f /usr/include/hwy/highway.h ]]; then
  benches=${benches/bench_highway /}
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DKINSPH_BUILD_BENCH=ON -DKINSPH_BUILD_TOOLS=OFF \
      -DKINSPH_BUILD_TESTS=OFF > "$results/cmake.log"
# shellcheck disable=SC2086
cmake --build "$build" -j"$jobs" --target $benches time_to_accuracy

{
  echo "date: $(date -u)"
  echo "host: $(uname -srm)"
  lscpu | grep -E 'Model name|^CPU\(s\)|Thread|Core|Socket|MHz|L1d|L2|L3|Flags' | sed 's/^Flags:.*\(avx512f\).*/Flags: ... avx512f .../'
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$results/machine.txt"
cat "$results/machine.txt"

run_bench() {  # program, results name, then extra environment via env(1)
  local b=$1 name=$2
  shift 2
  echo "== $name"
  env "$@" "$build/bench/$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="$results/$name.json" --benchmark_out_format=json | tee "$results/$name.txt"
}
for b in $benches; do
  if [[ $b == bench_search ]]; then
    # Its two tables: CPU time single-threaded, wall time with 2 threads (the threads come from the environment).
    run_bench "$b" bench_search_1thread OMP_NUM_THREADS=1
    run_bench "$b" bench_search_2threads OMP_NUM_THREADS=2
  else
    run_bench "$b" "$b"
  fi
done
if [[ -f "$results/bench_step.json" ]] && command -v python3 > /dev/null; then
  # The step-cost scaling of docs/benchmarks.md: least-squares slope of log(median time) vs log N, 10^4..10^6.
  python3 - "$results/bench_step.json" <<'PY' | tee "$results/bench_step_slopes.txt"
import json, math, re, sys
rows = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    m = re.match(r"BM_step/N:(\d+)/search:(\d)/threads:(\d)/pilot:(\d)/.*_median$", b["name"])
    if m:
        n, search, threads, pilot = map(int, m.groups())
        # Process CPU time per step (all threads) = wall × cpu_per_wall: the load-robust figure.
        rows.setdefault((search, threads, pilot), []).append((n, b["real_time"], b["real_time"] * b["cpu_per_wall"]))
names = {0: "brute", 1: "projection", 2: "cells"}
def slope(pts):
    mx = sum(p[0] for p in pts) / len(pts); my = sum(p[1] for p in pts) / len(pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
for (search, threads, pilot), pts in sorted(rows.items()):
    pts = [p for p in pts if p[0] >= 10000]
    if len(pts) < 2:
        continue
    wall = slope([(math.log(n), math.log(t)) for n, t, _ in pts])
    cpu = slope([(math.log(n), math.log(c)) for n, _, c in pts])
    print(f"{names[search]:10s} threads={threads} pilot={('fixed', 'previous', 'lagged', 'bingham')[pilot]}: "
          f"slope wall {wall:.3f}, process CPU {cpu:.3f} over N = {min(p[0] for p in pts)}..{max(p[0] for p in pts)}")
PY
fi
echo "load average after the benchmarks: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results/machine.txt"

if [[ "${SKIP_TTA:-0}" != 1 ]]; then
  # Idle OpenMP threads sleep rather than spin: on a shared, loaded machine spinning threads burn
  # the CPU time the CPU-seconds column is meant to measure (and steal it from the other thread).
  tta=$results/time_to_accuracy
  mkdir -p "$tta"
  OMP_WAIT_POLICY=${TTA_OMP_WAIT_POLICY:-passive} "$build/bench/time_to_accuracy/time_to_accuracy" \
    --out "$tta" --threads 2 \
    ${TTA_GRID:---case all --sph-N 500,1000,2000 --sph-neighbours 100 --sph-integrators euler,heun \
      --sph-dt-fraction 0.8 --sph-step auto --sph-init fibonacci --sph-richardson 2 \
      --sph-configs wendland:fixed:lagged:100/200/300,wendland-c4:fixed:lagged:200/450,wendland:fixed+cap100:lagged:200/300,wendland:fixed+cap300:lagged:200/300,wendland-c4:fixed+cap100:lagged:200/300,wendland-c4:fixed+cap300:lagged:200/450,wendland:adaptive:bingham:100/150/200,wendland:adaptive:bingham:100/150/200:rkc \
      --sph-rkc-dt 0.025,0.05,0.1 --bd-N 10000,30000,100000,300000,1000000 --bd-dt 0.005 --spectral-L 8,12,16 --levels 1e-2,3e-3,1e-3,3e-4} \
    | tee "$tta/table.md"
  cases=("elongation:elongation U = 7.5, Pe = 2, t <= 6" "shear:shear U = 4, Pe = 1, t <= 10"
         "planar:planar elongation U = 6, kappa = diag(0, -3, 3), t <= 6"
         "mixed:mixed kappa = [[.5,1,0],[2,-1,0],[0,0,.5]], U = 3, t <= 6"
         "biaxial:biaxial elongation U = 3, kappa = diag(1.5, 1.5, -3), t <= 6"
         "tumbling:tumbling shear U = 6, Pe = 3, t <= 8")
  for entry in "${cases[@]}"; do
    c=${entry%%:*}
    [[ -f "$tta/runs_$c.csv" ]] || continue  # a TTA_GRID with one --case
    cp "$tta/runs_$c.csv" "$figures/pareto_runs_$c.csv"
    cp "$tta/pareto_$c.csv" "$figures/pareto_$c.csv"
    (cd "$figures" && gnuplot -e "runs='pareto_runs_$c.csv'; front='pareto_$c.csv'; out='pareto_$c.png'; name='${entry#*:}'" \
       "$root/bench/time_to_accuracy/pareto.gp")
  done
  # docs/benchmarks.md's level and slope tables, from the fronts just written.
  python3 "$root/bench/time_to_accuracy/level_table.py" "$tta" | tee "$tta/levels.md"
fi
echo "results in $results; figures in $figures"
