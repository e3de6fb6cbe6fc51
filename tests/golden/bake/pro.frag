#version 450
// The master tracer. `shaderbake bake` resolves the includes, writes the scene's tables
// and settings in place of "sb:scene", and drops every part the scene does not use.

// Scene "pro", baked by shaderbake 0.1.0.
#ifndef SB_UNROLL
#define SB_UNROLL
#endif
#define SB_SCENE_LOOP SB_UNROLL
uniform vec3 u_eye;
uniform int cfg_shadows;  // 0 or 1
uniform int cfg_glow;  // 0 or 1
uniform int cfg_normal_maps;  // 0 or 1
uniform int cfg_depth;
const int SB_MAX_DEPTH = 5;
const int SB_STACK_SIZE = 4;
const int SB_NUM_SPHERES = 108;
const int SB_NUM_SPHERE_CASTERS = 107;
const int SB_NUM_MOVING = 2;
const int SB_NUM_MOVING_CASTERS = 2;
const int SB_NUM_PLANES = 1;
const int SB_NUM_DISCS = 1;
const int SB_NUM_TRIANGLES = 14;
const int SB_NUM_TORI = 1;
uniform float u_time;
const vec4 sb_sphere[108] = vec4[](
  vec4(0.0, -1.4, -12.0, 1.5),
  vec4(3.2, -2.0, -10.8, 1.0),
  vec4(-2.8, -2.0, -10.0, 1.0),
  vec4(1.6, -2.4, -8.4, 0.6),
  vec4(-4.5, -2.2, -14.0, 0.8),
  vec4(-0.4, -2.5, -7.8, 0.5),
  vec4(-1.8, -2.6, -7.2, 0.4),
  vec4(11.5, -4.15, -12.0, 0.35),
  vec4(13.64, -3.975, -10.716, 0.525),
  vec4(11.409, -4.05, -10.559, 0.45),
  vec4(13.371, -4.125, -9.017, 0.375),
  vec4(11.139, -3.95, -9.14, 0.55),
  vec4(12.892, -4.025, -7.365, 0.475),
  vec4(10.692, -4.1, -7.767, 0.4),
  vec4(12.209, -3.925, -5.785, 0.575),
  vec4(10.078, -4.0, -6.46, 0.5),
  vec4(11.334, -4.075, -4.304, 0.425),
  vec4(9.304, -4.15, -5.24, 0.35),
  vec4(10.28, -3.975, -2.944, 0.525),
  vec4(8.383, -4.05, -4.128, 0.45),
  vec4(9.064, -4.125, -1.727, 0.375),
  vec4(7.33, -3.95, -3.139, 0.55),
  vec4(7.705, -4.025, -0.672, 0.475),
  vec4(6.162, -4.1, -2.29, 0.4),
  vec4(6.225, -3.925, 0.204, 0.575),
  vec4(4.896, -4.0, -1.594, 0.5),
  vec4(4.646, -4.075, 0.888, 0.425),
  vec4(3.554, -4.15, -1.063, 0.35),
  vec4(2.994, -3.975, 1.369, 0.525),
  vec4(2.155, -4.05, -0.704, 0.45),
  vec4(1.295, -4.125, 1.639, 0.375),
  vec4(0.722, -3.95, -0.523, 0.55),
  vec4(-0.425, -4.025, 1.693, 0.475),
  vec4(-0.722, -4.1, -0.523, 0.4),
  vec4(-2.138, -3.925, 1.532, 0.575),
  vec4(-2.155, -4.0, -0.704, 0.5),
  vec4(-3.817, -4.075, 1.158, 0.425),
  vec4(-3.554, -4.15, -1.063, 0.35),
  vec4(-5.436, -3.975, 0.576, 0.525),
  vec4(-4.896, -4.05, -1.594, 0.45),
  vec4(-6.969, -4.125, -0.205, 0.375),
  vec4(-6.162, -3.95, -2.29, 0.55),
  vec4(-8.392, -4.025, -1.171, 0.475),
  vec4(-7.33, -4.1, -3.139, 0.4),
  vec4(-9.683, -3.925, -2.309, 0.575),
  vec4(-8.383, -4.0, -4.128, 0.5),
  vec4(-10.822, -4.075, -3.599, 0.425),
  vec4(-9.304, -4.15, -5.24, 0.35),
  vec4(-11.789, -3.975, -5.021, 0.525),
  vec4(-10.078, -4.05, -6.46, 0.45),
  vec4(-12.571, -4.125, -6.554, 0.375),
  vec4(-10.692, -3.95, -7.767, 0.55),
  vec4(-13.154, -4.025, -8.172, 0.475),
  vec4(-11.139, -4.1, -9.14, 0.4),
  vec4(-13.53, -3.925, -9.851, 0.575),
  vec4(-11.409, -4.0, -10.559, 0.5),
  vec4(-13.693, -4.075, -11.564, 0.425),
  vec4(-11.5, -4.15, -12.0, 0.35),
  vec4(-13.64, -3.975, -13.284, 0.525),
  vec4(-11.409, -4.05, -13.441, 0.45),
  vec4(-13.371, -4.125, -14.983, 0.375),
  vec4(-11.139, -3.95, -14.86, 0.55),
  vec4(-12.892, -4.025, -16.635, 0.475),
  vec4(-10.692, -4.1, -16.233, 0.4),
  vec4(-12.209, -3.925, -18.215, 0.575),
  vec4(-10.078, -4.0, -17.54, 0.5),
  vec4(-11.334, -4.075, -19.696, 0.425),
  vec4(-9.304, -4.15, -18.76, 0.35),
  vec4(-10.28, -3.975, -21.056, 0.525),
  vec4(-8.383, -4.05, -19.872, 0.45),
  vec4(-9.064, -4.125, -22.273, 0.375),
  vec4(-7.33, -3.95, -20.861, 0.55),
  vec4(-7.705, -4.025, -23.328, 0.475),
  vec4(-6.162, -4.1, -21.71, 0.4),
  vec4(-6.225, -3.925, -24.204, 0.575),
  vec4(-4.896, -4.0, -22.406, 0.5),
  vec4(-4.646, -4.075, -24.888, 0.425),
  vec4(-3.554, -4.15, -22.937, 0.35),
  vec4(-2.994, -3.975, -25.369, 0.525),
  vec4(-2.155, -4.05, -23.296, 0.45),
  vec4(-1.295, -4.125, -25.639, 0.375),
  vec4(-0.722, -3.95, -23.477, 0.55),
  vec4(0.425, -4.025, -25.693, 0.475),
  vec4(0.722, -4.1, -23.477, 0.4),
  vec4(2.138, -3.925, -25.532, 0.575),
  vec4(2.155, -4.0, -23.296, 0.5),
  vec4(3.817, -4.075, -25.158, 0.425),
  vec4(3.554, -4.15, -22.937, 0.35),
  vec4(5.436, -3.975, -24.576, 0.525),
  vec4(4.896, -4.05, -22.406, 0.45),
  vec4(6.969, -4.125, -23.795, 0.375),
  vec4(6.162, -3.95, -21.71, 0.55),
  vec4(8.392, -4.025, -22.829, 0.475),
  vec4(7.33, -4.1, -20.861, 0.4),
  vec4(9.683, -3.925, -21.691, 0.575),
  vec4(8.383, -4.0, -19.872, 0.5),
  vec4(10.822, -4.075, -20.401, 0.425),
  vec4(9.304, -4.15, -18.76, 0.35),
  vec4(11.789, -3.975, -18.979, 0.525),
  vec4(10.078, -4.05, -17.54, 0.45),
  vec4(12.571, -4.125, -17.446, 0.375),
  vec4(10.692, -3.95, -16.233, 0.55),
  vec4(13.154, -4.025, -15.828, 0.475),
  vec4(11.139, -4.1, -14.86, 0.4),
  vec4(13.53, -3.925, -14.149, 0.575),
  vec4(11.409, -4.0, -13.441, 0.5),
  vec4(13.693, -4.075, -12.436, 0.425),
  vec4(-30.0, 22.0, -72.0, 5.0));
