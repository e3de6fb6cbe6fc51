#include "runtime/hosts/egl_host.h"

// Keeps <EGL/eglplatform.h> from including Xlib, whose macros (None, Bool...) clash with C++.
#ifndef EGL_NO_X11
#define EGL_NO_X11
#endif
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <iterator>

#include "runtime/gl_program.h"
#include "runtime/hosts/host_library.h"

namespace sbrt {
namespace {

// The EGL entry points the host calls, from libEGL opened on first use (host_library.h).
struct Egl {
  decltype(&::eglBindAPI) eglBindAPI = nullptr;
  decltype(&::eglChooseConfig) eglChooseConfig = nullptr;
  decltype(&::eglCreateContext) eglCreateContext = nullptr;
  decltype(&::eglDestroyContext) eglDestroyContext = nullptr;
  decltype(&::eglGetCurrentContext) eglGetCurrentContext = nullptr;
  decltype(&::eglGetError) eglGetError = nullptr;
  decltype(&::eglGetPlatformDisplay) eglGetPlatformDisplay = nullptr;
  decltype(&::eglGetProcAddress) eglGetProcAddress = nullptr;
  decltype(&::eglInitialize) eglInitialize = nullptr;
  decltype(&::eglMakeCurrent) eglMakeCurrent = nullptr;
  decltype(&::eglQueryString) eglQueryString = nullptr;
  std::string error;  // empty when every entry point resolved
};

const Egl& egl() {
  static const Egl api = [] {
    static HostLibrary library({"libEGL.so.1", "libEGL.so"});
    Egl a;
    bool ok =
        SB_HOST_RESOLVE(library, a, eglBindAPI) && SB_HOST_RESOLVE(library, a, eglChooseConfig) &&
        SB_HOST_RESOLVE(library, a, eglCreateContext) &&
        SB_HOST_RESOLVE(library, a, eglDestroyContext) &&
        SB_HOST_RESOLVE(library, a, eglGetCurrentContext) &&
        SB_HOST_RESOLVE(library, a, eglGetError) &&
        SB_HOST_RESOLVE(library, a, eglGetPlatformDisplay) &&
        SB_HOST_RESOLVE(library, a, eglGetProcAddress) &&
        SB_HOST_RESOLVE(library, a, eglInitialize) && SB_HOST_RESOLVE(library, a, eglMakeCurrent) &&
        SB_HOST_RESOLVE(library, a, eglQueryString);
    if (!ok) a.error = "cannot load EGL: " + library.error();
    return a;
  }();
  return api;
}

void* egl_get_proc(const char* name) {
  return reinterpret_cast<void*>(egl().eglGetProcAddress(name));
}

const char* egl_error_name(EGLint code) {
  static constexpr const char* kNames[] = {
      "EGL_SUCCESS",       "EGL_NOT_INITIALIZED",     "EGL_BAD_ACCESS",
      "EGL_BAD_ALLOC",     "EGL_BAD_ATTRIBUTE",       "EGL_BAD_CONFIG",
      "EGL_BAD_CONTEXT",   "EGL_BAD_CURRENT_SURFACE", "EGL_BAD_DISPLAY",
      "EGL_BAD_MATCH",     "EGL_BAD_NATIVE_PIXMAP",   "EGL_BAD_NATIVE_WINDOW",
      "EGL_BAD_PARAMETER", "EGL_BAD_SURFACE",         "EGL_CONTEXT_LOST"};
  // The codes are consecutive from EGL_SUCCESS (0x3000) to EGL_CONTEXT_LOST (0x300E).
  const EGLint index = code - EGL_SUCCESS;
  if (index < 0 || index >= static_cast<EGLint>(std::size(kNames))) return "unknown EGL error";
  return kNames[index];
}

// Describes the pending EGL error; names a version override, which caps what Mesa offers.
std::string egl_error(const std::string& what) {
  const EGLint code = egl().eglGetError();
  char hex[16] = {};
  std::snprintf(hex, sizeof(hex), "0x%04X", static_cast<unsigned>(code));
  std::string text = what + " failed: " + egl_error_name(code) + " (" + hex + ")";
  if (const char* cap = std::getenv("MESA_GLES_VERSION_OVERRIDE")) {
    text += std::string(", MESA_GLES_VERSION_OVERRIDE=") + cap;
  }
  return text;
}

// EGL_NO_DISPLAY asks for the client extensions.
bool egl_has(EGLDisplay display, const char* extension) {
  return in_extension_list(egl().eglQueryString(display, EGL_EXTENSIONS), extension);
}

// Every caller gets the same surfaceless display, and eglTerminate is not reference counted:
// terminating it would destroy contexts other code in the process still uses. So the display
// stays initialised until exit; eglInitialize on an initialised display is a cheap no-op.
// (Terminating also unloads Mesa's driver, which makes LeakSanitizer report its caches.)
EGLDisplay initialise_display(std::string* error) {
  if (!egl_has(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
    *error = "EGL client lacks EGL_MESA_platform_surfaceless";
    return EGL_NO_DISPLAY;
  }
  EGLDisplay display =
      egl().eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) {
    *error = egl_error("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)");
    return EGL_NO_DISPLAY;
  }
  EGLint major = 0, minor = 0;
  if (egl().eglInitialize(display, &major, &minor) != EGL_TRUE) {
    *error = egl_error("eglInitialize");
    return EGL_NO_DISPLAY;
  }
  return display;
}

// Rendering goes to an FBO, so the config only has to support the API: EGL_SURFACE_TYPE 0
// lifts eglChooseConfig's default EGL_WINDOW_BIT, which surfaceless configs never have.
EGLConfig choose_config(EGLDisplay display, int es_major) {
  const EGLint attribs[] = {EGL_RENDERABLE_TYPE,
                            es_major >= 3 ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_ES2_BIT,
                            EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig config = EGL_NO_CONFIG_KHR;
  EGLint count = 0;
  if (egl().eglChooseConfig(display, attribs, &config, 1, &count) != EGL_TRUE || count < 1) {
    return EGL_NO_CONFIG_KHR;
  }
  return config;
}

std::string query(EGLDisplay display, EGLint name) {
  const char* s = egl().eglQueryString(display, name);
  return s == nullptr ? std::string() : std::string(s);
}

}  // namespace

std::unique_ptr<EglHost> EglHost::create(const EglOptions& options, std::string* error) {
  if (!check_surface_size(options.width, options.height, error)) return nullptr;
  if (options.es_major != 2 && options.es_major != 3) {
    *error = "es_major must be 2 or 3, not " + std::to_string(options.es_major);
    return nullptr;
  }
  if (!egl().error.empty()) {
    *error = egl().error;
    return nullptr;
  }
  EGLDisplay display = initialise_display(error);
  if (display == EGL_NO_DISPLAY) return nullptr;
  std::unique_ptr<EglHost> host(new EglHost(display));
  if (!host->create_context(options.es_major, error)) return nullptr;
  if (!load_gl_api(&host->gl_, &egl_get_proc, error)) return nullptr;
  if (!host->create_target(options.width, options.height, error)) return nullptr;
  return host;
}

EglHost::~EglHost() {
  if (context_ != EGL_NO_CONTEXT) {
    // The GL objects go with the context; unbinding first lets it be destroyed right away.
    if (egl().eglGetCurrentContext() == context_) {
      egl().eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    egl().eglDestroyContext(display_, context_);
  }
}

bool EglHost::create_context(int es_major, std::string* error) {
  if (!egl_has(display_, "EGL_KHR_surfaceless_context")) {
    *error = "EGL display lacks EGL_KHR_surfaceless_context";
    return false;
  }
  if (egl().eglBindAPI(EGL_OPENGL_ES_API) != EGL_TRUE) {
    *error = egl_error("eglBindAPI(EGL_OPENGL_ES_API)");
    return false;
  }
  EGLConfig config = choose_config(display_, es_major);
  if (config == EGL_NO_CONFIG_KHR && !egl_has(display_, "EGL_KHR_no_config_context")) {
    *error = "no EGL config renders OpenGL ES " + std::to_string(es_major);
    return false;
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, es_major, EGL_NONE};
  context_ = egl().eglCreateContext(display_, config, EGL_NO_CONTEXT, attribs);
  if (context_ == EGL_NO_CONTEXT) {
    *error = egl_error("eglCreateContext(OpenGL ES " + std::to_string(es_major) + ")");
    return false;
  }
  if (egl().eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    *error = egl_error("eglMakeCurrent(EGL_NO_SURFACE)");
    return false;
  }
  return true;
}

bool EglHost::create_target(int width, int height, std::string* error) {
  // Decided by the context actually obtained: an ES 2 request may well yield ES 3.2.
  const ContextInfo info = query_context(gl_);
  return target_.create(gl_, width, height, info.es && info.major >= 3, error);
}

bool EglHost::make_current() {
  return egl().eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

std::string EglHost::egl_vendor() const {
  return query(display_, EGL_VENDOR);
}

std::string EglHost::egl_version() const {
  return query(display_, EGL_VERSION);
}

std::string EglHost::egl_extensions() const {
  return query(display_, EGL_EXTENSIONS);
}

std::string EglHost::egl_driver() const {
  if (!egl_has(display_, "EGL_MESA_query_driver")) return {};
  auto driver_name = reinterpret_cast<PFNEGLGETDISPLAYDRIVERNAMEPROC>(
      egl().eglGetProcAddress("eglGetDisplayDriverName"));
  const char* name = driver_name != nullptr ? driver_name(display_) : nullptr;
  return name == nullptr ? std::string() : std::string(name);
}

}  // namespace sbrt
