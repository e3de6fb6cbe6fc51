#include "devtools/report_gpu.h"

#include <set>

#include "devtools/report_format.h"

namespace sb {

using nlohmann::json;

namespace {

json family_json(const GpuFamilyResult& f) {
  if (!f.stats) return {{"error", f.error}};
  const GpuExecutable* e = f.stats->stage("fragment");
  auto get = [e](const char* name) { return e ? e->get(name).value_or(0) : 0.0; };
  return {{"vgprs", get("VGPRs")},
          {"sgprs", get("SGPRs")},
          {"waves", get("Subgroups per SIMD")},
          {"spilled_vgprs", get("Spilled VGPRs")},
          {"spilled_sgprs", get("Spilled SGPRs")},
          {"scratch_bytes", get("Scratch size")},
          {"instructions", get("Instructions")},
          {"latency", get("Latency")},
          {"inverse_throughput", get("Inverse Throughput")},
          {"code_bytes", get("Code size")},
          {"create_ms", median_create_ms(*f.stats)}};
}

double num(const json& j, const char* key) {
  return j.value(key, 0.0);
}

}  // namespace

void add_gpu_statistics(const std::vector<GpuProgram>& programs,
                        const std::vector<std::string>& families, json& programs_json) {
  if (families.empty()) return;
  auto results = measure_gpu_stats(programs, families, 1);
  for (const auto& r : results) {
    json g = {{"version", r.version}};
    if (!r.mapping.empty()) g["mapping"] = r.mapping;
    if (!r.error.empty()) g["not_measurable"] = r.error;
    json fams = json::object();
    for (const auto& f : r.families) fams[f.family] = family_json(f);
    g["families"] = fams;
    for (auto& pj : programs_json) {
      if (pj["id"] == r.name) pj["gpu"] = g;
    }
  }
}

std::string gpu_headline_cell(const json& gpu) {
  if (gpu.contains("not_measurable")) return "not measurable";
  std::string waves, spills;
  for (const auto& [name, f] : gpu["families"].items()) {
    if (f.contains("error")) return "–";
    waves += (waves.empty() ? "" : "/") + fmt(num(f, "waves"), 0);
    spills +=
        (spills.empty() ? "" : "/") + fmt(num(f, "spilled_vgprs") + num(f, "spilled_sgprs"), 0);
  }
  return waves + ", spills " + spills;
}

void md_gpu_section(const json& doc, std::ostringstream& md) {
  std::vector<std::string> families;
  for (const auto& p : doc["programs"]) {
    if (!p.contains("gpu")) continue;
    for (const auto& [name, f] : p["gpu"]["families"].items()) families.push_back(name);
    break;
  }
  if (families.empty()) return;
  md << "\n## AMD compiler (ACO) per family\n\n"
        "Each program's text as the driver gets it, through glslang (relaxed Vulkan rules) and "
        "AMD's compiler on RADV's null device: an AMD Vulkan proxy for the GL path, ACO's static "
        "estimates, not measured frames. Each cell: fragment VGPRs, waves per SIMD, spilled "
        "VGPRs+SGPRs, instructions, inverse throughput (ACO's estimate), pipeline creation ms "
        "(shader cache off).\n\n| Program |";
  for (const auto& f : families) {
    const GpuFamily* fam = find_gpu_family(f);
    md << " " << f << (fam ? std::string(" (") + fam->gfx + ")" : "") << " |";
  }
  md << "\n|---|";
  for (std::size_t i = 0; i < families.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& p : doc["programs"]) {
    if (!p.contains("gpu")) continue;
    const json& g = p["gpu"];
    md << "| `" << p["id"].get<std::string>() << "` |";
    if (g.contains("not_measurable")) {
      md << " not measurable: " << g["not_measurable"].get<std::string>() << " |\n";
      continue;
    }
    for (const auto& f : families) {
      const json& c = g["families"].value(f, json::object());
      if (c.contains("error")) {
        md << " – |";
        continue;
      }
      md << " " << fmt(num(c, "vgprs"), 0) << " v, " << fmt(num(c, "waves"), 0) << " w, "
         << fmt(num(c, "spilled_vgprs") + num(c, "spilled_sgprs"), 0) << " sp, "
         << fmt(num(c, "instructions"), 0) << " i, " << fmt(num(c, "inverse_throughput"), 0)
         << " t, " << fmt(num(c, "create_ms"), 0) << " ms |";
    }
    md << "\n";
  }
  std::set<std::string> mappings;
  for (const auto& p : doc["programs"]) {
    if (p.contains("gpu") && p["gpu"].contains("mapping")) mappings.insert(p["gpu"]["mapping"]);
  }
  if (!mappings.empty()) md << "\nVersion mappings (tool/gpu/vulkan_spirv.h):";
  for (const auto& m : mappings) md << " " << m << ";";
  if (!mappings.empty()) md << " the other targets are measured as emitted.\n";
}

}  // namespace sb
