#!/usr/bin/env bash
# Output size per variant (issue 15): the fragment shader's bytes for --opt speed and --opt size
# against the raw baked master (the `--dump` 1-baked source of the same target), for this tool
# and, when given, a baseline tool (e.g. one built from main). Writes a markdown table to stdout.
# Usage: bash bench/output_size.sh [TOOL] [BASELINE_TOOL]
set -euo pipefail
cd "$(dirname "$0")/.."
tool=$(realpath "${1:-build/tool/shaderbake}")
base=${2:+$(realpath "$2")}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

bytes() { wc -c < "$1" | tr -d ' '; }
# Bytes of leading indentation: what a whitespace-free form (a minifier) would drop first.
indent_bytes() { awk '{ match($0, /^ */); n += RLENGTH } END { print n + 0 }' "$1"; }
compile() {  # compile TOOL TAG SCENE TARGET OPT
  "$1" compile --scene "variants/$3.json" --target "$4" --opt "$5" --no-driver-check \
    -o "$work/$2-$5" --dump "$work/$2-$5-dump" > /dev/null
}

echo "| Variant | raw master | before speed | before size | after speed | after size |" \
     "after speed / raw | after size / raw | indentation in after speed |"
echo "|---|---|---|---|---|---|---|---|---|"
for scene in lite pro; do
  for target in glsl120 glsl330 glsl100es glsl300es; do
    v=$scene-$target
    row="| $v"
    for opt in speed size; do compile "$tool" after "$scene" "$target" "$opt"; done
    raw=$(bytes "$work/after-speed-dump/$v.1-baked.frag.glsl")
    row+=" | $raw"
    for opt in speed size; do
      if [ -n "$base" ]; then
        compile "$base" before "$scene" "$target" "$opt"
        row+=" | $(bytes "$work/before-$opt/$v.frag")"
      else
        row+=" | –"
      fi
    done
    speed=$(bytes "$work/after-speed/$v.frag") size=$(bytes "$work/after-size/$v.frag")
    row+=" | $speed | $size"
    row+=" | $(awk -v a="$speed" -v r="$raw" 'BEGIN { printf "×%.2f", a / r }')"
    row+=" | $(awk -v a="$size" -v r="$raw" 'BEGIN { printf "×%.2f", a / r }')"
    row+=" | $(indent_bytes "$work/after-speed/$v.frag") |"
    echo "$row"
  done
done
