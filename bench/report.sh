#!/usr/bin/env bash
# A first report: per-variant stage times and sizes from the build, and the render times of the
# previews. Usage: bench/report.sh OUT_DIR (as left by scripts/main.sh).
set -euo pipefail
out=${1:-out}
SB=build/tool/shaderbake
mkdir -p "$out/report"
{
  echo "# shaderbake report"
  echo
  echo "Machine: $(nproc) cores, $(uname -m); $(glxinfo -B 2>/dev/null | grep 'OpenGL version' || echo 'Mesa (OSMesa llvmpipe)')"
  echo
  echo "## Build (\`shaderbake build -j $(nproc) --timings\`)"
  echo
  echo '```'
  "$SB" build -o "$out/report/variants" --timings
  echo '```'
  echo
  echo "## Output sizes"
  echo
  echo "| file | bytes | lines |"
  echo "|---|---|---|"
  for f in "$out"/baked/*.frag "$out"/variants/*.frag; do
    echo "| $(basename "$f") | $(wc -c <"$f") | $(wc -l <"$f") |"
  done
  echo
  echo "## Renders under OSMesa at 800x600 (raw baked master vs each variant)"
  echo
  echo '```'
  for scene in lite pro; do
    for v in raw glsl120 glsl330 glsl100es glsl300es; do
      if [ "$v" = raw ]; then frag="$out/baked/$scene.frag"; vert=();
      else frag="$out/variants/$scene-$v.frag"; vert=(--vertex "$out/variants/$scene-$v.vert"); fi
      echo "$scene $v: $(MESA_SHADER_CACHE_DISABLE=true "$SB" render "$frag" "${vert[@]}" --scene "variants/$scene.json" --size 800x600 --frames 5 -o "$out/report/$scene-$v.png" | sed 's/.*: //')"
    done
  done
  echo '```'
} > "$out/report/report.md"
echo "wrote $out/report/report.md"
