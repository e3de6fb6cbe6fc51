#!/usr/bin/env bash
# An interleaved A/B of two builds of the tool, each with its own master (shaders_src), on the
# scenes of bench/bvh_scenes.py (plus pro forced to the BVH in constants and in a texture, and
# lite and pro as shipped, and the earth-sized ground of tests/data/stiff):
# each scene and target compiled by both, then rendered A, B, A, B, ... (ROUNDS each, 21
# frames a render, medians), so that both see the same machine. Prints Markdown rows:
# compile s, fragment bytes, first frame ms, frame ms (A / B, and A / B as a ratio), and the
# two renders compared (max difference 0 when they draw the same image).
# Usage: bash bench/ab.sh TOOL_A SHADERS_A TOOL_B SHADERS_B
#   (env: SCENES, TARGETS="glsl330 glsl100es", ROUNDS=3, SIZE=160x120)
# Example (bench/results/bvh.md, "Leaf size"): A = this tree's build, B = a build of 31695e6
# (four objects a leaf everywhere), each with its own checkout's shaders_src.
set -euo pipefail
cd "$(dirname "$0")/.."
tool_a=$(realpath "$1") dir_a=$(realpath "$2") tool_b=$(realpath "$3") dir_b=$(realpath "$4")
scenes=${SCENES:-"pro-bvh pro-tex lattice100-bvh lattice100-tex lattice1000-tex ico80-bvh ico80-tex ico5120-tex"}
targets=${TARGETS:-"glsl330 glsl100es"}
rounds=${ROUNDS:-3}
size=${SIZE:-160x120}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export MESA_SHADER_CACHE_DISABLE=true

python3 bench/bvh_scenes.py "$work/scenes" >/dev/null
for v in lite pro; do cp "variants/$v.json" "$work/scenes/$v.json"; done  # as shipped
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("$schema",None);
d["name"]="ground_sphere"; print(json.dumps(d))' tests/data/stiff/ground_sphere.json \
  >"$work/scenes/ground_sphere.json"  # an earth-sized ground: sphere rows (P, k)
for mode in bvh tex; do
  geometry=$([ $mode = tex ] && echo texture || echo code)
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("$schema",None);
d["name"]=sys.argv[2]; d["acceleration"]="bvh"; d["geometry"]=sys.argv[3];
print(json.dumps(d))' variants/pro.json "pro-$mode" "$geometry" >"$work/scenes/pro-$mode.json"
done

source bench/render_times.sh
echo "| scene | target | compile s | bytes | first frame ms | frame ms | A vs B |"
echo "|---|---|---|---|---|---|---|"
for s in $scenes; do
  for t in $targets; do
    declare -A tool=([a]=$tool_a [b]=$tool_b) dir=([a]=$dir_a [b]=$dir_b) secs bytes ff fr
    for k in a b; do
      start=$(date +%s.%N)
      "${tool[$k]}" compile --scene "$work/scenes/$s.json" --target "$t" --shader-dir "${dir[$k]}" \
        -o "$work/$s-$t-$k" >/dev/null
      secs[$k]=$(printf '%.2f' "$(echo "$(date +%s.%N) - $start" | bc)")
      bytes[$k]=$(stat -c %s "$work/$s-$t-$k/$s-$t.frag")
      ff[$k]="" fr[$k]=""
    done
    host=$(case $t in *es) echo egl ;; *) echo osmesa ;; esac)
    for _ in $(seq 1 "$rounds"); do
      for k in a b; do
        read -r _c f r < <(timed_render "${tool[$k]}" "$work/$s-$t-$k" --scene "$s" \
          --host "$host" --size "$size" --frames 21 -o "$work/$s-$t-$k.png")
        ff[$k]+="$f " fr[$k]+="$r "
      done
    done
    fa=$(echo "${fr[a]}" | median) fb=$(echo "${fr[b]}" | median)
    same=$("$tool_a" compare "$work/$s-$t-a.png" "$work/$s-$t-b.png" --threshold 0 2>&1 | tail -1)
    echo "| $s | $t | ${secs[a]} / ${secs[b]} | ${bytes[a]} / ${bytes[b]} |" \
      "$(echo "${ff[a]}" | median) / $(echo "${ff[b]}" | median) |" \
      "$fa / $fb (x$(awk -v a="$fa" -v b="$fb" 'BEGIN {printf "%.2f", a / b}')) | $same |"
  done
done
