// The request most render tests start from: one scene's shader pair drawn from one view.
#pragma once

#include "pipeline/bake.h"
#include "render/render.h"
#include "scene/scene.h"

namespace sb_test {

// (vertex, fragment) of `scene` drawn from `view` at w x h; the other fields their defaults.
inline sb::RenderRequest render_request(const sb::Scene& scene, const sb::SourceText& vertex,
                                        const sb::SourceText& fragment, int w, int h,
                                        const sb::CameraView& view) {
  sb::RenderRequest r;
  r.scene = &scene;
  r.vertex = vertex;
  r.fragment = fragment;
  r.width = w;
  r.height = h;
  r.view = view;
  return r;
}

// The baked shader, with its data texture where the bake made one (`baked` must outlive the
// request).
inline sb::RenderRequest render_request(const sb::Scene& scene, const sb::BakedShader& baked, int w,
                                        int h, const sb::CameraView& view) {
  sb::RenderRequest r = render_request(scene, baked.vertex, baked.fragment, w, h, view);
  r.data = &baked.data;
  return r;
}

}  // namespace sb_test
