#include "runtime/gl_api.h"

#include <cstdio>
#include <string_view>

#include "runtime/gl_version.h"
#include "runtime/limits.h"

namespace sbrt {

bool check_surface_size(int width, int height, std::string* error) {
  constexpr int kMaxSide = kMaxImageSide;
  if (width > 0 && height > 0 && width <= kMaxSide && height <= kMaxSide) return true;
  *error = "surface size " + std::to_string(width) + "x" + std::to_string(height) +
           " is outside 1.." + std::to_string(kMaxSide);
  return false;
}
namespace {

using GetProc = void* (*)(const char* name);

// Resolves entry points and remembers the first required one that is missing, so the loader
// can be written as a flat list of names without an early return after every line.
class Loader {
 public:
  explicit Loader(GetProc get_proc) : get_proc_(get_proc) {}

  // `fallback` is tried when `name` resolves to null; GL 2.1 drivers without
  // ARB_framebuffer_object only export the EXT-suffixed framebuffer functions.
  template <typename Fn>
  void required(Fn* slot, const char* name, const char* fallback = nullptr) {
    *slot = resolve<Fn>(name, fallback);
    if (*slot == nullptr && first_missing_.empty()) first_missing_ = name;
  }

  template <typename Fn>
  void optional(Fn* slot, const char* name) {
    *slot = resolve<Fn>(name, nullptr);
  }

  const std::string& first_missing() const { return first_missing_; }

 private:
  template <typename Fn>
  Fn resolve(const char* name, const char* fallback) const {
    void* p = get_proc_(name);
    if (p == nullptr && fallback != nullptr) p = get_proc_(fallback);
    // POSIX guarantees that object and function pointers convert losslessly (dlsym relies on
    // it), which is what every get_proc returning void* assumes.
    return reinterpret_cast<Fn>(p);
  }

