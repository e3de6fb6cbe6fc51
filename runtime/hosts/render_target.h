// The colour buffer every offscreen host draws into: an FBO whose colour attachment is a
// width x height RGBA8 texture (unsized RGBA on ES 2.0 contexts, which lack the sized format).
//
// Why OSMesa draws into one too, not into its own buffer: Mesa draws a window-system
// framebuffer upside down (its viewport transform is flipped) and an FBO upright, so llvmpipe
// sets up each triangle from mirrored coordinates and rounds the interpolated values (the
// camera ray of every pixel) differently by an ulp. A ray tracer turns that into whole pixels:
// lite's gold view differed by 84/255 at one pixel between OSMesa and EGL. With both hosts on
// an FBO the two render bit for bit alike (tests/e2e/equivalence_test.cpp, the generated
// suite).
#ifndef SHADERBAKE_RUNTIME_HOSTS_RENDER_TARGET_H_
#define SHADERBAKE_RUNTIME_HOSTS_RENDER_TARGET_H_

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/hosts/offscreen_host.h"

namespace sbrt {

class RenderTarget {
 public:
  // Creates the texture and FBO on the current context, binds the FBO and sets the viewport.
  bool create(const GlApi& gl, int width, int height, bool sized_rgba8, std::string* error);
  // Reallocates the texture (contents are lost), binds the FBO and sets the viewport; on
  // failure the old size is restored.
  bool resize(const GlApi& gl, int width, int height, std::string* error);

  unsigned framebuffer() const { return framebuffer_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  bool allocate(const GlApi& gl, int width, int height, std::string* error);

  unsigned framebuffer_ = 0;
  unsigned color_texture_ = 0;
  bool sized_rgba8_ = false;
  int width_ = 0, height_ = 0;
};

// The half of a host that draws into a RenderTarget, the same for both (OsmesaHost, EglHost):
// the GL API, the target's size and FBO, resizing it and reading it back. Each host adds its
// context, creates gl_ and target_ on it, and makes it current.
class FboHost : public OffscreenHost {
 public:
  const GlApi& gl() const final { return gl_; }
  int width() const final { return target_.width(); }
  int height() const final { return target_.height(); }
  // The FBO to bind again after rendering elsewhere; read_rgba() reads whatever is bound.
  unsigned framebuffer() const final { return target_.framebuffer(); }
  // Reallocates the colour texture (contents are lost), rebinds the FBO and sets the viewport;
  // on failure the old size is restored.
  bool resize(int width, int height) final;
  // Reads the current framebuffer (the host's FBO unless the caller bound another), top row
  // first. Empty on a GL error.
  std::vector<uint8_t> read_rgba() const final;

 protected:
  RenderTarget target_;
  GlApi gl_;
};

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_HOSTS_RENDER_TARGET_H_
