#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the whole suite twice,
# in a normal build and in an AddressSanitizer/UndefinedBehaviorSanitizer build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
# The web tests' npm packages (playwright-core, pngjs), as tests/web/package-lock.json pins them.
[ -d tests/web/node_modules ] || (cd tests/web && npm ci --no-audit --no-fund)
jobs=$(nproc)
# ccache (when installed) shares objects between this tree's two builds and with other clones
# of the repository on this machine: paths are hashed relative to the checkout.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

# Optimised (-O2 -g) with the sanitizers: the float64 reference and the report's sweeps are
# CPU-bound C++ that an -O0 build would slow past the tests' timeouts.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADERBAKE_SANITIZE=ON
cmake --build build-asan -j "$jobs"
# Leak checking is off: Mesa's llvmpipe JIT keeps process-lifetime allocations that LSan
# reports; ASan's memory errors and UBSan stay fatal. The consumer-project tests (label cmake)
# check the build system, not memory safety, and ran in the normal build above; so do the
# Chromium rendering tests (label browser), whose server web.serve checks here. Of the
# generated scenes the first ten seeds run here (tests/gensuite/gensuite_test.cpp).
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE 'cmake|browser' -E 'MoreSeeds/'

# The libFuzzer targets (fuzz/), so that the campaign of bench/fuzz.sh stays runnable: built with
# clang-14 (-fsanitize=fuzzer,address,undefined) in a tree of their own, then each run for 5 s
# from its committed seeds. A finding (a crash, a sanitizer report, a leak) fails the suite.
FUZZ_BUILD_DIR="$PWD/build-fuzz-ci" FUZZ_CHECK=1 bash bench/fuzz.sh 5
