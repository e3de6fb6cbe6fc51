#include "pipeline/emit.h"

#include <spirv_cross/spirv_glsl.hpp>

namespace sb {

std::optional<std::string> emit_glsl(const SpirvModule& module, Target target, Diagnostics& diags) {
  const TargetInfo& info = target_info(target);
  try {
    spirv_cross::CompilerGLSL compiler(module.words);
    spirv_cross::CompilerGLSL::Options options;
    options.version = static_cast<std::uint32_t>(info.version);
    options.es = info.es;
    options.vulkan_semantics = false;
    // GL_ARB_shading_language_420pack is not a GL 2.1 / 3.3 feature to rely on.
    options.enable_420pack_extension = false;
    // Phi temporaries would otherwise be declared without a value ("used uninitialized").
    options.force_zero_initialized_variables = true;
    // highp everywhere; the ES fix-up falls back to mediump where the host lacks it.
    options.fragment.default_float_precision = spirv_cross::CompilerGLSL::Options::Highp;
    options.fragment.default_int_precision = spirv_cross::CompilerGLSL::Options::Highp;
    options.separate_shader_objects = false;
    compiler.set_common_options(options);
    // Varyings are matched by name on GL 2.1 / ES 2.0: SPIRV-Cross keeps the source names.
    return compiler.compile();
  } catch (const std::exception& e) {
    diags.error({}, std::string("SPIRV-Cross (") + info.name + "): " + e.what());
    return std::nullopt;
  }
}

}  // namespace sb
