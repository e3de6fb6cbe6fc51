#!/usr/bin/env bash
# The README's main command: installs what is missing, builds the tool, builds every shipped
# variant, renders previews of each scene and writes the report, all under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j "$(nproc)"
SB=build/tool/shaderbake
mkdir -p out/previews out/baked

"$SB" build -o out/variants --timings
for scene in lite pro; do
  "$SB" bake --scene "variants/$scene.json" -o "out/baked/$scene.frag"
  "$SB" render "out/baked/$scene.frag" --scene "variants/$scene.json" --size 800x600 \
    -o "out/previews/$scene-raw.png"
  for target in glsl120 glsl330 glsl100es glsl300es; do
    "$SB" render "out/variants/$scene-$target.frag" --vertex "out/variants/$scene-$target.vert" \
      --scene "variants/$scene.json" --size 800x600 -o "out/previews/$scene-$target.png"
    "$SB" compare "out/previews/$scene-raw.png" "out/previews/$scene-$target.png"
  done
done
bash bench/report.sh out
echo "done: variants in out/variants, previews in out/previews, report in out/report/report.md"
