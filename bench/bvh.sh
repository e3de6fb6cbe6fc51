#!/usr/bin/env bash
# The BVH's scaling table: for each benchmark scene (bench/bvh_scenes.py) and for
# lite and pro, flat loops against the baked BVH in constants ("bvh") and in a data texture
# ("tex"), per target: frame time (median of --frames), first frame, compile time and fragment
# shader size, under OSMesa llvmpipe (EGL GLES for the ES targets). Writes bench/results/bvh.md.
# Usage: bash bench/bvh.sh [BUILD_DIR]   (env: TARGETS="glsl330 glsl100es", SCENES="...",
#                                         MODES="flat bvh tex", SIZE=160x120, FRAMES=5,
#                                         OUT=bench/results/bvh.md)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
sb="$build/tool/shaderbake"
targets=${TARGETS:-"glsl330 glsl100es"}
scenes=${SCENES:-"lite pro lattice100 lattice400 lattice1000 ico80 ico1280 ico5120"}
modes=${MODES:-"flat bvh tex"}
size=${SIZE:-160x120}
frames=${FRAMES:-5}
out=${OUT:-bench/results/bvh.md}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export MESA_SHADER_CACHE_DISABLE=true
source bench/render_times.sh

python3 bench/bvh_scenes.py "$work/scenes"
# The shipped scenes with the choice forced both ways ($schema dropped: it is relative).
for s in lite pro; do
  for mode in flat bvh tex; do
    accel=$([ $mode = flat ] && echo none || echo bvh)
    geometry=$([ $mode = tex ] && echo texture || echo code)
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("$schema",None);
d["name"]=sys.argv[3]; d["acceleration"]=sys.argv[2]; d["geometry"]=sys.argv[4];
print(json.dumps(d))' "variants/$s.json" "$accel" "$s-$mode" "$geometry" >"$work/scenes/$s-$mode.json"
  done
done

{
  echo "# BVH against flat loops (issue 14)"
  echo
  echo "\`bash bench/bvh.sh\` at $(git rev-parse --short HEAD), ${size}, OSMesa llvmpipe,"
  echo "median of ${frames} frames after the first; compile = \`shaderbake compile\` wall time."
  echo "$(nproc) cores, load average at start: $(cut -d' ' -f1-3 /proc/loadavg)."
  echo
  echo "| scene | target | mode | compile s | fragment bytes | compile+link ms | first frame ms | frame ms |"
  echo "|---|---|---|---|---|---|---|---|"
} >"$out"

for s in $scenes; do
  for t in $targets; do
    for mode in $modes; do
      name="$s-$mode"
      [ -f "$work/scenes/$name.json" ] || continue  # soup100k: tex only
      dir="$work/out/$name-$t"
      start=$(date +%s.%N)
      if ! "$sb" compile --scene "$work/scenes/$name.json" --target "$t" -o "$dir" \
        >"$work/log" 2>&1; then
        echo "| $s | $t | $mode | failed: $(head -c 200 "$work/log" | tr '\n|' '  ') | | | | |" >>"$out"
        continue
      fi
      compile_s=$(echo "$(date +%s.%N) - $start" | bc)
      bytes=$(stat -c %s "$dir/$name-$t.frag")
      host=$(case $t in *es) echo egl ;; *) echo osmesa ;; esac)
      read -r cl ff fr < <(timed_render "$sb" "$dir" --scene "$name" --host "$host" \
        --size "$size" --frames "$frames" -o "$work/$name-$t.png")
      printf '| %s | %s | %s | %.2f | %s | %s | %s | %s |\n' "$s" "$t" "$mode" "$compile_s" \
        "$bytes" "$cl" "$ff" "$fr" >>"$out"
    done
    # The renders against each other (max difference 0 expected between bvh and tex; flat
    # and bvh may differ by the driver's fusing, README).
    for pair in "flat bvh" "bvh tex"; do
      set -- $pair
      if [ -f "$work/$s-$1-$t.png" ] && [ -f "$work/$s-$2-$t.png" ]; then
        same=$("$sb" compare "$work/$s-$1-$t.png" "$work/$s-$2-$t.png" --threshold 0 2>&1 | tail -1)
        echo "| $s | $t | $1 vs $2 | $same | | | | |" >>"$out"
      fi
    done
  done
done
echo "wrote $out"
