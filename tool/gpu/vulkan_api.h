// The Vulkan entry points the null-device host calls, resolved at run time through
// vkGetInstanceProcAddr (libvulkan.so.1 is opened with dlopen, never linked). Private to gpu/.
#ifndef SHADERBAKE_TOOL_GPU_VULKAN_API_H_
#define SHADERBAKE_TOOL_GPU_VULKAN_API_H_

#define VK_NO_PROTOTYPES
#include <vulkan/vulkan.h>

namespace sb {

#define SB_VK_FN(name) PFN_##name name = nullptr
struct VulkanApi {
  VkInstance instance = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  SB_VK_FN(vkGetInstanceProcAddr);
  SB_VK_FN(vkDestroyInstance);
  SB_VK_FN(vkEnumeratePhysicalDevices);
  SB_VK_FN(vkGetPhysicalDeviceProperties);
  SB_VK_FN(vkCreateDevice);
  SB_VK_FN(vkGetDeviceProcAddr);
  SB_VK_FN(vkDestroyDevice);
  SB_VK_FN(vkCreateShaderModule);
  SB_VK_FN(vkDestroyShaderModule);
  SB_VK_FN(vkCreateDescriptorSetLayout);
  SB_VK_FN(vkDestroyDescriptorSetLayout);
  SB_VK_FN(vkCreatePipelineLayout);
  SB_VK_FN(vkDestroyPipelineLayout);
  SB_VK_FN(vkCreateRenderPass);
  SB_VK_FN(vkDestroyRenderPass);
  SB_VK_FN(vkCreateGraphicsPipelines);
  SB_VK_FN(vkDestroyPipeline);
  SB_VK_FN(vkGetPipelineExecutablePropertiesKHR);
  SB_VK_FN(vkGetPipelineExecutableStatisticsKHR);
};
#undef SB_VK_FN

}  // namespace sb

#endif  // SHADERBAKE_TOOL_GPU_VULKAN_API_H_
