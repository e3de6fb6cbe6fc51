#!/usr/bin/env bash
# Installs what the build, the tests and the main job need, from Debian 12's packages only.
# Does nothing when everything is already there.
set -euo pipefail

# libvulkan-dev and mesa-vulkan-drivers: `shaderbake gpustats` and its test run AMD's compiler
# (ACO) on RADV's null device (tool/gpu); without them that test fails rather than skips.
PACKAGES=(
  build-essential cmake ninja-build pkg-config git python3
  glslang-dev glslang-tools spirv-tools libspirv-cross-c-shared-dev spirv-cross
  libglm-dev libosmesa6-dev libegl-dev libegl1-mesa-dev libgles-dev libgl-dev
  nlohmann-json3-dev libstb-dev libpng-dev libcli11-dev googletest libgtest-dev libbenchmark-dev
  libssl-dev libsdl2-dev xvfb ccache
  libcpp-httplib-dev chromium
  libcurl4-openssl-dev nginx
  libvulkan-dev mesa-vulkan-drivers
  clang-14 libclang-rt-14-dev
)

# Node.js runs the web tests (playwright-core drives Debian's chromium); Debian's own when the
# machine has none.
command -v npm >/dev/null 2>&1 || PACKAGES+=(nodejs npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The manifest JSON Schema check (tests/unit/runtime/runtime_manifest_test.cpp) validates with
# ajv, pinned in tests/data/runtime/package-lock.json; without it that check skips, and fails
# under CI=true (tests/unit/required_tool.h), as the tests needing glslangValidator or Xvfb do.
RUNTIME_NPM_DIR="$(cd "$(dirname "$0")/.." && pwd)/tests/data/runtime"
if command -v npm >/dev/null 2>&1 && [ ! -d "$RUNTIME_NPM_DIR/node_modules/ajv" ]; then
  (cd "$RUNTIME_NPM_DIR" && npm ci --no-audit --no-fund --silent)
fi
