#!/usr/bin/env bash
# Output size per variant: the fragment shader's bytes at each --opt level (none, the
# default, size, speed) and of the default with --minify, against the raw baked master
# (`shaderbake bake`: #version 450, what every variant is compiled from), with the
# targets judged on the default output (glsl100es <= 1.5x raw, the other targets <= 1x).
# With a baseline tool (e.g. one built from main), its default output's bytes beside them.
# Writes a markdown table to stdout.
# Usage: bash bench/output_size.sh [TOOL] [BASELINE_TOOL]
set -euo pipefail
source "$(dirname "$0")/lib.sh"  # cd to the root; $tool, $work
base=${2:+$(realpath "$2")}

bytes() { wc -c < "$1" | tr -d ' '; }
compile() {  # compile TOOL TAG SCENE TARGET [ARGS...]
  local t=$1 tag=$2 scene=$3 target=$4
  shift 4
  "$t" compile --scene "variants/$scene.json" --target "$target" --no-driver-check \
    -o "$work/$tag" "$@" > /dev/null
}
ratio() { awk -v a="$1" -v r="$2" 'BEGIN { printf "×%.2f", a / r }'; }

echo "| Variant | raw master | baseline default | none (default) | size | speed | none / raw |" \
     "size / raw | speed / raw | default --minify | minified / raw | target (default) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for scene in lite pro; do
  "$tool" bake --scene "variants/$scene.json" -o "$work/$scene-raw.frag" > /dev/null
  raw=$(bytes "$work/$scene-raw.frag")
  for target in glsl120 glsl330 glsl100es glsl300es; do
    v=$scene-$target
    row="| $v | $raw"
    if [ -n "$base" ]; then
      compile "$base" "before-$v" "$scene" "$target"
      row+=" | $(bytes "$work/before-$v/$v.frag")"
    else
      row+=" | –"
    fi
    declare -A n
    for opt in none size speed; do
      compile "$tool" "$v-$opt" "$scene" "$target" --opt "$opt"
      n[$opt]=$(bytes "$work/$v-$opt/$v.frag")
    done
    compile "$tool" "$v-default" "$scene" "$target"
    compile "$tool" "$v-minified" "$scene" "$target" --minify
    default=$(bytes "$work/$v-default/$v.frag") minified=$(bytes "$work/$v-minified/$v.frag")
    [ "$default" = "${n[none]}" ] || { echo "the default is not --opt none" >&2; exit 1; }
    row+=" | ${n[none]} | ${n[size]} | ${n[speed]} | $(ratio "${n[none]}" "$raw")"
    row+=" | $(ratio "${n[size]}" "$raw") | $(ratio "${n[speed]}" "$raw")"
    limit=1.0
    [ "$target" = glsl100es ] && limit=1.5
    verdict=$(awk -v a="$default" -v r="$raw" -v l="$limit" \
      'BEGIN { printf "%s (≤ ×%.1f)", (a <= l * r ? "met" : "missed"), l }')
    row+=" | $minified | $(ratio "$minified" "$raw") | $verdict |"
    echo "$row"
  done
done