vec4 sb_sphere_at(int i) { return sb_sphere[i]; }
const int sb_sphere_mat[108] = int[](
  2,
  5,
  4,
  7,
  11,
  0,
  13,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  14,
  13,
  0,
  6,
  11,
  5,
  7,
  10,
  12);
int sb_sphere_mat_at(int i) { return sb_sphere_mat[i]; }
const vec4 sb_moving_base[2] = vec4[](
  vec4(0.0, -0.8, -12.0, 0.4),
  vec4(4.8, -1.5, -14.5, 0.8));
vec4 sb_moving_base_at(int i) { return sb_moving_base[i]; }
const vec4 sb_moving_u[2] = vec4[](
  vec4(2.6, 0.0, 0.0, 0.31415927),
  vec4(0.0, 0.0, 0.0, 1.5707964));
vec4 sb_moving_u_at(int i) { return sb_moving_u[i]; }
const vec4 sb_moving_v[2] = vec4[](
  vec4(0.0, 0.0, -2.6, 0.0),
  vec4(0.0, 0.6, 0.0, 0.0));
vec4 sb_moving_v_at(int i) { return sb_moving_v[i]; }
const int sb_moving_mat[2] = int[](
  8,
  6);
int sb_moving_mat_at(int i) { return sb_moving_mat[i]; }
const vec4 sb_plane[1] = vec4[](
  vec4(0.0, 1.0, 0.0, -4.5));
vec4 sb_plane_at(int i) { return sb_plane[i]; }
const vec4 sb_plane_u[1] = vec4[](
  vec4(0.0, 0.0, 0.25, 3.0));
vec4 sb_plane_u_at(int i) { return sb_plane_u[i]; }
const vec4 sb_plane_v[1] = vec4[](
  vec4(0.25, 0.0, 0.0, 0.0));
vec4 sb_plane_v_at(int i) { return sb_plane_v[i]; }
const int sb_plane_mat[1] = int[](
  1);
int sb_plane_mat_at(int i) { return sb_plane_mat[i]; }
const vec4 sb_disc[1] = vec4[](
  vec4(0.0, -3.0, -12.0, 9.0));
vec4 sb_disc_at(int i) { return sb_disc[i]; }
const vec3 sb_disc_n[1] = vec3[](
  vec3(0.0, 1.0, 0.0));
vec3 sb_disc_n_at(int i) { return sb_disc_n[i]; }
const int sb_disc_mat[1] = int[](
  3);
int sb_disc_mat_at(int i) { return sb_disc_mat[i]; }
const mat3 sb_tri[14] = mat3[](
  mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 0.0, 0.0), vec3(9.0, 5.0, 0.0)),
  mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 5.0, 0.0), vec3(0.0, 5.0, 0.0)),
  mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(2.6, 2.6, 0.0)),
  mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 2.6, 0.0), vec3(2.6, 0.0, 0.0)),
  mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 0.0, 0.0), vec3(2.6, 2.6, 0.0)),
  mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 2.6, 0.0), vec3(0.0, 2.6, 0.0)),
  mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 0.0), vec3(2.6, 0.0, 2.6)),
  mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 2.6), vec3(0.0, 0.0, 2.6)),
  mat3(vec3(-7.8, -0.1, -14.3), vec3(0.0, 0.0, 2.6), vec3(2.6, 0.0, 2.6)),
  mat3(vec3(-7.8, -0.1, -14.3), vec3(2.6, 0.0, 2.6), vec3(2.6, 0.0, 0.0)),
  mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 0.0, 2.6), vec3(0.0, 2.6, 2.6)),
  mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 2.6, 0.0)),
  mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(0.0, 2.6, 2.6)),
  mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 0.0, 2.6)));
mat3 sb_tri_at(int i) { return sb_tri[i]; }
const int sb_tri_mat[14] = int[](
  7,
  7,
  4,
  4,
  4,
  4,
  4,
  4,
  4,
  4,
  4,
  4,
  4,
  4);
int sb_tri_mat_at(int i) { return sb_tri_mat[i]; }
const vec3 sb_torus_centre[1] = vec3[](
  vec3(-6.5, -1.4, -13.0));
vec3 sb_torus_centre_at(int i) { return sb_torus_centre[i]; }
const mat3 sb_torus_frame[1] = mat3[](
  mat3(vec3(0.0, -0.19611613, 0.9805807), vec3(0.9593508, -0.2767358, -0.055347163), vec3(0.28221625, 0.94072086, 0.18814418)));
mat3 sb_torus_frame_at(int i) { return sb_torus_frame[i]; }
const vec2 sb_torus_radii[1] = vec2[](
  vec2(0.8, 0.28));
vec2 sb_torus_radii_at(int i) { return sb_torus_radii[i]; }
const int sb_torus_mat[1] = int[](
  9);
int sb_torus_mat_at(int i) { return sb_torus_mat[i]; }
const int SB_NUM_MATERIALS = 15;
const vec4 sb_mat_albedo[15] = vec4[](
  vec4(0.15, 0.3, 0.85, 0.0),
  vec4(1.0, 1.0, 1.0, 0.0),
  vec4(1.0, 1.0, 1.0, 0.0),
  vec4(0.5, 0.55, 0.6, 0.0),
  vec4(0.96, 0.98, 1.0, 2.0),
  vec4(1.0, 1.0, 1.0, 3.0),
  vec4(0.15, 0.7, 0.2, 0.0),
  vec4(0.9, 0.9, 0.92, 1.0),
  vec4(1.0, 1.0, 1.0, 0.0),
  vec4(0.95, 0.45, 0.1, 0.0),
  vec4(0.55, 0.2, 0.75, 0.0),
  vec4(0.85, 0.15, 0.12, 0.0),
  vec4(1.0, 0.92, 0.65, 4.0),
  vec4(0.9, 0.9, 0.9, 0.0),
  vec4(0.9, 0.8, 0.2, 0.0));
