#include "runtime/gl_program.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <climits>

namespace sbrt {
namespace {

// Shader and program logs share one shape of API, so one reader serves both.
template <typename Getiv, typename GetLog>
std::string info_log(GLuint object, Getiv getiv, GetLog get_log) {
  GLint length = 0;
  getiv(object, GL_INFO_LOG_LENGTH, &length);
  if (length <= 0) return {};
  std::string log(static_cast<size_t>(length), '\0');
  GLsizei written = 0;
  get_log(object, length, &written, log.data());
  log.resize(static_cast<size_t>(std::clamp<GLsizei>(written, 0, length)));
  return log;
}

void append_log(std::string* all, const char* stage, std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  if (text.empty()) return;
  *all += std::string(stage) + " info log:\n" + text + "\n";
}

// Returns the shader, or 0 after appending why it failed to *log.
GLuint compile_stage(const GlApi& gl, GLenum type, const char* stage, const std::string& src,
                     std::string* log) {
  if (src.size() > static_cast<size_t>(INT_MAX)) {
    append_log(log, stage, "source is too large for glShaderSource");
    return 0;
  }
  const GLuint shader = gl.CreateShader(type);
  if (shader == 0) {
    append_log(log, stage, "glCreateShader failed: " + gl_error_string(take_gl_errors(gl)));
    return 0;
  }
  const GLchar* text = src.c_str();
  const GLint length = static_cast<GLint>(src.size());
  gl.ShaderSource(shader, 1, &text, &length);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  std::string text_log = info_log(shader, gl.GetShaderiv, gl.GetShaderInfoLog);
  if (ok != GL_TRUE && text_log.empty()) text_log = "compilation failed (the driver gave no log)";
  append_log(log, stage, std::move(text_log));
  if (ok == GL_TRUE) return shader;
  gl.DeleteShader(shader);
  return 0;
}

bool bind_attributes(const GlApi& gl, GLuint program,
                     const std::vector<std::pair<std::string, int>>& attrib_locations,
                     std::string* log) {
  for (const auto& [name, location] : attrib_locations) {
    if (location < 0) {
      append_log(log, "program link", "negative location for attribute " + name);
      return false;
    }
    gl.BindAttribLocation(program, static_cast<GLuint>(location), name.c_str());
  }
  return true;
}

// Returns the linked program, or 0 after appending why linking failed to *log.
GLuint link_stages(const GlApi& gl, GLuint vertex, GLuint fragment,
                   const std::vector<std::pair<std::string, int>>& attrib_locations,
                   std::string* log) {
  const GLuint program = gl.CreateProgram();
  if (program == 0) {
    append_log(log, "program link",
               "glCreateProgram failed: " + gl_error_string(take_gl_errors(gl)));
    return 0;
  }
  gl.AttachShader(program, vertex);
  gl.AttachShader(program, fragment);
  GLint ok = GL_FALSE;
  if (bind_attributes(gl, program, attrib_locations, log)) {
    gl.LinkProgram(program);
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    std::string text_log = info_log(program, gl.GetProgramiv, gl.GetProgramInfoLog);
    if (ok != GL_TRUE && text_log.empty()) text_log = "linking failed (the driver gave no log)";
    append_log(log, "program link", std::move(text_log));
  }
  if (ok == GL_TRUE) return program;
  gl.DeleteProgram(program);
  return 0;
}

}  // namespace

CompileResult compile_program(const GlApi& gl, const std::string& vertex_src,
                              const std::string& fragment_src,
                              const std::vector<std::pair<std::string, int>>& attrib_locations) {
  CompileResult result;
  const auto start = std::chrono::steady_clock::now();
  // Both stages are compiled even if the first fails, so one run reports every error.
  const GLuint vertex =
      compile_stage(gl, GL_VERTEX_SHADER, "vertex shader", vertex_src, &result.log);
  const GLuint fragment =
      compile_stage(gl, GL_FRAGMENT_SHADER, "fragment shader", fragment_src, &result.log);
  const auto compiled = std::chrono::steady_clock::now();
  if (vertex != 0 && fragment != 0) {
    result.program = link_stages(gl, vertex, fragment, attrib_locations, &result.log);
  }
  const auto linked = std::chrono::steady_clock::now();
  result.compile_ms = std::chrono::duration<double, std::milli>(compiled - start).count();
  result.link_ms = std::chrono::duration<double, std::milli>(linked - compiled).count();
  // Attached shaders live on inside the program; the rest are freed now.
  if (vertex != 0) gl.DeleteShader(vertex);
  if (fragment != 0) gl.DeleteShader(fragment);
  result.ok = result.program != 0;
  const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now() - start;
  result.compile_link_ms = elapsed.count();
  return result;
}

bool FullscreenQuad::create(const GlApi& gl, std::string* error) {
  if (vbo_ != 0) {
    *error = "FullscreenQuad::create called twice";
    return false;
  }
  static constexpr float kCorners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  take_gl_errors(gl);  // Errors from earlier calls are not this function's to report.
  gl.GenBuffers(1, &vbo_);
  if (vbo_ == 0) {
    *error = "glGenBuffers returned 0: " + gl_error_string(take_gl_errors(gl));
    return false;
  }
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof(kCorners), kCorners, GL_STATIC_DRAW);
  if (gl.GenVertexArrays != nullptr && gl.BindVertexArray != nullptr) {
    // A loader stub for a function the driver lacks leaves the name 0: draw without a VAO then.
    gl.GenVertexArrays(1, &vao_);
    if (vao_ != 0) {
      gl.BindVertexArray(vao_);
      bind_attributes(gl);
      gl.BindVertexArray(0);
    }
  }
  gl.BindBuffer(GL_ARRAY_BUFFER, 0);
  const GLenum err = take_gl_errors(gl);
  if (err == GL_NO_ERROR) return true;
  *error = "FullscreenQuad::create: " + gl_error_string(err);
  destroy(gl);
  return false;
}

