// One scene through every check the generated suite makes:
//  - each target's optimised variant against the master it was compiled from (the raw baked
//    master; for GLSL ES 1.00 its bake with the tables as functions), same driver (OSMesa,
//    llvmpipe), every frame: owed bit-identity, a maximum difference of 0; except GLSL ES
//    1.00, whose pipeline must unroll loops: another shape of the code, bounded as below;
//  - every target at the other optimisation levels, the same (or one of them, rotated);
//  - other shapes of the same master (the bounding volume hierarchy against the flat loops,
//    the table functions against the arrays): identical with `precise` on every local, and
//    within a measured bound without it (the driver fuses multiply-adds by the code's shape);
//  - the ES variants under EGL GLES against the same variant under OSMesa, the same llvmpipe
//    (both hosts draw into an FBO: runtime/hosts/render_target.h): owed bit-identity;
//  - glsl330 under softpipe (another rasteriser and shader compiler, in a child process)
//    against the same variant under llvmpipe, at each view and time: a measured bound;
//  - the raw master against the float64 reference: measured and reported.
// A frame is one view at one time with one combination of the live settings.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"
#include "pipeline/target.h"
#include "render/render.h"
#include "scene/scene.h"

namespace sb::gen {

enum class Owed {
  Identical,    // the same program semantics on the same driver: max difference 0
  DriverShape,  // another shape of the same arithmetic (the BVH, GLSL ES 1.00's table functions)
                // on the same driver, which may fuse multiply-adds differently: a stated bound
  OtherDriver,  // the same variant on another implementation (softpipe): a stated bound
  Measured,     // reported only
};

struct Comparison {
  std::string what;   // "glsl330 vs raw (OSMesa)"
  std::string frame;  // "view v0 t=0 cfg_depth=1"
  Owed owed = Owed::Identical;
  ImageDiff diff;            // threshold 2/255
  double share_changed = 0;  // the share of pixels differing at all (threshold 0)
  Image expected, actual;    // kept only for failures
};

struct CheckOptions {
  int width = 40;
  int height = 30;
  std::filesystem::path shader_dir;
  bool egl = true;        // the ES variants under EGL GLES too
  bool reference = true;  // the float64 reference
  // The targets at the --opt levels other than the default (other_level_jobs()): all of them,
  // or, when false and level_job >= 0, the one numbered level_job (modulo their count), so that
  // a suite can rotate them over its seeds.
  bool opt_levels = true;
  int level_job = -1;
  // softpipe against llvmpipe as well, when set: this shaderbake executable renders in a child
  // process (Mesa reads GALLIUM_DRIVER once, when it loads) the scene file's text below.
  std::filesystem::path softpipe_cli;
  std::string scene_text;
  // Only the comparison with this name (Comparison::what), when not empty: for shrinking.
  std::string only;
};

struct SceneReport {
  std::string error;  // why the scene could not be checked (bake, compile or render failed)
  int frames = 0;
  std::vector<Comparison> comparisons;
  std::string acceleration;  // what the baker chose: "bvh" or "flat"
};

// The frames a scene is judged on: every view (at most three), time 0 and, when something
// moves, time 1.7; the scene's settings and, per live setting, one other value.
std::vector<FrameSpec> scene_frames(const Scene& scene, std::vector<std::string>* labels);

SceneReport check_scene(const Scene& scene, const CheckOptions& options);

// Every target at every --opt level other than the default, level by level.
std::vector<std::pair<Target, OptLevel>> other_level_jobs();

// The bounds a comparison is held to; the shape bound is measured by bench/gensuite.sh and
// stated in docs/fidelity.md (tests/gensuite/check.cpp says where the figure comes from).
bool within_bound(const Comparison& c);

// The share of a frame's pixels another shape of the same code may change at all (by any
// amount): within_bound's DriverShape arm.
inline constexpr double kShapeChangedShare = 0.5;

// Writes a failing comparison's images (expected, actual, diff) as PNGs into dir; returns the
// paths written, one per line, for a failure message.
std::string write_failure_images(const Comparison& c, const std::filesystem::path& dir,
                                 const std::string& stem);

}  // namespace sb::gen
