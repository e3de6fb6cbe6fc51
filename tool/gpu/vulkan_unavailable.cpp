// The null-device host where the build found no Vulkan headers (libvulkan-dev): every family
// reports why there is no measurement, and everything else builds and runs.
#include "gpu/vulkan_host.h"

namespace sb {

struct VulkanApi {};

std::optional<double> GpuExecutable::get(const std::string& wanted) const {
  for (const auto& s : statistics) {
    if (s.name == wanted) return s.value;
  }
  return std::nullopt;
}

const GpuExecutable* GpuPipelineStats::stage(const std::string& wanted) const {
  for (const auto& e : executables) {
    if (e.stage == wanted) return &e;
  }
  return nullptr;
}

std::unique_ptr<VulkanNullDevice> VulkanNullDevice::open(const std::string&, std::string* error) {
  *error =
      "built without the Vulkan headers (install libvulkan-dev and mesa-vulkan-drivers, "
      "then reconfigure)";
  return nullptr;
}

VulkanNullDevice::~VulkanNullDevice() = default;

std::optional<GpuPipelineStats> VulkanNullDevice::measure(const GpuProgramSpirv&, int,
                                                          std::string* error) {
  *error = "built without the Vulkan headers";
  return std::nullopt;
}

}  // namespace sb
