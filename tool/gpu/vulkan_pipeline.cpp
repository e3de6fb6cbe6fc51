// VulkanNullDevice::measure: the program's descriptor layout and vertex inputs read back from
// its SPIR-V (SPIRV-Cross reflection), one graphics pipeline into a one-attachment render pass,
// and every executable statistic the driver reports.
#include <chrono>
#include <map>
#include <spirv_cross/spirv_cross.hpp>

#include "gpu/vulkan_api.h"
#include "gpu/vulkan_host.h"

namespace sb {
namespace {

using Api = VulkanNullDevice::Api;

struct Binding {
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  uint32_t count = 1;
};
using SetLayouts = std::map<uint32_t, std::map<uint32_t, Binding>>;  // set -> binding -> what

void add_resources(const spirv_cross::Compiler& c,
                   const spirv_cross::SmallVector<spirv_cross::Resource>& list,
                   VkDescriptorType type, SetLayouts* sets) {
  for (const auto& r : list) {
    uint32_t set = c.get_decoration(r.id, spv::DecorationDescriptorSet);
    uint32_t binding = c.get_decoration(r.id, spv::DecorationBinding);
    const auto& t = c.get_type(r.type_id);
    Binding b{type, t.array.empty() ? 1u : t.array[0]};
    (*sets)[set][binding] = b;
  }
}

// Every descriptor either stage declares, and the vertex stage's inputs (location, components).
void reflect(const GpuProgramSpirv& program, SetLayouts* sets,
             std::vector<std::pair<uint32_t, uint32_t>>* inputs) {
  for (const auto* words : {&program.vertex, &program.fragment}) {
    spirv_cross::Compiler c(*words);
    auto res = c.get_shader_resources();
    add_resources(c, res.uniform_buffers, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets);
    add_resources(c, res.storage_buffers, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sets);
    add_resources(c, res.sampled_images, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sets);
    add_resources(c, res.separate_images, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, sets);
    add_resources(c, res.separate_samplers, VK_DESCRIPTOR_TYPE_SAMPLER, sets);
    add_resources(c, res.storage_images, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, sets);
    if (words != &program.vertex) continue;
    for (const auto& in : res.stage_inputs) {
      uint32_t location = c.get_decoration(in.id, spv::DecorationLocation);
      inputs->push_back({location, c.get_type(in.type_id).vecsize});
    }
  }
}

// The handles one measurement creates, destroyed in reverse order whatever happens.
struct PipelineObjects {
  Api& api;
  std::vector<VkDescriptorSetLayout> set_layouts;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkShaderModule modules[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
  VkPipeline pipeline = VK_NULL_HANDLE;
  ~PipelineObjects() {
    if (pipeline) api.vkDestroyPipeline(api.device, pipeline, nullptr);
    for (VkShaderModule m : modules) {
      if (m) api.vkDestroyShaderModule(api.device, m, nullptr);
    }
    if (render_pass) api.vkDestroyRenderPass(api.device, render_pass, nullptr);
    if (layout) api.vkDestroyPipelineLayout(api.device, layout, nullptr);
    for (auto l : set_layouts) api.vkDestroyDescriptorSetLayout(api.device, l, nullptr);
  }
};

bool create_layout(PipelineObjects& o, const SetLayouts& sets) {
  uint32_t set_count = sets.empty() ? 0 : sets.rbegin()->first + 1;
  for (uint32_t s = 0; s < set_count; ++s) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    auto it = sets.find(s);
    if (it != sets.end()) {
      for (const auto& [index, b] : it->second) {
        bindings.push_back({index, b.type, b.count, VK_SHADER_STAGE_ALL_GRAPHICS, nullptr});
      }
    }
    VkDescriptorSetLayoutCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    info.bindingCount = static_cast<uint32_t>(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout l = VK_NULL_HANDLE;
    if (o.api.vkCreateDescriptorSetLayout(o.api.device, &info, nullptr, &l) != VK_SUCCESS) {
      return false;
    }
    o.set_layouts.push_back(l);
  }
  VkPipelineLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  info.setLayoutCount = static_cast<uint32_t>(o.set_layouts.size());
  info.pSetLayouts = o.set_layouts.data();
  return o.api.vkCreatePipelineLayout(o.api.device, &info, nullptr, &o.layout) == VK_SUCCESS;
}

bool create_render_pass(PipelineObjects& o) {
  VkAttachmentDescription color{};
  color.format = VK_FORMAT_R8G8B8A8_UNORM;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkRenderPassCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  return o.api.vkCreateRenderPass(o.api.device, &info, nullptr, &o.render_pass) == VK_SUCCESS;
}

bool create_modules(PipelineObjects& o, const GpuProgramSpirv& program) {
  const std::vector<uint32_t>* words[2] = {&program.vertex, &program.fragment};
  for (int i = 0; i < 2; ++i) {
    VkShaderModuleCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    info.codeSize = words[i]->size() * sizeof(uint32_t);
    info.pCode = words[i]->data();
    if (o.api.vkCreateShaderModule(o.api.device, &info, nullptr, &o.modules[i]) != VK_SUCCESS) {
      return false;
    }
  }
  return true;
}

// Fixed-function state that does not change the shaders' code: a triangle list, one viewport
// and scissor (dynamic), no blending, no depth.
struct FixedState {
  VkVertexInputBindingDescription binding{};
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPipelineVertexInputStateCreateInfo vertex_input{};
  VkPipelineInputAssemblyStateCreateInfo assembly{};
  VkPipelineViewportStateCreateInfo viewport{};
  VkPipelineRasterizationStateCreateInfo raster{};
  VkPipelineMultisampleStateCreateInfo multisample{};
  VkPipelineColorBlendAttachmentState blend_attachment{};
  VkPipelineColorBlendStateCreateInfo blend{};
  VkDynamicState dynamic_states[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{};

  explicit FixedState(const std::vector<std::pair<uint32_t, uint32_t>>& inputs) {
    static const VkFormat kFormats[] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32_SFLOAT,
                                        VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT};
    binding = {0, 16, VK_VERTEX_INPUT_RATE_VERTEX};
    for (const auto& [location, components] : inputs) {
      attributes.push_back({location, 0, kFormats[(components < 1 ? 1 : components) - 1], 0});
    }
    vertex_input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
    vertex_input.vertexBindingDescriptionCount = attributes.empty() ? 0 : 1;
    vertex_input.pVertexBindingDescriptions = &binding;
    vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
    vertex_input.pVertexAttributeDescriptions = attributes.data();
    assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    blend_attachment.colorWriteMask = 0xf;
    blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
    blend.attachmentCount = 1;
    blend.pAttachments = &blend_attachment;
    dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;
  }
};

const char* stage_name(VkShaderStageFlags stages) {
  if (stages & VK_SHADER_STAGE_FRAGMENT_BIT) return "fragment";
  if (stages & VK_SHADER_STAGE_VERTEX_BIT) return "vertex";
  return "other";
}

double statistic_value(const VkPipelineExecutableStatisticKHR& s) {
  switch (s.format) {
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR:
      return s.value.b32 ? 1 : 0;
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR:
      return static_cast<double>(s.value.i64);
    case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR:
      return static_cast<double>(s.value.u64);
    default:
      return s.value.f64;
  }
}

std::vector<GpuExecutable> read_statistics(Api& api, VkPipeline pipeline) {
  VkPipelineInfoKHR info{VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR, nullptr, pipeline};
  uint32_t count = 0;
  api.vkGetPipelineExecutablePropertiesKHR(api.device, &info, &count, nullptr);
  std::vector<VkPipelineExecutablePropertiesKHR> props(
      count, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR, nullptr, 0, {}, {}, 0});
  api.vkGetPipelineExecutablePropertiesKHR(api.device, &info, &count, props.data());
  std::vector<GpuExecutable> out;
  for (uint32_t i = 0; i < count; ++i) {
    VkPipelineExecutableInfoKHR exec{VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR, nullptr,
                                     pipeline, i};
    uint32_t n = 0;
    api.vkGetPipelineExecutableStatisticsKHR(api.device, &exec, &n, nullptr);
    std::vector<VkPipelineExecutableStatisticKHR> stats(n);
    for (auto& s : stats) s.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR;
    api.vkGetPipelineExecutableStatisticsKHR(api.device, &exec, &n, stats.data());
    GpuExecutable e{props[i].name, stage_name(props[i].stages), {}};
    for (const auto& s : stats) e.statistics.push_back({s.name, s.description, statistic_value(s)});
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

std::optional<GpuPipelineStats> VulkanNullDevice::measure(const GpuProgramSpirv& program,
                                                          int repeats, std::string* error) {
  SetLayouts sets;
  std::vector<std::pair<uint32_t, uint32_t>> inputs;
  reflect(program, &sets, &inputs);
  PipelineObjects o{*api_, {}};
  if (!create_layout(o, sets) || !create_render_pass(o) || !create_modules(o, program)) {
    *error = "could not create the pipeline layout, render pass or shader modules";
    return std::nullopt;
  }
  FixedState fixed(inputs);
  VkPipelineShaderStageCreateInfo stages[2] = {};
  const VkShaderStageFlagBits bits[2] = {VK_SHADER_STAGE_VERTEX_BIT, VK_SHADER_STAGE_FRAGMENT_BIT};
  for (int i = 0; i < 2; ++i) {
    stages[i].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[i].stage = bits[i];
    stages[i].module = o.modules[i];
    stages[i].pName = "main";
  }
  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.flags = VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &fixed.vertex_input;
  info.pInputAssemblyState = &fixed.assembly;
  info.pViewportState = &fixed.viewport;
  info.pRasterizationState = &fixed.raster;
  info.pMultisampleState = &fixed.multisample;
  info.pColorBlendState = &fixed.blend;
  info.pDynamicState = &fixed.dynamic;
  info.layout = o.layout;
  info.renderPass = o.render_pass;
  GpuPipelineStats result;
  for (int i = 0; i < (repeats < 1 ? 1 : repeats); ++i) {
    if (o.pipeline) api_->vkDestroyPipeline(api_->device, o.pipeline, nullptr);
    o.pipeline = VK_NULL_HANDLE;
    auto start = std::chrono::steady_clock::now();
    VkResult r = api_->vkCreateGraphicsPipelines(api_->device, VK_NULL_HANDLE, 1, &info, nullptr,
                                                 &o.pipeline);
    auto stop = std::chrono::steady_clock::now();
    if (r != VK_SUCCESS) {
      *error = "vkCreateGraphicsPipelines failed (" + std::to_string(r) + ")";
      return std::nullopt;
    }
    result.create_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  result.executables = read_statistics(*api_, o.pipeline);
  return result;
}

}  // namespace sb
