#!/usr/bin/env bash
# The report of the README's main command: `shaderbake report` (the quick sweep) into
# OUT_DIR/report: index.html, report.md, results.json and the images beside them.
# Usage: bench/report.sh OUT_DIR [shaderbake report args, e.g. --sweep full]
# `bash bench/report.sh bench/results` refreshes the committed report: git keeps its report.md
# and results.json; index.html, img/ and shaders/ are regenerated (bench/results/report/.gitignore).
set -euo pipefail
out=${1:-out}
shift || true
SB=${SB:-build/tool/shaderbake}
"$SB" report -o "$out/report" "$@"
echo "wrote $out/report/index.html, $out/report/report.md, $out/report/results.json"
