#!/usr/bin/env bash
# The field self-test on every native host this machine has, merged: bench/field.sh SHADERBAKE OUT
# builds lite and pro with reference images, runs `shaderbake selftest` on OSMesa llvmpipe (GL 4.5
# and, capped, 2.1), softpipe, EGL GLES 3.2 and 2.0 and zink on lavapipe (through EGL), and
# writes OUT/records/*.json and OUT/report/{report.md,index.html} (`report --field --field-only`).
set -euo pipefail
SB=${1:?shaderbake}
OUT=${2:?output folder}
rm -rf "$OUT/variants" "$OUT/records" "$OUT/report"
mkdir -p "$OUT/records"
"$SB" build -o "$OUT/variants" -j 2 --references
st() { local name=$1; shift; env "$@" "$SB" selftest "$OUT/variants" "${ARGS[@]}" -o "$OUT/records/$name.json"; }
ARGS=(--frames 5); st llvmpipe-gl45
ARGS=(--frames 5); st llvmpipe-gl21 MESA_GL_VERSION_OVERRIDE=2.1 MESA_GLSL_VERSION_OVERRIDE=120
ARGS=(--host egl --frames 5); st llvmpipe-gles32
ARGS=(--host egl --frames 5); st llvmpipe-gles20 MESA_GLES_VERSION_OVERRIDE=2.0
ARGS=(--frames 1); st softpipe GALLIUM_DRIVER=softpipe
mkdir -p "$OUT/xdg" && chmod 700 "$OUT/xdg"
ARGS=(--host egl --frames 3)
st zink-lavapipe GALLIUM_DRIVER=zink LIBGL_ALWAYS_SOFTWARE=1 XDG_RUNTIME_DIR="$OUT/xdg" ||
  echo "zink: no record"
rm -rf "$OUT/xdg"
"$SB" report --field "$OUT/records" --field-only -o "$OUT/report"
