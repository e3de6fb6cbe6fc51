// What a bake takes (BakeOptions) and gives (BakedShader): the types bake.h's bake_scene() and
// the baker's rooms (scene_baker.h) share.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"
#include "pipeline/features.h"
#include "pipeline/preprocess.h"

namespace sb {

struct UniformInfo {
  std::string name;
  std::string type;  // GLSL type: "vec3", "float", "int", "bool", "sampler2D"
  std::string role;  // "camera", "time", "setting", "texture"
};

struct SamplerBinding {
  std::string uniform;  // "t_earth"
  std::string texture;  // the scene's texture name
  int unit = 0;
};

struct BakedShader {
  SourceText fragment;  // #version 450, OpenGL semantics
  SourceText vertex;
  FeatureSet features;
  std::vector<UniformInfo> uniforms;  // both stages, in binding order
  std::vector<SamplerBinding> samplers;
  std::vector<std::string> live_settings;
  int max_depth = 8;       // the deepest ray level the shader can trace
  int trace_steps = 8;     // the trace loop's constant bound
  int max_loop_trips = 8;  // the largest bound of a loop that is never unrolled
  // How the shader finds hits ("bvh" or "flat", the scene's "acceleration" resolved) and the
  // size of the hierarchy it walks (0 when flat).
  std::string acceleration = "flat";
  int bvh_nodes = 0;
  // The tables as rows of a float texture (the scene's "geometry" resolved to "texture");
  // empty when they are constants in the code.
  DataTexture data;
};

struct BakeOptions {
  std::filesystem::path shader_dir;  // holds tracer.frag, quad.vert and their includes
  // Each table NAME is read through `T NAME_at(int i)`. Normally that returns a constant
  // array's element; with table_functions it is a balanced tree of comparisons over the rows'
  // constants instead, for targets without constant arrays (GLSL ES 1.00): the scene loops
  // then stay loops (SB_SCENE_LOOP is not unrolled) rather than one copy per object.
  bool table_functions = false;
  // With table_functions, the table of sphere groups (mat4 rows, read in the shadow loop) is a
  // structured tree, each `if` with its `else` and a return in every leaf, instead of a chain
  // that falls through to the next rows (bake_tables.cpp says why). Set at --opt none only:
  // the other levels inline the lookups, where spirv-opt's merge of the returns left a loop
  // with `continue` and phi copies that GLSL ES 1.00 cannot take.
  bool structured_groups = false;
  // The variant computes in mediump only (compile --precision mediump): sets the flag SB_MEDIUMP,
  // so that the master's precision-dependent constants (the secondary-ray offsets) follow.
  bool mediump = false;
  // Sets the flag SB_DISCARD_NAN: main() discards a pixel whose colour is not a number, so a
  // numerical failure leaves it as cleared. compile sets it for every variant; a raw bake
  // keeps the master as written. On llvmpipe it also halves the machine code the first draw
  // generates: llvmpipe builds a second, whole-tile copy of every fragment shader that cannot
  // discard (bench/results/first_frame_experiments.md).
  bool discard_nan = false;
};

}  // namespace sb
