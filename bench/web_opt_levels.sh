#!/usr/bin/env bash
# --opt none / size / speed in Chromium (ANGLE on SwiftShader): tests/web/bench_opt_levels.mjs.
# Usage: bash bench/web_opt_levels.sh [BUILD_DIR] [ROUNDS]   (needs `npm ci` in tests/web)
#   env SB_DIRS="LABEL=DIR,...": compare built variant directories instead (the last is the base)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd tests/web
SB_SHADERBAKE_EXE="$build/tool/shaderbake" SB_SOURCE_DIR="$(cd ../.. && pwd)" \
  SB_WEB_WORK_DIR="$work" SB_ROUNDS="${2:-2}" SB_DIRS="${SB_DIRS:-}" node bench_opt_levels.mjs
