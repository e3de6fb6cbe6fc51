// Stage: every output is checked under its target's own rules before it may be written:
// glslang re-parses it (for GLSL ES 1.00 with the Appendix A limits switched on), and Mesa
// compiles and links it (OSMesa; for the ES targets also a real GLES context through EGL).
#pragma once

#include <string>

#include "core/diagnostics.h"
#include "pipeline/target.h"

namespace sb {

struct ValidationOptions {
  bool driver = true;  // compile and link with Mesa too
};

struct ValidationReport {
  std::string driver_logs;  // Mesa's info logs, for the record
};

bool validate_variant(const std::string& vertex, const std::string& fragment, Target target,
                      const ValidationOptions& options, ValidationReport* report,
                      Diagnostics& diags);

// glslang's check alone, for golden-file tests and tools.
bool validate_with_glslang(const std::string& vertex, const std::string& fragment, Target target,
                           Diagnostics& diags);

}  // namespace sb
