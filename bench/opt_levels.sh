#!/usr/bin/env bash
# --opt none / size / speed per scene and target, under llvmpipe (OSMesa for the desktop
# targets, surfaceless EGL GLES for the ES ones): fragment bytes, first frame and frame time,
# the levels rendered in turn (none, size, speed, none, ...) for ROUNDS rounds so that they see
# the same machine; medians (frames: --frames 21 each). MESA_SHADER_CACHE_DISABLE=true.
# Usage: bash bench/opt_levels.sh [TOOL] [ROUNDS] [SCENES] [TARGETS]
#   (default build/tool/shaderbake 3 "lite pro" "glsl120 glsl330 glsl100es glsl300es")
set -euo pipefail
source "$(dirname "$0")/lib.sh"  # cd to the root; $tool, $work
rounds=${2:-3}
scenes=${3:-lite pro}
targets=${4:-glsl120 glsl330 glsl100es glsl300es}
levels="none size speed"
export MESA_SHADER_CACHE_DISABLE=true
source bench/render_times.sh

echo "| scene | target | level | fragment bytes | first frame ms | frame ms | first frame × speed | frame × speed |"
echo "|---|---|---|---|---|---|---|---|"
for s in $scenes; do
  for t in $targets; do
    declare -A ff fr bytes
    for o in $levels; do
      "$tool" compile --scene "variants/$s.json" --target "$t" --opt "$o" --no-driver-check \
        -o "$work/$s-$t-$o" >/dev/null
      bytes[$o]=$(stat -c %s "$work/$s-$t-$o/$s-$t.frag")
      ff[$o]="" fr[$o]=""
    done
    host=$(case $t in *es) echo egl ;; *) echo osmesa ;; esac)
    for _ in $(seq 1 "$rounds"); do
      for o in $levels; do
        read -r _c f r < <(timed_render "$tool" "$work/$s-$t-$o" --scene "$s" --host "$host" \
          --size 160x120 --frames 21 -o "$work/$s-$t-$o.png")
        ff[$o]+="$f " fr[$o]+="$r "
      done
    done
    sff=$(echo "${ff[speed]}" | median) sfr=$(echo "${fr[speed]}" | median)
    for o in $levels; do
      f=$(echo "${ff[$o]}" | median) r=$(echo "${fr[$o]}" | median)
      echo "| $s | $t | $o | ${bytes[$o]} | $f | $r |" \
        "×$(awk -v a="$f" -v b="$sff" 'BEGIN {printf "%.2f", a / b}') |" \
        "×$(awk -v a="$r" -v b="$sfr" 'BEGIN {printf "%.2f", a / b}') |"
    done
  done
done
