// The master tracer. `shaderbake bake` resolves the includes, writes the scene's tables
// and settings in place of "sb:scene", and drops every part the scene does not use.

#include "sb:scene"
#include "common.glsl"
#include "camera.glsl"
#include "torus.glsl"
#include "intersect.glsl"
#include "materials.glsl"
#include "fresnel.glsl"
#include "textures.glsl"
#include "scene.glsl"
#include "bvh.glsl"
#include "shading.glsl"
#include "trace.glsl"

layout(location = 0) in vec3 v_ray;
layout(location = 0) out vec4 frag_color;

void main() {
  vec3 color = sb_trace(sb_camera_ray(v_ray));
#if SB_DISCARD_NAN
  // A colour that is not a number (a numerical failure) leaves the pixel as it was cleared.
  if (any(notEqual(color, color))) discard;
#endif
  frag_color = vec4(sb_apply_color_mode(clamp(color, 0.0, 1.0)), 1.0);
}
