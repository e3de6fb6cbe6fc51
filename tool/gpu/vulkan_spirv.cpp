#include "gpu/vulkan_spirv.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <regex>

#include "pipeline/spirv_compile.h"

namespace sb {
namespace {

// The text after "#version " on the first #version line, or "" when there is none.
std::string version_of(const std::string& text, size_t* line_end) {
  static const std::regex kVersion(R"(^[ \t]*#[ \t]*version[ \t]+([^\r\n]*?)[ \t]*$)",
                                   std::regex::multiline);
  std::smatch m;
  if (!std::regex_search(text, m, kVersion)) return "";
  *line_end = static_cast<size_t>(m.position(0) + m.length(0));
  return m[1].str();
}

std::string replace_words(std::string text, const char* word, const char* with) {
  return std::regex_replace(text, std::regex(std::string("\\b") + word + "\\b"), with);
}

// `text` with its #version line replaced by `version` and the GLSL 1.x words of the header's
// mapping substituted; `extra` goes on the line after #version.
std::string reversion(const std::string& text, bool legacy, bool fragment,
                      const std::string& version, const std::string& extra) {
  size_t end = 0;
  version_of(text, &end);
  size_t start = text.rfind('\n', end == 0 ? 0 : end - 1);
  start = start == std::string::npos ? 0 : start + 1;
  std::string body = text.substr(end);
  if (legacy) {
    body = replace_words(body, "attribute", "in");
    body = replace_words(body, "varying", fragment ? "in" : "out");
    body = std::regex_replace(body, std::regex(R"(\btexture2D[ \t]*\()"), "texture(");
    body = replace_words(body, "gl_FragColor", "sb_FragColor");
  }
  if (!body.empty() && body[0] == '\n') body.erase(0, 1);
  return text.substr(0, start) + "#version " + version + "\n" + extra + body;
}

}  // namespace

std::optional<GlslForVulkan> map_for_vulkan(const std::string& vertex, const std::string& fragment,
                                            Diagnostics& diags) {
  size_t end = 0;
  std::string v = version_of(fragment, &end);
  if (version_of(vertex, &end) != v) {
    diags.error({}, "the vertex and fragment shaders carry different #version lines");
    return std::nullopt;
  }
  GlslForVulkan out{vertex, fragment, v, ""};
  if (v == "330" || v == "450" || v == "310 es" || v == "320 es") return out;
  bool legacy = v == "120" || v == "100";
  if (!legacy && v != "300 es") {
    diags.error({}, "#version " + (v.empty() ? std::string("(none)") : v) +
                        ": not one the Vulkan mapping knows (120, 330, 450, 100, 300 es)");
    return std::nullopt;
  }
  std::string to = v == "120" ? "330" : "310 es";
  std::string frag_out = !legacy      ? ""
                         : v == "100" ? "layout(location = 0) out highp vec4 sb_FragColor;\n"
                                      : "layout(location = 0) out vec4 sb_FragColor;\n";
  out.vertex = reversion(vertex, legacy, false, to, "");
  out.fragment = reversion(fragment, legacy, true, to, frag_out);
  out.mapping = "#version " + v + " -> " + to +
                (legacy ? " (attribute/varying -> in/out, texture2D -> texture, gl_FragColor -> "
                          "out vec4)"
                        : "");
  return out;
}

std::optional<GpuProgramSpirv> compile_vulkan_spirv(const GlslForVulkan& program,
                                                    const std::string& name, Diagnostics& diags) {
  initialize_glslang();
  glslang::TShader vs(EShLangVertex), fs(EShLangFragment);
  const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  const std::string* texts[2] = {&program.vertex, &program.fragment};
  glslang::TShader* shaders[2] = {&vs, &fs};
  const EShLanguage langs[2] = {EShLangVertex, EShLangFragment};
  for (int i = 0; i < 2; ++i) {
    const char* strings[] = {texts[i]->c_str()};
    glslang::TShader& s = *shaders[i];
    s.setStrings(strings, 1);
    s.setEnvInput(glslang::EShSourceGlsl, langs[i], glslang::EShClientVulkan, 100);
    s.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    s.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    s.setEnvInputVulkanRulesRelaxed();
    s.setAutoMapBindings(true);
    s.setAutoMapLocations(true);
    if (!s.parse(GetDefaultResources(), 100, false, messages)) {
      diags.error({}, name + ": glslang (Vulkan rules) rejected the " +
                          (i == 0 ? "vertex" : "fragment") + " shader:\n" + s.getInfoLog());
      return std::nullopt;
    }
  }
  glslang::TProgram linked;
  linked.addShader(&vs);
  linked.addShader(&fs);
  if (!linked.link(messages) || !linked.mapIO()) {
    diags.error({}, name + ": glslang link (Vulkan rules): " + linked.getInfoLog());
    return std::nullopt;
  }
  GpuProgramSpirv out;
  glslang::SpvOptions options;
  options.disableOptimizer = true;
  glslang::GlslangToSpv(*linked.getIntermediate(EShLangVertex), out.vertex, &options);
  glslang::GlslangToSpv(*linked.getIntermediate(EShLangFragment), out.fragment, &options);
  return out;
}

}  // namespace sb
