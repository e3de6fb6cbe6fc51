// The stability suite, intersections of spheres: far, grazing, from inside, rays leaving the
// surface. How a case runs and is judged: intersect_cases.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "intersect_cases.h"
#include "scene/scene_layout.h"

namespace sbst {
namespace {

// ---- spheres --------------------------------------------------------------------------------

struct SphereFigures {
  int wrong = 0;           // all rays
  int wrong_resolved = 0;  // rays float32 can resolve: |1 - b/r| > 64 * 2^-24 * D / r
  int rays = 0;
};

SphereFigures far_sphere_case(Formulas f, double distance) {
  const double radius = 1.0;
  dvec3 centre(0.5, -0.25, 0.75);
  dvec3 eye = centre + glm::normalize(dvec3(-0.4, 0.3, 1.0)) * distance;
  auto rays = cone_rays(eye, centre, radius, 200, 1.2);
  ProbeParams p;
  p.mode = ProbeMode::Sphere;
  p.a = vec4(sb::sphere_surface_row(dvec4(centre, radius)));  // the table's row
  auto out = probe(f, rays, p);
  SphereFigures fig;
  fig.rays = static_cast<int>(rays.size());
  double band = 64.0 * std::ldexp(1.0, -24) * distance / radius;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    auto r = widen(rays[i]);
    dvec3 fo = r.origin - centre;
    double b = glm::length(fo - glm::dot(fo, r.dir) * r.dir);
    bool truth = b <= radius && glm::dot(fo, r.dir) < 0.0;
    if (is_hit(out[i].x) != truth) {
      ++fig.wrong;
      if (std::abs(1.0 - b / radius) > band) ++fig.wrong_resolved;
    }
  }
  return fig;
}

TEST(StabilitySphere, SmallSphereFarAway) {
  for (double d : {10.0, 100.0, 1000.0, 2000.0, 4100.0, 10000.0}) {
    SphereFigures thesis = far_sphere_case(Formulas::Thesis, d);
    SphereFigures robust = far_sphere_case(Formulas::Robust, d);
    std::string name = "far sphere D=" + std::to_string(static_cast<int>(d));
    // The thesis's b*b - c cancels from D = 100 on.
    Thesis claim = d >= 100.0 ? Thesis::Fails : Thesis::Passes;
    check_row(name, "misclassified rays of 40000", thesis.wrong, robust.wrong, zero(), claim);
    check_row(name, "misclassified, abs(1-b/r) > 64*2^-24*D/r", thesis.wrong_resolved,
              robust.wrong_resolved, zero(), claim);
  }
}

// Rays past a sphere at impact parameter b = r (1 -+ 10^-k): a grazing ray (just inside) must
// hit, a false hit (a ray just outside) must miss. 16384 rays per row, from 2 to 20 radii away.
// Only rays whose float32 form still clears the band |1 - b/r| <= 1e-6 are judged: float32
// places an origin that far out to about 1e-6 of r, so b = r (1 -+ 1e-7) is no longer on the
// side it was aimed at, and k stops at 6. The thesis's b*b - c decides both wrongly from
// k = 5 on.
TEST(StabilitySphere, GrazingAndFalseHitRays) {
  const double radius = 1.0;
  dvec3 centre(0.3, -0.2, 0.1);
  ProbeParams p;
  p.mode = ProbeMode::Sphere;
  p.a = vec4(sb::sphere_surface_row(dvec4(centre, radius)));  // the table's row
  for (double side : {-1.0, 1.0}) {
    for (int k = 1; k <= 6; ++k) {
      Rng rng(1000 + k + (side > 0.0 ? 100 : 0));
      std::vector<ProbeRay> rays;
      for (int i = 0; i < 16384; ++i) {
        dvec3 d = rng.unit();
        dvec3 perp = glm::normalize(glm::cross(d, rng.unit()));
        double along = rng.uniform(2.0, 20.0);
        rays.push_back(
            to_float(centre + perp * (radius * (1.0 + side * std::pow(10.0, -k))) - d * along, d));
      }
      int wrong[2] = {0, 0}, judged = 0;
      for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
        auto out = probe(f, rays, p);
        judged = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
          auto r = widen(rays[i]);
          dvec3 fo = r.origin - centre;
          double b = glm::length(fo - glm::dot(fo, r.dir) * r.dir);
          if (side * (b / radius - 1.0) <= 1e-6) continue;
          ++judged;
          if (is_hit(out[i].x) == (side > 0.0)) ++wrong[f == Formulas::Robust];
        }
      }
      std::string name =
          std::string(side < 0.0 ? "grazing b=1-1e-" : "false hit b=1+1e-") + std::to_string(k);
      EXPECT_GT(judged, 8000) << name << ": too few rays to judge";
      check_row(name,
                std::string(side < 0.0 ? "misses" : "hits") + " where abs(1-b/r) > 1e-6 (of " +
                    std::to_string(judged) + ")",
                wrong[0], wrong[1], zero(), k >= 5 ? Thesis::Fails : Thesis::Passes);
    }
  }
}

