// AMD's shader compiler (ACO, through RADV's null device) as a proxy for what a GPU makes of a
// variant: per family, the registers, occupancy (waves per SIMD), spills, instruction count and
// ACO's static latency / inverse-throughput estimates, and the pipeline's creation time. These
// are a compiler's estimates for the Vulkan path of the same GLSL, not measured frames.
#ifndef SHADERBAKE_TOOL_GPU_GPUSTATS_H_
#define SHADERBAKE_TOOL_GPU_GPUSTATS_H_

#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "gpu/vulkan_host.h"

namespace sb {

// The families measured by default: one per GCN/RDNA generation RADV's null device knows.
struct GpuFamily {
  const char* name;  // RADV_FORCE_FAMILY
  const char* gfx;   // the ISA generation
  int max_waves;     // waves per SIMD at the lowest register use, as ACO counts them
};
const std::vector<GpuFamily>& gpu_families();
// Only these are opened: RADV aborts the whole process on a family name it does not know.
const GpuFamily* find_gpu_family(const std::string& name);
std::string family_names();  // "tahiti, polaris10, ..."

// One program to measure: a vertex/fragment pair as a GL driver gets it.
struct GpuProgram {
  std::string name;  // "lite/glsl330-none", "pro/raw", a file stem
  std::string vertex;
  std::string fragment;
};

struct GpuFamilyResult {
  std::string family;
  std::string device;  // "Null hardware (RADV VEGA10)"
  std::string error;   // why there is no measurement
  std::optional<GpuPipelineStats> stats;
};

struct GpuProgramResult {
  std::string name;
  std::string version;  // the #version the text carries
  std::string mapping;  // the version mapping applied (gpu/vulkan_spirv.h), empty if none
  std::string error;    // not measurable: why (then `families` is empty)
  std::vector<GpuFamilyResult> families;
  const GpuFamilyResult* family(const std::string& name) const;
};

// Every program on every family, `repeats` pipeline creations each (the statistics of the
// last, the creation times of all). One instance and device per family, all in this process:
// RADV reads RADV_FORCE_FAMILY each time an instance enumerates its devices. A family whose
// device cannot be created gets its error in every program's result; a program glslang
// rejects gets its error and no families. Nothing is thrown and nothing is printed.
std::vector<GpuProgramResult> measure_gpu_stats(const std::vector<GpuProgram>& programs,
                                                const std::vector<std::string>& families,
                                                int repeats);

// The fragment stage's headline figures, one row per (program, family); and everything as JSON
// (every statistic of every stage, every creation time).
std::string gpu_stats_table(const std::vector<GpuProgramResult>& results);
std::string gpu_stats_json(const std::vector<GpuProgramResult>& results);

// The median of the creation times (0 when there are none).
double median_create_ms(const GpuPipelineStats& stats);

}  // namespace sb

#endif  // SHADERBAKE_TOOL_GPU_GPUSTATS_H_
