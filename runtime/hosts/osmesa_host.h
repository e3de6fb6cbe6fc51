// An offscreen desktop GL context rendered by Mesa (llvmpipe) into an FBO (render_target.h).
#ifndef SHADERBAKE_RUNTIME_OSMESA_HOST_H_
#define SHADERBAKE_RUNTIME_OSMESA_HOST_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/hosts/render_target.h"

// Declared rather than including <GL/osmesa.h>, which drags <GL/gl.h> into every includer.
struct osmesa_context;

namespace sbrt {

struct OsmesaOptions {
  int width = 64, height = 64;
  bool core_profile = false;
  // 0 = let Mesa choose (the highest version of the profile, or MESA_GL_VERSION_OVERRIDE's).
  int major = 0, minor = 0;
};

class OsmesaHost final : public FboHost {
 public:
  // Creates the context, makes it current and binds an FBO with a width x height RGBA8 colour
  // texture.
  static std::unique_ptr<OsmesaHost> create(const OsmesaOptions& options, std::string* error);
  ~OsmesaHost() override;
  OsmesaHost(const OsmesaHost&) = delete;
  OsmesaHost& operator=(const OsmesaHost&) = delete;

  // Only needed when several hosts share a thread: each create() makes its own context current
  // (and binds its FBO).
  bool make_current() override;

 private:
  explicit OsmesaHost(osmesa_context* context) : context_(context) {}
  bool attach_buffer();

  osmesa_context* context_ = nullptr;
  std::vector<uint8_t> buffer_;  // the 1x1 buffer OSMesaMakeCurrent requires
};

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_OSMESA_HOST_H_
