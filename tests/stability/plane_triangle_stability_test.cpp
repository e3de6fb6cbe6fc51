// The stability suite, intersections of planes and discs under parallel rays, triangles along a
// shared edge. How a case runs and is judged: intersect_cases.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "intersect_cases.h"

namespace sbst {
namespace {

// A float32 t that is a number or the miss sentinel, not NaN or Inf.
bool finite_or_sentinel(float t) {
  return std::isfinite(t);
}

// ---- planes and discs -----------------------------------------------------------------------

TEST(StabilityPlane, ParallelAndNearlyParallelRays) {
  const vec4 plane(0.0f, 1.0f, 0.0f, 0.5f);  // y = 0.5
  const vec4 disc(0.0f, 0.5f, 0.0f, 5.0f);
  const vec3 disc_n(0.0f, 1.0f, 0.0f);
  for (double dn : {0.0, 1e-30, 1e-8, 1e-4}) {
    Rng rng(3);
    std::vector<ProbeRay> rays;
    for (int i = 0; i < 4096; ++i) {
      double a = rng.uniform(0.0, 2.0 * 3.14159265358979);
      // Float32 direction with d.n exactly dn: y is the tiny component.
      vec3 d(static_cast<float>(std::cos(a)), static_cast<float>(dn),
             static_cast<float>(std::sin(a)));
      float heights[] = {0.5f, 0.5f + 1e-3f, 1.5f, -0.5f};
      vec3 o(static_cast<float>(rng.uniform(-8, 8)), heights[i % 4],
             static_cast<float>(rng.uniform(-8, 8)));
      rays.push_back({o, d});
    }
    for (ProbeMode mode : {ProbeMode::Plane, ProbeMode::Disc}) {
      ProbeParams p;
      p.mode = mode;
      p.a = mode == ProbeMode::Plane ? plane : disc;
      p.b = vec4(disc_n, 0.0f);
      int nonfinite[2] = {0, 0}, mismatch[2] = {0, 0};
      for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
        auto out = probe(f, rays, p);
        for (std::size_t i = 0; i < rays.size(); ++i) {
          // The reference takes the float32 ray as is: d.n is exactly dn there too.
          sb::ref::Ray r{dvec3(rays[i].origin), dvec3(rays[i].dir)};
          double truth = mode == ProbeMode::Plane
                             ? sb::ref::hit_plane(r, dvec4(plane), 0.0)
                             : sb::ref::hit_disc(r, dvec4(disc), dvec3(disc_n), 0.0);
          float t = out[i].x;
          if (!finite_or_sentinel(t)) {
            ++nonfinite[f == Formulas::Robust];
            continue;
          }
          bool match = is_hit(t) == is_hit(truth) &&
                       (!is_hit(t) || std::abs(t - truth) <= 1e-5 * std::max(1.0, truth));
          if (!match) ++mismatch[f == Formulas::Robust];
        }
      }
      char dn_text[32];
      std::snprintf(dn_text, sizeof dn_text, "%g", dn);
      std::string name =
          std::string(mode == ProbeMode::Plane ? "plane" : "disc") + " d.n=" + dn_text;
      // The thesis divides by d.n unguarded: exactly parallel rays give NaN and Inf.
      check_row(name, "NaN/Inf results of 4096", nonfinite[0], nonfinite[1], zero(),
                dn == 0.0 ? Thesis::Fails : Thesis::Passes);
      check_row(name, "differ from float64", mismatch[0], mismatch[1], zero(), Thesis::Passes);
    }
  }
}

// ---- triangles ------------------------------------------------------------------------------

struct TrianglePair {
  std::string name;
  dvec3 a, b, c, d;     // two triangles as bake.cpp splits a quad: (a, b, c) and (a, c, d)
  double max_distance;  // of the ray origins from the edge
};

double edge_distance(const dvec3& p, const dvec3& a, const dvec3& b) {
  dvec3 ab = b - a;
  double s = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + s * ab));
}

// Rays aimed at the shared edge a-c from every side with |cos| > 0.1 to both normals.
std::vector<ProbeRay> shared_edge_rays(const TrianglePair& tp) {
  dvec3 e1 = tp.b - tp.a, e2 = tp.c - tp.a, f2 = tp.d - tp.a;
  dvec3 normal = glm::normalize(glm::cross(e1, e2));
  dvec3 normal2 = glm::normalize(glm::cross(e2, f2));
  Rng rng(5);
  std::vector<ProbeRay> rays;
  while (rays.size() < 16384) {
    dvec3 d = rng.unit();
    // |cos| > 0.1 to both, and both seen from the same side: where a folded pair shows one
    // triangle's front and the other's back, the shared edge is a silhouette (the two
    // overlap in projection), and a ray grazing it may rightly miss both.
    double c1 = glm::dot(d, normal), c2 = glm::dot(d, normal2);
    if (std::abs(c1) <= 0.1 || std::abs(c2) <= 0.1 || c1 * c2 < 0.0) continue;
    dvec3 target = tp.a + e2 * rng.uniform(0.02, 0.98);
    rays.push_back(to_float(target - d * rng.uniform(0.05, 1.0) * tp.max_distance, d));
  }
  return rays;
}

// The probe's tables for the pair: (v0, e1, e2) and (w0, f1, f2), rounded to float32 as the
// bake rounds them.
ProbeParams pair_params(const TrianglePair& tp) {
  ProbeParams p;
  p.mode = ProbeMode::Triangles;
  p.v0 = vec3(tp.a);
  p.e1 = vec3(tp.b - tp.a);
  p.e2 = vec3(tp.c - tp.a);
  p.w0 = vec3(tp.a);
  p.f1 = vec3(tp.c - tp.a);
  p.f2 = vec3(tp.d - tp.a);
  return p;
}

