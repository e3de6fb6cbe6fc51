#!/usr/bin/env bash
# AMD's compiler (ACO, RADV's null device) on every shipped variant of lite and pro and on their
# raw baked masters, per family: `shaderbake gpustats` (tool/gpu). Static estimates of the
# Vulkan SPIR-V of each text as emitted, not measured frames.
# Usage: bench/gpustats.sh [OUT_DIR] [extra gpustats args, e.g. --family vega10,gfx1100]
set -euo pipefail
out=${1:-out/gpustats}
shift || true
SB=${SB:-build/tool/shaderbake}
mkdir -p "$out"
"$SB" build lite pro -o "$out/variants" >/dev/null
"$SB" gpustats "$out/variants" --scene variants/lite.json --scene variants/pro.json \
  --repeats 3 --json "$out/gpustats.json" "$@" | tee "$out/gpustats.md"
echo "wrote $out/gpustats.md, $out/gpustats.json"
