#!/usr/bin/env bash
# The report's page in a browser: a tiny sweep into a temporary directory, then
# check_html.mjs in headless Chromium. Usage: run.sh SHADERBAKE_EXE
set -euo pipefail
sb=$1
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$sb" report lite-glsl330 --size 40x30 -q -o "$dir/report"
node "$here/check_html.mjs" "$dir/report"
