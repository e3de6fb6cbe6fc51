#include "pipeline/spirv_compile.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>

#include "core/source_map.h"

namespace sb {

void initialize_glslang() {
  static std::once_flag once;
  std::call_once(once, [] {
    glslang::InitializeProcess();
    std::atexit([] { glslang::FinalizeProcess(); });
  });
}

std::optional<SpirvModule> compile_to_spirv(const SourceText& source, Stage stage,
                                            const SpirvCompileOptions& options,
                                            Diagnostics& diags) {
  initialize_glslang();
  EShLanguage lang = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(lang);
  std::string text = source.str();
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  // The preamble is a separate string, so line numbers of the baked text stay as they are.
  std::string preamble = options.unroll_scene_loops
                             ? "#extension GL_EXT_control_flow_attributes : require\n"
                               "#define SB_UNROLL [[unroll]]\n"
                             : "";
  shader.setPreamble(preamble.c_str());
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientOpenGL, 450);
  shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  shader.setAutoMapLocations(true);
  shader.setAutoMapBindings(true);
  auto messages = static_cast<EShMessages>(EShMsgSpvRules);
  if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
    if (!add_compiler_log(shader.getInfoLog(), source, diags, "glslang: ")) {
      diags.error({}, std::string("glslang: ") + shader.getInfoLog());
    }
    return std::nullopt;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages) || !program.mapIO()) {
    diags.error({}, std::string("glslang link: ") + program.getInfoLog());
    return std::nullopt;
  }
  SpirvModule module;
  glslang::SpvOptions spv_options;
  spv_options.generateDebugInfo = false;
  spv_options.disableOptimizer = true;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(lang), module.words, &logger, &spv_options);
  std::string messages_text = logger.getAllMessages();
  if (!messages_text.empty()) diags.warning({}, "glslang: " + messages_text);
  return module;
}

}  // namespace sb
