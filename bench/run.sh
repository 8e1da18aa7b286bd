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
# default all), SKIP_TTA=1 (no time-to-accuracy grid), TTA_OMP_WAIT_POLICY (default passive, see below).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-bench-run}
results=${2:-$root/bench-results}
figures=$root/docs/figures
jobs=${JOBS:-2}
mkdir -p "$results" "$figures"

benches=${BENCHES:-$(cd "$root/bench" && ls bench_*.cpp | sed 's/\.cpp$//' | tr '\n' ' ')}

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

for b in $benches; do
  echo "== $b"
  "$build/bench/$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="$results/$b.json" --benchmark_out_format=json | tee "$results/$b.txt"
done
echo "load average after the benchmarks: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results/machine.txt"

if [[ "${SKIP_TTA:-0}" != 1 ]]; then
  # Idle OpenMP threads sleep rather than spin: on a shared, loaded machine spinning threads burn
  # the CPU time the CPU-seconds column is meant to measure (and steal it from the other thread).
  tta=$results/time_to_accuracy
  mkdir -p "$tta"
  OMP_WAIT_POLICY=${TTA_OMP_WAIT_POLICY:-passive} "$build/bench/time_to_accuracy/time_to_accuracy" \
    --out "$tta" --threads 2 \
    --sph-N 300,1000,3000 --sph-neighbours 30,100 --sph-integrators euler,heun,adaptive \
    --sph-dt-fraction 0.5,0.2 --sph-tol 1e-3 --sph-init fibonacci \
    --bd-N 1000,10000,100000,1000000 --bd-dt 0.02,0.005 \
    | tee "$tta/table.md"
  for c in elongation shear; do
    cp "$tta/runs_$c.csv" "$figures/pareto_runs_$c.csv"
    cp "$tta/pareto_$c.csv" "$figures/pareto_$c.csv"
  done
  (cd "$figures" &&
    gnuplot -e "runs='pareto_runs_elongation.csv'; front='pareto_elongation.csv'; out='pareto_elongation.png'; name='elongation U = 7.5, Pe = 2, t <= 6'" "$root/bench/time_to_accuracy/pareto.gp" &&
    gnuplot -e "runs='pareto_runs_shear.csv'; front='pareto_shear.csv'; out='pareto_shear.png'; name='shear U = 4, Pe = 1, t <= 10'" "$root/bench/time_to_accuracy/pareto.gp")
fi
echo "results in $results; figures in $figures"