vec4 sb_mat_albedo_at(int i) { return sb_mat_albedo[i]; }
const vec4 sb_mat_spec[15] = vec4[](
  vec4(0.5, 30.0, 1.5, 0.0),
  vec4(0.1, 30.0, 1.5, 0.0),
  vec4(0.25, 40.0, 1.5, 0.0),
  vec4(0.1, 30.0, 1.5, 0.0),
  vec4(0.9, 80.0, 1.5, 0.0),
  vec4(0.8, 60.0, 1.5, 0.0),
  vec4(0.5, 30.0, 1.5, 0.0),
  vec4(0.6, 30.0, 1.5, 0.0),
  vec4(0.05, 30.0, 1.5, 0.0),
  vec4(0.6, 50.0, 1.5, 0.0),
  vec4(0.5, 30.0, 1.5, 0.0),
  vec4(0.5, 30.0, 1.5, 0.0),
  vec4(0.5, 30.0, 1.5, 0.0),
  vec4(0.5, 30.0, 1.5, 0.0),
  vec4(0.5, 30.0, 1.5, 0.0));
vec4 sb_mat_spec_at(int i) { return sb_mat_spec[i]; }
const vec4 sb_mat_n[15] = vec4[](
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, 0.0),
  vec4(1.0, 1.0, 1.0, 1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(0.143, 0.374, 1.442, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, 3.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0),
  vec4(1.0, 1.0, 1.0, -1.0));
vec4 sb_mat_n_at(int i) { return sb_mat_n[i]; }
const vec4 sb_mat_k[15] = vec4[](
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, 2.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(3.983, 2.385, 1.603, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, 4.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0),
  vec4(0.0, 0.0, 0.0, -1.0));
vec4 sb_mat_k_at(int i) { return sb_mat_k[i]; }
const int SB_NUM_LIGHTS = 3;
vec3 sb_light_pos(int i) {
  vec3 v = vec3(0.0);
  if (i == 0) v = vec3(10.0, 12.0, -2.0);
  if (i == 1) v = vec3(-10.0, 9.0, -6.0);
  if (i == 2) v = vec3(-30.0, 22.0, -72.0);
  return v;
}
vec3 sb_light_color(int i) {
  vec3 v = vec3(0.0);
  if (i == 0) v = vec3(0.75, 0.75, 0.75);
  if (i == 1) v = vec3(0.35, 0.3, 0.25);
  if (i == 2) v = vec3(0.45, 0.4, 0.3);
  return v;
}
const vec3 SB_AMBIENT = vec3(0.12, 0.12, 0.14);
const vec3 SB_BACKGROUND = vec3(0.6, 0.75, 0.9);
const int SB_NUM_GLOWS = 1;
const vec4 sb_glow_sphere[1] = vec4[](
  vec4(-30.0, 22.0, -72.0, 5.0));
vec4 sb_glow_sphere_at(int i) { return sb_glow_sphere[i]; }
const vec4 sb_glow_color[1] = vec4[](
  vec4(1.0, 0.65, 0.25, 14.0));
vec4 sb_glow_color_at(int i) { return sb_glow_color[i]; }
uniform sampler2D t_checker;
uniform sampler2D t_earth;
uniform sampler2D t_earth_normal;
uniform sampler2D t_moon;
uniform sampler2D t_moon_normal;
uniform sampler2D t_sky;
vec3 sb_sample_sky(vec2 uv) { return texture(t_sky, uv).rgb; }
vec3 sb_sample_texture(int slot, vec2 uv) {
  vec3 c = vec3(1.0);
  if (slot == 0) c = texture(t_checker, uv).rgb;
  if (slot == 1) c = texture(t_earth, uv).rgb;
  if (slot == 2) c = texture(t_earth_normal, uv).rgb;
  if (slot == 3) c = texture(t_moon, uv).rgb;
  if (slot == 4) c = texture(t_moon_normal, uv).rgb;
  return c;
}
uniform int cfg_color_mode;
vec3 sb_apply_color_mode(vec3 c) {
  vec3 r = c;
  if (cfg_color_mode == 1) r = c.brb;
  if (cfg_color_mode == 2) r = c.brr;
  if (cfg_color_mode == 3) r = c.rbb;
  if (cfg_color_mode == 4) r = c.ggr;
  return r;
}
const int SB_TRACE_STEPS = 31;
// Types and constants shared by every part of the tracer.

const float SB_PI = 3.14159265358979;
// Offset for secondary-ray origins, along the normal on the side the new ray leaves from:
// 2^-18 (64 float32 ulps) of the largest number the hit point was computed from: its
// coordinates, those of the ray that found it (the hit point's rounding grows with both
// |origin| and t), and the hit's own scale (Hit.scale: a sphere's radius, since a point on it
// is known only to float32's spacing at its own size; a ring's R + r, capped for a thin one;
// 0 for planes, discs, triangles and sphere rows (P, k)). Every term is a length of the
// scene, so the offset scales with it and a scene in other units is the same picture
// (tests/stability/scale_test.cpp: k = 1e-3..1e4); there is no absolute floor (highp's SB_EPS
// is only a guard against an offset of 0). No acne and no
// leaks far out or on huge objects, without a gap that shows (tests/stability: acne, leaks,
// the scene moved to 1e2..1e5, spheres of radius 1e-3..1e5). The same 2^-18 is what tells two
// hits apart (sb_nearer in scene.glsl).
const float SB_EPS = 1.0e-30;
const float SB_EPS_REL = 3.814697265625e-06;
const float SB_INF = 1.0e30;
const float SB_TINY = 1.0e-30;

// Material kinds, as baked into the w component of sb_mat_albedo.
const float SB_KIND_DIFFUSE = 0.0;
const float SB_KIND_MIRROR = 1.0;
const float SB_KIND_GLASS = 2.0;
const float SB_KIND_METAL = 3.0;
const float SB_KIND_EMISSIVE = 4.0;

struct Ray {
  vec3 origin;
  vec3 dir;
};

// A sphere row (the sphere table, sb_moving_sphere): (centre, radius), or, in a scene with a
// sphere far larger than its distance from the camera (SB_SURFACE_SPHERES; sb::surface_spheres
// decides), (P, k): P the point of the sphere's surface nearest the frame's origin (the default
// camera) and k = r / s, s = |C| - r the origin's signed height above it; the centre is
// (1 + k) P, the radius |k| |P| (sb::sphere_surface_row bakes it in double). Its tests measure
// ray origins from P, a point near them for a ground sphere far larger than the scene, so its
// surface is known to float32's spacing at the scene's coordinates instead of at its radius
// (issue 29), at the cost of a few more operations a test (ordinary scenes keep the centre).
vec4 sb_sphere_row(vec3 centre, float radius) { return vec4(centre, radius); }