void FullscreenQuad::bind_attributes(const GlApi& gl) const {
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl.VertexAttribPointer(kPositionLocation, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl.EnableVertexAttribArray(kPositionLocation);
}

void FullscreenQuad::draw(const GlApi& gl) const {
  if (vbo_ == 0) return;
  if (vao_ != 0) {
    gl.BindVertexArray(vao_);
    gl.DrawArrays(GL_TRIANGLES, 0, 6);
    // Unbound so later attribute calls by the caller cannot edit this VAO.
    gl.BindVertexArray(0);
    return;
  }
  // Without a VAO the attribute state is global, so it is set again on every draw.
  bind_attributes(gl);
  gl.DrawArrays(GL_TRIANGLES, 0, 6);
}

void FullscreenQuad::destroy(const GlApi& gl) {
  if (vao_ != 0 && gl.DeleteVertexArrays != nullptr) gl.DeleteVertexArrays(1, &vao_);
  if (vbo_ != 0) gl.DeleteBuffers(1, &vbo_);
  vao_ = 0;
  vbo_ = 0;
}

std::vector<uint8_t> read_framebuffer_rgba(const GlApi& gl, int width, int height) {
  if (width <= 0 || height <= 0) return {};
  const size_t row = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> pixels(row * static_cast<size_t>(height));
  take_gl_errors(gl);
  gl.Finish();
  // An alignment of 8 would pad odd-width rows, so pack tightly and restore the caller's value.
  GLint alignment = 4;
  gl.GetIntegerv(GL_PACK_ALIGNMENT, &alignment);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl.PixelStorei(GL_PACK_ALIGNMENT, alignment);
  if (take_gl_errors(gl) != GL_NO_ERROR) return {};
  uint8_t* data = pixels.data();
  for (size_t top = 0, bottom = static_cast<size_t>(height) - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(data + top * row, data + (top + 1) * row, data + bottom * row);
  }
  return pixels;
}

namespace {

std::string to_string(const GLubyte* s) {
  return s == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(s));
}

std::vector<std::string> split_extensions(const std::string& list) {
  std::vector<std::string> names;
  size_t begin = 0;
  while (begin < list.size()) {
    size_t end = list.find(' ', begin);
    if (end == std::string::npos) end = list.size();
    if (end > begin) names.push_back(list.substr(begin, end - begin));
    begin = end + 1;
  }
  return names;
}

std::vector<std::string> query_extensions(const GlApi& gl, const ContextInfo& info) {
  if (gl.GetStringi == nullptr) {
    // GL_EXTENSIONS through glGetString is an error in core profiles.
    if (info.core_profile) return {};
    return split_extensions(to_string(gl.GetString(GL_EXTENSIONS)));
  }
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  std::vector<std::string> names;
  for (GLint i = 0; i < count; ++i) {
    std::string name = to_string(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (!name.empty()) names.push_back(std::move(name));
  }
  return names;
}

bool query_core_profile(const GlApi& gl, const ContextInfo& info) {
  if (at_least(info, 3, 2)) {
    GLint mask = 0;
    gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    return (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  }
  // GL 3.1 has no profiles: it is core-like unless it keeps the deprecated features.
  if (at_least(info, 3, 1)) return !has_extension(info, "GL_ARB_compatibility");
  return info.core_profile;
}

void query_fragment_precision(const GlApi& gl, ContextInfo* info) {
  if (gl.GetShaderPrecisionFormat == nullptr) {
    info->fragment_highp = false;
    return;
  }
  GLint range[2] = {0, 0};
  GLint precision = 0;
  gl.GetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT, range, &precision);
  // GLES reports a zero precision (and range) for highp when the stage does not support it.
  info->fragment_highp = precision != 0;
  info->fragment_highp_bits = precision;
  info->fragment_highp_range = range[1];
  range[0] = range[1] = 0;
  precision = 0;
  gl.GetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_MEDIUM_FLOAT, range, &precision);
  info->fragment_mediump_bits = precision;
  info->fragment_mediump_range = range[1];
}

// GL 4.3 lists every #version it accepts; older contexts (and GLES) leave the list empty.
std::vector<std::string> query_glsl_versions(const GlApi& gl, const ContextInfo& info) {
  std::vector<std::string> versions;
  if (info.es || gl.GetStringi == nullptr || !at_least(info, 4, 3)) return versions;
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_SHADING_LANGUAGE_VERSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    std::string v = to_string(gl.GetStringi(GL_SHADING_LANGUAGE_VERSION, static_cast<GLuint>(i)));
    if (!v.empty()) versions.push_back(std::move(v));
  }
  return versions;
}

}  // namespace

ContextInfo query_context(const GlApi& gl) {
  ContextInfo info;
  info.version = to_string(gl.GetString(GL_VERSION));
  info.glsl_version = to_string(gl.GetString(GL_SHADING_LANGUAGE_VERSION));
  info.renderer = to_string(gl.GetString(GL_RENDERER));
  info.vendor = to_string(gl.GetString(GL_VENDOR));
  parse_gl_version(info.version, info.glsl_version, &info);
  info.extensions = query_extensions(gl, info);
  if (info.es) {
    query_fragment_precision(gl, &info);
  } else {
    info.core_profile = query_core_profile(gl, info);
    info.glsl_versions = query_glsl_versions(gl, info);
  }
  take_gl_errors(gl);  // Leave no error from these queries for the caller to trip over.
  return info;
}

}  // namespace sbrt
