#!/usr/bin/env bash
# Two reshapes of the master tried for the first frame, each against the master as it is,
# in the same run: the raw baked master and its glsl330 variant, drawn the same way as
# bench/first_frame_shape.sh (textures generated before the clock, MESA_SHADER_CACHE_DISABLE),
# median of REPS fresh processes for the first frame and the median of 10 frames after it.
#   master         shaders_src as it is
#   one-query      bench/experiments/one_query.patch: shadow rays traced through the same
#                  sb_query call as every other ray (one copy of each intersector), not kept
#   opaque-tris    the baked master with its triangle loops' bound made opaque to the driver
#                  (+ a uniform that is 0), so Mesa cannot unroll them; raw only
#   nan-guard      the baked master with the NaN guard every compiled variant has
#                  (tracer.frag, SB_DISCARD_NAN) pasted in; raw only. Kept, in the variants.
# Prints a Markdown table; "image" says whether the render equals the master's, byte for byte.
# Usage: bash bench/first_frame_experiments.sh [TOOL] [REPS] [SCENES]
#   (default build/tool/shaderbake 3 "lite pro")
set -euo pipefail
source "$(dirname "$0")/lib.sh"  # cd to the root; $tool, $work
reps=${2:-3}
scenes=${3:-lite pro}
root=$PWD
export MESA_SHADER_CACHE_DISABLE=true

cp -r shaders_src "$work/master"
mkdir -p "$work/one-query"
cp -r shaders_src "$work/one-query/shaders_src"
patch -s -d "$work/one-query" -p1 < bench/experiments/one_query.patch

source bench/render_times.sh

# measure FRAG SCENE PNG [VERT]: "first-frame-ms frame-ms" (medians); the last render is PNG.
measure() {
  local frag=$1 scene=$2 png=$3 vert=${4:-} _c ff fr
  read -r _c ff fr < <(timed_medians "$reps" "$tool" "$frag" --scene "$scene" \
    ${vert:+--vertex "$vert"} --size 200x150 --frames 10 -o "$png")
  echo "$ff $fr"
}

echo "| scene | master | shader | bytes | first frame ms | frame ms | first frame × master raw | frame × master raw | image |"
echo "|---|---|---|---|---|---|---|---|---|"
for scene in $scenes; do
  s="$root/variants/$scene.json"
  base_ff="" base_fr=""
  for shape in master one-query opaque-tris nan-guard; do
    dir="$work/master"
    [ "$shape" = one-query ] && dir="$work/one-query/shaders_src"
    "$tool" bake --scene "$s" --shader-dir "$dir" -o "$work/$shape.frag" >/dev/null
    kinds="raw glsl330"
    if [ "$shape" = nan-guard ]; then
      kinds="raw"
      sed -i 's/^  vec3 color = sb_trace(sb_camera_ray(v_ray));$/&\n  if (any(notEqual(color, color))) discard;/' \
        "$work/$shape.frag"
      grep -q 'discard;' "$work/$shape.frag" || { echo "nan-guard: main() not found" >&2; exit 1; }
    fi
    if [ "$shape" = opaque-tris ]; then
      kinds="raw"
      sed -i 's/^uniform float u_time;/uniform float u_time;\nuniform int u_zero;/; /SB_SCENE_LOOP for/ s/; i < \(SB_NUM_TRIANGLES\);/; i < \1 + u_zero;/' \
        "$work/$shape.frag"
      grep -q 'SB_NUM_TRIANGLES + u_zero' "$work/$shape.frag" || continue  # no triangle loop
    fi
    for kind in $kinds; do
      frag="$work/$shape.frag" vert=""
      if [ "$kind" = glsl330 ]; then
        rm -rf "$work/v"
        "$tool" compile --scene "$s" --target glsl330 --shader-dir "$dir" -o "$work/v" \
          --no-driver-check >/dev/null
        frag=$(ls "$work"/v/*.frag)
        vert=$(ls "$work"/v/*.vert)
      fi
      png="$work/$scene-$shape-$kind.png"
      read -r ff fr < <(measure "$frag" "$s" "$png" "$vert")
      if [ -z "$base_ff" ]; then base_ff=$ff base_fr=$fr; fi
      image=same
      cmp -s "$png" "$work/$scene-master-raw.png" || image=differs
      echo "| $scene | $shape | $kind | $(wc -c < "$frag") | $ff | $fr |" \
        "×$(awk -v a="$ff" -v b="$base_ff" 'BEGIN {printf "%.2f", a / b}') |" \
        "×$(awk -v a="$fr" -v b="$base_fr" 'BEGIN {printf "%.2f", a / b}') | $image |"
    done
  done
done
