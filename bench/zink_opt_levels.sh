#!/usr/bin/env bash
# --opt none / size / speed on zink over lavapipe (GALLIUM_DRIVER=zink under EGL, GLES 3.2):
# lite's and pro's WebGL targets built at each level, each drawn by `shaderbake selftest --host
# egl` (every view at 64x48, median of FRAMES frames), ROUNDS rounds with the levels in turn;
# prints a Markdown table of medians: first frame, and the sum of the views' frame times.
# Usage: bash bench/zink_opt_levels.sh [BUILD_DIR=build] [ROUNDS=3] [FRAMES=9]
set -euo pipefail
cd "$(dirname "$0")/.."
sb=$(realpath "${1:-build}")/tool/shaderbake
rounds=${2:-3} frames=${3:-9}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR=$work/xdg GALLIUM_DRIVER=zink LIBGL_ALWAYS_SOFTWARE=1
export MESA_SHADER_CACHE_DISABLE=true
mkdir -p "$XDG_RUNTIME_DIR"
levels="none size speed"
for o in $levels; do
  python3 -c 'import json,sys; print(json.dumps({"variants": [{"scene": sys.argv[1] + "/variants/"
    + s + ".json", "targets": ["glsl100es", "glsl300es"], "opt": sys.argv[2]} for s in ("lite",
    "pro")]}))' "$PWD" "$o" >"$work/$o.json"
  "$sb" build --matrix "$work/$o.json" -o "$work/$o" --no-driver-check >/dev/null
done
for ((r = 0; r < rounds; r++)); do
  for o in $levels; do
    "$sb" selftest "$work/$o" --host egl --frames "$frames" -o "$work/$o.$r.json" \
      >/dev/null 2>>"$work/selftest.log" || { cat "$work/selftest.log" >&2; exit 1; }
  done
done
python3 - "$work" "$rounds" <<'PY'
import json, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
rows, renderer = {}, ""
for o in ("none", "size", "speed"):
    for r in range(rounds):
        d = json.load(open(f"{work}/{o}.{r}.json"))
        renderer = d["host"]["renderer"]
        for v in d["variants"]:
            x = rows.setdefault((v["name"], o), {"first": [], "frame": []})
            x["first"].append(v["first_frame_ms"])
            x["frame"].append(sum(view["median_frame_ms"] for view in v["views"]))
print(f"GL_RENDERER: {renderer}\n")
print("| variant | level | first frame ms | frame ms (sum of views) | first × none | frame × none |")
print("|---|---|---:|---:|---:|---:|")
for name in sorted({k[0] for k in rows}):
    base = {m: statistics.median(rows[(name, "none")][m]) for m in ("first", "frame")}
    for o in ("none", "size", "speed"):
        f, fr = (statistics.median(rows[(name, o)][m]) for m in ("first", "frame"))
        print(f"| {name} | {o} | {f:.1f} | {fr:.2f} | ×{f / base['first']:.2f} | "
              f"×{fr / base['frame']:.2f} |")
PY
