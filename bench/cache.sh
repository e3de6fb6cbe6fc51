#!/usr/bin/env bash
# The cache's cost: the whole matrix built into an empty cache (all misses), then
# rebuilt from it REPS times (all hits) into a fresh output directory each time. Prints the
# tool's own "N variants in X ms" (build_variants' wall time), the process's wall time and its
# CPU time (user + system, all threads), which a busy machine disturbs less than wall time.
# Last, "edited": the same matrix from a copy of variants/ whose scenes each have one more
# camera view: every variant misses (the scene's bytes are in the key) but compiles to the
# same texts, so Mesa's check is restored from the cache instead of run ("checks reused").
# Usage: bash bench/cache.sh [TOOL] [REPS] [extra build args, e.g. --no-driver-check]
set -euo pipefail
source "$(dirname "$0")/lib.sh"  # cd to the root; $tool, $work
reps=${2:-5}
shift 2 || shift $#
export MESA_SHADER_CACHE_DISABLE=true

run() {  # run LABEL OUT_DIR [build args]
  local label=$1 out=$2 start end
  shift 2
  start=$(date +%s%N)
  /usr/bin/time -f "%U %S" -o "$work/cpu" "$tool" build -o "$out" --cache "$work/cache" "$@" \
    > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
  end=$(date +%s%N)
  local hits cpu reused
  hits=$(grep -c ", cached)" "$work/log" || true)
  reused=$(grep -c "validate:reused" "$work/log" || true)
  cpu=$(awk '{printf "%d", ($1 + $2) * 1000}' "$work/cpu")
  echo "$label: $(tail -1 "$work/log" | sed 's/ ->.*//'), process $(( (end - start) / 1000000 )) ms wall, $cpu ms CPU, $hits cached, $reused checks reused"
}
run miss "$work/out0" "$@"
for i in $(seq 1 "$reps"); do run "hit $i" "$work/out$i" "$@"; done
cp -r variants "$work/variants"
for scene in "$work"/variants/lite.json "$work"/variants/pro.json; do
  sed -i 's/"views": {/"views": {"bench_extra": {"position": [1, 2, 3], "target": [0, 0, 0]}, /' "$scene"
done
run edited "$work/out-edited" --matrix "$work/variants/variants.json" --timings "$@"
