#!/usr/bin/env bash
# Each ctest label's duration, from a ctest run's output (issue 31): the tests' own times summed
# per label (a test with no label counts as "unit"; one with several counts under each), the
# slowest test of each, and the run's wall time. Writes a markdown table (stdout, or OUT).
#
#   ctest --test-dir build -j 2 | tee ctest.log          # or scripts/test.sh's output
#   bash bench/ci_durations.sh ctest.log build [OUT]      # OUT e.g. bench/results/ci.md
#
# The labels come from the build's test list (ctest --show-only=json-v1), so the log and the
# build must be of the same tree. With -j N the sums exceed the wall time (tests overlap).
set -euo pipefail
LOG="$1"
BUILD="$2"
OUT="${3:-/dev/stdout}"
LABELS_JSON="$(mktemp)"
trap 'rm -f "$LABELS_JSON"' EXIT
ctest --test-dir "$BUILD" --show-only=json-v1 >"$LABELS_JSON"
python3 - "$LOG" "$LABELS_JSON" "$BUILD" <<'PY' >"$OUT"
import json, re, sys, collections
log, labels_json, build = sys.argv[1:4]
labels = {}
for t in json.load(open(labels_json)).get("tests", []):
    ls = []
    for p in t.get("properties", []):
        if p.get("name") == "LABELS":
            ls = p.get("value") or []
    labels[t["name"]] = ls or ["unit"]
line = re.compile(r"^\s*\d+/\d+ Test\s+#\d+: (\S+).*?\.\s*(?:\*\*\*)?(\w[\w ]*?)\s+([\d.]+) sec")
total = collections.defaultdict(float)
count = collections.Counter()
slowest = {}
failed = []
wall = None
for raw in open(log, errors="replace"):
    m = line.match(raw)
    if m:
        name, status, secs = m.group(1), m.group(2), float(m.group(3))
        if status != "Passed":
            failed.append(name)
        for l in labels.get(name, ["unit"]):
            total[l] += secs
            count[l] += 1
            if l not in slowest or secs > slowest[l][1]:
                slowest[l] = (name, secs)
    w = re.search(r"Total Test time \(real\) =\s*([\d.]+) sec", raw)
    if w:
        wall = float(w.group(1))
print(f"# CI durations per ctest label\n")
print(f"From `{log}` (build `{build}`), by `bash bench/ci_durations.sh`. "
      f"Wall time of the run: {wall if wall is not None else 'not in the log'} s.\n")
print("| Label | Tests | Sum of test times (s) | Slowest test (s) |")
print("|---|---|---|---|")
for l in sorted(total, key=lambda k: -total[k]):
    n, s = slowest[l]
    print(f"| {l} | {count[l]} | {total[l]:.1f} | {n} ({s:.1f}) |")
if failed:
    print(f"\nNot passed: {', '.join(failed)}")
PY
