// The context's version and capabilities (ContextInfo) and the parser of the driver's version
// strings: what the GL loader prunes its optional entry points by and what variant selection
// compares a variant's needs with.
#ifndef SHADERBAKE_RUNTIME_GL_VERSION_H_
#define SHADERBAKE_RUNTIME_GL_VERSION_H_

#include <string>
#include <string_view>
#include <vector>

namespace sbrt {

struct ContextInfo {
  bool es = false;
  int major = 0, minor = 0;
  // As in a #version directive: "1.20" -> 1, 20 and "OpenGL ES GLSL ES 1.0" -> 1, 0.
  int glsl_major = 0, glsl_minor = 0;
  std::string version, glsl_version, renderer, vendor;
  bool core_profile = false;
  std::vector<std::string> extensions;
  // GL_SHADING_LANGUAGE_VERSION by index (GL 4.3+ only; empty otherwise), e.g. "450 core",
  // "120", "300 es": the #version lines the context accepts, where the driver says so.
  std::vector<std::string> glsl_versions;
  bool fragment_highp = true;  // GLES only: false when fragment shaders lack highp float.
  // glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT / GL_MEDIUM_FLOAT) on GLES:
  // mantissa bits (0 = not supported) and log2 of the range; 0 when not queried.
  int fragment_highp_bits = 0, fragment_highp_range = 0;
  int fragment_mediump_bits = 0, fragment_mediump_range = 0;
};

// Parses driver strings such as "4.6.0 NVIDIA 580.95", "3.3 (Core Profile) Mesa 22.3.6",
// "OpenGL ES 3.2 Mesa 22.3.6", "WebGL 1.0 (...)" and "4.60 NVIDIA", "OpenGL ES GLSL ES 3.20",
// "WebGL GLSL ES 1.0 (...)". Sets es, major, minor, glsl_major, glsl_minor and core_profile
// (from a "(Core Profile)" hint only); leaves *out untouched and returns false when either
// string is unrecognised or names a context without shaders (OpenGL ES-CM/ES-CL 1.x).
bool parse_gl_version(std::string_view gl_version, std::string_view glsl_version, ContextInfo* out);

// True when the context's version is major.minor or later.
bool at_least(const ContextInfo& info, int major, int minor);

bool has_extension(const ContextInfo& info, std::string_view name);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_GL_VERSION_H_