  GetProc get_proc_;
  std::string first_missing_;
};

void load_queries(Loader& l, GlApi* gl) {
  l.required(&gl->GetString, "glGetString");
  l.required(&gl->GetIntegerv, "glGetIntegerv");
  l.required(&gl->GetError, "glGetError");
  l.optional(&gl->GetStringi, "glGetStringi");
  l.optional(&gl->GetShaderPrecisionFormat, "glGetShaderPrecisionFormat");
}

void load_shaders(Loader& l, GlApi* gl) {
  l.required(&gl->CreateShader, "glCreateShader");
  l.required(&gl->ShaderSource, "glShaderSource");
  l.required(&gl->CompileShader, "glCompileShader");
  l.required(&gl->GetShaderiv, "glGetShaderiv");
  l.required(&gl->GetShaderInfoLog, "glGetShaderInfoLog");
  l.required(&gl->DeleteShader, "glDeleteShader");
  l.required(&gl->CreateProgram, "glCreateProgram");
  l.required(&gl->AttachShader, "glAttachShader");
  l.required(&gl->BindAttribLocation, "glBindAttribLocation");
  l.required(&gl->LinkProgram, "glLinkProgram");
  l.required(&gl->GetProgramiv, "glGetProgramiv");
  l.required(&gl->GetProgramInfoLog, "glGetProgramInfoLog");
  l.required(&gl->UseProgram, "glUseProgram");
  l.required(&gl->DeleteProgram, "glDeleteProgram");
  l.required(&gl->GetUniformLocation, "glGetUniformLocation");
  l.required(&gl->GetActiveUniform, "glGetActiveUniform");
  l.required(&gl->Uniform1i, "glUniform1i");
  l.required(&gl->Uniform1f, "glUniform1f");
  l.required(&gl->Uniform2f, "glUniform2f");
  l.required(&gl->Uniform3f, "glUniform3f");
  l.required(&gl->Uniform4f, "glUniform4f");
}

void load_drawing(Loader& l, GlApi* gl) {
  l.required(&gl->GenBuffers, "glGenBuffers");
  l.required(&gl->BindBuffer, "glBindBuffer");
  l.required(&gl->BufferData, "glBufferData");
  l.required(&gl->DeleteBuffers, "glDeleteBuffers");
  l.required(&gl->VertexAttribPointer, "glVertexAttribPointer");
  l.required(&gl->EnableVertexAttribArray, "glEnableVertexAttribArray");
  l.optional(&gl->GenVertexArrays, "glGenVertexArrays");
  l.optional(&gl->BindVertexArray, "glBindVertexArray");
  l.optional(&gl->DeleteVertexArrays, "glDeleteVertexArrays");
  l.required(&gl->DrawArrays, "glDrawArrays");
  l.required(&gl->Viewport, "glViewport");
  l.required(&gl->Clear, "glClear");
  l.required(&gl->ClearColor, "glClearColor");
  l.required(&gl->Finish, "glFinish");
  l.required(&gl->ReadPixels, "glReadPixels");
  l.required(&gl->PixelStorei, "glPixelStorei");
}

void load_textures(Loader& l, GlApi* gl) {
  l.required(&gl->GenTextures, "glGenTextures");
  l.required(&gl->BindTexture, "glBindTexture");
  l.required(&gl->TexImage2D, "glTexImage2D");
  l.required(&gl->TexParameteri, "glTexParameteri");
  l.required(&gl->ActiveTexture, "glActiveTexture");
  l.required(&gl->DeleteTextures, "glDeleteTextures");
}

void load_framebuffers(Loader& l, GlApi* gl) {
  l.required(&gl->GenFramebuffers, "glGenFramebuffers", "glGenFramebuffersEXT");
  l.required(&gl->BindFramebuffer, "glBindFramebuffer", "glBindFramebufferEXT");
  l.required(&gl->FramebufferTexture2D, "glFramebufferTexture2D", "glFramebufferTexture2DEXT");
  l.required(&gl->CheckFramebufferStatus, "glCheckFramebufferStatus",
             "glCheckFramebufferStatusEXT");
  l.required(&gl->DeleteFramebuffers, "glDeleteFramebuffers", "glDeleteFramebuffersEXT");
  l.required(&gl->GenRenderbuffers, "glGenRenderbuffers", "glGenRenderbuffersEXT");
  l.required(&gl->BindRenderbuffer, "glBindRenderbuffer", "glBindRenderbufferEXT");
  l.required(&gl->RenderbufferStorage, "glRenderbufferStorage", "glRenderbufferStorageEXT");
  l.required(&gl->FramebufferRenderbuffer, "glFramebufferRenderbuffer",
             "glFramebufferRenderbufferEXT");
  l.required(&gl->DeleteRenderbuffers, "glDeleteRenderbuffers", "glDeleteRenderbuffersEXT");
}

// Desktop contexts below 3.0 may still offer VAOs and precision queries by extension. The
// legacy GL_EXTENSIONS string is only asked for in compatibility contexts, where it is valid.
void prune_desktop_optionals(const ContextInfo& info, GlApi* gl) {
  const char* ext = nullptr;
  if (!info.core_profile && !at_least(info, 3, 0)) {
    ext = reinterpret_cast<const char*>(gl->GetString(GL_EXTENSIONS));
  }
  // Mesa can report "2.1 (Core Profile)" under MESA_GL_VERSION_OVERRIDE; a core context
  // cannot draw without a VAO, so keep them whenever the profile says core.
  const bool vao = at_least(info, 3, 0) || info.core_profile ||
                   in_extension_list(ext, "GL_ARB_vertex_array_object");
  if (!vao) {
    gl->GenVertexArrays = nullptr;
    gl->BindVertexArray = nullptr;
    gl->DeleteVertexArrays = nullptr;
  }
  if (!at_least(info, 3, 0)) gl->GetStringi = nullptr;
  if (!at_least(info, 4, 1) && !in_extension_list(ext, "GL_ARB_ES2_compatibility")) {
    gl->GetShaderPrecisionFormat = nullptr;
  }
}

void prune_es_optionals(const ContextInfo& info, GlApi* gl) {
  if (info.major >= 3) return;
  // GLES 2.0 only has VAOs under the OES-suffixed names, which this table does not use.
  gl->GetStringi = nullptr;
  gl->GenVertexArrays = nullptr;
  gl->BindVertexArray = nullptr;
  gl->DeleteVertexArrays = nullptr;
}

const char* to_cstr(const GLubyte* s) {
  return s ? reinterpret_cast<const char*>(s) : "";
}

// Nulls the optional entry points the current context does not really provide.
bool prune_optionals(GlApi* gl, std::string* error) {
  const GLubyte* version = gl->GetString(GL_VERSION);
  if (version == nullptr) {
    *error = "no current GL context: glGetString(GL_VERSION) returned null";
    return false;
  }
  const char* glsl = to_cstr(gl->GetString(GL_SHADING_LANGUAGE_VERSION));
  ContextInfo info;
  if (!parse_gl_version(to_cstr(version), glsl, &info)) {
    *error = std::string("unrecognised context: GL_VERSION \"") + to_cstr(version) +
             "\", GL_SHADING_LANGUAGE_VERSION \"" + glsl + "\"";
    return false;
  }
  if (info.es) {
    prune_es_optionals(info, gl);
  } else {
    prune_desktop_optionals(info, gl);
  }
  return true;
}

}  // namespace

bool load_gl_api(GlApi* api, void* (*get_proc)(const char* name), std::string* error) {
  *api = GlApi{};
  if (get_proc == nullptr) {
    *error = "load_gl_api: get_proc is null";
    return false;
  }
  GlApi gl;
  Loader loader(get_proc);
  load_queries(loader, &gl);
  load_shaders(loader, &gl);
  load_drawing(loader, &gl);
  load_textures(loader, &gl);
  load_framebuffers(loader, &gl);
  if (!loader.first_missing().empty()) {
    *error = "missing required GL function " + loader.first_missing();
    return false;
  }
  if (!prune_optionals(&gl, error)) return false;
  *api = gl;
  return true;
}

bool in_extension_list(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

GLenum take_gl_errors(const GlApi& gl) {
  // Bounded because a lost context may report GL_CONTEXT_LOST forever.
  constexpr int kMaxErrors = 64;
  GLenum first = GL_NO_ERROR;
  for (int i = 0; i < kMaxErrors; ++i) {
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) break;
    if (first == GL_NO_ERROR) first = e;
  }
  return first;
}

std::string gl_error_string(GLenum code) {
  struct Named {
    GLenum code;
    const char* name;
  };
  static constexpr Named kNames[] = {
      {GL_NO_ERROR, "GL_NO_ERROR"},
      {GL_INVALID_ENUM, "GL_INVALID_ENUM"},
      {GL_INVALID_VALUE, "GL_INVALID_VALUE"},
      {GL_INVALID_OPERATION, "GL_INVALID_OPERATION"},
      {GL_INVALID_FRAMEBUFFER_OPERATION, "GL_INVALID_FRAMEBUFFER_OPERATION"},
      {GL_OUT_OF_MEMORY, "GL_OUT_OF_MEMORY"},
      {GL_STACK_OVERFLOW, "GL_STACK_OVERFLOW"},
      {GL_STACK_UNDERFLOW, "GL_STACK_UNDERFLOW"},
      {GL_CONTEXT_LOST, "GL_CONTEXT_LOST"},
  };
  const char* name = "unknown GL error";
  for (const Named& n : kNames) {
    if (n.code == code) name = n.name;
  }
  char hex[16] = {};
  std::snprintf(hex, sizeof(hex), "0x%04X", code);
  return std::string(name) + " (" + hex + ")";
}

}  // namespace sbrt
