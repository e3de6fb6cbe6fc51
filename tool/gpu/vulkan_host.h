// A Vulkan host on RADV's null device: AMD's shader compiler (ACO) without an AMD GPU. With
// RADV_FORCE_FAMILY set, RADV offers "Null hardware (RADV FAMILY)" as a physical device that
// creates pipelines (and nothing else: no memory, no queue submissions). The host creates one
// graphics pipeline per program with VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR and reads
// every VK_KHR_pipeline_executable_properties statistic of every executable (stage).
//
// libvulkan.so.1 is opened with dlopen on first use, not linked, so a machine without a Vulkan
// loader builds and runs everything else; open() then says what is missing.
#ifndef SHADERBAKE_TOOL_GPU_VULKAN_HOST_H_
#define SHADERBAKE_TOOL_GPU_VULKAN_HOST_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sb {

// One statistic as the driver names it ("VGPRs", "Instructions", "Inverse Throughput", ...).
struct GpuStatistic {
  std::string name;
  std::string description;
  double value = 0;
};

// One executable of a pipeline: on RADV one per shader stage ("Vertex Shader", "Fragment
// Shader").
struct GpuExecutable {
  std::string name;
  std::string stage;  // "vertex", "fragment", or "other"
  std::vector<GpuStatistic> statistics;
  // The statistic named `name`, or nullopt when the driver does not report it.
  std::optional<double> get(const std::string& name) const {
    for (const auto& s : statistics) {
      if (s.name == name) return s.value;
    }
    return std::nullopt;
  }
};

struct GpuPipelineStats {
  std::vector<GpuExecutable> executables;
  // vkCreateGraphicsPipelines wall time, one sample per fresh creation (the shader cache off).
  std::vector<double> create_ms;
  const GpuExecutable* stage(const std::string& stage) const {
    for (const auto& e : executables) {
      if (e.stage == stage) return &e;
    }
    return nullptr;
  }
};

// The vertex and fragment stages as Vulkan SPIR-V (see gpu/vulkan_spirv.h).
struct GpuProgramSpirv {
  std::vector<uint32_t> vertex;
  std::vector<uint32_t> fragment;
};

struct VulkanApi;  // gpu/vulkan_api.h, private to gpu/

class VulkanNullDevice {
 public:
  // Creates an instance and a device on RADV's null device for `family` (a RADV_FORCE_FAMILY
  // name such as "vega10"; RADV aborts the process on a name it does not know, so callers pass
  // only the families of gpu/gpustats.h). Sets RADV_FORCE_FAMILY and MESA_SHADER_CACHE_DISABLE=true
  // in this process's environment first: both are read when the instance and device are created. On
  // failure returns null and says why in *error (no loader, no RADV, unknown family).
  static std::unique_ptr<VulkanNullDevice> open(const std::string& family, std::string* error);
  ~VulkanNullDevice();
  VulkanNullDevice(const VulkanNullDevice&) = delete;
  VulkanNullDevice& operator=(const VulkanNullDevice&) = delete;

  const std::string& device_name() const { return device_name_; }

  // Creates the program's pipeline `repeats` times (each a full compile: no pipeline cache, the
  // disk cache off) and returns the statistics of the last one, or nullopt with *error.
  std::optional<GpuPipelineStats> measure(const GpuProgramSpirv& program, int repeats,
                                          std::string* error);

  using Api = VulkanApi;  // the entry points, resolved through vkGetInstanceProcAddr

 private:
  VulkanNullDevice() = default;
  std::unique_ptr<Api> api_;
  std::string device_name_;
};

}  // namespace sb

#endif  // SHADERBAKE_TOOL_GPU_VULKAN_HOST_H_
