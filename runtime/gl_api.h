// A table of GL entry points shared by desktop GL (2.1..4.5, compat or core) and GLES 2.0/3.x.
//
// The runtime never links libGL/libGLESv2 directly: each host (OSMesa, EGL) hands its own
// get_proc function to load_gl_api(), so one binary can drive either kind of context.
#ifndef SHADERBAKE_RUNTIME_GL_API_H_
#define SHADERBAKE_RUNTIME_GL_API_H_

// glcorearb.h gives the PFNGL...PROC typedefs for every version including 1.0/1.1, and it can
// share a translation unit with <GL/gl.h> (pulled in by osmesa.h) and with <GLES2/gl2.h> /
// <GLES3/gl3.h>; the GLES tokens used here have the same values as the desktop ones.
#include <GL/glcorearb.h>

#include <string>
#include <string_view>

namespace sbrt {

// Both hosts' surface limit: far beyond any preview size, and keeps width * height * 4 well
// inside size_t and GLsizei. Sets *error and returns false outside 1..16384.
bool check_surface_size(int width, int height, std::string* error);

// Field names mirror the GL function names minus the "gl" prefix (glGetString -> GetString),
// rather than Google-style snake_case, so that call sites read like the GL specification.
struct GlApi {
  // Context queries.
  PFNGLGETSTRINGPROC GetString = nullptr;
  PFNGLGETSTRINGIPROC GetStringi = nullptr;  // Optional: null before GL 3.0 / GLES 3.0.
  PFNGLGETINTEGERVPROC GetIntegerv = nullptr;
  PFNGLGETERRORPROC GetError = nullptr;
  // Optional: null on desktop contexts below 4.1 without GL_ARB_ES2_compatibility.
  PFNGLGETSHADERPRECISIONFORMATPROC GetShaderPrecisionFormat = nullptr;

  // Shaders and programs.
  PFNGLCREATESHADERPROC CreateShader = nullptr;
  PFNGLSHADERSOURCEPROC ShaderSource = nullptr;
  PFNGLCOMPILESHADERPROC CompileShader = nullptr;
  PFNGLGETSHADERIVPROC GetShaderiv = nullptr;
  PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog = nullptr;
  PFNGLDELETESHADERPROC DeleteShader = nullptr;
  PFNGLCREATEPROGRAMPROC CreateProgram = nullptr;
  PFNGLATTACHSHADERPROC AttachShader = nullptr;
  PFNGLBINDATTRIBLOCATIONPROC BindAttribLocation = nullptr;
  PFNGLLINKPROGRAMPROC LinkProgram = nullptr;
  PFNGLGETPROGRAMIVPROC GetProgramiv = nullptr;
  PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog = nullptr;
  PFNGLUSEPROGRAMPROC UseProgram = nullptr;
  PFNGLDELETEPROGRAMPROC DeleteProgram = nullptr;
  PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation = nullptr;
  PFNGLGETACTIVEUNIFORMPROC GetActiveUniform = nullptr;
  PFNGLUNIFORM1IPROC Uniform1i = nullptr;
  PFNGLUNIFORM1FPROC Uniform1f = nullptr;
  PFNGLUNIFORM2FPROC Uniform2f = nullptr;
  PFNGLUNIFORM3FPROC Uniform3f = nullptr;
  PFNGLUNIFORM4FPROC Uniform4f = nullptr;

  // Vertex input and drawing.
  PFNGLGENBUFFERSPROC GenBuffers = nullptr;
  PFNGLBINDBUFFERPROC BindBuffer = nullptr;
  PFNGLBUFFERDATAPROC BufferData = nullptr;
  PFNGLDELETEBUFFERSPROC DeleteBuffers = nullptr;
  PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer = nullptr;
  PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray = nullptr;
  // Optional: null on GL 2.1 (unless GL_ARB_vertex_array_object) and on GLES 2.0.
  PFNGLGENVERTEXARRAYSPROC GenVertexArrays = nullptr;
  PFNGLBINDVERTEXARRAYPROC BindVertexArray = nullptr;
  PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays = nullptr;
  PFNGLDRAWARRAYSPROC DrawArrays = nullptr;
  PFNGLVIEWPORTPROC Viewport = nullptr;
  PFNGLCLEARPROC Clear = nullptr;
  PFNGLCLEARCOLORPROC ClearColor = nullptr;
  PFNGLFINISHPROC Finish = nullptr;
  PFNGLREADPIXELSPROC ReadPixels = nullptr;
  PFNGLPIXELSTOREIPROC PixelStorei = nullptr;

  // Textures.
  PFNGLGENTEXTURESPROC GenTextures = nullptr;
  PFNGLBINDTEXTUREPROC BindTexture = nullptr;
  PFNGLTEXIMAGE2DPROC TexImage2D = nullptr;
  PFNGLTEXPARAMETERIPROC TexParameteri = nullptr;
  PFNGLACTIVETEXTUREPROC ActiveTexture = nullptr;
  PFNGLDELETETEXTURESPROC DeleteTextures = nullptr;

  // Framebuffer objects (GL 3.0 / ARB_framebuffer_object / EXT_framebuffer_object / GLES 2.0).
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
  PFNGLFRAMEBUFFERTEXTURE2DPROC FramebufferTexture2D = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers = nullptr;
  PFNGLGENRENDERBUFFERSPROC GenRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC BindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer = nullptr;
  PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers = nullptr;
};

// Fills *api from get_proc (e.g. OSMesaGetProcAddress, eglGetProcAddress). Needs the target
// context to be current: loaders such as glvnd's return a non-null stub for any name, so the
// optional entry points are kept or nulled by asking the context for its version and
// extensions, which makes "null" mean "do not call" for callers. On failure *api is left all
// null and *error names the first missing required function (or why the context was unusable).
bool load_gl_api(GlApi* api, void* (*get_proc)(const char* name), std::string* error);

// Returns the oldest pending GL error (GL_NO_ERROR if none) and clears the rest, so a check
// after a group of calls is not confused by errors left over from earlier ones.
GLenum take_gl_errors(const GlApi& gl);

// Whole-word search of a space-separated list such as GL_EXTENSIONS or EGL_EXTENSIONS; a null
// list contains nothing.
bool in_extension_list(const char* list, std::string_view name);

// "GL_INVALID_OPERATION (0x0502)" and the like, for error strings.
std::string gl_error_string(GLenum code);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_GL_API_H_
