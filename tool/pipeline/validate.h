// Stage: every output is checked under its target's own rules before it may be written:
// glslang re-parses it (for GLSL ES 1.00 with the Appendix A limits switched on), and Mesa
// compiles and links it on the host kind that loads it: OSMesa for the desktop targets, a real
// GLES context of the target's version through EGL for the ES targets.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "pipeline/target.h"

namespace sb {

// Where Mesa's checks that passed are kept, by the tool, the target and both texts, with the
// driver's logs. The cache implements it (build/cache.h): the pipeline only asks, so it does
// not depend on the cache above it.
class CheckRecords {
 public:
  virtual ~CheckRecords() = default;
  virtual std::optional<std::string> load(Target target, const std::string& vertex,
                                          const std::string& fragment) const = 0;
  virtual bool store(Target target, const std::string& vertex, const std::string& fragment,
                     const std::string& logs, std::string* error) const = 0;
};

struct ValidationOptions {
  bool driver = true;  // compile and link with Mesa too
  // With the driver: the records of passed checks. A pair of texts recorded there is not
  // checked again. Null: every check runs.
  const CheckRecords* records = nullptr;
};

struct ValidationReport {
  std::string driver_logs;  // Mesa's info logs, for the record
  // Where the check's time went (ms): "glslang", and "mesa" (the context's setup, the compile
  // and link, waiting for the driver). `--timings` prints them as validate:glslang, validate:mesa.
  std::map<std::string, double> ms;
  bool reused = false;  // the check came from ValidationOptions::records ("reused" in ms)
};

bool validate_variant(const std::string& vertex, const std::string& fragment, Target target,
                      const ValidationOptions& options, ValidationReport* report,
                      Diagnostics& diags);

// glslang's check alone, for golden-file tests and tools.
bool validate_with_glslang(const std::string& vertex, const std::string& fragment, Target target,
                           Diagnostics& diags);

}  // namespace sb
