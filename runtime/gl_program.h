// Program compilation, a fullscreen quad and context introspection over a GlApi table.
#ifndef SHADERBAKE_RUNTIME_GL_PROGRAM_H_
#define SHADERBAKE_RUNTIME_GL_PROGRAM_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/gl_version.h"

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
  double compile_ms = 0, link_ms = 0;  // the parts: both stages' glCompileShader; glLinkProgram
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

// Describes the current context. Version fields stay 0 if its strings do not parse.
ContextInfo query_context(const GlApi& gl);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_GL_PROGRAM_H_
