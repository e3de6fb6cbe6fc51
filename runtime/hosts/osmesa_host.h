// An offscreen desktop GL context rendered by Mesa (llvmpipe) into an FBO (render_target.h).
#ifndef SHADERBAKE_RUNTIME_OSMESA_HOST_H_
#define SHADERBAKE_RUNTIME_OSMESA_HOST_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/hosts/offscreen_host.h"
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

class OsmesaHost final : public OffscreenHost {
 public:
  // Creates the context, makes it current and binds an FBO with a width x height RGBA8 colour
  // texture.
  static std::unique_ptr<OsmesaHost> create(const OsmesaOptions& options, std::string* error);
  ~OsmesaHost() override;
  OsmesaHost(const OsmesaHost&) = delete;
  OsmesaHost& operator=(const OsmesaHost&) = delete;

  const GlApi& gl() const override { return gl_; }
  int width() const override { return target_.width(); }
  int height() const override { return target_.height(); }
  // The FBO to bind again after rendering elsewhere; read_rgba() reads whatever is bound.
  unsigned framebuffer() const override { return target_.framebuffer(); }

  // Only needed when several hosts share a thread: each create() makes its own context current
  // (and binds its FBO).
  bool make_current() override;
  // Reallocates the colour texture (contents are lost), rebinds the FBO and sets the viewport;
  // on failure the old size is restored.
  bool resize(int width, int height) override;
  // Reads the current framebuffer (the host's FBO unless the caller bound another), top row
  // first. Empty on a GL error.
  std::vector<uint8_t> read_rgba() const override;

 private:
  explicit OsmesaHost(osmesa_context* context) : context_(context) {}
  bool attach_buffer();

  osmesa_context* context_ = nullptr;
  std::vector<uint8_t> buffer_;  // the 1x1 buffer OSMesaMakeCurrent requires
  RenderTarget target_;
  GlApi gl_;
};

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_OSMESA_HOST_H_
