// Rendering a baked or compiled tracer under OSMesa (or EGL GLES): the scene supplies textures,
// views and live settings. Used by `shaderbake render` and by the rendering tests.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/image.h"
#include "core/source_map.h"
#include "runtime/frame.h"
#include "runtime/gl_program.h"
#include "runtime/hosts/host_factory.h"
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
  const DataTexture* data = nullptr;    // the bake's data texture, where it made one
};

struct RenderResult {
  Image image;
  std::string gl_version;
  std::string gl_renderer;  // GL_RENDERER: "llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", ...
  std::string driver_log;   // compile and link info logs
  double texture_ms = 0;    // generating the scene's textures, before the first frame's clock
  double compile_link_ms = 0;
  // compile + link + texture upload + first draw (llvmpipe compiles at first draw)
  double first_frame_ms = 0;
  double frame_ms = 0;  // median of the frames after the first
};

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

// Which offscreen context a sweep renders in.
using ContextKind = sbrt::HostKind;

// Compiles request's shaders once in one context and renders every frame from them (the
// request's view, time and settings are ignored): for sweeps over views and settings, where
// compiling (and llvmpipe's first-draw JIT) would otherwise dominate.
std::optional<std::vector<Image>> render_frames(const RenderRequest& request,
                                                const std::vector<FrameSpec>& frames,
                                                ContextKind context, Diagnostics& diags);

// The scene's textures, in the order of scene.textures (generated here, so that callers who
// time a first frame can leave their generation out of it).
std::vector<Image> generate_scene_textures(const Scene& scene);

// The uniforms of one frame: the view as a camera, the aspect of width x height, the time, and
// the scene's live settings with `overrides` applied ("cfg_depth" -> 3).
sbrt::FrameState scene_frame_state(const Scene& scene, const CameraView& view,
                                   const std::map<std::string, int>& overrides, int width,
                                   int height, double time);

// What a program is compiled from: the driver's sources and, where the fragment shader came
// from the tool, its lines, so that a driver error points at the line the user wrote.
struct ProgramSources {
  std::string vertex, fragment;
  const SourceText* fragment_lines = nullptr;  // null: a rejection is reported as the raw log
  const DataTexture* data = nullptr;           // uploaded with the scene's textures
};

// A scene's program with its GL objects in the current context, released together: the program
// (in use once loaded), the scene's textures and the fullscreen quad every frame is drawn on.
class SceneProgram {
 public:
  explicit SceneProgram(const sbrt::GlApi& gl) : gl_(gl) {}
  SceneProgram(const SceneProgram&) = delete;
  SceneProgram& operator=(const SceneProgram&) = delete;
  ~SceneProgram();

  // Compiles and links (the time goes to *compile_ms, the driver's log to *log), uploads
  // `textures` (the scene's, in order) and puts the program in use; any program loaded before is
  // released first. A rejected shader is an error in diags.
  bool load(const ProgramSources& sources, const Scene& scene, const std::vector<Image>& textures,
            double* compile_ms, std::string* log, Diagnostics& diags);
  // The program and its textures, released (the quad stays).
  void release_program();
  bool create_quad(Diagnostics& diags);
  // Sets the uniforms of the frames drawn next.
  void apply(const sbrt::FrameState& frame) const;
  // Draws the quad and waits for the driver to finish it (glFinish), so the draw can be timed.
  void draw() const;

 private:
  const sbrt::GlApi& gl_;
  unsigned program_ = 0;
  std::vector<unsigned> textures_;
  sbrt::FullscreenQuad quad_;
  bool has_quad_ = false;
};

}  // namespace sb
