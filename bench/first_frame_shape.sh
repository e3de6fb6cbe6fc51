#!/usr/bin/env bash
# What in the shader's shape drives the time to first frame: each scene as it is and
# with one feature pinned off (shadows, glow, normal maps), raw
# baked master against the glsl330 variant, both drawn the same way (`shaderbake render FILE
# --scene S`: the scene's textures generated before the clock starts, then compile + link +
# upload + first draw), median of REPS fresh processes, MESA_SHADER_CACHE_DISABLE=true.
# Prints a Markdown table. Usage:
#   bash bench/first_frame_shape.sh [TOOL] [REPS] [SCENES]   (default build/tool/shaderbake 3 "lite pro")
set -euo pipefail
source "$(dirname "$0")/lib.sh"  # cd to the root; $tool, $work
reps=${2:-3}
scenes=${3:-lite pro}
export MESA_SHADER_CACHE_DISABLE=true

# shape SCENE NAME [SETTING]: a copy of variants/SCENE.json with SETTING pinned to false.
shape() {
  python3 - "$1" "$2" "${3:-}" "$work" <<'EOF'
import json, sys
scene, name, setting, work = sys.argv[1:]
doc = json.load(open(f"variants/{scene}.json"))
if setting:
    doc["settings"][setting] = {"value": False, "mode": "pinned"}
doc.pop("$schema", None)
json.dump(doc, open(f"{work}/{scene}-{name}.json", "w"), indent=1)
EOF
}

source bench/render_times.sh

# first_frame FRAG SCENE [VERT]: "compile+link first-frame" medians over REPS processes.
first_frame() {
  local frag=$1 scene=$2 vert=${3:-} cl ff _fr
  read -r cl ff _fr < <(timed_medians "$reps" "$tool" "$frag" --scene "$scene" \
    ${vert:+--vertex "$vert"} --size 200x150 -o "$work/out.png")
  echo "$cl $ff"
}

echo "| scene | shape | raw bytes | glsl330 bytes | raw compile+link ms | raw first frame ms | glsl330 compile+link ms | glsl330 first frame ms | × raw |"
echo "|---|---|---|---|---|---|---|---|---|"
for scene in $scenes; do
  for spec in "as-is:" "no-shadows:shadows" "no-glow:glow" "no-normal-maps:normal_maps"; do
    name=${spec%%:*}
    setting=${spec#*:}
    if [ -n "$setting" ] && ! python3 -c "import json,sys; sys.exit(0 if '$setting' in json.load(open('variants/$scene.json'))['settings'] else 1)"; then
      continue
    fi
    shape "$scene" "$name" "$setting"
    s="$work/$scene-$name.json"
    "$tool" bake --scene "$s" -o "$work/raw.frag" >/dev/null
    rm -rf "$work/v"
    "$tool" compile --scene "$s" --target glsl330 -o "$work/v" --no-driver-check >/dev/null
    frag=$(ls "$work"/v/*.frag)
    vert=$(ls "$work"/v/*.vert)
    read -r raw_cl raw_ff < <(first_frame "$work/raw.frag" "$s")
    read -r opt_cl opt_ff < <(first_frame "$frag" "$s" "$vert")
    ratio=$(awk -v a="$opt_ff" -v b="$raw_ff" 'BEGIN {printf "%.2f", a / b}')
    echo "| $scene | $name | $(wc -c < "$work/raw.frag") | $(wc -c < "$frag") | $raw_cl | $raw_ff | $opt_cl | $opt_ff | ×$ratio |"
  done
done