// The closest hit found so far. uv and tangent are only meaningful for textured objects;
// scale is the size of the object's own numbers that the hit point's precision follows
// (sb_offset_length): a sphere's radius (0 for a row (P, k), whose points are as precise as
// their own coordinates: every point of the sphere is at least |P| from the origin), a ring's
// R + r, a triangle's longest edge, 0 for planes and discs (a point on them is as precise as
// its own coordinates).
struct Hit {
  float t;
  vec3 normal;
  int material;
  vec2 uv;
  vec3 tangent;
  float scale;
};

// Settings are pinned (const bool) or live (uniform int: SPIR-V has no bool uniforms).
bool sb_on(bool pinned) { return pinned; }
bool sb_on(int live) { return live != 0; }

Hit sb_no_hit() {
  return Hit(SB_INF, vec3(0.0, 1.0, 0.0), -1, vec2(0.0), vec3(1.0, 0.0, 0.0), 0.0);
}

// How far off the surface a secondary ray leaving p starts, along the normal (the rule above).
float sb_offset_length(vec3 p, vec3 from, float scale) {
  vec3 m = max(abs(p), abs(from));
  return max(SB_EPS, SB_EPS_REL * max(max(m.x, max(m.y, m.z)), scale));
}

vec3 sb_offset_origin(vec3 p, vec3 n, vec3 from, float scale) {
  return p + n * sb_offset_length(p, from, scale);
}
// The primary ray. The vertex shader interpolates the ray through the canvas
// (forward * focal + right * ratio * x + up * y, the thesis's 3.3 model), so the fragment
// shader only normalises it.

Ray sb_camera_ray(vec3 canvas_ray) {
  return Ray(u_eye, normalize(canvas_ray));
}
// The torus's quartic solver and normal, shared by intersect.glsl and the thesis baseline
// intersect_thesis.glsl (the two differ in where the ray origin is put and in which root they
// take, not in the solver). Inside the #if: a scene without a torus bakes none of it.
// The real roots t of |ro + t rd| on the torus around the local z axis (major radius R,
// minor radius r), solved analytically after Inigo Quilez; SB_INF where a pair of roots is
// complex. Roots of either sign are returned: the caller decides which it may take.
vec4 sb_torus_roots(vec3 ro, vec3 rd, float big_r, float small_r) {
  float po = 1.0;
  float big_r2 = big_r * big_r;
  float small_r2 = small_r * small_r;
  float m = dot(ro, ro);
  float n = dot(ro, rd);
  float k = (m - small_r2 - big_r2) * 0.5;
  float k3 = n;
  float k2 = n * n + big_r2 * rd.z * rd.z + k;
  float k1 = k * n + big_r2 * ro.z * rd.z;
  float k0 = k * k + big_r2 * ro.z * ro.z - big_r2 * small_r2;
  // Keep |c1| away from zero by solving for 1/t instead.
  if (abs(k3 * (k3 * k3 - k2) + k1) < 0.01) {
    po = -1.0;
    float tmp = k1;
    k1 = k3;
    k3 = tmp;
    k0 = 1.0 / k0;
    k1 = k1 * k0;
    k2 = k2 * k0;
    k3 = k3 * k0;
  }
  float c2 = (2.0 * k2 - 3.0 * k3 * k3) / 3.0;
  float c1 = 2.0 * (k3 * (k3 * k3 - k2) + k1);
  float c0 = (k3 * (k3 * (-3.0 * k3 * k3 + 4.0 * k2) - 8.0 * k1) + 4.0 * k0) / 3.0;
  float qq = c2 * c2 + c0;
  float rr = 3.0 * c0 * c2 - c2 * c2 * c2 - c1 * c1;
  float h = rr * rr - qq * qq * qq;
  float z = 0.0;
  if (h < 0.0) {
    float sq = sqrt(qq);
    z = 2.0 * sq * cos(acos(clamp(rr / (sq * qq), -1.0, 1.0)) / 3.0);
  } else {
    float sq = pow(sqrt(h) + abs(rr), 1.0 / 3.0);
    z = (rr >= 0.0 ? 1.0 : -1.0) * abs(sq + qq / sq);
  }
  z = c2 - z;
  float d1 = z - 3.0 * c2;
  float d2 = z * z - 3.0 * c0;
  vec4 roots = vec4(SB_INF);
  bool valid = true;
  if (abs(d1) < 1.0e-4) {
    valid = d2 >= 0.0;
    d2 = sqrt(max(d2, 0.0));
  } else {
    valid = d1 >= 0.0;
    d1 = sqrt(max(d1, 0.0) * 0.5);
    d2 = d1 != 0.0 ? c1 / d1 : 0.0;
  }
  if (valid) {
    float h1 = d1 * d1 - z + d2;
    if (h1 > 0.0) {
      h1 = sqrt(h1);
      roots.xy = vec2(-d1 - h1 - k3, -d1 + h1 - k3);
    }
    float h2 = d1 * d1 - z - d2;
    if (h2 > 0.0) {
      h2 = sqrt(h2);
      roots.zw = vec2(d1 - h2 - k3, d1 + h2 - k3);
    }
    // Solved for 1/t: back to t (a pair left at SB_INF stays there).
    if (po < 0.0) roots = vec4(roots.x < SB_INF ? 2.0 / roots.x : SB_INF,
                               roots.y < SB_INF ? 2.0 / roots.y : SB_INF,
                               roots.z < SB_INF ? 2.0 / roots.z : SB_INF,
                               roots.w < SB_INF ? 2.0 / roots.w : SB_INF);
  }
  return roots;
}

// The hit's scale for sb_offset_length: the solver's roots, refined, are good to about 2^-13
// of the torus's size (R + r), not to float32's 2^-24, so its secondary rays leave from
// 2^-13 (R + r) off the surface, capped at 2^-8 of the tube's radius for a thin ring. Both in
// units of the torus: the same at any scale.
float sb_torus_scale(vec2 radii) {
  return min(32.0 * (radii.x + radii.y), 1024.0 * radii.y);
}

// The gradient in units of R, as the intersection (its R^3 factor would overflow float32's
// squares near R = 1e13 and underflow them for a tiny torus).
vec3 sb_torus_normal(vec3 p_world, vec3 centre, mat3 frame, float big_r, float small_r) {
  float inv_r = 1.0 / big_r;
  vec3 p = ((p_world - centre) * frame) * inv_r;
  float s = small_r * inv_r;
  vec3 n = p * (dot(p, p) - s * s - vec3(1.0, 1.0, -1.0));
  return normalize(frame * n);
}
// Ray/primitive intersections. Each returns the nearest t in (t_min, t_max), or SB_INF.
// Rays are normalised (|dir| = 1).

