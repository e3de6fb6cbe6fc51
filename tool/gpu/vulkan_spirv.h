// What a GL driver gets, turned into Vulkan SPIR-V for the null-device host: each target's text
// as emitted, compiled in process by glslang under its relaxed Vulkan rules (the equivalent of
// `glslangValidator -V -R --amb --aml`: loose uniforms gathered into one uniform block,
// bindings and locations mapped automatically).
//
// Vulkan GLSL needs desktop #version 140+ or ES 310+, so two targets go through a stated
// version mapping, and nothing else changes:
//   #version 330, 450        as emitted
//   #version 300 es          -> #version 310 es (a superset: the text is unchanged otherwise)
//   #version 120             -> #version 330, and     #version 100 -> #version 310 es, with
//     `attribute` -> `in`, `varying` -> `out` (vertex) / `in` (fragment), `texture2D(` ->
//     `texture(`, `gl_FragColor` -> a declared `out vec4` at location 0 (whole words only).
// The ES texts keep their precision qualifiers, so mediump stays a hint ACO may take.
#ifndef SHADERBAKE_TOOL_GPU_VULKAN_SPIRV_H_
#define SHADERBAKE_TOOL_GPU_VULKAN_SPIRV_H_

#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "gpu/vulkan_host.h"

namespace sb {

struct GlslForVulkan {
  std::string vertex;
  std::string fragment;
  std::string from_version;  // "120", "330", "300 es", ... as the file says
  std::string mapping;       // empty when the texts are measured as emitted
};

// The pair re-versioned as above, or nullopt with an error in diags when the #version is not
// one this mapping knows (both stages must carry the same one).
std::optional<GlslForVulkan> map_for_vulkan(const std::string& vertex, const std::string& fragment,
                                            Diagnostics& diags);

// Both stages compiled and linked as one program (so the varyings' automatic locations agree).
// `name` prefixes glslang's messages.
std::optional<GpuProgramSpirv> compile_vulkan_spirv(const GlslForVulkan& program,
                                                    const std::string& name, Diagnostics& diags);

}  // namespace sb

#endif  // SHADERBAKE_TOOL_GPU_VULKAN_SPIRV_H_
