// Per-frame state of a tracer program: camera, time, live settings and textures, all bound by
// uniform name (the names the manifest lists), so any variant of any target takes the same
// calls.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "runtime/camera.h"
#include "runtime/gl_api.h"

namespace sbrt {

// The time the shader is given: t modulo the scene's time period (the manifest's
// "time_period", 0 for none), reduced in double before it is rounded to float32's u_time, so
// that frame n of an app running for days is frame n of one just started. Negative times
// reduce into [0, period) too.
double phase_time(double t, double period);

struct FrameState {
  CameraBasis camera;
  float aspect = 1.0f;
  float time = 0.0f;
  // Live settings by uniform name: cfg_depth, cfg_shadows, cfg_glow, cfg_normal_maps,
  // cfg_color_mode. Booleans are 0 or 1. A setting the program does not have is ignored.
  std::map<std::string, int> settings;
};

struct TextureUpload {
  std::string uniform;  // sampler name in the shader, e.g. "t_earth"
  int width = 0;
  int height = 0;
  const std::uint8_t* rgba = nullptr;  // row 0 is the image's top row
  int unit = -1;                       // the texture unit; -1 = its index in the list
  // A data texture instead (RGBA float, read texel by texel): nearest filtering, clamped.
  const float* data = nullptr;
};

// Uploads textures (linear filtering, repeat; data textures nearest and clamped, as RGBA32F,
// or as RGBA of type FLOAT on OpenGL ES 2.0 with OES_texture_float) and binds them to their
// units (by default consecutive ones) and their sampler uniforms to those units.
// Returns the GL texture names, for delete_textures().
std::vector<unsigned> upload_textures(const GlApi& gl, unsigned program,
                                      const std::vector<TextureUpload>& textures);
void delete_textures(const GlApi& gl, const std::vector<unsigned>& names);

// Sets every uniform of FrameState that the program declares. Call with the program in use.
void apply_frame(const GlApi& gl, unsigned program, const FrameState& state);

}  // namespace sbrt