// f + s dir (f = origin - centre), to float32's precision at the result's own magnitude. For a
// far camera or a far object f and s dir are large and nearly cancel, and rounding s dir at
// their magnitude (2^-24 |s|: 6e-4 at 1e4) would move the point off the ray. So s dir is split
// into s_hi dir_hi, exact in float32 (s_hi has at most 11 significant bits, dir_hi at most 13),
// and a small remainder; f + s_hi dir_hi is a difference of two nearby floats and itself exact
// (Sterbenz). Only floor and powers of two: no fma, no `precise`, nothing a compiler may
// reassociate, so it holds on every target (a fused multiply-add gives the same result). f
// itself is exact when origin and centre are close or one of them is 0 or coarse, which the
// camera-relative baking (scene "origin") makes the rule.
vec3 sb_ray_point(vec3 f, vec3 dir, float s) {
  float as = abs(s);
  float q = as < 2048.0 ? 1.0 : (as < 32768.0 ? 16.0 : (as < 524288.0 ? 256.0 : 4096.0));
  float s_hi = floor(s / q) * q;
  vec3 d_hi = floor(dir * 4096.0) * (1.0 / 4096.0);
  return (f + s_hi * d_hi) + (s_hi * (dir - d_hi) + (s - s_hi) * dir);
}

// Sphere, in the Ray Tracing Gems (2019) ch. 7 form: the discriminant is computed as
// r^2 - |f - (f.d)d|^2, which does not cancel catastrophically for far spheres, and the
// two roots come from the stable q = b' + sign(b') sqrt(disc).
float sb_sphere_roots(vec3 f, vec3 perp, float b, float r2, float t_min) {
  float disc = r2 - dot(perp, perp);
  float t = SB_INF;
  if (disc >= 0.0) {
    float c = dot(f, f) - r2;
    float q = b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
    float t0 = q != 0.0 ? c / q : 0.0;
    float t1 = q;
    float near_t = min(t0, t1);
    float far_t = max(t0, t1);
    t = near_t > t_min ? near_t : (far_t > t_min ? far_t : SB_INF);
  }
  return t;
}

float sb_hit_sphere(Ray ray, vec4 sphere, float t_min) {
  vec3 f = ray.origin - sphere.xyz;
  float b = -dot(f, ray.dir);
  return sb_sphere_roots(f, sb_ray_point(f, ray.dir, b), b, sphere.w * sphere.w, t_min);
}

// Shadow rays, the hottest loop (every caster for every light): the same test with the plain
// f + b dir. A shadow ray starts on a surface of the (camera-relative) scene, so b is the
// distance to a nearby occluder and b dir rounds at its small magnitude; an occluder far away
// subtends too small an angle for a 2^-24 |b| error in its silhouette to show.
float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min) {
  vec3 f = ray.origin - sphere.xyz;
  float b = -dot(f, ray.dir);
  return sb_sphere_roots(f, f + b * ray.dir, b, sphere.w * sphere.w, t_min);
}

// Plane dot(n, p) = d. Rays parallel to the plane miss (no division by zero).
float sb_hit_plane(Ray ray, vec4 plane, float t_min) {
  float denom = dot(plane.xyz, ray.dir);
  float t = SB_INF;
  if (abs(denom) > 1.0e-12) {
    float tp = (plane.w - dot(plane.xyz, ray.origin)) / denom;
    t = tp > t_min ? tp : SB_INF;
  }
  return t;
}

// Disc: the plane through the centre, then the distance test in plane coordinates.
float sb_hit_disc(Ray ray, vec4 centre_radius, vec3 normal, float t_min) {
  float t = sb_hit_plane(ray, vec4(normal, dot(normal, centre_radius.xyz)), t_min);
  if (t < SB_INF) {
    vec3 q = ray.origin - centre_radius.xyz + t * ray.dir;
    t = dot(q, q) <= centre_radius.w * centre_radius.w ? t : SB_INF;
  }
  return t;
}

// Triangle: the watertight test of Woop, Benthin and Wald (JCGT 2013). The vertices are
// taken relative to the ray origin and sheared so that the ray runs along +z; the three edge
// functions then depend only on the two vertices of their edge, so two triangles sharing an
// edge (the two halves of a baked quad share v0 and the diagonal, bit for bit) never both
// miss a ray through it. Moller-Trumbore computes the shared edge's barycentric differently
// for each triangle and leaks there (tests/stability). Both sides hit. The axis permutation
// is done with swizzles (no dynamic vector indexing, which GLSL ES 1.00 lacks).
vec3 sb_permute(vec3 v, int kz) {
  return kz == 0 ? v.yzx : (kz == 1 ? v.zxy : v);
}

// The 2D edge function p x q, made exactly antisymmetric: the pair is put in a fixed order
// first, so edge(q, p) is bit for bit -edge(p, q) even where the compiler fuses the products
// into an fma (llvmpipe does), and a shared edge's two triangles cannot both reject a ray.
float sb_edge(vec2 p, vec2 q) {
  bool swap = p.x > q.x || (p.x == q.x && p.y > q.y);
  vec2 lo = swap ? q : p;
  vec2 hi = swap ? p : q;
  float e = lo.x * hi.y - lo.y * hi.x;
  return swap ? -e : e;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min) {
  vec3 ad = abs(ray.dir);
  int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  vec3 d = sb_permute(ray.dir, kz);
  vec3 a = sb_permute(v0 - ray.origin, kz);
  vec3 b = a + sb_permute(e1, kz);
  vec3 c = a + sb_permute(e2, kz);
  // Keep the winding: a negative z component swaps x and y.
  if (d.z < 0.0) {
    d = d.yxz;
    a = a.yxz;
    b = b.yxz;
    c = c.yxz;
  }
  float sx = d.x / d.z;
  float sy = d.y / d.z;
  float sz = 1.0 / d.z;
  vec2 a2 = a.xy - vec2(sx, sy) * a.z;
  vec2 b2 = b.xy - vec2(sx, sy) * b.z;
  vec2 c2 = c.xy - vec2(sx, sy) * c.z;
  float u = sb_edge(c2, b2);
  float v = sb_edge(a2, c2);
  float w = sb_edge(b2, a2);
  float t = SB_INF;
  bool outside = (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0);
  float det = u + v + w;
  if (!outside && det != 0.0) {
    float tt = (u * a.z + v * b.z + w * c.z) * sz / det;
    t = tt > t_min ? tt : SB_INF;
  }
  return t;
}

// One Newton step on the torus's implicit quartic along the ray,
// f(t) = (|p|^2 + R^2 - r^2)^2 - 4 R^2 |p.xy|^2 with p = ro + t rd: the analytic solver's
// roots carry its cancellation; sb_torus_take's two steps take t to nearly float32's own
// precision, even from a root of a close pair (a ray leaving the tube at a grazing angle).
float sb_torus_newton(vec3 ro, vec3 rd, float big_r, float small_r, float t) {
  vec3 p = ro + t * rd;
  float big_r2 = big_r * big_r;
  float k = dot(p, p) + big_r2 - small_r * small_r;
  float f = k * k - 4.0 * big_r2 * dot(p.xy, p.xy);
  float df = 4.0 * k * dot(p, rd) - 8.0 * big_r2 * dot(p.xy, rd.xy);
  float dt = df != 0.0 ? f / df : 0.0;
  return abs(dt) < 0.1 * small_r ? t - dt : t;
}

