// The report: a sweep over scenes, targets, optimisation levels, precisions and live settings,
// measured under OSMesa (llvmpipe) against the raw baked master and the Khronos command-line
// tools in the same run, and against the float64 reference; written as results.json,
// report.md and a self-contained index.html with SVG plots drawn here. Planned in report_plan,
// measured in report_measure, run and recorded in report.cpp, written in report_writers.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "devtools/report_measure.h"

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
};

struct ReportSummary {
  int programs = 0, configurations = 0, failed = 0;
  double wall_s = 0;
};

// Runs the sweep and writes DIR/results.json, DIR/report.md, DIR/index.html and DIR/img/*.png.
// A configuration that fails is recorded with its error; only a failure to write is fatal.
std::optional<ReportSummary> run_report(const ReportOptions& options, Diagnostics& diags);

}  // namespace sb
