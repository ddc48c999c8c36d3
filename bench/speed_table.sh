#!/usr/bin/env bash
# The speed table of issue 16, measured as a ratio against a baseline binary built from a given
# commit in the same run: both binaries on the same machine, runs interleaved (baseline, current,
# baseline, ...), the median of N of each. Rows:
#   main     the main job, scenarios/rear-stemper-1.8.toml: solver wall time (summary.json)
#   fe       the same with head_neck.discs = "fe": solver wall time (the current binary on all
#            cores, simulation.threads = nproc; the baseline had no threads)
#   study    `necksim study activation` of the main job (6 runs): command wall time
#   sweep    a sweep of the main job over SWEEP_RUNS cases (default 100; the issue's row is 1000:
#            SWEEP_RUNS=1000), all cores: command wall time, and the same per 1000 runs
# usage: bench/speed_table.sh [-n N] [-b BASE_COMMIT] [ROW ...]     (default: -n 5 -b 38e33a0, all
#        rows; the fe row uses N = 1 unless FE_RUNS is set: one run takes minutes)
# The baseline is built once into build/bench-base/<commit> (a git worktree there, Release, only
# the necksim target) and reused. Outputs are limited to channels and summary in every run.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
n=5
base=38e33a0
while getopts "n:b:" o; do
  case $o in
    n) n=$OPTARG ;;
    b) base=$OPTARG ;;
    *) echo "usage: $0 [-n N] [-b BASE_COMMIT] [main|fe|study|sweep ...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
rows=("$@")
[ ${#rows[@]} -eq 0 ] && rows=(main fe study sweep)
sweep_runs=${SWEEP_RUNS:-100}
fe_runs=${FE_RUNS:-1}

cur="$root/build/release/necksim"
[ -x "$cur" ] || { echo "build the current tree first (scripts/build.sh)" >&2; exit 2; }
full=$(git rev-parse "$base")
bdir="$root/build/bench-base/$full"
if [ ! -x "$bdir/build/release/necksim" ]; then
  echo "building the baseline $base into $bdir ..." >&2
  mkdir -p "$root/build/bench-base"
  [ -d "$bdir" ] || git worktree add --detach "$bdir" "$full" > /dev/null
  (cd "$bdir" && cmake --preset release > /dev/null &&
    cmake --build --preset release --target necksim > /dev/null)
fi
old="$bdir/build/release/necksim"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
quiet=(--quiet --set output.report=false --set output.vtk=false --set output.iso_mme=false
       --set output.opensim=false)

# Each binary runs the main job of its own commit (the scenario files of its tree: a scenario key
# added since the baseline would be an input error there).
tree() { [ "$1" = "$old" ] && echo "$bdir" || echo "$root"; }
solver() {  # binary, extra args...: solver seconds of one run of the main job
  local bin=$1
  shift
  rm -f "$tmp/run/summary.json"
  (cd "$(tree "$bin")" && "$bin" run scenarios/rear-stemper-1.8.toml --out "$tmp/run" "${quiet[@]}" "$@" > /dev/null 2>&1) || true
  /usr/bin/python3 -c "import json;print(json.load(open('$tmp/run/summary.json'))['wall_seconds'])"
}
wall() {  # command...: wall seconds
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1 || true
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
sweep_axis() {  # SWEEP_RUNS values of a parameter that changes every case a little
  /usr/bin/python3 -c "print('head_neck.muscle_fiber_damping=' + ','.join('%.6f' % (0.05 + 0.1 * k / $sweep_runs) for k in range($sweep_runs)))"
}
measure() {  # row binary
  case $1 in
    main) solver "$2" ;;
    fe) if [ "$2" = "$old" ]; then solver "$2" --set 'head_neck.discs="fe"'
        else solver "$2" --set 'head_neck.discs="fe"' --set simulation.threads="$(nproc)"; fi ;;
    study) (cd "$(tree "$2")" && wall "$2" study activation scenarios/rear-stemper-1.8.toml \
             --out "$tmp/study" --quiet) ;;
    sweep) (cd "$(tree "$2")" && wall "$2" study sweep scenarios/rear-stemper-1.8.toml \
             --vary "$(sweep_axis)" --case-outputs none --out "$tmp/sweep" --quiet) ;;
  esac
}
med() { printf "%s\n" "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "baseline $base ($old), current $(git rev-parse --short HEAD)$(git diff --quiet || echo '+changes'); median of N interleaved runs"
printf "%-8s %4s %14s %14s %9s\n" row N "baseline (s)" "current (s)" "speed-up"
for row in "${rows[@]}"; do
  k=$n
  [ "$row" = fe ] && k=$fe_runs
  a=() b=()
  for ((i = 0; i < k; i++)); do
    a+=("$(measure "$row" "$old")")
    b+=("$(measure "$row" "$cur")")
  done
  ma=$(med "${a[@]}") mb=$(med "${b[@]}")
  printf "%-8s %4d %14.3f %14.3f %8.1fx\n" "$row" "$k" "$ma" "$mb" "$(echo "$ma / $mb" | bc -l)"
  if [ "$row" = sweep ]; then
    printf "%-8s %4s %14.1f %14.1f   (per 1000 runs, from %d)\n" "" "" \
      "$(echo "$ma * 1000 / $sweep_runs" | bc -l)" "$(echo "$mb * 1000 / $sweep_runs" | bc -l)" "$sweep_runs"
  fi
done
