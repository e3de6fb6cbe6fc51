#include "pipeline/pipeline.h"

#include "glsl/minify.h"
#include "pipeline/emit.h"
#include "pipeline/fixups.h"
#include "pipeline/optimize.h"
#include "pipeline/spirv_compile.h"
#include "runtime/clock.h"

namespace sb {
namespace {

// Adds the time from its construction to its end to out[name].
class StageTimer {
 public:
  StageTimer(std::map<std::string, double>& out, const char* name)
      : out_(out), name_(name), start_(sbrt::Clock::now()) {}
  ~StageTimer() { out_[name_] += sbrt::ms_since(start_); }

 private:
  std::map<std::string, double>& out_;
  const char* name_;
  sbrt::Clock::time_point start_;
};

// Runs glslang -> spirv-opt -> SPIRV-Cross -> fix-ups (-> the minifier) for one stage.
std::optional<std::string> compile_stage(const SourceText& source, Stage stage,
                                         const CompileOptions& options, int max_loop_trips,
                                         CompiledVariant& v, Diagnostics& diags) {
  SpirvCompileOptions spv;
  spv.unroll_scene_loops = unrolls_loops(options.target, options.opt);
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
    glsl = emit_glsl(*optimized, options.target, diags);
  }
  if (!glsl) return std::nullopt;
  std::optional<std::string> fixed;
  {
    StageTimer t(v.stage_ms, "fixups");
    fixed = apply_target_fixups(
        *glsl, {options.target, stage, max_loop_trips, options.force_mediump}, diags);
  }
  auto set = [&](const char* key, const std::string& text) {
    (stage == Stage::Vertex ? v.intermediates[key].vertex : v.intermediates[key].fragment) = text;
  };
  if (options.keep_intermediates) {
    set("1-baked.glsl", source.str());
    set("2-spirv.spvasm", disassemble_spirv(*module));
    set("3-optimized.spvasm", disassemble_spirv(*optimized));
    set("4-spirv-cross.glsl", *glsl);
  }
  if (!fixed || !options.minify) return fixed;
  if (options.keep_intermediates) set("5-unminified.glsl", *fixed);
  StageTimer t(v.stage_ms, "minify");
  const std::string file = std::string(target_info(options.target).name) + " " + stage_name(stage) +
                           " shader (fixed up)";
  auto minified = minify_glsl(*fixed, file, diags);
  if (!minified) return std::nullopt;
  return std::move(minified->text);
}

// validate_variant, or the record of a check that passed for the same texts (validate.h).
bool check_variant(const std::string& vertex, const std::string& fragment,
                   const CompileOptions& options, ValidationReport* report, Diagnostics& diags) {
  const ValidationOptions& vo = options.validation;
  const bool recorded = vo.driver && vo.records != nullptr;
  if (recorded) {
    const auto start = sbrt::Clock::now();
    if (auto logs = vo.records->load(options.target, vertex, fragment)) {
      report->driver_logs = std::move(*logs);
      report->reused = true;
      report->ms["reused"] = sbrt::ms_since(start);
      return true;
    }
  }
  if (!validate_variant(vertex, fragment, options.target, vo, report, diags)) return false;
  std::string error;
  if (recorded &&
      !vo.records->store(options.target, vertex, fragment, report->driver_logs, &error)) {
    diags.warning(SourceLoc{}, "cache not used: " + error);
  }
  return true;
}

}  // namespace

BakeOptions bake_options(const CompileOptions& options) {
  BakeOptions out{options.shader_dir};
  // Without constant arrays, tables become functions so that scene loops stay loops.
  out.table_functions = !target_info(options.target).constant_arrays;
  out.structured_groups = out.table_functions && options.opt == OptLevel::None;
  out.mediump = options.force_mediump;
  out.discard_nan = true;
  return out;
}

std::optional<CompiledVariant> compile_variant(const Scene& scene, const CompileOptions& options,
                                               Diagnostics& diags) {
  std::map<std::string, double> stage_ms;
  std::optional<BakedShader> baked;
  {
    StageTimer t(stage_ms, "bake");
    baked = bake_scene(scene, bake_options(options), diags);
  }
  if (!baked) return std::nullopt;
  auto v = compile_baked(std::move(*baked), options, diags);
  if (v) v->stage_ms.insert(stage_ms.begin(), stage_ms.end());
  return v;
}

std::optional<CompiledVariant> compile_baked(BakedShader baked, const CompileOptions& options,
                                             Diagnostics& diags) {
  CompiledVariant v;
  v.baked = std::move(baked);
  auto vertex = compile_stage(v.baked.vertex, Stage::Vertex, options, 0, v, diags);
  auto fragment =
      compile_stage(v.baked.fragment, Stage::Fragment, options, v.baked.max_loop_trips, v, diags);
  if (!vertex || !fragment) return std::nullopt;
  {
    StageTimer t(v.stage_ms, "validate");
    if (!check_variant(*vertex, *fragment, options, &v.validation, diags)) return std::nullopt;
  }
  for (const auto& [part, ms] : v.validation.ms) v.stage_ms["validate:" + part] = ms;
  v.vertex = std::move(*vertex);
  v.fragment = std::move(*fragment);
  return v;
}

std::vector<std::string> kept_features(const BakedShader& baked) {
  return baked.features.manifest_names();
}

}  // namespace sb
