#!/usr/bin/env bash
# Throughput of parameter sweeps (`necksim study sweep`): the same design run on 1 thread and on
# every hardware thread, in cases per hour (sweep.json cases_per_hour), each case writing only its
# summary. Default design: the Stemper scenario over 4 activation levels x F_v off/on (8 runs).
# usage: bench/sweep_throughput.sh [scenario] [--vary ...]
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-scenarios/rear-stemper-1.8.toml}
shift || true
axes=("$@")
if [ ${#axes[@]} -eq 0 ]; then
  axes=(--vary 'head_neck.activation=cadaver,human_without_notice,study_0.5,human_with_notice'
        --vary 'head_neck.force_velocity=false,true')
fi
bin=build/release/necksim
tmp=$(mktemp -d)
printf "%-8s %8s %12s %16s\n" threads cases "wall (s)" "cases per hour"
for jobs in 1 "$(nproc)"; do
  "$bin" study sweep "$scenario" "${axes[@]}" --jobs "$jobs" --out "$tmp/sweep" --quiet > /dev/null
  /usr/bin/python3 - "$tmp/sweep/sweep.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{j['jobs']:<8} {len(j['cases']):8d} {j['wall_seconds']:12.2f} {j['cases_per_hour']:16.0f}")
PY
done
rm -rf "$tmp"
