#!/usr/bin/env bash
# Runs every libFuzzer target (fuzz/) for a given time, one at a time and niced (the machine is
# shared), from the committed seeds; new inputs go to build-fuzz/corpus/TARGET, crashes to
# build-fuzz/crashes/TARGET (fuzz_bake starts from the scene seeds). Prints each target's last libFuzzer status line (executions, cov,
# ft) for bench/results/fuzz.md.
#   bench/fuzz.sh [SECONDS_PER_TARGET=60] [TARGET...]     (targets: scene bake preprocess
#   manifest serve png; default all)    FUZZ_RUNS=N bench/fuzz.sh 0 scene: N executions instead
#   FUZZ_MAX_LEN=N: the largest input libFuzzer makes (default 65536; the inputs' size is what
#   slows a long run: fuzz_preprocess does 1500 executions a second on the seeds, 200 at 64 KiB)
#   FUZZ_CHECK=1: exit non-zero when a target stops with a finding (scripts/test.sh sets it).
#   fuzz/TARGET.dict, where there is one, is the target's libFuzzer dictionary.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene bake preprocess manifest serve png)

if [ ! -f "$build/build.ninja" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADERBAKE_FUZZ=ON -DSHADERBAKE_TESTS=OFF
fi
nice -n 10 ninja -C "$build" -j"${FUZZ_JOBS:-2}" "${targets[@]/#/fuzz_}"

failed=0
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t crashes=$build/crashes/$t
  mkdir -p "$corpus" "$crashes"
  limit=(-max_total_time="$seconds")
  [ -n "${FUZZ_RUNS:-}" ] && limit=(-runs="$FUZZ_RUNS")
  log=$build/fuzz-$t.log
  dict=()
  [ -f "$root/fuzz/$t.dict" ] && dict=(-dict="$root/fuzz/$t.dict")
  # -rss_limit_mb: the largest legal input stays far below it; -timeout: a hang (generous: on
  # a loaded machine an ordinary input can take seconds of wall time).
  nice -n 10 "$build/fuzz/fuzz_$t" "${limit[@]}" -rss_limit_mb=2048 -timeout="${FUZZ_TIMEOUT:-30}" \
    -max_len="${FUZZ_MAX_LEN:-65536}" -print_final_stats=1 -artifact_prefix="$crashes/" \
    "${dict[@]}" "$corpus" "$root/fuzz/corpus/${t/bake/scene}" >"$log" 2>&1 ||
    { echo "fuzz_$t: stopped with a finding, see $log"; failed=1; }
  echo "fuzz_$t: $(grep -E '^#[0-9]+' "$log" | tail -1)"
  grep -E '^stat::number_of_executed_units' "$log" || true
done
if [ "${FUZZ_CHECK:-0}" = 1 ] && [ "$failed" = 1 ]; then
  tail -n 40 "$build"/fuzz-*.log >&2
  exit 1
fi
