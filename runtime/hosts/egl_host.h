// A surfaceless GLES 2.0/3.x context (EGL_MESA_platform_surfaceless) rendering into an FBO.
#ifndef SHADERBAKE_RUNTIME_EGL_HOST_H_
#define SHADERBAKE_RUNTIME_EGL_HOST_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/hosts/render_target.h"

namespace sbrt {

struct EglOptions {
  int width = 64, height = 64;
  // 2 or 3. Mesa may return a higher version than asked for (ES 3.2 for 2); set
  // MESA_GLES_VERSION_OVERRIDE=2.0 before the first context to get a true ES 2.0 one.
  int es_major = 3;
};

class EglHost final : public FboHost {
 public:
  // Initialises the display, creates and makes current the context, and binds an FBO whose
  // colour attachment is a width x height RGBA8 texture (unsized RGBA on ES 2.0 contexts).
  // The display is shared and stays initialised for the rest of the process.
  static std::unique_ptr<EglHost> create(const EglOptions& options, std::string* error);
  // Destroys the context (and with it the FBO); the display is left initialised.
  ~EglHost() override;
  EglHost(const EglHost&) = delete;
  EglHost& operator=(const EglHost&) = delete;

  // Only needed when several hosts share a thread: each create() makes its own context current.
  bool make_current() override;

  // Diagnostics: EGL_VENDOR, EGL_VERSION, the display's EGL_EXTENSIONS, and the Mesa driver
  // name ("swrast" for llvmpipe) when EGL_MESA_query_driver is offered, else "".
  std::string egl_vendor() const;
  std::string egl_version() const;
  std::string egl_extensions() const;
  std::string egl_driver() const;

 private:
  explicit EglHost(void* display) : display_(display) {}
  bool create_context(int es_major, std::string* error);
  bool create_target(int width, int height, std::string* error);

  // EGLDisplay and EGLContext are void* typedefs; spelled out to keep EGL headers private.
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_EGL_HOST_H_
