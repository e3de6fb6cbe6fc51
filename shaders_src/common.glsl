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
#if SB_MEDIUMP
// A mediump-only variant (GLSL ES's minimum is a 10-bit mantissa; fp16 on real hardware and in
// llvmpipe): the same rule at fp16's spacing, 2^-7 (8 fp16 ulps) of the coordinate.
const float SB_EPS = 1.0e-2;
const float SB_EPS_REL = 0.0078125;
// "No hit" must stay finite: sb_nearer subtracts a share of it from itself, and fp16 turns
// 1e30 into infinity, infinity - infinity into NaN, and so every hit into a miss (the mediump
// variant drew nothing but the sky). 2^14 is the largest magnitude GLSL ES promises mediump.
const float SB_INF = 16384.0;
const float SB_TINY = 1.0e-4;  // the smallest magnitude kept apart from 0 (fp16: 6.1e-5)
#else
const float SB_EPS = 1.0e-30;
const float SB_EPS_REL = 3.814697265625e-06;
const float SB_INF = 1.0e30;
const float SB_TINY = 1.0e-30;
#endif

// Material kinds, as baked into the w component of sb_mat_albedo.
#include "sb:material_kinds"  // SB_KIND_DIFFUSE ...: the baker's, from scene.h's MaterialKind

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
#if SB_SURFACE_SPHERES
vec3 sb_sphere_arm(vec4 row) { return -row.w * row.xyz; }  // P - C: |arm| = r

// The row of a sphere whose centre is computed at run time (a moving sphere), as the bake's.
vec4 sb_sphere_row(vec3 centre, float radius) {
  float lc = length(centre);
  float eps = radius * 9.094947017729282e-13;  // 2^-40 r
  float s = lc - radius;
  s = abs(s) < eps ? -eps : s;
  vec3 e = lc > 0.0 ? centre / lc : vec3(0.0, 1.0, 0.0);
  return vec4(e * s, radius / s);
}
#else
vec4 sb_sphere_row(vec3 centre, float radius) { return vec4(centre, radius); }
#endif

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
