// Stage: every output is checked under its target's own rules before it may be written:
// glslang re-parses it (for GLSL ES 1.00 with the Appendix A limits switched on), and Mesa
// compiles and links it on the host kind that loads it: OSMesa for the desktop targets, a real
// GLES context of the target's version through EGL for the ES targets.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "core/diagnostics.h"
#include "pipeline/target.h"

namespace sb {

struct ValidationOptions {
  bool driver = true;  // compile and link with Mesa too
  // With the driver: where passed checks are recorded (the --cache directory, cache.h
  // load_check). A pair of texts recorded there is not checked again. Empty: every check runs.
  std::filesystem::path record_dir;
};

struct ValidationReport {
  std::string driver_logs;  // Mesa's info logs, for the record
  // Where the check's time went (ms): "glslang", and "mesa" (the context's setup, the compile
  // and link, waiting for the driver). `--timings` prints them as validate:glslang, validate:mesa.
  std::map<std::string, double> ms;
  bool reused = false;  // the check came from ValidationOptions::record_dir ("reused" in ms)
};

bool validate_variant(const std::string& vertex, const std::string& fragment, Target target,
                      const ValidationOptions& options, ValidationReport* report,
                      Diagnostics& diags);

// glslang's check alone, for golden-file tests and tools.
bool validate_with_glslang(const std::string& vertex, const std::string& fragment, Target target,
                           Diagnostics& diags);

}  // namespace sb
