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
#include "devtools/report_plan.h"

namespace sb {

struct ReportSummary {
  int programs = 0, configurations = 0, failed = 0;
  double wall_s = 0;
};

// Runs the sweep and writes DIR/results.json, DIR/report.md, DIR/index.html and DIR/img/*.png.
// A configuration that fails is recorded with its error; only a failure to write is fatal.
std::optional<ReportSummary> run_report(const ReportOptions& options, Diagnostics& diags);

}  // namespace sb
