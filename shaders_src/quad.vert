#version 450
// Two triangles cover the window; each vertex carries its ray through the canvas
// (thesis 3.3: pos = eye + forward * focal + ratio * right * x + up * y; ray = pos - eye).

layout(location = 0) in vec2 a_pos;
layout(location = 0) out vec3 v_ray;

uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform float u_focal;  // 1 / tan(fov_y / 2): 3.0 for the thesis's canvas
uniform float u_aspect; // width / height

void main() {
  v_ray = u_forward * u_focal + u_right * (u_aspect * a_pos.x) + u_up * a_pos.y;
  gl_Position = vec4(a_pos, 0.0, 1.0);
}
