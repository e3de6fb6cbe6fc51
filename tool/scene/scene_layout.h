// The scene as the tracer reads it: one row of double-precision numbers per object and per
// kind, in the order the shader's loops visit them. The baker prints these rows as GLSL
// constants (rounded to float32 there) and the float64 reference traces them as they are, so
// both see the same objects in the same order (ties between equal t go to the earlier row,
// as in the shader's `t < hit.t`). A new primitive gets its row here, once.
//
// The layout is a plain struct of per-kind row vectors so that a later stage (a BVH) may
// reorder the rows; within spheres and moving spheres it must keep the casters first.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "scene/scene.h"

namespace sb {

// A sphere: (centre, radius). In a scene with surface_spheres() the shader's table holds it as
// sphere_surface_row() gives it.
struct SphereRow {
  glm::dvec4 sphere{0.0};
  int material = 0;
  SourceLoc loc;
};

// A sphere on a path: centre(t) = base.xyz + u.xyz cos(u.w t + v.w) + v.xyz sin(u.w t + v.w).
struct MovingSphereRow {
  glm::dvec4 base{0.0};  // path centre, radius
  glm::dvec4 u{0.0};     // first axis, omega
  glm::dvec4 v{0.0};     // second axis, phase
  int material = 0;
  SourceLoc loc;
};

// A plane dot(n, p) = d as (n, d), and its texture axes: uv = (dot(p, u.xyz) + u.w,
// dot(p, v.xyz) + v.w), scaled by the plane's uv_scale and measured from its point, so the
// coordinates move with the scene (and do not depend on where its origin is).
struct PlaneRow {
  glm::dvec4 plane{0.0};
  glm::dvec4 u{0.0}, v{0.0};
  int material = 0;
  SourceLoc loc;
};

struct DiscRow {
  glm::dvec4 disc{0.0};  // centre, radius
  glm::dvec3 normal{0.0, 1.0, 0.0};
  int material = 0;
  SourceLoc loc;
};

// A triangle as its first vertex and two edges (v1 - v0, v2 - v0); boxes arrive here as the
// 12 triangles of box_triangles().
struct TriangleRow {
  glm::dvec3 v0{0.0}, e1{0.0}, e2{0.0};
  int material = 0;
  SourceLoc loc;
};

struct TorusRow {
  glm::dvec3 centre{0.0};
  glm::dmat3 frame{1.0};        // columns: local x, local y, symmetry axis
  glm::dvec2 radii{1.0, 0.25};  // major, minor
  int material = 0;
  SourceLoc loc;
};

// A glowing static sphere's halo: the sphere, and its glow colour and extent.
struct GlowRow {
  glm::dvec4 sphere{0.0};
  glm::dvec4 color{0.0};  // colour, extent
  SourceLoc sphere_loc;   // the object
  SourceLoc color_loc;    // its material
};

struct SceneLayout {
  // Casters (non-emissive) first, emissives after them: shadow loops stop at the count.
  std::vector<SphereRow> spheres;
  std::size_t sphere_casters = 0;
  std::vector<MovingSphereRow> moving;
  std::size_t moving_casters = 0;
  std::vector<PlaneRow> planes;
  std::vector<DiscRow> discs;
  std::vector<TriangleRow> triangles;
  std::vector<TorusRow> tori;
  // In static-sphere order; none when the scene pins glow off.
  std::vector<GlowRow> glows;
  // The deepest ray level the shader can trace: a pinned depth's value, or a live depth's
  // "max" (the runtime's limit, 8, when the scene gives none).
  int max_depth = 8;
  // The trace stack's entries: max_depth - 1 (at least 1). A pending ray is pushed with the
  // level of the ray that goes on, and every later push on that path is one level deeper, so
  // the stack's levels rise strictly from bottom to top, each in 2..max_depth: at most
  // max_depth - 1 wait at once. Each entry costs AMD's compiler about 9 VGPRs
  // (bench/results/gpustats.md).
  int stack_size = 7;
  // The trace loop's bound: a ray tree of depth D has at most 2^D - 1 segments when surfaces
  // split rays (glass), D otherwise.
  int trace_steps = 8;
};

SceneLayout layout_scene(const Scene& scene);

// A sphere (centre C, radius r, in the frame whose origin is the default camera) as the
// shader's sphere table holds it in a scene with surface_spheres() (common.glsl,
// SB_SURFACE_SPHERES): (P, k), P the point of its surface nearest the origin and k = r / s,
// where s = |C| - r is the origin's signed height above the surface (negative inside). The
// centre is (1 + k) P and the radius |k| |P|, and P - C = -k P, so the shader measures every
// ray origin from a point on the surface instead of from the centre: a ground sphere of radius
// 6.4e6 is then known near the camera to float32's spacing at the scene's own coordinates, not
// at its radius (issue 29). An origin closer than 2^-40 r to the surface (s = 0 would put P at
// 0 and k at infinity) is taken to be 2^-40 r inside it, a move far below float32's spacing at r.
glm::dvec4 sphere_surface_row(const glm::dvec4& sphere);

// Whether the scene's spheres are baked as sphere_surface_row()s: when a static sphere's radius
// is more than kSurfaceSphereRatio times the default camera's distance from its surface (a
// ground or a planet under the scene). Other scenes keep (centre, radius), whose test is a few
// operations cheaper and whose offsets (2^-18 r) stay below the scene's detail there.
constexpr double kSurfaceSphereRatio = 64.0;
bool surface_spheres(const SceneLayout& layout);

// Why the live depth in `settings` ("cfg_depth" -> N) cannot be traced by this scene's shader
// (deeper than its max_depth's "max": the trace stack would overflow); empty when it can.
std::string depth_override_error(const Scene& scene, const std::map<std::string, int>& settings);

// One setting of the scene by the runtime's table: its value as the uniform takes it (booleans
// 0 or 1, a colour mode its number) and whether it is live.
struct SettingState {
  int value = 0;
  bool live = false;
};
SettingState setting_state(const Settings& settings, sbrt::Setting which);

// The live settings' values from the scene, by uniform name.
std::map<std::string, int> scene_setting_values(const Scene& scene);

// Whether any material of the scene is of this kind.
bool uses_material(const Scene& scene, MaterialKind kind);

// Two unit vectors spanning the plane orthogonal to the unit vector n (a plane's texture
// axes, a torus's local x and y).
void orthonormal_basis(const glm::dvec3& n, glm::dvec3* u, glm::dvec3* v);

// The scene's time period: the shortest time after which every motion is where it started
// (a common multiple of the motions' periods, found as small rationals of the first: each
// ratio's denominator at most 1000 and the result at most kMaxTimePeriod seconds); 0 when
// nothing moves or the periods have no such common multiple. Hosts pass the time modulo it
// (sbrt::phase_time), reduced in double, so that float32's u_time stays precise however long
// an app runs.
constexpr double kMaxTimePeriod = 1.0e4;
double time_period(const Scene& scene);

}  // namespace sb
