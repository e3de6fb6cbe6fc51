// Planning the report's sweep: which scenes and targets the options select, and which programs
// (the raw baked master, shaderbake's variants, the Khronos CLI baseline) are measured at which
// frame points. Nothing here compiles or draws.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "devtools/report_measure.h"
#include "pipeline/target.h"
#include "scene/scene.h"

namespace sb {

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
  // AMD families every program also goes through ACO for (tool/gpu); empty: none.
  std::vector<std::string> gpu_families;
  bool progress = true;  // config n of N, elapsed and estimate on stderr
  // Field records (devtools/field_report.h) to merge into the report; with field_only, the
  // report is those records alone (no sweep).
  std::vector<std::filesystem::path> field;
  bool field_only = false;
};

enum class ProgramKind { Raw, Shaderbake, Cli };

// "raw", "shaderbake" or "cli", as results.json writes it.
const char* program_kind_name(ProgramKind kind);

struct ProgramSpec {
  const Scene* scene = nullptr;
  ProgramKind kind = ProgramKind::Raw;
  Target target = Target::Glsl330;
  OptLevel opt = kDefaultOptLevel;
  bool mediump = false;
  // Set for the twin of a shipped variant that walks the scene the other way: the BVH where
  // the scene ships flat loops, flat loops where it ships the BVH ("acceleration" forced).
  std::optional<Acceleration> walk;
  std::string id;                   // "pro/glsl330-none", "pro/glsl330-none-bvh"
  std::string label;                // "330 none", for plots
  std::vector<std::size_t> points;  // indices into the scene's frame points
};

// The frame points of a scene: the settings grid at the main view (the headline one first),
// then, in the full sweep, every other named view at the headline settings.
struct ScenePoints {
  std::vector<FramePoint> points;
  std::vector<std::string> keys;  // "front d4 sh1"
  std::vector<bool> is_view;      // the extra named-view points
};

struct Sweep {
  std::vector<std::unique_ptr<Scene>> scenes;
  std::map<const Scene*, ScenePoints> points;
  std::map<const Scene*, std::set<Target>> targets;
  std::vector<ProgramSpec> programs;  // scene by scene, the raw master first in each
  int width = 0, height = 0;          // of every frame
};

// Loads the matrix's scenes that the options name, bakes each once to learn how it ships, and
// lists their programs; fails when a scene does not load or nothing matches.
std::optional<Sweep> plan_sweep(const ReportOptions& options, Diagnostics& diags);

}  // namespace sb
