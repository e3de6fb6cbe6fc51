#!/usr/bin/env bash
# The mutation bench (issue 31): each mutant below is one deliberate bug in the master shader or
# the tool, applied with perl on a scratch copy of the committed tree (a detached git worktree
# under /tmp, built once), the tests that should notice it built and run (a ctest -R regex, not
# the whole suite), and the copy restored. A mutant is killed when some test fails; the table
# (bench/results/mutants.md, or $SB_MUTANTS_OUT, rewritten after each mutant) says which. Before
# any mutant the same tests must pass unmutated, so that a kill means the mutant, not a test
# that fails anyway.
#
#   nice bash bench/mutants.sh            # every mutant (a scratch build, then minutes each)
#   nice bash bench/mutants.sh NAME...    # only these
#   SB_MUTANTS_JOBS=2 (build and ctest -j), SB_MUTANTS_KEEP=1 (keep the scratch copy)
#   SB_MUTANTS_TREE=DIR: mutate DIR in place instead (a clean clone whose build/ is configured
#   and built, e.g. the one `.ci/run` leaves), skipping the scratch build; each file is restored
set -euo pipefail
SRC="$(cd "$(dirname "$0")/.." && pwd)"
OUT="${SB_MUTANTS_OUT:-$SRC/bench/results/mutants.md}"
JOBS="${SB_MUTANTS_JOBS:-2}"
SCRATCH="$(mktemp -d /tmp/sb-mutants.XXXXXX)"
TREE="${SB_MUTANTS_TREE:-$SCRATCH/src}"
TARGETS="shaderbake shaderbake_tests shaderbake_gensuite_tests shaderbake_stability"

cleanup() {
  if [ "${SB_MUTANTS_KEEP:-0}" = 1 ]; then echo "kept $SCRATCH"; return; fi
  [ -n "${SB_MUTANTS_TREE:-}" ] || git -C "$SRC" worktree remove --force "$TREE" >/dev/null 2>&1 || true
  rm -rf "$SCRATCH"
}
trap cleanup EXIT