// The camera inside a sphere: the far root, never t <= 0.
TEST(StabilitySphere, CameraInside) {
  Rng rng(7);
  const double radius = 2.0;
  for (double offset : {0.0, 100.0, 1000.0}) {
    dvec3 centre = dvec3(1.0, 0.5, -2.0) + dvec3(offset, offset * 0.5, -offset);
    std::vector<ProbeRay> rays;
    for (int i = 0; i < 8192; ++i) {
      rays.push_back(to_float(centre + rng.unit() * (radius * 0.95 * rng.uniform()), rng.unit()));
    }
    ProbeParams p;
    p.mode = ProbeMode::Sphere;
    p.a = vec4(sb::sphere_surface_row(dvec4(centre, radius)));  // the table's row
    double worst[2] = {0, 0};
    int bad[2] = {0, 0};
    for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
      auto out = probe(f, rays, p);
      for (std::size_t i = 0; i < rays.size(); ++i) {
        double truth = sb::ref::hit_sphere(widen(rays[i]), dvec4(centre, radius), 0.0);
        double t = out[i].x;
        bool ok = is_hit(t) && t > 0.0;
        if (!ok) ++bad[f == Formulas::Robust];
        if (ok)
          worst[f == Formulas::Robust] =
              std::max(worst[f == Formulas::Robust], std::abs(t - truth) / radius);
      }
    }
    std::string name = "camera inside sphere, offset " + std::to_string(static_cast<int>(offset));
    double limit = 64.0 * std::ldexp(1.0, -24) * std::max(1.0, offset / radius);
    // Inside, the far root has no cancellation: the thesis's formula is fine here too.
    check_row(name, "rays without the far root", bad[0], bad[1], zero(), Thesis::Passes);
    check_row(name, "max abs(t - t64) / r", worst[0], worst[1], at_most(limit), Thesis::Passes);
  }
}

// A ray origin on a surface: the secondary rays trace.glsl spawns at a sphere hit. The
// reflected ray must leave (any hit is acne, in the closest-hit and the shadow test), the
// refracted one must reach the far side. Rays come from a camera `camera` away from points on
// the sphere (within `patch` of its top, or anywhere for patch = 0).
struct SurfaceFigures {
  int acne[2] = {0, 0}, leaks[2] = {0, 0}, n = 0;
};

