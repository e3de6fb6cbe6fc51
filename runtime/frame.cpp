#include "runtime/frame.h"

#include <cmath>
#include <string>

namespace sbrt {
namespace {

void set_vec3(const GlApi& gl, unsigned program, const char* name, const glm::vec3& v) {
  int loc = gl.GetUniformLocation(program, name);
  if (loc >= 0) gl.Uniform3f(loc, v.x, v.y, v.z);
}

void set_float(const GlApi& gl, unsigned program, const char* name, float v) {
  int loc = gl.GetUniformLocation(program, name);
  if (loc >= 0) gl.Uniform1f(loc, v);
}

// The internal format of a float RGBA texture: sized (GL 3.0, ARB_texture_float, ES 3.0)
// except on OpenGL ES 2.0, whose OES_texture_float takes the unsized RGBA.
GLint float_internal_format(const GlApi& gl) {
  const auto* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  const std::string v = version ? version : "";
  return v.rfind("OpenGL ES 2.", 0) == 0 ? GL_RGBA : GL_RGBA32F;
}

}  // namespace

std::vector<unsigned> upload_textures(const GlApi& gl, unsigned program,
                                      const std::vector<TextureUpload>& textures) {
  std::vector<unsigned> names(textures.size(), 0);
  if (textures.empty()) return names;
  gl.GenTextures(static_cast<int>(names.size()), names.data());
  gl.UseProgram(program);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t i = 0; i < textures.size(); ++i) {
    const TextureUpload& t = textures[i];
    const int unit = t.unit >= 0 ? t.unit : static_cast<int>(i);
    gl.ActiveTexture(GL_TEXTURE0 + static_cast<unsigned>(unit));
    gl.BindTexture(GL_TEXTURE_2D, names[i]);
    // GL's first row is the bottom one; the shaders' v runs from the image top, so upload
    // as is and let v = 0 address row 0.
    const GLint filter = t.data ? GL_NEAREST : GL_LINEAR;
    const GLint wrap = t.data ? GL_CLAMP_TO_EDGE : GL_REPEAT;
    if (t.data) {
      gl.TexImage2D(GL_TEXTURE_2D, 0, float_internal_format(gl), t.width, t.height, 0, GL_RGBA,
                    GL_FLOAT, t.data);
    } else {
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    t.rgba);
    }
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    int loc = gl.GetUniformLocation(program, t.uniform.c_str());
    if (loc >= 0) gl.Uniform1i(loc, unit);
  }
  gl.ActiveTexture(GL_TEXTURE0);
  return names;
}

void delete_textures(const GlApi& gl, const std::vector<unsigned>& names) {
  if (!names.empty()) gl.DeleteTextures(static_cast<int>(names.size()), names.data());
}

void apply_frame(const GlApi& gl, unsigned program, const FrameState& state) {
  set_vec3(gl, program, "u_eye", state.camera.eye);
  set_vec3(gl, program, "u_forward", state.camera.forward);
  set_vec3(gl, program, "u_right", state.camera.right);
  set_vec3(gl, program, "u_up", state.camera.up);
  set_float(gl, program, "u_focal", state.camera.focal);
  set_float(gl, program, "u_aspect", state.aspect);
  set_float(gl, program, "u_time", state.time);
  for (const auto& [name, value] : state.settings) {
    int loc = gl.GetUniformLocation(program, name.c_str());
    if (loc >= 0) gl.Uniform1i(loc, value);
  }
}

double phase_time(double t, double period) {
  if (!(period > 0.0) || !std::isfinite(t)) return t;
  double r = t - period * std::floor(t / period);
  return r >= period || r < 0.0 ? 0.0 : r;
}

}  // namespace sbrt
