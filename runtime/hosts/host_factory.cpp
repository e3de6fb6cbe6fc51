#include "runtime/hosts/host_factory.h"

#include <cstdlib>

#include "runtime/hosts/egl_host.h"
#include "runtime/hosts/osmesa_host.h"

namespace sbrt {

std::unique_ptr<OffscreenHost> create_host(const HostOptions& options, std::string* error) {
  std::unique_ptr<OffscreenHost> host;
  if (options.kind == HostKind::Osmesa) {
    OsmesaOptions o;
    o.width = options.width;
    o.height = options.height;
    host = OsmesaHost::create(o, error);
    if (!host) *error = "OSMesa: " + *error;
    return host;
  }
  EglOptions o;
  o.width = options.width;
  o.height = options.height;
  o.es_major = options.kind == HostKind::EglGles2 ? 2 : 3;
  host = EglHost::create(o, error);
  if (!host) *error = "EGL: " + *error;
  return host;
}

HostKind egl_kind_from_environment() {
  const char* cap = std::getenv("MESA_GLES_VERSION_OVERRIDE");
  return cap != nullptr && cap[0] == '2' ? HostKind::EglGles2 : HostKind::EglGles3;
}

}  // namespace sbrt
