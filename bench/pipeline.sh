#!/usr/bin/env bash
# The compile pipeline's benchmark: builds the tool and bench/pipeline_bench in
# build/, runs it and writes bench/results/pipeline.md and pipeline.json.
# Usage: bash bench/pipeline.sh [BUILD_DIR] [pipeline_bench args, e.g. --reps 5 --size 200x150]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target pipeline_bench shaderbake
export MESA_SHADER_CACHE_DISABLE=true
"$build/bench/pipeline_bench" --out bench/results "$@"
