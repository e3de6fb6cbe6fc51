#include "runtime/hosts/osmesa_host.h"

#include <GL/osmesa.h>

#include <cstdlib>

#include "runtime/gl_program.h"
#include "runtime/hosts/host_library.h"

namespace sbrt {
namespace {

// The OSMesa entry points the host calls, from libOSMesa opened on first use (host_library.h).
struct Osmesa {
  decltype(&::OSMesaCreateContextAttribs) OSMesaCreateContextAttribs = nullptr;
  decltype(&::OSMesaMakeCurrent) OSMesaMakeCurrent = nullptr;
  decltype(&::OSMesaGetCurrentContext) OSMesaGetCurrentContext = nullptr;
  decltype(&::OSMesaDestroyContext) OSMesaDestroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) OSMesaGetProcAddress = nullptr;
  std::string error;  // empty when every entry point resolved
};

const Osmesa& osmesa() {
  static const Osmesa api = [] {
    static HostLibrary library({"libOSMesa.so.8", "libOSMesa.so"});
    Osmesa a;
    bool ok = SB_HOST_RESOLVE(library, a, OSMesaCreateContextAttribs) &&
              SB_HOST_RESOLVE(library, a, OSMesaMakeCurrent) &&
              SB_HOST_RESOLVE(library, a, OSMesaGetCurrentContext) &&
              SB_HOST_RESOLVE(library, a, OSMesaDestroyContext) &&
              SB_HOST_RESOLVE(library, a, OSMesaGetProcAddress);
    if (!ok) a.error = "cannot load OSMesa: " + library.error();
    return a;
  }();
  return api;
}

void* osmesa_get_proc(const char* name) {
  return reinterpret_cast<void*>(osmesa().OSMesaGetProcAddress(name));
}

std::vector<int> context_attribs(const OsmesaOptions& o) {
  // No depth, stencil or accumulation buffers: a fullscreen-quad ray tracer never uses them.
  std::vector<int> attribs = {
      OSMESA_FORMAT,       OSMESA_RGBA,
      OSMESA_DEPTH_BITS,   0,
      OSMESA_STENCIL_BITS, 0,
      OSMESA_ACCUM_BITS,   0,
      OSMESA_PROFILE,      o.core_profile ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE};
  // Without an explicit version Mesa picks the highest it offers, which is also the only
  // request that succeeds whatever MESA_GL_VERSION_OVERRIDE says.
  if (o.major > 0) {
    attribs.insert(attribs.end(),
                   {OSMESA_CONTEXT_MAJOR_VERSION, o.major, OSMESA_CONTEXT_MINOR_VERSION, o.minor});
  }
  attribs.push_back(0);
  return attribs;
}

std::string creation_failure(const OsmesaOptions& o) {
  std::string what = std::string("OSMesaCreateContextAttribs failed for a ") +
                     (o.core_profile ? "core" : "compatibility") + " profile context";
  if (o.major > 0) what += " of version " + std::to_string(o.major) + "." + std::to_string(o.minor);
  // The override caps what Mesa offers, and a version above it is refused outright.
  if (const char* cap = std::getenv("MESA_GL_VERSION_OVERRIDE")) {
    what += std::string(" (MESA_GL_VERSION_OVERRIDE=") + cap + ")";
  }
  return what;
}

}  // namespace

std::unique_ptr<OsmesaHost> OsmesaHost::create(const OsmesaOptions& options, std::string* error) {
  if (!check_surface_size(options.width, options.height, error)) return nullptr;
  if (options.major < 0 || options.minor < 0 || (options.major == 0 && options.minor != 0)) {
    *error = "invalid GL version request " + std::to_string(options.major) + "." +
             std::to_string(options.minor);
    return nullptr;
  }
  if (!osmesa().error.empty()) {
    *error = osmesa().error;
    return nullptr;
  }
  const std::vector<int> attribs = context_attribs(options);
  OSMesaContext context = osmesa().OSMesaCreateContextAttribs(attribs.data(), nullptr);
  if (context == nullptr) {
    *error = creation_failure(options);
    return nullptr;
  }
  std::unique_ptr<OsmesaHost> host(new OsmesaHost(context));
  if (!host->attach_buffer()) {
    *error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  if (!load_gl_api(&host->gl_, &osmesa_get_proc, error)) return nullptr;
  // Drawn into an FBO, as EglHost draws: render_target.h says why.
  if (!host->target_.create(host->gl_, options.width, options.height, true, error)) return nullptr;
  return host;
}

OsmesaHost::~OsmesaHost() {
  // OSMesaDestroyContext does not unbind, and a dangling current context would be reused by
  // the next GL call on this thread.
  const Osmesa& api = osmesa();
  if (api.OSMesaGetCurrentContext() == context_) api.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  api.OSMesaDestroyContext(context_);
}

bool OsmesaHost::make_current() {
  if (!attach_buffer()) return false;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer());
  return true;
}

bool OsmesaHost::attach_buffer() {
  // OSMesa wants a buffer to make a context current; nothing is drawn into it.
  buffer_.assign(4, 0);
  return osmesa().OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
}

}  // namespace sbrt
