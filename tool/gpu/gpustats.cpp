#include "gpu/gpustats.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "gpu/vulkan_spirv.h"

namespace sb {

const std::vector<GpuFamily>& gpu_families() {
  // Waves per SIMD at the lowest register use, as ACO counts them (its max_waves_per_simd).
  static const std::vector<GpuFamily> kFamilies = {
      {"tahiti", "gfx6", 10},  {"polaris10", "gfx8", 8},  {"vega10", "gfx9", 10},
      {"navi10", "gfx10", 20}, {"navi21", "gfx10.3", 16}, {"gfx1100", "gfx11", 16},
  };
  return kFamilies;
}

const GpuFamily* find_gpu_family(const std::string& name) {
  for (const auto& f : gpu_families()) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

const GpuFamilyResult* GpuProgramResult::family(const std::string& wanted) const {
  for (const auto& f : families) {
    if (f.family == wanted) return &f;
  }
  return nullptr;
}

std::string family_names() {
  std::string names;
  for (const auto& f : gpu_families()) names += std::string(names.empty() ? "" : ", ") + f.name;
  return names;
}

double median_create_ms(const GpuPipelineStats& stats) {
  if (stats.create_ms.empty()) return 0;
  std::vector<double> v = stats.create_ms;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::vector<GpuProgramResult> measure_gpu_stats(const std::vector<GpuProgram>& programs,
                                                const std::vector<std::string>& families,
                                                int repeats) {
  std::vector<GpuProgramResult> results;
  std::vector<std::optional<GpuProgramSpirv>> spirv;
  for (const auto& p : programs) {
    GpuProgramResult r{p.name, "", "", "", {}};
    Diagnostics diags;
    auto mapped = map_for_vulkan(p.vertex, p.fragment, diags);
    if (mapped) {
      r.version = mapped->from_version;
      r.mapping = mapped->mapping;
      spirv.push_back(compile_vulkan_spirv(*mapped, p.name, diags));
    } else {
      spirv.push_back(std::nullopt);
    }
    if (diags.has_errors()) r.error = diags.all().front().message;
    results.push_back(std::move(r));
  }
  for (const auto& family : families) {
    std::string open_error;
    std::unique_ptr<VulkanNullDevice> device;
    if (find_gpu_family(family) == nullptr) {
      open_error = "unknown family '" + family + "' (measured: " + family_names() + ")";
    } else {
      device = VulkanNullDevice::open(family, &open_error);
    }
    for (size_t i = 0; i < programs.size(); ++i) {
      if (!spirv[i]) continue;
      GpuFamilyResult f{family, device ? device->device_name() : "", open_error, std::nullopt};
      if (device) f.stats = device->measure(*spirv[i], repeats, &f.error);
      results[i].families.push_back(std::move(f));
    }
  }
  return results;
}

namespace {

std::string cell(const GpuExecutable* e, const char* name) {
  if (!e) return "–";
  auto v = e->get(name);
  if (!v) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", *v);
  return buf;
}

}  // namespace

std::string gpu_stats_table(const std::vector<GpuProgramResult>& results) {
  std::string out =
      "| Program | Family | VGPRs | SGPRs | Waves/SIMD | Spilled VGPRs | Spilled SGPRs | Scratch "
      "B | Instructions | Latency | Inverse throughput | Code bytes | Create ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : results) {
    if (!r.error.empty()) {
      out += "| `" + r.name + "` | – | not measurable: " + r.error + " |\n";
      continue;
    }
    for (const auto& f : r.families) {
      out += "| `" + r.name + "` | " + f.family + " | ";
      if (!f.stats) {
        out += "no measurement: " + f.error + " |\n";
        continue;
      }
      const GpuExecutable* e = f.stats->stage("fragment");
      for (const char* s :
           {"VGPRs", "SGPRs", "Subgroups per SIMD", "Spilled VGPRs", "Spilled SGPRs",
            "Scratch size", "Instructions", "Latency", "Inverse Throughput", "Code size"}) {
        out += cell(e, s) + " | ";
      }
      char ms[32];
      std::snprintf(ms, sizeof ms, "%.1f", median_create_ms(*f.stats));
      out += std::string(ms) + " |\n";
    }
  }
  return out;
}

std::string gpu_stats_json(const std::vector<GpuProgramResult>& results) {
  nlohmann::ordered_json programs = nlohmann::ordered_json::array();
  for (const auto& r : results) {
    nlohmann::ordered_json p{{"name", r.name}, {"version", r.version}};
    if (!r.mapping.empty()) p["mapping"] = r.mapping;
    if (!r.error.empty()) p["not_measurable"] = r.error;
    nlohmann::ordered_json fams = nlohmann::ordered_json::array();
    for (const auto& f : r.families) {
      nlohmann::ordered_json j{{"family", f.family}, {"device", f.device}};
      if (!f.stats) {
        j["error"] = f.error;
      } else {
        j["create_ms"] = f.stats->create_ms;
        j["create_ms_median"] = median_create_ms(*f.stats);
        nlohmann::ordered_json stages = nlohmann::ordered_json::object();
        for (const auto& e : f.stats->executables) {
          nlohmann::ordered_json s = nlohmann::ordered_json::object();
          for (const auto& st : e.statistics) s[st.name] = st.value;
          stages[e.stage] = s;
        }
        j["stages"] = stages;
      }
      fams.push_back(j);
    }
    p["families"] = fams;
    programs.push_back(p);
  }
  nlohmann::ordered_json root{
      {"what", "ACO (RADV null device) static statistics of the Vulkan SPIR-V of each program"},
      {"programs", programs}};
  return root.dump(2) + "\n";
}

}  // namespace sb
