#!/usr/bin/env bash
# The consumer-project test: builds variants through shaderbake_add_variants() the way another
# project would, and checks that the build system reruns the tool exactly when it must.
#   run.sh find_package SOURCE_DIR BUILD_DIR WORK_DIR   install the tool, then find_package
#   run.sh add_subdirectory SOURCE_DIR BUILD_DIR WORK_DIR   add_subdirectory() on the sources
set -euo pipefail
mode=$1 src=$(realpath "$2") build=$(realpath "$3") work=$4
rm -rf "$work" && mkdir -p "$work" && work=$(realpath "$work")
fail() { echo "FAIL: $*" >&2; exit 1; }
# Compiles a build ran, from the build tool's output: one "shaderbake: compiling" line each.
compiles() { grep -c "shaderbake: compiling" "$1" || true; }

# The consumer's own copies of the scenes and the master, so edits here touch nothing else.
mkdir -p "$work/scenes"
cp "$src/variants/lite.json" "$src/variants/pro.json" "$work/scenes/"
cp -r "$src/shaders_src" "$work/shaders_src"
args=(-DSCENE_DIR="$work/scenes" -DSHADER_DIR="$work/shaders_src")

if [ "$mode" = find_package ]; then
  cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
  [ -x "$work/prefix/bin/shaderbake" ] || fail "install did not put bin/shaderbake in the prefix"
  [ -f "$work/prefix/share/shaderbake/shaders_src/tracer.frag" ] || fail "install left out the master shader"
  cmake -S "$src/tests/cmake_consumer" -B "$work/b" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
    "${args[@]}" > "$work/configure.log"
  buildcmd=(cmake --build "$work/b")
  targets=(glsl330 glsl100es)
else
  # This mode also builds the tool from source, so it keeps to one target to stay quick.
  targets=(glsl330)
  cmake -S "$src/tests/cmake_consumer" -B "$work/b" -G "Unix Makefiles" \
    -DSHADERBAKE_SOURCE_DIR="$src" -DCONSUMER_TARGETS=glsl330 "${args[@]}" > "$work/configure.log"
  buildcmd=(cmake --build "$work/b" -j 2)
fi
per_scene=${#targets[@]}

step() {  # step NAME EXPECTED_COMPILES
  "${buildcmd[@]}" > "$work/$1.log" 2>&1 || { cat "$work/$1.log"; fail "$1: the build failed"; }
  local n; n=$(compiles "$work/$1.log")
  echo "$1: $n variant compiles (expected $2)"
  [ "$n" -eq "$2" ] || { cat "$work/$1.log"; fail "$1: expected $2 variant compiles, saw $n"; }
}

step first-build $((2 * per_scene))
out="$work/b/shaders"
for v in "${targets[@]/#/lite-}" "${targets[@]/#/pro-}"; do
  [ -s "$out/$v.frag" ] && [ -s "$out/$v.vert" ] || fail "missing $v.frag/.vert"
  grep -q "\"name\": \"$v\"" "$out/manifest.json" || fail "manifest.json does not list $v"
done
ls "$out"/textures/*.png > /dev/null || fail "no textures written"

step no-op 0
if [ "$mode" = find_package ]; then
  grep -q "no work to do" "$work/no-op.log" || { cat "$work/no-op.log"; fail "no-op build did work"; }
fi

sleep 1  # file times must move forward for the build tool to see the edits below
touch "$work/scenes/lite.json"
step scene-edit "$per_scene"   # lite's variants only, pro untouched
# The files were touched, not changed: the function's default cache restores those variants.
cached=$(grep -c "(cached)" "$work/scene-edit.log" || true)
[ "$cached" -eq "$per_scene" ] || { cat "$work/scene-edit.log"; fail "scene-edit: $cached of $per_scene variants came from the cache"; }
touch "$work/shaders_src/intersect.glsl"
step include-edit $((2 * per_scene))  # an include every variant reads (known through the depfiles only)
step no-op-again 0

if [ "$mode" = find_package ]; then
  cmake --install "$work/b" --prefix "$work/consumer-prefix" > /dev/null
  dest="$work/consumer-prefix/share/consumer/shaders"
  [ -f "$dest/manifest.json" ] && [ -f "$dest/pro-glsl100es.frag" ] || fail "install() did not ship the variants"
  ls "$dest"/textures/*.png > /dev/null || fail "install() did not ship the textures"
  [ ! -e "$dest/.shaderbake" ] || fail "install() shipped the per-variant build state"
fi
echo "PASS ($mode)"