# name @@ file @@ perl substitution (perl -0pi -e) @@ ctest -R regex @@ what the bug is
MUTANTS=(
"bvh-torus-scale@@shaders_src/bvh.glsl@@s/\n *c\.hit\.scale = sb_torus_scale\(radii\);[^\n]*//@@Regression.*bvh_@@the BVH's torus hit loses its offset scale (Hit.scale = sb_torus_scale)"
"margin-ignores-origin@@shaders_src/scene.glsl@@s/SB_EPS_REL \* max\(best_t, origin_scale\)/SB_EPS_REL * best_t/@@CoincidentSurfaces\.@@the coincidence margin ignores the ray origin, in the shader only (flat loops)"
"bvh-margin-ignores-origin@@shaders_src/bvh.glsl@@s/return SB_EPS_REL \* max\(hit_t, origin_scale\);/return SB_EPS_REL * hit_t;/@@CoincidentSurfaces\.@@the BVH's coincidence margin ignores the ray origin (shader only)"
"nan-guard-y-only@@shaders_src/tracer.frag@@s/any\(notEqual\(color, color\)\)/color.y != color.y/@@AColourThatIsNotANumber@@the NaN guard tests only .y"
"max-lights-3@@tool/core/limits.h@@s/kMaxLights = 16;/kMaxLights = 3;/@@DocumentedLimits\.@@kMaxLights 16 -> 3"
"cache-key-drops-mediump@@tool/build/cache.cpp@@s/\(options\.force_mediump \? \"1\" : \"0\"\)/std::string(\"0\")/@@CacheKey\.|CacheTest\.@@the cache key leaves out --precision mediump"
"cache-key-drops-driver-check@@tool/build/cache.cpp@@s/\(options\.validation\.driver \? \"1\" : \"0\"\)/std::string(\"1\")/@@CacheKey\.@@the cache key leaves out --no-driver-check"
"cache-key-drops-build-ids@@tool/build/cache.cpp@@s/\n *dl_iterate_phdr\(append_build_ids, &ids\);//@@CacheKey\.@@the tool identity holds no build-ids"
"cache-key-drops-opt@@tool/build/cache.cpp@@s/\" opt \" \+ std::string\(opt_level_name\(options\.opt\)\)/std::string(\" opt\")/@@CacheKey\.|CacheTest\.@@the cache key leaves out --opt"
"texture-side-16384@@tool/core/limits.h@@s/kMaxTextureSide = 8192;/kMaxTextureSide = 16384;/@@DocumentedLimits\.@@textures may be 16384 a side"
"include-depth-64@@tool/core/limits.h@@s/kMaxIncludeDepth = 32;/kMaxIncludeDepth = 64;/@@DocumentedLimits\.@@#include may nest 64 deep"
"data-texture-rows-4096@@tool/core/limits.h@@s/kMaxDataTextureRows = 2048;/kMaxDataTextureRows = 4096;/@@DocumentedLimits\.@@a data texture may have 4096 rows"
"png-side-32768@@runtime/limits.h@@s/kMaxImageSide = 16384;/kMaxImageSide = 32768;/@@DocumentedLimits\.@@a PNG may be 32768 a side"
"fixup-mediump-ignored@@tool/pipeline/fixups.cpp@@s/precision_fallback\(lines, ctx\.force_mediump\)/precision_fallback(lines, false)/@@GoldenFlavoursTest|Mediump|mediump|CompileTest\.|GlslOutput@@the ES fix-up ignores --precision mediump"
"fixup-keeps-fragdata@@tool/pipeline/fixups.cpp@@s/replace_all\(text, \"gl_FragData\[0\]\", \"gl_FragColor\"\);//@@GoldenVariantsTest|CompileTest\.|GlslOutput@@glsl120 and glsl100es keep gl_FragData[0]"
"bvh-walk-inverted@@shaders_src/bvh.glsl@@s/node = sb_bvh_next\(node, n, hit\);/node = sb_bvh_next(node, n, !hit);/@@Regression.*bvh_|BvhTest\.@@the BVH walk descends into the boxes it misses"
"bvh-box-no-margin@@shaders_src/bvh.glsl@@s/c\.hit\.t \+ sb_bvh_margin\(c\.hit\.t, origin_scale\)\)/c.hit.t)/@@CoincidentSurfaces\.|Regression.*bvh_@@a box just beyond the best hit is skipped, though it may hold an earlier object within the margin"
"reference-ignores-origin@@tool/reference/reference.cpp@@s/kEpsRel \* std::max\(best_t, origin_scale\)/kEpsRel * best_t/@@CoincidentSurfaces\.|Reference\.@@the float64 reference's coincidence margin ignores the ray origin"
"reference-no-shadows@@tool/reference/reference.cpp@@s/if \(s_\.shadows && occluded/if (false \&\& occluded/@@Reference\.|AnalyticShading\.@@the float64 reference draws no shadows"
"offset-rel-doubled@@shaders_src/common.glsl@@s/const float SB_EPS_REL = 3\.814697265625e-06;/const float SB_EPS_REL = 7.62939453125e-06;/@@StabilityOffset\.@@secondary rays leave from 2^-17 instead of 2^-18 of the hit's lengths (highp)"
"torus-cap-2-7@@shaders_src/torus.glsl@@s/1024\.0 \* radii\.y\)/2048.0 * radii.y)/@@StabilityOffset\.@@a thin torus's offset capped at 2^-7 r instead of 2^-8 r"
"image-diff-threshold@@tool/core/image.cpp@@s/if \(pixel_max > threshold\) \+\+d\.pixels_over;/if (pixel_max > threshold + 1) ++d.pixels_over;/@@CompareImages\.|ImageTest\.@@compare_images counts a pixel over the threshold only one step later"
)

build() { nice cmake --build "$TREE/build" -j "$JOBS" --target $TARGETS >"$SCRATCH/build.log" 2>&1; }

# Runs ctest on a regex; prints the failing tests, comma-separated; status 0 when all passed.
run_tests() {
  local regex="$1" log="$SCRATCH/ctest.log"
  if nice ctest --test-dir "$TREE/build" -R "$regex" -j "$JOBS" --timeout 900 --output-on-failure >"$log" 2>&1; then
    grep -q "tests passed" "$log" || { echo "(no test matched)"; return 0; }
    return 0
  fi
  sed -n '/The following tests FAILED:/,$p' "$log" | grep -E '^\s+[0-9]+ - ' |
    sed -E 's/^\s+[0-9]+ - ([^ ]+).*/\1/' | head -5 | paste -sd, -
  return 1
}

