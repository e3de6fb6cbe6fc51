// Program compilation, a fullscreen quad and context introspection over a GlApi table.
#ifndef SHADERBAKE_RUNTIME_GL_PROGRAM_H_
#define SHADERBAKE_RUNTIME_GL_PROGRAM_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "runtime/gl_api.h"

namespace sbrt {

struct CompileResult {
  bool ok = false;
  unsigned program = 0;  // 0 unless ok; the caller owns it (DeleteProgram).
  // Compile and link info logs, each under a "<stage> info log:" heading; kept on success too
  // because drivers report warnings (e.g. "used uninitialized") only there. Mesa's shader
  // cache skips compiling sources it has seen before and then logs nothing, so set
  // MESA_SHADER_CACHE_DISABLE=true before the first context when the warnings matter.
  std::string log;
  double compile_link_ms = 0;
};

// Compiles both stages and links them. attrib_locations are bound before linking so that
// GLSL 1.20 / ES 1.00 `attribute`s (which have no layout qualifiers) get fixed locations,
// e.g. {{"a_pos", 0}} to match FullscreenQuad.
CompileResult compile_program(const GlApi& gl, const std::string& vertex_src,
                              const std::string& fragment_src,
                              const std::vector<std::pair<std::string, int>>& attrib_locations);

// Two triangles covering clip space, as vec2 positions at attribute location 0. Uses a VAO when
// the context has them, since core profiles cannot draw without one. The GL objects belong to
// the context that was current at create(); call destroy() while it is current, or let the
// context's destruction free them.
class FullscreenQuad {
 public:
  static constexpr int kPositionLocation = 0;

  FullscreenQuad() = default;
  FullscreenQuad(const FullscreenQuad&) = delete;
  FullscreenQuad& operator=(const FullscreenQuad&) = delete;

  bool create(const GlApi& gl, std::string* error);
  // Draws with whatever program is in use; a no-op before create().
  void draw(const GlApi& gl) const;
  void destroy(const GlApi& gl);

  bool uses_vao() const { return vao_ != 0; }

 private:
  void bind_attributes(const GlApi& gl) const;

  unsigned vbo_ = 0;
  unsigned vao_ = 0;
};

// Reads the currently bound framebuffer as RGBA8 after glFinish, top row first (GL returns the
// bottom row first). Empty when the size is not positive or the read raised a GL error.
std::vector<uint8_t> read_framebuffer_rgba(const GlApi& gl, int width, int height);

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

// Describes the current context. Version fields stay 0 if its strings do not parse.
ContextInfo query_context(const GlApi& gl);

bool has_extension(const ContextInfo& info, std::string_view name);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_GL_PROGRAM_H_
