// An offscreen desktop GL context rendered by Mesa (llvmpipe) into memory the host owns.
#ifndef SHADERBAKE_RUNTIME_OSMESA_HOST_H_
#define SHADERBAKE_RUNTIME_OSMESA_HOST_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/gl_api.h"

// Declared rather than including <GL/osmesa.h>, which drags <GL/gl.h> into every includer.
struct osmesa_context;

namespace sbrt {

struct OsmesaOptions {
  int width = 64, height = 64;
  bool core_profile = false;
  // 0 = let Mesa choose (the highest version of the profile, or MESA_GL_VERSION_OVERRIDE's).
  int major = 0, minor = 0;
};

class OsmesaHost {
 public:
  // Creates the context, binds a width x height RGBA8 buffer and makes it current.
  static std::unique_ptr<OsmesaHost> create(const OsmesaOptions& options, std::string* error);
  ~OsmesaHost();
  OsmesaHost(const OsmesaHost&) = delete;
  OsmesaHost& operator=(const OsmesaHost&) = delete;

  const GlApi& gl() const { return gl_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // Only needed when several hosts share a thread: each create() makes its own context current.
  bool make_current();
  // Replaces the buffer (contents are lost) and sets the viewport to it; on failure the old
  // buffer stays bound.
  bool resize(int width, int height);
  // Reads the current framebuffer (the host's buffer unless the caller bound an FBO), top row
  // first. Empty on a GL error.
  std::vector<uint8_t> read_rgba() const;

 private:
  explicit OsmesaHost(osmesa_context* context) : context_(context) {}
  bool attach_buffer(int width, int height);

  osmesa_context* context_ = nullptr;
  std::vector<uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  GlApi gl_;
};

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_OSMESA_HOST_H_
