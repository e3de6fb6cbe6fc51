#include "gpu/vulkan_host.h"

#include <chrono>
#include <cstdlib>
#include <cstring>

#include "gpu/vulkan_api.h"
#include "runtime/hosts/host_library.h"

namespace sb {

namespace {

sbrt::HostLibrary& vulkan_library() {
  static sbrt::HostLibrary library({"libvulkan.so.1", "libvulkan.so"});
  return library;
}

template <typename Fn>
bool instance_fn(VulkanNullDevice::Api& api, VkInstance instance, const char* name, Fn* fn) {
  *fn = reinterpret_cast<Fn>(api.vkGetInstanceProcAddr(instance, name));
  return *fn != nullptr;
}

template <typename Fn>
bool device_fn(VulkanNullDevice::Api& api, const char* name, Fn* fn) {
  *fn = reinterpret_cast<Fn>(api.vkGetDeviceProcAddr(api.device, name));
  return *fn != nullptr;
}

bool create_instance(VulkanNullDevice::Api& api, std::string* error) {
  PFN_vkCreateInstance create = nullptr;
  instance_fn(api, VK_NULL_HANDLE, "vkCreateInstance", &create);
  if (create == nullptr) {
    *error = "the Vulkan loader has no vkCreateInstance";
    return false;
  }
  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "shaderbake gpustats";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pApplicationInfo = &app;
  VkResult r = create(&info, nullptr, &api.instance);
  if (r != VK_SUCCESS) {
    *error = "vkCreateInstance failed (" + std::to_string(r) +
             "): no Vulkan driver (install mesa-vulkan-drivers)";
    return false;
  }
  return instance_fn(api, api.instance, "vkDestroyInstance", &api.vkDestroyInstance) &&
         instance_fn(api, api.instance, "vkEnumeratePhysicalDevices",
                     &api.vkEnumeratePhysicalDevices) &&
         instance_fn(api, api.instance, "vkGetPhysicalDeviceProperties",
                     &api.vkGetPhysicalDeviceProperties) &&
         instance_fn(api, api.instance, "vkCreateDevice", &api.vkCreateDevice) &&
         instance_fn(api, api.instance, "vkGetDeviceProcAddr", &api.vkGetDeviceProcAddr);
}

// RADV's null device: AMD's vendor id and a name that says so. A real AMD GPU is never picked.
VkPhysicalDevice find_null_device(VulkanNullDevice::Api& api, std::string* name) {
  uint32_t count = 0;
  api.vkEnumeratePhysicalDevices(api.instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  api.vkEnumeratePhysicalDevices(api.instance, &count, devices.data());
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties props{};
    api.vkGetPhysicalDeviceProperties(d, &props);
    if (props.vendorID == 0x1002 && std::strstr(props.deviceName, "Null hardware") != nullptr) {
      *name = props.deviceName;
      return d;
    }
  }
  return VK_NULL_HANDLE;
}

bool create_device(VulkanNullDevice::Api& api, VkPhysicalDevice physical, std::string* error) {
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{};
  queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue.queueFamilyIndex = 0;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR exec{};
  exec.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR;
  exec.pipelineExecutableInfo = VK_TRUE;
  const char* extensions[] = {VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME};
  VkDeviceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.pNext = &exec;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = 1;
  info.ppEnabledExtensionNames = extensions;
  VkResult r = api.vkCreateDevice(physical, &info, nullptr, &api.device);
  if (r != VK_SUCCESS) {
    *error = "vkCreateDevice on the null device failed (" + std::to_string(r) + ")";
    return false;
  }
#define SB_DEVICE_FN(name) device_fn(api, #name, &api.name)
  bool ok = SB_DEVICE_FN(vkDestroyDevice) && SB_DEVICE_FN(vkCreateShaderModule) &&
            SB_DEVICE_FN(vkDestroyShaderModule) && SB_DEVICE_FN(vkCreateDescriptorSetLayout) &&
            SB_DEVICE_FN(vkDestroyDescriptorSetLayout) && SB_DEVICE_FN(vkCreatePipelineLayout) &&
            SB_DEVICE_FN(vkDestroyPipelineLayout) && SB_DEVICE_FN(vkCreateRenderPass) &&
            SB_DEVICE_FN(vkDestroyRenderPass) && SB_DEVICE_FN(vkCreateGraphicsPipelines) &&
            SB_DEVICE_FN(vkDestroyPipeline) && SB_DEVICE_FN(vkGetPipelineExecutablePropertiesKHR) &&
            SB_DEVICE_FN(vkGetPipelineExecutableStatisticsKHR);
#undef SB_DEVICE_FN
  if (!ok) *error = "the null device lacks VK_KHR_pipeline_executable_properties";
  return ok;
}

}  // namespace

std::unique_ptr<VulkanNullDevice> VulkanNullDevice::open(const std::string& family,
                                                         std::string* error) {
  auto& library = vulkan_library();
  if (!library.loaded()) {
    *error = "no Vulkan loader (libvulkan.so.1: install libvulkan1 and mesa-vulkan-drivers): " +
             library.error();
    return nullptr;
  }
  std::unique_ptr<VulkanNullDevice> host(new VulkanNullDevice);
  host->api_ = std::make_unique<Api>();
  Api& api = *host->api_;
  if (!library.resolve("vkGetInstanceProcAddr", &api.vkGetInstanceProcAddr)) {
    *error = "libvulkan.so.1 has no vkGetInstanceProcAddr";
    return nullptr;
  }
  // Read by RADV when it enumerates devices (the family) and creates one (the cache).
  setenv("RADV_FORCE_FAMILY", family.c_str(), 1);
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  // And RADV's in-memory cache off (measured: without it a repeat creation takes 0.1 ms).
  const char* debug = std::getenv("RADV_DEBUG");
  std::string flags = debug ? debug : "";
  if (flags.find("nocache") == std::string::npos) {
    setenv("RADV_DEBUG", (flags.empty() ? "nocache" : flags + ",nocache").c_str(), 1);
  }
  if (!create_instance(api, error)) return nullptr;
  VkPhysicalDevice physical = find_null_device(api, &host->device_name_);
  if (physical == VK_NULL_HANDLE) {
    *error = "no RADV null device for family '" + family +
             "' (is mesa-vulkan-drivers installed, and is the family one RADV knows?)";
    return nullptr;
  }
  if (!create_device(api, physical, error)) return nullptr;
  return host;
}

VulkanNullDevice::~VulkanNullDevice() {
  if (!api_) return;
  if (api_->device != VK_NULL_HANDLE) api_->vkDestroyDevice(api_->device, nullptr);
  if (api_->instance != VK_NULL_HANDLE) api_->vkDestroyInstance(api_->instance, nullptr);
}

}  // namespace sb
