// The report: a sweep over scenes, targets, optimisation levels, precisions and live settings,
// measured under OSMesa (llvmpipe) against the raw baked master and the Khronos command-line
// tools in the same run, and against the float64 reference; written as results.json,
// report.md and a self-contained index.html with SVG plots drawn here.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "render/image.h"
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
  const std::vector<Image>* textures = nullptr;  // the scene's, generated before timing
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

// Scene textures, generated once per scene (their cost is no part of any timing).
std::vector<Image> generate_scene_textures(const Scene& scene);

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

enum class SweepSize { Quick, Full };

struct ReportOptions {
  std::filesystem::path output_dir;
  std::vector<std::string> variants;  // "lite", "pro-glsl330", ...; empty: all
  std::filesystem::path matrix_file;  // variants/variants.json (the scenes)
  std::filesystem::path shader_dir;   // empty: the default
  SweepSize sweep = SweepSize::Quick;
  int width = 0, height = 0;  // 0: the sweep's default
  int frames = 10;
  int first_frame_reps = 5;
  bool progress = true;  // config n of N, elapsed and estimate on stderr
};

struct ReportSummary {
  int programs = 0, configurations = 0, failed = 0;
  double wall_s = 0;
};

// Runs the sweep and writes DIR/results.json, DIR/report.md, DIR/index.html and DIR/img/*.png.
// A configuration that fails is recorded with its error; only a failure to write is fatal.
std::optional<ReportSummary> run_report(const ReportOptions& options, Diagnostics& diags);

}  // namespace sb
