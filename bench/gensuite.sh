#!/usr/bin/env bash
# The generated-scene suite over many seeds: build/tests/shaderbake_gensweep checks
# each seed's scene (tests/gensuite/check.h: every target against the master it was compiled
# from, the BVH against the flat loops, EGL GLES against OSMesa, raw against float64), prints
# a summary per process, and shrinks every failure into DIR/shrunk (copy one to
# tests/data/gensuite/ to keep it as a regression test). Runs JOBS processes niced, each over
# its share of the seeds.
#   bench/gensuite.sh [FIRST=0] [COUNT=1000] [JOBS=2] [DIR=build/gensuite] [extra sweep flags]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
first=${1:-0}
count=${2:-1000}
jobs=${3:-2}
dir=${4:-$root/build/gensuite}
shift $(($# < 4 ? $# : 4))
sweep=$root/build/tests/shaderbake_gensweep
[ -x "$sweep" ] || { echo "build first: cmake --build build (no $sweep)" >&2; exit 1; }
mkdir -p "$dir"
per=$(((count + jobs - 1) / jobs))
pids=()
for ((j = 0; j < jobs; j++)); do
  f=$((first + j * per))
  n=$((per < first + count - f ? per : first + count - f))
  [ "$n" -gt 0 ] || continue
  nice -n 10 "$sweep" --first "$f" --count "$n" --shrink-dir "$dir/shrunk" "$@" \
    > "$dir/sweep-$j.log" 2>&1 &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=1; done
grep -h -E '^(SUMMARY|WORST|FLOAT64)' "$dir"/sweep-*.log
grep -h 'FAIL' "$dir"/sweep-*.log || true
exit $status