// The nearer of `best` and root t (refined) beyond t_min. Every root is refined before it is
// judged: a ray that starts on the tube (a reflection, a shadow ray) has a root at about
// -offset, which the solver's error may put on either side of 0; refined, it lands where it
// belongs, behind the origin, and the next root is taken (no self-hit; tests/stability).
float sb_torus_take(float best, vec3 ro, vec3 rd, float big_r, float small_r, float t,
                    float t_min) {
  float tr = t;
  if (t < SB_INF) {
    tr = sb_torus_newton(ro, rd, big_r, small_r, t);
    tr = sb_torus_newton(ro, rd, big_r, small_r, tr);
  }
  return tr > t_min ? min(best, tr) : best;
}

// A torus at `centre` whose local frame is (axis_x, axis_y, axis_z = the symmetry axis).
// The ray origin moves to the bounding sphere's entry point (radius R + 2r) before the
// quartic, forwards for a far origin and backwards for one inside the sphere: the quartic is
// then always solved from a point at least r from the tube. From an origin on the tube (every
// secondary ray the torus spawns) one root is about 0 and Quilez's solver loses the others in
// float32 (6% of such rays misclassified, tests/stability). f + shift dir is computed by
// sb_ray_point so that the shifted origin is a small vector exact to its own precision, and
// rotating it into the frame loses nothing.
float sb_hit_torus(Ray ray, vec3 centre, mat3 frame, float big_r, float small_r, float t_min) {
  vec3 f = ray.origin - centre;
  float bound = big_r + 2.0 * small_r;
  float b = dot(f, ray.dir);
  vec3 perp = f - b * ray.dir;
  float disc = bound * bound - dot(perp, perp);
  float t = SB_INF;
  if (disc > 0.0) {
    float sq = sqrt(disc);
    float shift = -b - sq;
    // In units of R (a torus of major radius 1): the quartic's coefficients grow like R^12
    // in absolute units (qq^3 passes float32's range near R = 1.7e3) and the solver's
    // thresholds are absolute; in units of R they are relative to the torus's own size.
    float inv_r = 1.0 / big_r;
    float s = small_r * inv_r;
    vec3 ro = (sb_ray_point(f, ray.dir, shift) * frame) * inv_r;
    vec3 rd = ray.dir * frame;
    vec4 roots = sb_torus_roots(ro, rd, 1.0, s);
    float tl_min = (t_min - shift) * inv_r;
    float tl = sb_torus_take(SB_INF, ro, rd, 1.0, s, roots.x, tl_min);
    tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.y, tl_min);
    tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.z, tl_min);
    tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.w, tl_min);
    t = tl < SB_INF ? tl * big_r + shift : SB_INF;
  }
  return t;
}
// Materials: read from the baked tables through their NAME_at(id) accessors (a function of
// constants on GLSL ES 1.00, which may not index arrays by a computed id).

// What shading reads. What only the next ray reads (a glass's ior, a metal's n and k) is read
// after the shadow rays, so that the registers do not hold it across them (sb_ior, sb_metal_n,
// sb_metal_k).
struct Material {
  vec3 albedo;
  float kind;
  float specular;
  float shininess;
  int texture;
  int normal_map;
};

bool sb_material_known(int id) { return id >= 0 && id < SB_NUM_MATERIALS; }

Material sb_material(int id) {
  Material m = Material(vec3(0.0), SB_KIND_DIFFUSE, 0.0, 1.0, -1, -1);
  if (sb_material_known(id)) {
    vec4 albedo = sb_mat_albedo_at(id), spec = sb_mat_spec_at(id);
    m = Material(albedo.rgb, albedo.w, spec.x, spec.y, int(sb_mat_n_at(id).w), int(sb_mat_k_at(id).w));
  }
  return m;
}

float sb_ior(int id) { return sb_material_known(id) ? sb_mat_spec_at(id).z : 1.0; }
// A metal's complex index of refraction per channel: real part n, extinction k.
vec3 sb_metal_n(int id) { return sb_material_known(id) ? sb_mat_n_at(id).rgb : vec3(1.0); }
vec3 sb_metal_k(int id) { return sb_material_known(id) ? sb_mat_k_at(id).rgb : vec3(0.0); }
// Fresnel reflectance: what share of light a surface reflects at a given angle. Scene-free
// (no tables), so the stability probe (tests/stability) runs these very functions against
// analytic values.

