// The report's AMD columns: every program it measured also goes through ACO on RADV's null
// device (tool/gpu) for each family, and results.json records the fragment stage's figures per
// program. An AMD Vulkan proxy for the GL path: the compiler's static estimates, not frames.
#pragma once

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gpu/gpustats.h"

namespace sb {

// Measures `programs` (named by their report ids) on `families` and sets each program's
// "gpu" object in `programs_json` (an array of program objects with "id"): per family
// {vgprs, sgprs, waves, spilled_vgprs, spilled_sgprs, scratch_bytes, instructions, latency,
// inverse_throughput, code_bytes, create_ms} or {error}; plus the version mapping, or
// "not_measurable" with the reason.
void add_gpu_statistics(const std::vector<GpuProgram>& programs,
                        const std::vector<std::string>& families, nlohmann::json& programs_json);

// "1/1/1/6/6/10" waves per family and the spills beside them, for the headline table.
std::string gpu_headline_cell(const nlohmann::json& gpu);

// The section "AMD compiler (ACO) per family": one row per program, one column per family.
void md_gpu_section(const nlohmann::json& doc, std::ostringstream& md);

}  // namespace sb
