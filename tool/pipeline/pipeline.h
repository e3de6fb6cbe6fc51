// One variant, start to end: bake -> glslang -> spirv-opt -> SPIRV-Cross -> fix-ups ->
// (minify) -> validation. Each stage takes the previous stage's result; nothing is written here.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "pipeline/bake.h"
#include "pipeline/target.h"
#include "pipeline/validate.h"
#include "scene/scene.h"

namespace sb {

struct CompileOptions {
  Target target = Target::Glsl330;
  OptLevel opt = kDefaultOptLevel;
  std::filesystem::path shader_dir;
  ValidationOptions validation;
  bool keep_intermediates = false;  // for --dump
  bool force_mediump = false;       // ES fragment shaders: mediump even where highp exists
  bool minify = false;              // --minify: the smallest equivalent text (minify.h)
};

struct StageOutput {
  std::string vertex;
  std::string fragment;
};

struct CompiledVariant {
  std::string vertex;  // final target GLSL
  std::string fragment;
  BakedShader baked;
  std::map<std::string, double> stage_ms;  // "bake", "glslang", "spirv-opt", "spirv-cross", ...
  std::map<std::string, StageOutput> intermediates;  // when keep_intermediates
  ValidationReport validation;
};

// How compile_variant bakes the scene for these options.
BakeOptions bake_options(const CompileOptions& options);

std::optional<CompiledVariant> compile_variant(const Scene& scene, const CompileOptions& options,
                                               Diagnostics& diags);
// The stages after the bake, for a scene baked with bake_options(options).
std::optional<CompiledVariant> compile_baked(BakedShader baked, const CompileOptions& options,
                                             Diagnostics& diags);

// The named feature flags a variant kept ("torus", "shadows", ...), for the manifest.
std::vector<std::string> kept_features(const BakedShader& baked);

}  // namespace sb