// Where the float64 ray meets the pair's plane.
dvec3 plane_point(const TrianglePair& tp, const sb::ref::Ray& r) {
  dvec3 normal = glm::normalize(glm::cross(tp.b - tp.a, tp.c - tp.a));
  double t_plane = glm::dot(tp.a - r.origin, normal) / glm::dot(r.dir, normal);
  return r.origin + t_plane * r.dir;
}

// The rays judged: those that hit a triangle of the float32 tables in float64, through the
// shared edge. A true hit within float32's resolution of the pair's outer boundary is a
// silhouette, not a gap between the two.
std::vector<bool> rays_through_shared_edge(const TrianglePair& tp, const ProbeParams& p,
                                           const std::vector<ProbeRay>& rays) {
  dvec3 v0(p.v0), pe1(p.e1), pe2(p.e2), pf1(p.f1), pf2(p.f2);
  std::vector<bool> judged(rays.size(), false);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    auto r = widen(rays[i]);
    bool truth = is_hit(sb::ref::hit_triangle(r, v0, pe1, pe2, 0.0)) ||
                 is_hit(sb::ref::hit_triangle(r, v0, pf1, pf2, 0.0));
    if (!truth) continue;
    dvec3 hp = plane_point(tp, r);
    double tol = 8.0 * std::ldexp(1.0, -24) * std::max(glm::length(r.origin), glm::length(hp));
    judged[i] = !(std::min({edge_distance(hp, tp.a, tp.b), edge_distance(hp, tp.b, tp.c),
                            edge_distance(hp, tp.c, tp.d), edge_distance(hp, tp.d, tp.a)}) < tol);
  }
  return judged;
}

// SB_DEBUG_LEAKS=1 prints each leaking ray of the robust formulas.
void print_leak(const TrianglePair& tp, const ProbeParams& p, const ProbeRay& ray) {
  auto r = widen(ray);
  dvec3 hp = plane_point(tp, r);
  std::printf(
      "leak %s: o=(%.9g %.9g %.9g) d=(%.9g %.9g %.9g) hp-a=(%.3g %.3g %.3g) t64=%.9g,%.9g\n",
      tp.name.c_str(), r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z, hp.x - tp.a.x,
      hp.y - tp.a.y, hp.z - tp.a.z,
      sb::ref::hit_triangle(r, dvec3(p.v0), dvec3(p.e1), dvec3(p.e2), 0.0),
      sb::ref::hit_triangle(r, dvec3(p.w0), dvec3(p.f1), dvec3(p.f2), 0.0));
}

// A leak: a judged ray that misses both triangles in float32.
int count_leaks(Formulas f, const TrianglePair& tp, const ProbeParams& p,
                const std::vector<ProbeRay>& rays, const std::vector<bool>& judged) {
  auto out = probe(f, rays, p);
  int leaks = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!judged[i] || is_hit(out[i].x) || is_hit(out[i].y)) continue;
    ++leaks;
    if (std::getenv("SB_DEBUG_LEAKS") && f == Formulas::Robust && p.mode == ProbeMode::Triangles)
      print_leak(tp, p, rays[i]);
  }
  return leaks;
}

// A leak is a ray that hits at least one triangle in float64 and neither in float32.
TEST(StabilityTriangle, SharedEdgesDoNotLeak) {
  dvec3 base(1.5, 0.7, -2.2), near(0.15, 0.07, -0.22), far = base + dvec3(1e3, 2e2, -1e3);
  std::vector<TrianglePair> pairs = {
      {"1 mm quad", base, base + dvec3(1e-3, 0, 0), base + dvec3(1e-3, 1e-3, 2e-4),
       base + dvec3(0, 1e-3, 2e-4), 1.0},
      {"1 mm + 1e-5 sliver, near the origin", near, near + dvec3(1e-3, 1e-3, 0),
       near + dvec3(0, 2e-3, 1e-4), near + dvec3(-1e-5, 1e-3, 5e-5), 0.2},
      {"1 m + 2e-5 sliver (folded)", base, base + dvec3(1.0, -0.5, 0.2),
       base + dvec3(0.0, 1.0, 0.0), base + dvec3(-2e-5, 0.5, 1e-5), 10.0},
      {"1 m quad at 1e3", far, far + dvec3(1.0, 0, 0), far + dvec3(1.0, 1.0, 0.3),
       far + dvec3(0, 1.0, 0.3), 10.0},
  };
  for (const auto& tp : pairs) {
    std::vector<ProbeRay> rays = shared_edge_rays(tp);
    ProbeParams p = pair_params(tp);
    std::vector<bool> judged = rays_through_shared_edge(tp, p, rays);
    int judged_rays = static_cast<int>(std::count(judged.begin(), judged.end(), true));
    int leaks[2] = {count_leaks(Formulas::Thesis, tp, p, rays, judged),
                    count_leaks(Formulas::Robust, tp, p, rays, judged)};
    // The master's former Moller-Trumbore, on the same judged rays.
    ProbeParams mt = p;
    mt.mode = ProbeMode::TrianglesMT;
    int mt_leaks = count_leaks(Formulas::Robust, tp, mt, rays, judged);
    std::string name = "triangles " + tp.name;
    // The thesis's Moller-Trumbore (and the master's former one) leak through shared edges.
    check_row(name, "rays through the shared edge (of " + std::to_string(judged_rays) + ")",
              leaks[0], leaks[1], zero(), Thesis::Fails);
    check_row(name, "the same, former Moller-Trumbore (det > 1e-12) vs watertight", mt_leaks,
              leaks[1], zero(), Thesis::Fails);
  }
}

}  // namespace
}  // namespace sbst
