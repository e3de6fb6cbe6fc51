// The stability suite's probe: the shader's own intersection code (shaders_src/intersect.glsl,
// or the thesis baseline intersect_thesis.glsl) compiled by Mesa under OSMesa, run on one ray
// per pixel. Rays go in as RGBA32F textures, results come back from an RGBA32F framebuffer,
// so nothing is lost to 8-bit colour. The float64 side is tool/reference/reference.h's ref::
// functions.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace sbst {

enum class Formulas { Thesis, Robust };
const char* formulas_name(Formulas f);

// Which function the probe runs (u_mode in the probe shader).
enum class ProbeMode {
  Sphere = 0,       // r.x = sb_hit_sphere(ray, a, t_min)
  Plane = 1,        // r.x = sb_hit_plane(ray, a, t_min)
  Disc = 2,         // r.x = sb_hit_disc(ray, a, b.xyz, t_min)
  Triangles = 3,    // r.x = sb_hit_triangle(ray, v0, e1, e2), r.y = the same for w0, f1, f2
  Torus = 4,        // r.x = sb_hit_torus(ray, a.xyz, mat3(v0, e1, e2), b.x, b.y, t_min)
  Mirrors = 5,      // trace.glsl's bounce between planes a and b, count times: r = (p, hits)
  Refraction = 6,   // trace.glsl's glass exit: r.x = TIR (0/1), r.y = reflected share (Fresnel)
  Secondary = 7,    // sphere a hit (r.x), then its reflected (r.y, shadow test r.w) and
                    // refracted (r.z) rays' t
  TrianglesMT = 8,  // as Triangles, with the master's former Moller-Trumbore (det > 1e-12)
  Fresnel = 9,      // fresnel.glsl at cos = origin.x: r.x = Schlick (f0 = a.w), r.yzw = the
                    // conductor (n = a.xyz, k = b.xyz)
  Offset = 10       // common.glsl's offset rule, p = origin, from = dir: r.x =
                    // sb_offset_length(p, from, a.x), r.y = sb_torus_scale(a.yz), r.z =
                    // sb_offset_length(p, from, sb_torus_scale(a.yz))
};

struct ProbeRay {
  glm::vec3 origin{0.0f};
  glm::vec3 dir{0.0f, 0.0f, 1.0f};
};

struct ProbeParams {
  ProbeMode mode = ProbeMode::Sphere;
  glm::vec4 a{0.0f}, b{0.0f};
  glm::vec3 v0{0.0f}, e1{0.0f}, e2{0.0f}, w0{0.0f}, f1{0.0f}, f2{0.0f};
  float t_min = 0.0f;
  int count = 0;
};

// Runs the probe for every ray; returns one vec4 per ray (empty and *error set on failure).
// The shaders are compiled once per process and formulas.
std::vector<glm::vec4> run_probe(Formulas formulas, const std::vector<ProbeRay>& rays,
                                 const ProbeParams& params, std::string* error);

// A row's threshold. A figure holds it when it is at most `limit` (below it if `strict`), or
// at least `limit` for a lower bound (PSNR).
struct Bound {
  double limit = 0.0;
  bool lower = false;
  bool strict = false;
  std::string text;
  bool holds(double v) const;
};
Bound zero();                  // == 0
Bound at_most(double limit);   // <= limit
Bound below(double limit);     // < limit
Bound at_least(double limit);  // >= limit

// What a row claims of the thesis formulas (or of the row's baseline column). The table prints
// the claim and the suite asserts it both ways, so the table cannot show the thesis failing
// where it no longer does, and the suite can tell the thesis formulas from the robust ones.
enum class Thesis { Fails, Passes };

// Prints the row ("STABILITY | case | figure | thesis | robust | threshold | status | claim")
// and asserts it: the robust figure holds the bound; the thesis figure breaks it where the
// claim is Fails and holds it where it is Passes.
void check_row(const std::string& name, const std::string& figure, double thesis, double robust,
               const Bound& bound, Thesis claim);

// A row that is reported, not asserted (its status says why), printed the same way.
void print_row(const std::string& name, const std::string& figure, double thesis, double robust,
               const std::string& threshold, const std::string& status);

}  // namespace sbst
