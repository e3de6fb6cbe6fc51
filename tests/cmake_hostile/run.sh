#!/usr/bin/env bash
# tests/cmake_hostile: run.sh SOURCE_DIR SHADERBAKE_EXE WORK_DIR
set -euo pipefail
src=$1 exe=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
shaders="$work/sh#a\$rp dir"
cp -r "$src/shaders_src" "$shaders"
cat >"$work/t.json" <<'JSON'
{"name": "t", "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
 "materials": {"m": {"type": "diffuse"}}, "lights": [{"position": [0, 5, 0]}],
 "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}]}
JSON
cmake -S "$src/tests/cmake_hostile" -B "$work/build" -G Ninja -DSHADERBAKE_EXE="$exe" \
  -DSHADERBAKE_SOURCE_DIR="$src" -DSCENE="$work/t.json" -DSHADER_DIR="$shaders" \
  -DCMAKE_INSTALL_PREFIX="$work/prefix" >/dev/null
ninja -C "$work/build" >/dev/null
# A build with nothing changed runs nothing (the depfile named the includes under the odd
# folder so that Ninja finds them all).
out=$(ninja -C "$work/build")
if ! grep -q "no work to do" <<<"$out"; then
  echo "FAIL: a no-op build ran commands:"; echo "$out"; ninja -C "$work/build" -d explain -n; exit 1
fi
sleep 0.05
touch "$shaders/tracer.frag"  # an include: only the depfile names it
out=$(ninja -C "$work/build")
if ! grep -q "compiling t-glsl330" <<<"$out"; then
  echo "FAIL: editing an include did not rebuild:"; echo "$out"; exit 1
fi
# A killed write's temporary in the variant directory is not installed.
stale="$work/build/odd/.t-glsl330.frag.tmp.somehost.12345.0123456789abcdef"
echo "half a shader" >"$stale"
cmake --install "$work/build" >/dev/null
[ -f "$work/prefix/share/odd/manifest.json" ] || { echo "FAIL: nothing installed"; exit 1; }
if find "$work/prefix" -name '*.tmp.*' | grep -q .; then
  echo "FAIL: a temporary was installed:"; find "$work/prefix"; exit 1
fi
echo "ok"
