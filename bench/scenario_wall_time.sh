#!/usr/bin/env bash
# Wall time of whole scenario runs (the main job and the validation scenarios): runs each one
# N times (default 5) with outputs limited to channels + summary, and prints the median of the
# solver's wall time (summary.json wall_seconds) and of the whole command (incl. set-up, output).
# usage: bench/scenario_wall_time.sh [N] [scenario ...]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-5}
shift || true
scenarios=("$@")
if [ ${#scenarios[@]} -eq 0 ]; then
  scenarios=(scenarios/rear-stemper-1.8.toml scenarios/rear-stemper-1.8-base.toml scenarios/rear-t1-8kmh.toml scenarios/head-neck-gravity.toml
             scenarios/rear-sled-8kmh.toml scenarios/rear-sled-8kmh-slope.toml scenarios/rear-sled-8kmh-torso-driven.toml)
fi
bin=build/release/necksim
tmp=$(mktemp -d)
printf "%-42s %10s %12s %12s\n" scenario steps "solver (s)" "command (s)"
for s in "${scenarios[@]}"; do
  solver=(); total=()
  for ((i = 0; i < n; i++)); do
    t0=$(date +%s.%N)
    "$bin" run "$s" --out "$tmp/run" --quiet \
      --set output.report=false --set output.vtk=false --set output.iso_mme=false --set output.opensim=false > /dev/null
    t1=$(date +%s.%N)
    total+=("$(echo "$t1 - $t0" | bc -l)")
    solver+=("$(/usr/bin/python3 -c "import json;print(json.load(open('$tmp/run/summary.json'))['wall_seconds'])")")
  done
  steps=$(/usr/bin/python3 -c "import json;print(json.load(open('$tmp/run/summary.json'))['steps'])")
  med() { printf "%s\n" "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
  printf "%-42s %10s %12.3f %12.3f\n" "$s" "$steps" "$(med "${solver[@]}")" "$(med "${total[@]}")"
done
rm -rf "$tmp"