SurfaceFigures surface_case(const dvec3& centre, double radius, double camera, double patch) {
  Rng rng(11);
  std::vector<ProbeRay> rays;
  for (int i = 0; i < 8192; ++i) {
    dvec3 target = centre + rng.unit() * (radius * 0.999 * std::sqrt(rng.uniform()));
    if (patch > 0.0) {
      dvec3 top = centre + dvec3(0.0, radius, 0.0);
      target = top + dvec3(rng.uniform(-patch, patch), 0.0, rng.uniform(-patch, patch));
    }
    dvec3 d = rng.unit();
    if (patch > 0.0 && d.y > -0.05) d = glm::normalize(dvec3(d.x, -0.05 - std::abs(d.y), d.z));
    rays.push_back(to_float(target - d * rng.uniform(0.3, 1.0) * camera, d));
  }
  ProbeParams p;
  p.mode = ProbeMode::Secondary;
  p.a = vec4(sb::sphere_surface_row(dvec4(centre, radius)));  // the table's row
  SurfaceFigures fig;
  for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
    auto out = probe(f, rays, p);
    int k = f == Formulas::Robust;
    fig.n = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (!is_hit(out[i].x)) continue;
      if (is_hit(out[i].y) || is_hit(out[i].w)) ++fig.acne[k];
      ++fig.n;
      // The refracted chord is at least a few percent of r for these rays; a miss or a
      // t within 1e-3 r is the ray escaping through (or stuck on) the surface it left.
      if (!is_hit(out[i].z) || out[i].z < 1e-3 * radius) ++fig.leaks[k];
    }
  }
  return fig;
}

void report_surface(const std::string& name, const SurfaceFigures& fig, Thesis claim) {
  check_row(name, "reflected rays hitting their own sphere (acne), of " + std::to_string(fig.n),
            fig.acne[0], fig.acne[1], zero(), claim);
  check_row(name, "refracted rays not reaching the far side", fig.leaks[0], fig.leaks[1], zero(),
            claim);
  EXPECT_GT(fig.n, 4000) << name << ": most rays should hit the sphere";
}

TEST(StabilitySphere, SecondaryRaysFromTheSurface) {
  const std::pair<double, double> cases[] = {{0.0, 10.0},     {100.0, 10.0}, {1000.0, 10.0},
                                             {10000.0, 10.0}, {0.0, 1000.0}, {100.0, 1000.0}};
  for (auto [offset, camera] : cases) {
    dvec3 centre = dvec3(0.5, 1.0, -1.5) + glm::normalize(dvec3(1.0, 0.3, -0.7)) * offset;
    // The thesis's fixed 1e-4 offset fails once float32's spacing at the hit, or the hit's
    // error from a far camera, outgrows it.
    Thesis claim = offset >= 1e4 || camera >= 1e3 ? Thesis::Fails : Thesis::Passes;
    report_surface("sphere surface rays, offset " + std::to_string(static_cast<int>(offset)) +
                       ", camera " + std::to_string(static_cast<int>(camera)) + " away",
                   surface_case(centre, 1.0, camera, 0.0), claim);
  }
}

// Spheres from 1e-3 to 1e5 of the scene's size, seen from a camera a metre away: a planet
// used as the ground (its top at the camera-relative origin, the rays from 0.3..1 above,
// looking down at a 10 m patch of it) and small ones seen whole. With a fixed offset, rays leaving
// a sphere of radius 5000 start within float32's spacing of its surface (2^-24 * 5000 = 3e-4) and
// find it again: shadow acne across the whole ground.
TEST(StabilitySphere, SurfaceRaysRadius1em3To1e5) {
  for (double radius : {1e-3, 1e-1, 1e1, 1e3, 5e3, 1e5}) {
    double patch = radius >= 10.0 ? 5.0 : 0.0;  // a small sphere is seen whole
    dvec3 centre(0.2, -radius, -0.4);
    char name[96];
    std::snprintf(name, sizeof name, "sphere radius %g, surface rays, camera 1 above", radius);
    // Beyond ~2000 float32's spacing at r exceeds the thesis's fixed 1e-4 offset; at 1e-3
    // the fixed offset is a tenth of the radius and lands refracted rays beyond the surface.
    Thesis claim = radius >= 5e3 || radius <= 1e-3 ? Thesis::Fails : Thesis::Passes;
    report_surface(name, surface_case(centre, radius, 1.0, patch), claim);
  }
}

}  // namespace
}  // namespace sbst
