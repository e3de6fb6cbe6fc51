#include "pipeline/pipeline.h"

#include <chrono>

#include "pipeline/emit.h"
#include "pipeline/fixups.h"
#include "pipeline/optimize.h"
#include "pipeline/spirv_compile.h"

namespace sb {
namespace {

using Clock = std::chrono::steady_clock;

class StageTimer {
 public:
  StageTimer(std::map<std::string, double>& out, const char* name)
      : out_(out), name_(name), start_(Clock::now()) {}
  ~StageTimer() {
    out_[name_] += std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

 private:
  std::map<std::string, double>& out_;
  const char* name_;
  Clock::time_point start_;
};

// Runs glslang -> spirv-opt -> SPIRV-Cross -> fix-ups for one stage.
std::optional<std::string> compile_stage(const SourceText& source, Stage stage,
                                         const CompileOptions& options, int max_loop_trips,
                                         CompiledVariant& v, Diagnostics& diags) {
  const char* label = stage_name(stage);
  SpirvCompileOptions spv;
  spv.unroll_scene_loops = options.target == Target::Glsl100es;
  std::optional<SpirvModule> module;
  {
    StageTimer t(v.stage_ms, "glslang");
    module = compile_to_spirv(source, stage, spv, diags);
  }
  if (!module) return std::nullopt;
  std::optional<SpirvModule> optimized;
  {
    StageTimer t(v.stage_ms, "spirv-opt");
    optimized = optimize_spirv(*module, options.target, options.opt, diags);
  }
  if (!optimized) return std::nullopt;
  std::optional<std::string> glsl;
  {
    StageTimer t(v.stage_ms, "spirv-cross");
    glsl = emit_glsl(*optimized, options.target, stage, diags);
  }
  if (!glsl) return std::nullopt;
  std::optional<std::string> fixed;
  {
    StageTimer t(v.stage_ms, "fixups");
    fixed = apply_target_fixups(
        *glsl, {options.target, stage, max_loop_trips, options.force_mediump}, diags);
  }
  if (options.keep_intermediates) {
    auto set = [&](const char* key, const std::string& text) {
      (stage == Stage::Vertex ? v.intermediates[key].vertex : v.intermediates[key].fragment) = text;
    };
    set("1-baked.glsl", source.str());
    set("2-spirv.spvasm", disassemble_spirv(*module));
    set("3-optimized.spvasm", disassemble_spirv(*optimized));
    set("4-spirv-cross.glsl", *glsl);
  }
  (void)label;
  return fixed;
}

}  // namespace

BakeOptions bake_options(const CompileOptions& options) {
  BakeOptions out{options.shader_dir};
  // GLSL ES 1.00 has no constant arrays: tables become functions so scene loops stay loops.
  out.table_functions = options.target == Target::Glsl100es;
  out.mediump = options.force_mediump;
  return out;
}

std::optional<CompiledVariant> compile_variant(const Scene& scene, const CompileOptions& options,
                                               Diagnostics& diags) {
  CompiledVariant v;
  std::optional<BakedShader> baked;
  {
    StageTimer t(v.stage_ms, "bake");
    baked = bake_scene(scene, bake_options(options), diags);
  }
  if (!baked) return std::nullopt;
  v.baked = std::move(*baked);
  auto vertex = compile_stage(v.baked.vertex, Stage::Vertex, options, 0, v, diags);
  auto fragment =
      compile_stage(v.baked.fragment, Stage::Fragment, options, v.baked.max_loop_trips, v, diags);
  if (!vertex || !fragment) return std::nullopt;
  {
    StageTimer t(v.stage_ms, "validate");
    if (!validate_variant(*vertex, *fragment, options.target, options.validation, &v.validation,
                          diags)) {
      return std::nullopt;
    }
  }
  v.vertex = std::move(*vertex);
  v.fragment = std::move(*fragment);
  return v;
}

std::vector<std::string> kept_features(const BakedShader& baked) {
  static const std::pair<const char*, const char*> kNames[] = {
      {"SB_HAS_SPHERES", "spheres"},     {"SB_HAS_MOVING", "moving_objects"},
      {"SB_HAS_PLANES", "planes"},       {"SB_HAS_DISCS", "discs"},
      {"SB_HAS_TRIANGLES", "triangles"}, {"SB_HAS_TORUS", "torus"},
      {"SB_HAS_TEXTURES", "textures"},   {"SB_HAS_NORMAL_MAPS", "normal_maps"},
      {"SB_HAS_SKY_TEXTURE", "skybox"},  {"SB_HAS_GLASS", "glass"},
      {"SB_HAS_METAL", "metal"},         {"SB_HAS_GLOW", "glow"},
      {"SB_SHADOWS", "shadows"}};
  std::vector<std::string> out;
  for (const auto& [flag, name] : kNames) {
    auto it = baked.features.find(flag);
    if (it != baked.features.end() && it->second) out.push_back(name);
  }
  return out;
}

}  // namespace sb
