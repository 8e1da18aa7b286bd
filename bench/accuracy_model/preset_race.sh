#!/usr/bin/env bash
# The --accuracy presets end to end on the six flows of the time-to-accuracy grid, at each E:
# `kinsph compare --method sph|bd --accuracy E` (the pilot, the run and the oracle at L = 32: its
# wall time is what a user waits for a result of error E, oracle included, and its error is
# measured) and `kinsph run --method spectral --accuracy E` (the oracle's own preset; its error is
# its pilot's estimate, far below E). Writes race.csv and prints a markdown table; docs/accuracy.md
# quotes it.
#   bench/accuracy_model/preset_race.sh BUILD_DIR OUT_DIR [E...]   (default E: 1e-2 3e-3 1e-3)
# SPH_FORMS="single pair" adds rows sph-single and sph-pair: the SPH preset asked for one form
# (pair = false in a config file, or --pair), where the sph row is the form it picks.
set -euo pipefail
build=${1:?usage: preset_race.sh BUILD_DIR OUT_DIR [E...]}
out=${2:?usage: preset_race.sh BUILD_DIR OUT_DIR [E...]}
shift 2
targets=("${@:-}")
[[ -n "${targets[0]}" ]] || targets=(1e-2 3e-3 1e-3)
kinsph=$build/kinsph
mkdir -p "$out"
cases=("elongation|--flow elongation --U 7.5 --Pe 2 --t-end 6"
       "shear|--flow shear --U 4 --Pe 1 --t-end 10"
       "planar|--flow custom --kappa 0,0,0,0,-3,0,0,0,3 --U 6 --t-end 6"
       "mixed|--flow custom --kappa 0.5,1,0,2,-1,0,0,0,0.5 --U 3 --t-end 6"
       "biaxial|--flow custom --kappa 1.5,0,0,0,1.5,0,0,0,-3 --U 3 --t-end 6"
       "tumbling|--flow shear --U 6 --Pe 3 --t-end 8")
echo "case,E,method,status,wall_s,uu_error_rms,choice" > "$out/race.csv"
printf 'pair = false\n' > "$out/single.toml"
methods=(sph bd spectral)
for form in ${SPH_FORMS:-}; do methods+=("sph-$form"); done
for entry in "${cases[@]}"; do
  name=${entry%%|*}
  args=${entry#*|}
  for E in "${targets[@]}"; do
    for method in "${methods[@]}"; do
      log=$out/${name}_${E}_${method}.log
      start=$(date +%s.%N)
      command=compare
      [[ $method == spectral ]] && command=run
      extra=()
      [[ $method == sph-single ]] && extra=(--config "$out/single.toml")
      [[ $method == sph-pair ]] && extra=(--pair)
      rc=0
      # shellcheck disable=SC2086 # the case's arguments are words
      "$kinsph" "$command" --method "${method%%-*}" $args --accuracy "$E" --threads 2 "${extra[@]}" \
        --summary "$out/s.json" > "$log" 2>&1 || rc=$?
      end=$(date +%s.%N)
      err=
      if [[ $rc == 0 ]]; then
        err=$(python3 -c "import json; d = json.load(open('$out/s.json')); print(d.get('uu_error_rms', d.get('accuracy_predicted_rms_error')))")
        status=ok
      elif [[ $rc == 2 ]]; then
        status=refused  # a usage error: the preset does not cover E on this flow
      else
        status=failed
      fi
      choice=$(head -1 "$log" | cut -d'(' -f1 | sed 's/^accuracy [^:]*: //; s/,/;/g; s/ *$//')
      wall=$(python3 -c "print(round($end - $start, 2))")
      echo "$name,$E,$method,$status,$wall,$err,$choice" >> "$out/race.csv"
      echo "$name E=$E $method: $status ${wall}s ${err}" >&2
    done
  done
done
python3 - "$out/race.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| flow | E | SPH s (measured) | BD s (measured) | spectral s | BD ÷ SPH |")
print("|---|---|---|---|---|---|")
key = {}
for r in rows:
    key[(r["case"], r["E"], r["method"])] = r
for r in rows:
    if r["method"] != "sph":
        continue
    c, E = r["case"], r["E"]
    cell = lambda m: (f"{float(key[(c, E, m)]['wall_s']):.3g} ({float(key[(c, E, m)]['uu_error_rms']):.2g})"
                      if key[(c, E, m)]["status"] == "ok" else key[(c, E, m)]["status"])
    sph, bd = key[(c, E, "sph")], key[(c, E, "bd")]
    ratio = (f"{float(bd['wall_s']) / float(sph['wall_s']):.3g}"
             if sph["status"] == bd["status"] == "ok" and float(sph["wall_s"]) > 0 else "")
    print(f"| {c} | {E} | {cell('sph')} | {cell('bd')} | {cell('spectral')} | {ratio} |")
PY