export CCACHE_BASEDIR="$TREE" CCACHE_NOHASHDIR=true
if [ -n "${SB_MUTANTS_TREE:-}" ]; then
  [ -z "$(git -C "$TREE" status --porcelain --untracked-files=no)" ] ||
    { echo "$TREE has changes: SB_MUTANTS_TREE must be a clean checkout"; exit 1; }
  COMMIT="$(git -C "$TREE" rev-parse --short HEAD)"
  echo "mutating $TREE in place, at $COMMIT"
else
  COMMIT="$(git -C "$SRC" rev-parse --short HEAD)"  # the copy's commit, whatever HEAD does later
  echo "scratch copy of $COMMIT in $TREE"
  git -C "$SRC" worktree add --detach "$TREE" HEAD >/dev/null
  cmake -S "$TREE" -B "$TREE/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$SCRATCH/cmake.log"
fi
build || { tail -30 "$SCRATCH/build.log"; exit 1; }

selected=("$@")
picked=()
for m in "${MUTANTS[@]}"; do
  name="${m%%@@*}"
  if [ ${#selected[@]} -gt 0 ] && ! printf '%s\n' "${selected[@]}" | grep -qx "$name"; then continue; fi
  picked+=("$m")
done

# The table is rewritten after every mutant, so a run cut short still leaves its rows.
rows=()
killed=0 total=0
write_table() {
  {
    echo "# Mutation bench (bench/mutants.sh)"
    echo
    echo "\`nice bash bench/mutants.sh ${selected[*]}\` at $COMMIT, started $STARTED,"
    echo "$(nproc) cores: **$killed of $total killed** (of ${#picked[@]} picked). Each mutant is one perl"
    echo "substitution on a scratch copy (the script lists them), then the tests of its regex;"
    echo "killed by: the first failing tests."
    echo
    echo "| Mutant | The bug | File | Result | Killed by | s |"
    echo "|---|---|---|---|---|---|"
    printf '%s\n' "${rows[@]}"
  } >"$OUT"
}
STARTED="$(date -u '+%Y-%m-%d %H:%M UTC')"

# One baseline for every regex at once: the tests must pass unmutated.
union=""
for m in "${picked[@]}"; do
  r="${m#*@@}" r="${r#*@@}" r="${r#*@@}"
  union="${union:+$union|}${r%%@@*}"
done
if ! baseline=$(run_tests "$union"); then
  echo "the tests fail unmutated: $baseline"
  grep -E -B2 -A12 'Failure|FAILED|Timeout' "$SCRATCH/ctest.log" | tail -60
  rows+=("| (baseline) | the tests, unmutated | | **fail**: $baseline | | |")
  write_table
  exit 1
fi

for m in "${picked[@]}"; do
  name="${m%%@@*}" r="${m#*@@}"
  file="${r%%@@*}" r="${r#*@@}"
  expr="${r%%@@*}" r="${r#*@@}"
  regex="${r%%@@*}" what="${r#*@@}"
  total=$((total + 1))
  start=$(date +%s)
  echo "== $name: $what"
  perl -0pi -e "$expr" "$TREE/$file"
  if git -C "$TREE" diff --quiet -- "$file"; then
    rows+=("| $name | $what | \`$file\` | not applied (the pattern matches nothing) | | |")
    write_table
    continue
  fi
  # The next mutant's build also rebuilds this one's file, restored.
  if ! build; then
    git -C "$TREE" checkout -q -- "$file"
    rows+=("| $name | $what | \`$file\` | does not build | | |")
    write_table
    continue
  fi
  if failed=$(run_tests "$regex"); then
    result="**survived**"
    failed="(\`$regex\` passed)"
  else
    result="killed"
    killed=$((killed + 1))
  fi
  git -C "$TREE" checkout -q -- "$file"
  secs=$(($(date +%s) - start))
  echo "   $result by $failed (${secs} s)"
  rows+=("| $name | $what | \`$file\` | $result | $failed | $secs |")
  write_table
done
echo "$killed of $total killed; table in $OUT"
