#!/usr/bin/env bash
# Output size per variant (issue 15): the fragment shader's bytes for --opt speed and --opt size
# against the raw baked master (the `--dump` 1-baked source of the same target), for this tool
# and, when given, a baseline tool (e.g. one built from main); then the default output without
# its leading indentation, and `--opt speed --minify` against the issue's targets (glsl100es
# <= 1.5x raw, the other targets <= 1x). Writes a markdown table to stdout.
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
compile() {  # compile TOOL TAG SCENE TARGET OPT [--minify]
  "$1" compile --scene "variants/$3.json" --target "$4" --opt "$5" --no-driver-check \
    -o "$work/$2-$5${6:-}" --dump "$work/$2-$5${6:-}-dump" ${6:+"$6"} > /dev/null
}
ratio() { awk -v a="$1" -v r="$2" 'BEGIN { printf "×%.2f", a / r }'; }

echo "| Variant | raw master | before speed | before size | after speed | after size |" \
     "after speed / raw | after size / raw | indentation in after speed |" \
     "after speed unindented / raw | minified | minified / raw | target |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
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
    indent=$(indent_bytes "$work/after-speed/$v.frag")
    row+=" | $(ratio "$speed" "$raw") | $(ratio "$size" "$raw") | $indent"
    row+=" | $(ratio $((speed - indent)) "$raw")"
    compile "$tool" after "$scene" "$target" speed --minify
    minified=$(bytes "$work/after-speed--minify/$v.frag")
    limit=1.0
    [ "$target" = glsl100es ] && limit=1.5
    verdict=$(awk -v a="$minified" -v r="$raw" -v l="$limit" \
      'BEGIN { printf "%s (≤ ×%.1f)", (a <= l * r ? "met" : "missed"), l }')
    row+=" | $minified | $(ratio "$minified" "$raw") | $verdict |"
    echo "$row"
  done
done