// Schlick's approximation for dielectrics and for tinted mirrors (f0 per channel).
vec3 sb_fresnel_schlick(float cos_theta, vec3 f0) {
  float m = clamp(1.0 - cos_theta, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (vec3(1.0) - f0) * (m2 * m2 * m);
}

// Fresnel reflectance of a conductor with complex index n + ik, unpolarised light: this is
// what makes gold look like gold rather than like a yellow mirror.
vec3 sb_fresnel_conductor(float cos_theta, vec3 n, vec3 k) {
  float c = clamp(cos_theta, 0.0, 1.0);
  float c2 = c * c;
  vec3 nk2 = n * n + k * k;
  vec3 two_nc = 2.0 * n * c;
  vec3 rs = (nk2 - two_nc + c2) / (nk2 + two_nc + c2);
  vec3 rp = (nk2 * c2 - two_nc + 1.0) / (nk2 * c2 + two_nc + 1.0);
  return 0.5 * (rs + rp);
}
// Texture coordinates and normal mapping. Equirectangular textures use
// u = 0.5 + atan(d.z, d.x) / (2 pi), v = acos(d.y) / pi (v = 0 at +Y, the top image row).

vec2 sb_direction_uv(vec3 d) {
  return vec2(0.5 + atan(d.z, d.x) / (2.0 * SB_PI), acos(clamp(d.y, -1.0, 1.0)) / SB_PI);
}

// The direction of increasing u on a sphere, for its tangent frame.
vec3 sb_sphere_tangent(vec3 n) {
  vec3 t = vec3(-n.z, 0.0, n.x);
  float len2 = dot(t, t);
  return len2 > 1.0e-12 ? t * inversesqrt(len2) : vec3(1.0, 0.0, 0.0);
}

// n = normalize(2 * map - 1) in the tangent frame (T along +u, B towards the image top).
vec3 sb_apply_normal_map(vec3 n, vec3 tangent, vec3 encoded) {
  vec3 m = normalize(encoded * 2.0 - 1.0);
  vec3 t = normalize(tangent - n * dot(n, tangent));
  vec3 b = cross(t, n);
  return normalize(t * m.x + b * m.y + n * m.z);
}
// The scene loops: the closest hit for traced rays, any hit for shadow rays. The loops run
// over the baked object tables with constant bounds, reading them through the baked NAME_at(i)
// accessors: a constant array where the target has them, a function of constants where it
// does not (GLSL ES 1.00), so the loops stay loops there instead of unrolling every object.

vec4 sb_moving_sphere(int i) {
  vec4 base = sb_moving_base_at(i), u = sb_moving_u_at(i), v = sb_moving_v_at(i);
  float angle = u.w * u_time + v.w;
  return sb_sphere_row(base.xyz + u.xyz * cos(angle) + v.xyz * sin(angle), base.w);
}

void sb_record(inout Hit hit, float t, vec3 normal, int material, vec2 uv, vec3 tangent) {
  hit.t = t;
  hit.normal = normal;
  hit.material = material;
  hit.uv = uv;
  hit.tangent = tangent;
  hit.scale = 0.0;
}

// Coincident surfaces (a box's bottom in the floor plane, touching objects): a candidate
// replaces the hit so far only when it is nearer by more than SB_EPS_REL (64 float32 ulps) of
// the larger of that hit's t and the ray origin's largest coordinate, the same spacing
// sb_offset_length treats as one point. Within it the earlier object wins, in the loops'
// fixed order: spheres, moving spheres, planes, discs, triangles, tori, each table in scene
// order. float32 and the float64 reference apply the same rule, so both pick the same surface
// instead of whichever rounding puts in front, pixel by pixel.
bool sb_nearer(float t, float best_t, float origin_scale) {
  return t < best_t - SB_EPS_REL * max(best_t, origin_scale);
}

// Sphere texture coordinates come from the normal, so they are computed once for the
// closest hit (sb_finish_hit) rather than for every candidate.
void sb_record_sphere(inout Hit hit, Ray ray, float t, vec4 sphere, int material) {
  vec3 n = (ray.origin + t * ray.dir - sphere.xyz) / sphere.w;
  sb_record(hit, t, n, material, vec2(-1.0), vec3(0.0));
  hit.scale = sphere.w;
}

void sb_finish_hit(inout Hit hit) {
  if (hit.tangent == vec3(0.0)) {
    hit.uv = sb_direction_uv(hit.normal);
    hit.tangent = sb_sphere_tangent(hit.normal);
  }
}

Hit sb_find_closest(Ray ray) {
  Hit hit = sb_no_hit();
  float t_min = 0.0;
  vec3 ao = abs(ray.origin);
  float origin_scale = max(ao.x, max(ao.y, ao.z));
  // The material is looked up once, after the loop: where the tables are functions (GLSL ES
  // 1.00) a lookup is a tree of comparisons, and one in the loop body would run every time.
  int sphere_hit = -1;
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_SPHERES; i++) {
    vec4 sphere = sb_sphere_at(i);
    float t = sb_hit_sphere(ray, sphere, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      sb_record_sphere(hit, ray, t, sphere, 0);
      sphere_hit = i;
    }
  }
  // The spheres come first, so a hit so far is theirs.
  if (sphere_hit >= 0) hit.material = sb_sphere_mat_at(sphere_hit);
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_MOVING; i++) {
    vec4 sphere = sb_moving_sphere(i);
    float t = sb_hit_sphere(ray, sphere, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) sb_record_sphere(hit, ray, t, sphere, sb_moving_mat_at(i));
  }
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_PLANES; i++) {
    vec4 plane = sb_plane_at(i);
    float t = sb_hit_plane(ray, plane, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      vec3 p = ray.origin + t * ray.dir;
      vec4 pu = sb_plane_u_at(i), pv = sb_plane_v_at(i);
      vec2 uv = vec2(dot(p, pu.xyz) + pu.w, dot(p, pv.xyz) + pv.w);
      sb_record(hit, t, plane.xyz, sb_plane_mat_at(i), uv, normalize(pu.xyz));
    }
  }
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_DISCS; i++) {
    vec3 n = sb_disc_n_at(i);
    float t = sb_hit_disc(ray, sb_disc_at(i), n, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) sb_record(hit, t, n, sb_disc_mat_at(i), vec2(0.0), vec3(1.0, 0.0, 0.0));
  }
  // A triangle is one row (v0, e1, e2); its material is looked up after the loop, as above.
  int tri_hit = -1;
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TRIANGLES; i++) {
    mat3 tri = sb_tri_at(i);
    float t = sb_hit_triangle(ray, tri[0], tri[1], tri[2], t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      sb_record(hit, t, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
      tri_hit = i;
    }
  }
  // No other loop ran since, so if a triangle was recorded the hit is still that triangle.
  if (tri_hit >= 0) hit.material = sb_tri_mat_at(tri_hit);
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TORI; i++) {
    vec3 centre = sb_torus_centre_at(i);
    mat3 frame = sb_torus_frame_at(i);
    vec2 radii = sb_torus_radii_at(i);
    float t = sb_hit_torus(ray, centre, frame, radii.x, radii.y, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      vec3 n = sb_torus_normal(ray.origin + t * ray.dir, centre, frame, radii.x, radii.y);
      sb_record(hit, t, n, sb_torus_mat_at(i), vec2(0.0), vec3(1.0, 0.0, 0.0));
      hit.scale = sb_torus_scale(radii);
    }
  }
  sb_finish_hit(hit);
  return hit;
}

// True when something opaque lies between the ray origin and max_t. Emissive objects are
// baked last in each table and cast no shadow (a light sits inside the sun).
bool sb_occluded(Ray ray, float max_t) {
  bool blocked = false;
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_SPHERE_CASTERS; i++) {
    blocked = blocked || sb_hit_sphere_shadow(ray, sb_sphere_at(i), 0.0) < max_t;
  }
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_MOVING_CASTERS; i++) {
    blocked = blocked || sb_hit_sphere_shadow(ray, sb_moving_sphere(i), 0.0) < max_t;
  }
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_PLANES; i++) {
    blocked = blocked || sb_hit_plane(ray, sb_plane_at(i), 0.0) < max_t;
  }
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_DISCS; i++) {
    blocked = blocked || sb_hit_disc(ray, sb_disc_at(i), sb_disc_n_at(i), 0.0) < max_t;
  }
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TRIANGLES; i++) {
    mat3 tri = sb_tri_at(i);
    blocked = blocked || sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
  }
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TORI; i++) {
    vec2 radii = sb_torus_radii_at(i);
    blocked = blocked || sb_hit_torus(ray, sb_torus_centre_at(i), sb_torus_frame_at(i), radii.x,
                                      radii.y, 0.0) < max_t;
  }
  return blocked;
}
// Local shading: ambient + Blinn-Phong per point light, with shadow rays; the sky; the glow.

vec3 sb_background(vec3 dir) {
  return sb_sample_sky(sb_direction_uv(dir));
}

