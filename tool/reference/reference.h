// The float64 CPU reference: the master tracer of shaders_src/ transcribed into C++ in double
// precision (GLM dvec3/dmat3), so that the difference between a variant's image and this one
// is the error of float32 arithmetic, not a different tracer. Every function below has the
// name of the GLSL function it mirrors (sb_hit_sphere -> ref::hit_sphere) and follows its
// statements one for one; reference.cpp says where it cannot (texture filtering).
#pragma once

#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/image.h"
#include "scene/scene.h"

namespace sb {

struct ReferenceRequest {
  const Scene* scene = nullptr;
  CameraView view;
  int width = 800;
  int height = 600;
  double time = 0.0;
  std::map<std::string, int> settings;  // overrides of live settings, as RenderRequest's
  int threads = 2;                      // rows are split between this many threads
};

struct ReferenceResult {
  Image image;  // what the shader writes, rounded to 8 bits as GL does (round(c * 255))
  // The shader's frag_color before the 8-bit conversion (colour mode applied, clamped to
  // 0..1): width * height * 3 floats, top row first.
  std::vector<float> linear_rgb;
  double ms = 0;
};

std::optional<ReferenceResult> render_reference(const ReferenceRequest& request,
                                                Diagnostics& diags);

// Writes linear_rgb as a PFM (".pfm": "PF", bottom row first, little-endian) or as raw
// little-endian floats (".f32", top row first, no header).
bool write_float_image_atomic(const std::filesystem::path& path, int width, int height,
                              const std::vector<float>& rgb, std::string* error);

// The intersection functions of shaders_src/intersect.glsl in float64, for the stability
// suite. Rays are normalised. Each returns the nearest t in (t_min, inf), or kRefInf.
namespace ref {

constexpr double kRefInf = 1.0e30;  // SB_INF

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 dir{0.0, 0.0, 1.0};
};

double hit_sphere(const Ray& ray, const glm::dvec4& sphere, double t_min);
double hit_plane(const Ray& ray, const glm::dvec4& plane, double t_min);
double hit_disc(const Ray& ray, const glm::dvec4& centre_radius, const glm::dvec3& normal,
                double t_min);
double hit_triangle(const Ray& ray, const glm::dvec3& v0, const glm::dvec3& e1,
                    const glm::dvec3& e2, double t_min);
// frame's columns are the torus's local x, y and z (symmetry) axes, as sb_torus_frame.
double hit_torus(const Ray& ray, const glm::dvec3& centre, const glm::dmat3& frame, double big_r,
                 double small_r, double t_min);
glm::dvec3 torus_normal(const glm::dvec3& p_world, const glm::dvec3& centre,
                        const glm::dmat3& frame, double big_r, double small_r);

// sb_torus_scale: the hit's scale (sb_offset_origin) for a torus of radii (R, r).
double torus_scale(const glm::dvec2& radii);

// Ground truth for the torus, independent of the quartic: sphere tracing of the exact signed
// distance in float64 from the bounding sphere's entry point; t to ~1e-12 of the scale.
double hit_torus_exact(const Ray& ray, const glm::dvec3& centre, const glm::dmat3& frame,
                       double big_r, double small_r, double t_min);
// Signed distance of p to the torus surface (negative inside the tube).
double torus_signed_distance(const glm::dvec3& p_world, const glm::dvec3& centre,
                             const glm::dmat3& frame, double big_r, double small_r);

// GLSL's refract(I, N, eta): the zero vector on total internal reflection.
glm::dvec3 refract(const glm::dvec3& i, const glm::dvec3& n, double eta);
// sb_offset_origin of common.glsl: p moved along n; `from` is the origin of the ray that hit p,
// `scale` the hit's own scale (a sphere's radius, else 0).
glm::dvec3 offset_origin(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& from,
                         double scale);

}  // namespace ref
}  // namespace sb
