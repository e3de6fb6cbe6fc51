// The one factory of offscreen GL contexts: OSMesa's desktop GL or GLES through EGL, by kind.
#ifndef SHADERBAKE_RUNTIME_HOST_FACTORY_H_
#define SHADERBAKE_RUNTIME_HOST_FACTORY_H_

#include <memory>
#include <string>

#include "runtime/hosts/offscreen_host.h"

namespace sbrt {

// Which context: OSMesa's desktop GL, or GLES 2 or 3 through EGL.
enum class HostKind { Osmesa, EglGles2, EglGles3 };

struct HostOptions {
  HostKind kind = HostKind::Osmesa;
  int width = 64, height = 64;
};

// The context, current; null with *error ("OSMesa: ..." or "EGL: ...") when it cannot be made.
// OSMesa gets no version or profile request: Mesa then gives its highest compatibility
// context, or the one MESA_GL_VERSION_OVERRIDE names.
std::unique_ptr<OffscreenHost> create_host(const HostOptions& options, std::string* error);

// The EGL kind to ask for: Mesa refuses a context above MESA_GLES_VERSION_OVERRIDE and gives
// ES 3.2 for a plain request, so EglGles2 when that variable starts with 2, else EglGles3.
HostKind egl_kind_from_environment();

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_HOST_FACTORY_H_
