#include "pipeline/validate.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <cstdlib>
#include <memory>

#include "pipeline/spirv_compile.h"
#include "runtime/clock.h"
#include "runtime/gl_program.h"
#include "runtime/hosts/host_factory.h"

namespace sb {
namespace {

// GLSL ES 1.00 Appendix A, as glslang's resource limits: only constant-bound inductive
// loops, no while/do, and arrays indexed only by constant-index expressions.
TBuiltInResource appendix_a_limits() {
  TBuiltInResource r = *GetDefaultResources();
  r.limits.nonInductiveForLoops = false;
  r.limits.whileLoops = false;
  r.limits.doWhileLoops = false;
  r.limits.generalUniformIndexing = false;
  r.limits.generalAttributeMatrixVectorIndexing = false;
  r.limits.generalVaryingIndexing = false;
  r.limits.generalSamplerIndexing = false;
  r.limits.generalVariableIndexing = false;
  r.limits.generalConstantMatrixVectorIndexing = false;
  return r;
}

bool parse_stage(glslang::TShader& shader, const std::string& text, const TBuiltInResource& res,
                 const char* label, Diagnostics& diags) {
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  if (shader.parse(&res, 100, false, EShMsgDefault)) return true;
  diags.error({}, std::string("glslang rejected the emitted ") + label + " shader:\n" +
                      shader.getInfoLog());
  return false;
}

// Mesa's shader cache would hand back an earlier compile with an empty info log, hiding the
// warnings checked below; it must be off before the first context of the process.
const bool kCacheDisabled = [] { return setenv("MESA_SHADER_CACHE_DISABLE", "true", 0) == 0; }();

// Mesa is called from several build threads at once: each check makes its own context,
// current on its own thread only (GL's current context is per thread), and gallium's screens
// are shared safely between contexts (CompileTest.BuildIsByteIdenticalWhateverTheJobCount
// checks the matrix on four threads against a one-thread build).
bool check_driver_log(const std::string& log, const char* host, Diagnostics& diags) {
  if (log.find("used uninitialized") != std::string::npos) {
    diags.error({}, std::string(host) + ": the driver reports an uninitialised value:\n" + log);
    return false;
  }
  return true;
}

bool compile_on(const sbrt::GlApi& gl, const std::string& vertex, const std::string& fragment,
                const char* host, ValidationReport* report, Diagnostics& diags) {
  auto result = sbrt::compile_program(gl, vertex, fragment, {{"a_pos", 0}});
  if (!result.ok) {
    diags.error({}, std::string(host) + " rejected the variant:\n" + result.log);
    return false;
  }
  if (report && !result.log.empty()) report->driver_logs += std::string(host) + ":\n" + result.log;
  gl.DeleteProgram(result.program);
  return check_driver_log(result.log, host, diags);
}

// Each target on the host kind that loads it (runtime/variant_select.cpp never gives an ES
// variant to desktop GL, nor a desktop one to ES): desktop targets on OSMesa, ES targets on a
// GLES context of their version through EGL.
bool validate_with_driver(const std::string& vertex, const std::string& fragment, Target target,
                          ValidationReport* report, Diagnostics& diags) {
  std::string error;
  const TargetInfo& info = target_info(target);
  const sbrt::HostKind kind = !info.es              ? sbrt::HostKind::Osmesa
                              : info.api_major == 2 ? sbrt::HostKind::EglGles2
                                                    : sbrt::HostKind::EglGles3;
  auto host = sbrt::create_host({.kind = kind}, &error);
  if (!host) {
    diags.error({}, error);
    return false;
  }
  return compile_on(host->gl(), vertex, fragment, info.es ? "Mesa (EGL GLES)" : "Mesa (OSMesa)",
                    report, diags);
}

}  // namespace

bool validate_with_glslang(const std::string& vertex, const std::string& fragment, Target target,
                           Diagnostics& diags) {
  initialize_glslang();
  TBuiltInResource res =
      target_info(target).appendix_a_limits ? appendix_a_limits() : *GetDefaultResources();
  glslang::TShader vs(EShLangVertex), fs(EShLangFragment);
  if (!parse_stage(vs, vertex, res, "vertex", diags) ||
      !parse_stage(fs, fragment, res, "fragment", diags)) {
    return false;
  }
  glslang::TProgram program;
  program.addShader(&vs);
  program.addShader(&fs);
  if (!program.link(EShMsgDefault)) {
    diags.error({},
                std::string("glslang could not link the emitted stages:\n") + program.getInfoLog());
    return false;
  }
  return true;
}

bool validate_variant(const std::string& vertex, const std::string& fragment, Target target,
                      const ValidationOptions& options, ValidationReport* report,
                      Diagnostics& diags) {
  auto start = sbrt::Clock::now();
  if (!validate_with_glslang(vertex, fragment, target, diags)) return false;
  if (report) report->ms["glslang"] = sbrt::ms_since(start);
  if (!options.driver) return true;
  start = sbrt::Clock::now();
  bool ok = validate_with_driver(vertex, fragment, target, report, diags);
  if (report) report->ms["mesa"] = sbrt::ms_since(start);
  return ok;
}

}  // namespace sb
