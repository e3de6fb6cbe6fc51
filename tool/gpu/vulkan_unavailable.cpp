// The null-device host where the build found no Vulkan headers (libvulkan-dev): every family
// reports why there is no measurement, and everything else builds and runs.
#include "gpu/vulkan_host.h"

namespace sb {

struct VulkanApi {};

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
