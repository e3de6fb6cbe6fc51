// Measuring one program under OSMesa (llvmpipe): time to first frame over fresh compiles, then
// frame times and images at each frame point; and the machine the figures come from. The report
// and bench/pipeline_bench both measure through this.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/image.h"
#include "render/render.h"
#include "scene/scene.h"

namespace sb {

// A spread of timings: every sample, and the median, minimum and maximum.
struct Samples {
  std::vector<double> values;
  double median = 0, min = 0, max = 0;
};
Samples make_samples(std::vector<double> values);

// One frame to draw with an already compiled program: a camera and live-setting values.
struct FramePoint {
  CameraView view;
  std::map<std::string, int> settings;  // "cfg_depth" -> 4; unset ones keep the scene's value
};

struct MeasureRequest {
  const Scene* scene = nullptr;
  std::string vertex, fragment;                  // what the driver gets
  const std::vector<Image>* textures = nullptr;  // generate_scene_textures(), before timing
  int width = 200, height = 150;
  double time = 0.0;
  std::vector<FramePoint> points;  // the first is also the one drawn for time to first frame
  int first_frame_reps = 5;        // fresh program each: compile + link + first draw
  int warmup_frames = 2;           // per point, before timing
  int frames = 10;                 // timed per point
};

struct PointMeasurement {
  Image image;
  Samples frame_ms;
};

struct MeasureResult {
  Samples compile_link_ms;
  Samples first_frame_ms;  // compile + link + texture upload + first draw + glFinish
  std::vector<PointMeasurement> points;
  std::string driver_log;
  std::string gl_version, gl_renderer;
};

// Compiles the program first_frame_reps times in one OSMesa context (the shader cache is off,
// so each is a real compile), then draws every point. Fails when the driver rejects it.
std::optional<MeasureResult> measure_program(const MeasureRequest& request, Diagnostics& diags);

// The machine the figures come from.
struct MachineInfo {
  std::string cpu;  // /proc/cpuinfo "model name"
  int cores = 0;
  std::string gl_vendor, gl_renderer, gl_version, mesa_version;
  std::string gpu;  // "not available: ..." when none
};
MachineInfo describe_machine();

}  // namespace sb
