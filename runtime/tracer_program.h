// A variant running in the current context: chosen from a manifest for the host, compiled and
// linked (falling back to the next variant when the driver rejects one), with its textures
// loaded and its uniforms and samplers bound by the names the manifest lists.
#ifndef SHADERBAKE_RUNTIME_TRACER_PROGRAM_H_
#define SHADERBAKE_RUNTIME_TRACER_PROGRAM_H_

#include <memory>
#include <string>
#include <vector>

#include "runtime/camera.h"
#include "runtime/gl_program.h"
#include "runtime/live_settings.h"
#include "runtime/variant_manifest.h"

namespace sbrt {

struct TracerLoadOptions {
  std::string scene;    // only this scene's variants; "" = the manifest's only scene
  std::string variant;  // this variant and no other (no ranking, no fallback); "" = rank
};

class TracerProgram {
 public:
  // Ranks the variants for `info` (the current context, from query_context), compiles the best
  // and on a driver rejection logs the driver's message to *log and tries the next. Returns
  // nullptr with *error when no variant could be chosen or all were rejected.
  static std::unique_ptr<TracerProgram> load(const GlApi& gl, const VariantManifest& manifest,
                                             const ContextInfo& info,
                                             const TracerLoadOptions& options,
                                             std::vector<std::string>* log, std::string* error);
  // Frees the program, textures and quad: call with the context still current.
  ~TracerProgram();
  TracerProgram(const TracerProgram&) = delete;
  TracerProgram& operator=(const TracerProgram&) = delete;

  const ManifestVariant& variant() const { return *variant_; }
  // One line: "chose pro-glsl120: host OpenGL 2.1, GLSL 1.20; pro-glsl330 needs OpenGL 3.3".
  const std::string& choice() const { return choice_; }
  const std::string& driver_log() const { return driver_log_; }  // the chosen one's info logs
  double compile_link_ms() const { return compile_link_ms_; }
  double texture_ms() const { return texture_ms_; }
  double compile_ms() const { return compile_ms_; }  // the parts of compile_link_ms
  double link_ms() const { return link_ms_; }

  LiveSettings& settings() { return settings_; }
  const LiveSettings& settings() const { return settings_; }

  // Draws one frame into the current framebuffer's (0, 0, width, height) viewport.
  void draw(const CameraBasis& camera, double time, int width, int height) const;

 private:
  explicit TracerProgram(const GlApi& gl) : gl_(gl) {}
  bool load_textures(const VariantManifest& manifest, std::string* error);
  void check_bindings(std::vector<std::string>* log) const;

  GlApi gl_;  // a copy of the host's table: a few pointers
  const ManifestVariant* variant_ = nullptr;
  unsigned program_ = 0;
  std::vector<unsigned> textures_;
  FullscreenQuad quad_;
  LiveSettings settings_;
  std::string choice_, driver_log_;
  double compile_link_ms_ = 0, texture_ms_ = 0, compile_ms_ = 0, link_ms_ = 0;
};

// The camera of a manifest view (position, target, vertical field of view).
CameraBasis camera_from_view(const ManifestView& view);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_TRACER_PROGRAM_H_
