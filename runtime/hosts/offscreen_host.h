// One interface for the offscreen GL contexts (OsmesaHost: desktop GL; EglHost: GLES through
// surfaceless EGL), both drawing into an FBO of the same kind through the FboHost base
// (render_target.h); host_factory.h makes either from a kind.
#ifndef SHADERBAKE_RUNTIME_OFFSCREEN_HOST_H_
#define SHADERBAKE_RUNTIME_OFFSCREEN_HOST_H_

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/gl_api.h"

namespace sbrt {

class OffscreenHost {
 public:
  virtual ~OffscreenHost() = default;
  virtual const GlApi& gl() const = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual unsigned framebuffer() const = 0;
  virtual bool make_current() = 0;
  virtual bool resize(int width, int height) = 0;
  // The FBO's pixels, RGBA, row 0 the top row.
  virtual std::vector<uint8_t> read_rgba() const = 0;
};

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_OFFSCREEN_HOST_H_