// above: where the shadow rays leave from (p lifted along n, as the reflected ray is).
vec3 sb_shade(vec3 dir, vec3 p, vec3 n, vec3 above, Material m, vec3 albedo) {
  if (m.kind == SB_KIND_EMISSIVE) return albedo;
  vec3 diffuse_weight = m.kind == SB_KIND_DIFFUSE ? albedo : vec3(0.0);
  vec3 color = SB_AMBIENT * diffuse_weight;
  for (int i = 0; i < SB_NUM_LIGHTS; i++) {
    vec3 to_light = sb_light_pos(i) - p;
    float dist = length(to_light);
    vec3 l = to_light / dist;
    float ndl = dot(n, l);
    if (ndl > 0.0) {
      float visible = 1.0;
      if (sb_on(cfg_shadows) && sb_occluded(Ray(above, l), dist)) visible = 0.0;
      vec3 h = normalize(l - dir);
      float spec = m.specular * pow(max(dot(n, h), 0.0), m.shininess);
      color += visible * sb_light_color(i) * (diffuse_weight * ndl + vec3(spec));
    }
  }
  return color;
}

// The halo around a glowing sphere (the sun): light scattered towards rays that pass near
// it, falling off with the distance of closest approach; only in front of the hit.
vec3 sb_glow(Ray ray, float hit_t) {
  vec3 glow = vec3(0.0);
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_GLOWS; i++) {
    vec4 sphere = sb_glow_sphere_at(i), color = sb_glow_color_at(i);
    vec3 to_centre = sphere.xyz - ray.origin;
    float t_close = dot(to_centre, ray.dir);
    if (t_close > 0.0 && t_close < hit_t + sphere.w) {
      vec3 perp = to_centre - t_close * ray.dir;
      float d = max(length(perp) - sphere.w, 0.0);
      float x = clamp(1.0 - d / color.w, 0.0, 1.0);
      glow += color.rgb * (x * x * x);
    }
  }
  return glow;
}
// The iterative Whitted trace (thesis 3.4.3): one loop with an explicit stack of pending
// rays. A surface that both reflects and refracts pushes the refracted ray and goes on with
// the reflected one; the loop ends when the current ray dies and the stack is empty.
// Written for GLSL ES 1.00: the loop has a constant bound (a ray tree of depth D has at most
// 2^D - 1 segments), and the stack is read and written through constant-bound select loops.
// Every stack entry lives in registers, so it holds what it must and no more: SB_STACK_SIZE is
// SB_MAX_DEPTH - 1 (scene_layout.h says why that is enough), and an entry keeps no level.

// A refracted ray waiting for its turn. The levels of the rays waiting rise strictly from the
// bottom of the stack to its top, each in 2..SB_MAX_DEPTH, so their set says each one's level:
// pending_levels holds it as a sum of 2^level, and the top's level is its highest bit.
struct Pending {
  Ray ray;
  vec3 coeff;
};

// 2^level (level in 0..SB_MAX_DEPTH), with GLSL ES 1.00's integer arithmetic.
int sb_level_bit(int level) {
  int bit = 1;
  SB_UNROLL for (int k = 1; k < SB_MAX_DEPTH + 1; k++) {
    if (k <= level) bit *= 2;
  }
  return bit;
}

vec3 sb_trace(Ray primary) {
  vec3 color = vec3(0.0);
  Ray ray = primary;
  vec3 coeff = vec3(1.0);
  int level = 1;
  Pending stack[SB_STACK_SIZE];
  SB_UNROLL for (int i = 0; i < SB_STACK_SIZE; i++) {
    stack[i] = Pending(Ray(vec3(0.0), vec3(0.0, 0.0, 1.0)), vec3(0.0));
  }
  int stack_size = 0;
  int pending_levels = 0;
  for (int step = 0; step < SB_TRACE_STEPS; step++) {
    bool alive = false;
    Hit hit = sb_find_closest(ray);
    if (sb_on(cfg_glow)) color += coeff * sb_glow(ray, hit.t);
    if (hit.material < 0) {
      color += coeff * sb_background(ray.dir);
    } else {
      Material m = sb_material(hit.material);
      vec3 p = ray.origin + hit.t * ray.dir;
      bool entering = dot(ray.dir, hit.normal) < 0.0;
      vec3 n = entering ? hit.normal : -hit.normal;
      vec3 albedo = m.albedo;
      if (m.texture >= 0) albedo *= sb_sample_texture(m.texture, hit.uv);
      if (sb_on(cfg_normal_maps) && m.normal_map >= 0) {
        n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
      }
      float lift = sb_offset_length(p, ray.origin, hit.scale);
      color += coeff * sb_shade(ray.dir, p, n, p + n * lift, m, albedo);
      float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
      if (level < cfg_depth && m.kind != SB_KIND_DIFFUSE && m.kind != SB_KIND_EMISSIVE) {
        alive = true;
        level++;
        vec3 reflected = reflect(ray.dir, n);
        if (m.kind == SB_KIND_GLASS) {
          float ior = sb_ior(hit.material);
          float eta = entering ? 1.0 / ior : ior;
          vec3 refracted = refract(ray.dir, n, eta);
          // Total internal reflection: refract() returns the zero vector.
          if (dot(refracted, refracted) > 0.0) {
            float f0 = (ior - 1.0) / (ior + 1.0);
            // Leaving the dense medium, Schlick needs the angle on the outside.
            float cos_f = entering ? cos_i : clamp(-dot(normalize(refracted), n), 0.0, 1.0);
            vec3 fresnel = sb_fresnel_schlick(cos_f, vec3(f0 * f0));
            Pending next = Pending(Ray(p + -n * lift, normalize(refracted)),
                                   coeff * (vec3(1.0) - fresnel) * albedo);
            SB_UNROLL for (int i = 0; i < SB_STACK_SIZE; i++) {
              if (i == stack_size) stack[i] = next;
            }
            stack_size++;
            pending_levels += sb_level_bit(level);
            coeff *= fresnel;
          }
        }
        if (m.kind == SB_KIND_MIRROR) coeff *= sb_fresnel_schlick(cos_i, albedo);
        if (m.kind == SB_KIND_METAL) coeff *= sb_fresnel_conductor(cos_i, sb_metal_n(hit.material), sb_metal_k(hit.material));
        ray = Ray(p + n * lift, normalize(reflected));
      }
    }
    if (!alive) {
      if (stack_size == 0) break;
      stack_size--;
      SB_UNROLL for (int i = 0; i < SB_STACK_SIZE; i++) {
        if (i == stack_size) {
          ray = stack[i].ray;
          coeff = stack[i].coeff;
        }
      }
      // The top's level: the highest bit of pending_levels.
      int top_bit = 0;
      SB_UNROLL for (int k = 2; k < SB_MAX_DEPTH + 1; k++) {
        int bit = sb_level_bit(k);
        if (pending_levels >= bit) {
          level = k;
          top_bit = bit;
        }
      }
      pending_levels -= top_bit;
    }
  }
  return color;
}

layout(location = 0) in vec3 v_ray;
layout(location = 0) out vec4 frag_color;

void main() {
  vec3 color = sb_trace(sb_camera_ray(v_ray));
  frag_color = vec4(sb_apply_color_mode(clamp(color, 0.0, 1.0)), 1.0);
}
