// Rendering a baked or compiled tracer under OSMesa (or EGL GLES): the scene supplies textures,
// views and live settings. Used by `shaderbake render` and by the rendering tests.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "pipeline/preprocess.h"
#include "render/image.h"
#include "scene/scene.h"

namespace sb {

struct RenderRequest {
  const Scene* scene = nullptr;
  SourceText vertex;
  SourceText fragment;
  int width = 800;
  int height = 600;
  CameraView view;
  double time = 0.0;
  std::map<std::string, int> settings;  // overrides of live settings: "cfg_depth" -> 3
  int frames = 1;                       // frames drawn after the first, for timing
};

struct RenderResult {
  Image image;
  std::string gl_version;
  std::string driver_log;  // compile and link info logs
  double compile_link_ms = 0;
  double first_frame_ms = 0;  // compile + link + first draw (llvmpipe compiles at first draw)
  double frame_ms = 0;        // median of the frames after the first
};

// The live settings' values from the scene, by uniform name.
std::map<std::string, int> scene_setting_values(const Scene& scene);
// Parses "shadows=0", "depth=3", "color_mode=BRB" into uniform name and value.
bool parse_setting_override(const std::string& text, std::string* name, int* value,
                            std::string* error);

std::optional<RenderResult> render_osmesa(const RenderRequest& request, Diagnostics& diags);
// The same under a surfaceless EGL GLES context (es_major 2 or 3; Mesa gives ES 3.x for 2
// unless MESA_GLES_VERSION_OVERRIDE=2.0 was set before the first EGL call). For the
// glsl100es and glsl300es variants.
std::optional<RenderResult> render_egl(const RenderRequest& request, int es_major,
                                       Diagnostics& diags);

// One frame of a sweep: what changes between draws of the same program.
struct FrameSpec {
  CameraView view;
  std::map<std::string, int> settings;  // overrides of live settings, as RenderRequest's
  double time = 0.0;
};

enum class RenderHost { Osmesa, EglGles2, EglGles3 };

// Compiles request's shaders once in one context and renders every frame from them (the
// request's view, time and settings are ignored): for sweeps over views and settings, where
// compiling (and llvmpipe's first-draw JIT) would otherwise dominate.
std::optional<std::vector<Image>> render_frames(const RenderRequest& request,
                                                const std::vector<FrameSpec>& frames,
                                                RenderHost host, Diagnostics& diags);

}  // namespace sb
