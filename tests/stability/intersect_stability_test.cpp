// The stability suite, intersections: each case runs the shader's intersection code under
// OSMesa (probe.h) on rays rounded to float32, for the thesis's formulas and for the robust
// ones of shaders_src/intersect.glsl, and judges the float32 answers against float64 truth
// for the very same (float32) rays. Each case prints its figure for both (a STABILITY row)
// and asserts it (check_row): the robust figure within the threshold, the thesis figure on the
// side of it that the row claims.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "probe.h"
#include "reference/reference.h"
#include "scene/scene_layout.h"

namespace sbst {
namespace {

using glm::dmat3;
using glm::dvec3;
using glm::dvec4;
using glm::vec3;
using glm::vec4;
using sb::ref::kRefInf;

constexpr double kNoHit = 1.0e29;  // t at or above this is a miss (SB_INF is 1e30)

bool is_hit(double t) {
  return t < kNoHit;
}
bool finite_or_sentinel(float t) {
  return std::isfinite(t);
}

// Deterministic uniform numbers (no <random> distributions: their output is unspecified).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  dvec3 unit() {
    for (;;) {
      dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      double l = glm::length(v);
      if (l > 0.1 && l <= 1.0) return v / l;
    }
  }

 private:
  std::mt19937_64 g_;
};

// The float32 ray the probe gets, and the same ray widened to float64 (direction renormalised
// in float64, so the truth is for a unit ray along the float32 direction).
ProbeRay to_float(const dvec3& o, const dvec3& d) {
  return {vec3(o), vec3(glm::normalize(d))};
}
sb::ref::Ray widen(const ProbeRay& r) {
  return {dvec3(r.origin), glm::normalize(dvec3(r.dir))};
}

std::vector<vec4> probe(Formulas f, const std::vector<ProbeRay>& rays, const ProbeParams& p) {
  std::string error;
  auto out = run_probe(f, rays, p, &error);
  EXPECT_EQ(out.size(), rays.size()) << error;
  if (out.size() != rays.size()) out.assign(rays.size(), vec4(NAN));
  return out;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

// A grid of n x n rays from eye, filling the cone towards centre that just holds a sphere
// of radius `radius` (times `margin`).
std::vector<ProbeRay> cone_rays(const dvec3& eye, const dvec3& centre, double radius, int n,
                                double margin) {
  dvec3 fwd = glm::normalize(centre - eye);
  dvec3 right = glm::normalize(glm::cross(fwd, dvec3(0.0, 1.0, 0.0)));
  dvec3 up = glm::cross(right, fwd);
  double tan_half =
      std::tan(std::asin(std::min(0.95, margin * radius / glm::length(centre - eye))));
  std::vector<ProbeRay> rays;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      double sx = 2.0 * (x + 0.5) / n - 1.0, sy = 2.0 * (y + 0.5) / n - 1.0;
      rays.push_back(to_float(eye, fwd + right * (sx * tan_half) + up * (sy * tan_half)));
    }
  }
  return rays;
}

// ---- torus ----------------------------------------------------------------------------------

struct TorusFigures {
  double misclassified = 0;  // share of all rays
  // Share of rays misclassified although they clear the surface (or cut into the tube) by
  // more than float32 can resolve at this distance, 64 * 2^-24 * D.
  double misclassified_resolved = 0;
  double p99_distance = 0;  // |signed distance| at the float32 hit points, world units
  int hits = 0;
};

// How far the ray stays from the torus surface: min |signed distance| along the ray inside
// the bounding sphere (the clearance of a miss, the depth a hit cuts into the tube), by dense
// sampling and a golden-section refinement around the best sample.
// Only t >= t_lo counts (a ray leaving the surface: its own origin is no clearance).
double torus_clearance(const sb::ref::Ray& r, const dvec3& centre, const dmat3& frame, double big_r,
                       double small_r, double t_lo = -1e30) {
  dvec3 f = r.origin - centre;
  double b = glm::dot(f, r.dir);
  double disc = (big_r + small_r) * (big_r + small_r) - glm::dot(f - b * r.dir, f - b * r.dir);
  if (disc <= 0.0) return 1e30;
  double t0 = std::max(t_lo, -b - std::sqrt(disc)), t1 = -b + std::sqrt(disc);
  if (t0 >= t1) return 1e30;
  auto sd = [&](double t) {
    return sb::ref::torus_signed_distance(r.origin + t * r.dir, centre, frame, big_r, small_r);
  };
  // Of the local minima of sd, the deepest; a hit's |min| is its depth, a miss's its clearance.
  const int n = 4000;
  double best_t = t0, best = 1e30;
  for (int i = 0; i <= n; ++i) {
    double t = t0 + (t1 - t0) * i / n;
    if (sd(t) < best) best = sd(t), best_t = t;
  }
  double lo = std::max(t0, best_t - (t1 - t0) / n), hi = std::min(t1, best_t + (t1 - t0) / n);
  for (int i = 0; i < 100; ++i) {
    double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
    if (sd(m1) < sd(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::abs(sd(0.5 * (lo + hi)));
}

TorusFigures torus_case(Formulas f, double distance) {
  const double big_r = 0.8, small_r = 0.28;  // pro's torus
  dvec3 axis = glm::normalize(dvec3(0.3, 1.0, 0.2));
  dvec3 x = glm::normalize(glm::cross(dvec3(0.0, 1.0, 0.0), axis));  // bake.cpp's basis
  if (std::abs(axis.y) >= 0.9) x = glm::normalize(glm::cross(dvec3(1.0, 0.0, 0.0), axis));
  dvec3 y = glm::cross(axis, x);
  dmat3 frame(x, y, axis);
  dvec3 centre(0.0);
  dvec3 eye = glm::normalize(dvec3(1.0, 0.6, 0.8)) * distance;
  auto rays = cone_rays(eye, centre, big_r + small_r, 200, 1.1);
  ProbeParams p;
  p.mode = ProbeMode::Torus;
  p.a = vec4(vec3(centre), 0.0f);
  p.b = vec4(static_cast<float>(big_r), static_cast<float>(small_r), 0.0f, 0.0f);
  p.v0 = vec3(x);
  p.e1 = vec3(y);
  p.e2 = vec3(axis);
  auto out = probe(f, rays, p);
  TorusFigures fig;
  int wrong = 0, wrong_resolved = 0;
  const double band = 64.0 * std::ldexp(1.0, -24) * distance;
  std::vector<double> dist;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    sb::ref::Ray r = widen(rays[i]);
    double truth = sb::ref::hit_torus_exact(r, centre, frame, big_r, small_r, 0.0);
    bool gpu_hit = is_hit(out[i].x);
    if (gpu_hit != is_hit(truth)) {
      ++wrong;
      if (torus_clearance(r, centre, frame, big_r, small_r) > band) ++wrong_resolved;
    }
    if (gpu_hit && is_hit(truth)) {
      dist.push_back(std::abs(sb::ref::torus_signed_distance(r.origin + double(out[i].x) * r.dir,
                                                             centre, frame, big_r, small_r)));
    }
  }
  fig.misclassified = static_cast<double>(wrong) / static_cast<double>(rays.size());
  fig.misclassified_resolved =
      static_cast<double>(wrong_resolved) / static_cast<double>(rays.size());
  fig.p99_distance = percentile(dist, 0.99);
  fig.hits = static_cast<int>(dist.size());
  return fig;
}

TEST(StabilityTorus, FromDistanceD) {
  const double big_r = 0.8, small_r = 0.28;
  for (double d : {3.0, 10.0, 100.0, 1000.0, 10000.0}) {
    TorusFigures thesis = torus_case(Formulas::Thesis, d);
    TorusFigures robust = torus_case(Formulas::Robust, d);
    double limit = 64.0 * std::ldexp(1.0, -24) * std::max(d, big_r + small_r);
    std::string name = "torus D=" + std::to_string(static_cast<int>(d));
    // The thesis's quartic loses the roots from D = 10 on; its hits are never within float32's
    // resolution of the surface, even close up.
    Thesis far = d >= 10.0 ? Thesis::Fails : Thesis::Passes;
    check_row(name, "misclassified share", thesis.misclassified, robust.misclassified,
              at_most(1e-4), far);
    check_row(name, "misclassified share, beyond 64*2^-24*D of the surface",
              thesis.misclassified_resolved, robust.misclassified_resolved, zero(), far);
    check_row(name, "p99 abs(signed distance)", thesis.p99_distance, robust.p99_distance,
              at_most(limit), Thesis::Fails);
    EXPECT_GT(robust.hits, 1000) << name << ": the rays should mostly hit the torus";
  }
}

// Rays that start on the tube: trace.glsl's reflections and shadow rays, from points all over
// a torus with any axis, their origins offset as sb_offset_origin does and rounded to float32.
// The thesis formulas (fixed 1e-4 offset, the nearest positive root) find their own surface
// again; the robust ones (torus.glsl's roots, each refined by Newton) must not.
struct TorusSurfaceFigures {
  int rays = 0, self_hits = 0, wrong = 0, wrong_resolved = 0;
};

TorusSurfaceFigures torus_surface_case(Formulas f, const dvec3& axis_in, bool shadow) {
  const double big_r = 0.8, small_r = 0.3;
  dvec3 axis = glm::normalize(axis_in);
  dvec3 x =
      glm::normalize(glm::cross(std::abs(axis.y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0), axis));
  dmat3 frame(x, glm::cross(axis, x), axis);
  dvec3 centre(0.2, -0.1, -0.3), eye(0.0, 0.4, 2.0);
  Rng rng(17);
  std::vector<ProbeRay> rays;
  while (rays.size() < 8192) {
    double u = rng.uniform(0.0, 2.0 * 3.14159265358979),
           v = rng.uniform(0.0, 2.0 * 3.14159265358979);
    dvec3 local_n(std::cos(u) * std::cos(v), std::sin(u) * std::cos(v), std::sin(v));
    dvec3 local_p = dvec3(std::cos(u), std::sin(u), 0.0) * big_r + local_n * small_r;
    dvec3 p = centre + frame * local_p, n = frame * local_n;
    // A shadow ray leaves towards any light above the surface; a reflection is the eye's ray
    // mirrored, at a point the eye sees from outside.
    dvec3 d = rng.unit(), in = glm::normalize(p - eye);
    if (glm::dot(d, n) < 0.0) d = -d;
    if (!shadow) d = glm::reflect(in, n);
    if (glm::dot(d, n) < 0.02 || (!shadow && glm::dot(in, n) >= 0.0)) continue;
    double scale = f == Formulas::Robust ? sb::ref::torus_scale({big_r, small_r}) : 0.0;
    dvec3 o = f == Formulas::Robust ? sb::ref::offset_origin(p, n, eye, scale) : p + n * 1e-4;
    rays.push_back(to_float(o, d));
  }
  ProbeParams p;
  p.mode = ProbeMode::Torus;
  p.a = vec4(vec3(centre), 0.0f);
  p.b = vec4(static_cast<float>(big_r), static_cast<float>(small_r), 0.0f, 0.0f);
  p.v0 = vec3(frame[0]);
  p.e1 = vec3(frame[1]);
  p.e2 = vec3(frame[2]);
  auto out = probe(f, rays, p);
  TorusSurfaceFigures fig;
  fig.rays = static_cast<int>(rays.size());
  const double band = 64.0 * std::ldexp(1.0, -24) * (big_r + small_r);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    sb::ref::Ray r = widen(rays[i]);
    double truth = sb::ref::hit_torus_exact(r, centre, frame, big_r, small_r, 0.0);
    double t = out[i].x;
    if (is_hit(t) && t < 1e-2 * small_r && !(is_hit(truth) && truth < 2e-2 * small_r)) {
      ++fig.self_hits;
      if (std::getenv("SB_DEBUG_TORUS_SELF") && f == Formulas::Robust)
        std::printf(
            "self-hit %s: o (%.9g %.9g %.9g) d (%.9g %.9g %.9g) t32 %.7g truth %.7g quartic64 "
            "%.7g\n",
            formulas_name(f), r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z, t,
            truth, sb::ref::hit_torus(r, centre, frame, big_r, small_r, 0.0));
    }
    if (is_hit(t) != is_hit(truth)) {
      ++fig.wrong;
      if (std::getenv("SB_DEBUG_TORUS") && fig.wrong < 6)
        std::printf("torus wrong %s: t32 %.7g truth %.7g quartic64 %.7g clearance %.3g\n",
                    formulas_name(f), t, truth,
                    sb::ref::hit_torus(r, centre, frame, big_r, small_r, 0.0),
                    torus_clearance(r, centre, frame, big_r, small_r, 0.0));
      if (torus_clearance(r, centre, frame, big_r, small_r, 0.0) > band) ++fig.wrong_resolved;
    }
  }
  return fig;
}

TEST(StabilityTorus, RaysFromTheSurfaceAnyAxis) {
  const dvec3 axes[] = {dvec3(0, 0, 1), dvec3(0.3, 1, 0.2), dvec3(0.5, 1, -0.35), dvec3(1, 0, 0),
                        dvec3(-0.7, 0.1, 0.7)};
  for (const dvec3& axis : axes) {
    for (bool shadow : {false, true}) {
      TorusSurfaceFigures fig[2];
      for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
        fig[f == Formulas::Robust] = torus_surface_case(f, axis, shadow);
      }
      char name[96];
      std::snprintf(name, sizeof name, "torus surface %s, axis (%g, %g, %g)",
                    shadow ? "shadow rays" : "reflections", axis.x, axis.y, axis.z);
      const TorusSurfaceFigures& th = fig[0];
      const TorusSurfaceFigures& ro = fig[1];
      double share[2] = {static_cast<double>(th.wrong) / th.rays,
                         static_cast<double>(ro.wrong) / ro.rays};
      // The thesis formulas hit their own surface, for every axis and both kinds of ray.
      // At most one ray of 8192 (on axis (-0.7, 0.1, 0.7), reflections): since the torus is
      // solved in units of R with relative thresholds, one grazing reflection re-hits its tube
      // (clearance above 64 ulps of R + r); twice the offset (sb_torus_scale) moved it to another
      // axis, 4x and 8x left it (measured). Was zero with the absolute 1e-4 floor, which broke the
      // torus away from unit size (docs/fidelity.md, units). One ray, not a share, so a regression
      // fails. The ray, measured (SB_DEBUG_TORUS_SELF=1 prints it): it leaves the tube's outer
      // equator at dot(d, n) = 0.034, from the offset 1.34e-4 above it; the quartic's pair of
      // roots behind it (the chord through the tube, the nearer at t = -3.9e-3) comes out of the
      // float32 solver about 6e-3 late, and two Newton steps at that near-double root leave it
      // at t = +2.34e-3, where the ray is 2.2e-4 above the tube (float64: no hit). A zero bound
      // needs the refined root to be accepted only where the quartic's distance estimate
      // |f| / |grad f| is within float32's noise of the tube (not built: its threshold meets
      // that noise for the thin ring, r = 1% of R).
      check_row(name, "self-hits (t < 1e-2 r) of " + std::to_string(ro.rays), th.self_hits,
                ro.self_hits, at_most(1.0), Thesis::Fails);
      check_row(name, "misclassified share", share[0], share[1], at_most(1.0 / 8192),
                Thesis::Fails);
      check_row(name, "misclassified, clearance > 64*2^-24*(R+r)", th.wrong_resolved,
                ro.wrong_resolved, at_most(1.0), Thesis::Fails);
    }
  }
}

// The float64 transcription of the shader's quartic agrees with the independent ground truth
// (sphere tracing): the reference renders the torus right.
TEST(StabilityTorus, ReferenceQuarticMatchesGroundTruth) {
  const double big_r = 0.8, small_r = 0.28;
  dvec3 axis = glm::normalize(dvec3(0.3, 1.0, 0.2));
  dvec3 x = glm::normalize(glm::cross(dvec3(0.0, 1.0, 0.0), axis));
  dmat3 frame(x, glm::cross(axis, x), axis);
  for (double d : {3.0, 100.0, 10000.0}) {
    dvec3 eye = glm::normalize(dvec3(1.0, 0.6, 0.8)) * d;
    auto rays = cone_rays(eye, dvec3(0.0), big_r + small_r, 100, 1.1);
    int wrong = 0;
    double max_dt = 0;
    for (const auto& fr : rays) {
      auto r = widen(fr);
      double a = sb::ref::hit_torus(r, dvec3(0.0), frame, big_r, small_r, 0.0);
      double b = sb::ref::hit_torus_exact(r, dvec3(0.0), frame, big_r, small_r, 0.0);
      if (is_hit(a) != is_hit(b)) {
        ++wrong;
      } else if (is_hit(a)) {
        max_dt = std::max(max_dt, std::abs(a - b));
      }
    }
    std::printf("reference torus D=%g: %d of %zu rays differ from sphere tracing, max |dt| %.3g\n",
                d, wrong, rays.size(), max_dt);
    EXPECT_LE(wrong, 2) << "D=" << d;
    EXPECT_LE(max_dt, 1e-6 * d) << "D=" << d;
  }
}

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

// Rays aimed at the shared edge a-c from every side with |cos| > 0.1 to the normal. A leak is
// a ray that hits at least one triangle in float64 and neither in float32.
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
    ProbeParams p;
    p.mode = ProbeMode::Triangles;
    p.v0 = vec3(tp.a);
    p.e1 = vec3(e1);
    p.e2 = vec3(e2);
    p.w0 = vec3(tp.a);
    p.f1 = vec3(e2);
    p.f2 = vec3(f2);
    int leaks[2] = {0, 0}, truth_hits = 0;
    std::vector<bool> judged(rays.size(), false);
    for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
      auto out = probe(f, rays, p);
      truth_hits = 0;
      for (std::size_t i = 0; i < rays.size(); ++i) {
        auto r = widen(rays[i]);
        // The float32 tables: e1, e2 as the bake rounds them.
        dvec3 v0(p.v0), pe1(p.e1), pe2(p.e2), pf1(p.f1), pf2(p.f2);
        bool truth = is_hit(sb::ref::hit_triangle(r, v0, pe1, pe2, 0.0)) ||
                     is_hit(sb::ref::hit_triangle(r, v0, pf1, pf2, 0.0));
        if (!truth) continue;
        // Only rays through the shared edge count: a true hit within float32's resolution
        // of the pair's outer boundary is a silhouette, not a gap between the two.
        double t_plane = glm::dot(tp.a - r.origin, normal) / glm::dot(r.dir, normal);
        dvec3 hp = r.origin + t_plane * r.dir;
        double tol = 8.0 * std::ldexp(1.0, -24) * std::max(glm::length(r.origin), glm::length(hp));
        if (std::min({edge_distance(hp, tp.a, tp.b), edge_distance(hp, tp.b, tp.c),
                      edge_distance(hp, tp.c, tp.d), edge_distance(hp, tp.d, tp.a)}) < tol) {
          continue;
        }
        ++truth_hits;
        judged[i] = true;
        if (!is_hit(out[i].x) && !is_hit(out[i].y)) {
          ++leaks[f == Formulas::Robust];
          if (std::getenv("SB_DEBUG_LEAKS") && f == Formulas::Robust) {
            std::printf(
                "leak %s: o=(%.9g %.9g %.9g) d=(%.9g %.9g %.9g) hp-a=(%.3g %.3g %.3g) "
                "t64=%.9g,%.9g\n",
                tp.name.c_str(), r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z,
                hp.x - tp.a.x, hp.y - tp.a.y, hp.z - tp.a.z,
                sb::ref::hit_triangle(r, v0, pe1, pe2, 0.0),
                sb::ref::hit_triangle(r, v0, pf1, pf2, 0.0));
          }
        }
      }
    }
    // The master's former Moller-Trumbore, on the same judged rays.
    int mt_leaks = 0;
    {
      ProbeParams mt = p;
      mt.mode = ProbeMode::TrianglesMT;
      auto out = probe(Formulas::Robust, rays, mt);
      for (std::size_t i = 0; i < rays.size(); ++i) {
        if (judged[i] && !is_hit(out[i].x) && !is_hit(out[i].y)) ++mt_leaks;
      }
    }
    std::string name = "triangles " + tp.name;
    // The thesis's Moller-Trumbore (and the master's former one) leak through shared edges.
    check_row(name, "rays through the shared edge (of " + std::to_string(truth_hits) + ")",
              leaks[0], leaks[1], zero(), Thesis::Fails);
    check_row(name, "the same, former Moller-Trumbore (det > 1e-12) vs watertight", mt_leaks,
              leaks[1], zero(), Thesis::Fails);
  }
}

// ---- glass: total internal reflection -------------------------------------------------------

TEST(StabilityGlass, TotalInternalReflectionAtTheCriticalAngle) {
  const double ior = 1.5;
  const double critical = std::asin(1.0 / ior);
  const double span = 1e-3 * 3.14159265358979 / 180.0;
  const int n = 40000;
  std::vector<ProbeRay> rays;
  for (int i = 0; i < n; ++i) {
    double theta = critical - span + 2.0 * span * (i + 0.5) / n;
    rays.push_back(to_float(dvec3(0.0), dvec3(std::sin(theta), std::cos(theta), 0.0)));
  }
  ProbeParams p;
  p.mode = ProbeMode::Refraction;
  p.a = vec4(static_cast<float>(ior), 0.0f, 0.0f, 0.0f);
  p.b = vec4(0.0f, -1.0f, 0.0f, 0.0f);  // n faces the ray, as trace.glsl flips it
  int disagree[2] = {0, 0};
  double max_colour[2] = {0, 0}, max_jump[2] = {0, 0};
  for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
    auto out = probe(f, rays, p);
    int k = f == Formulas::Robust;
    for (int i = 0; i < n; ++i) {
      dvec3 d = glm::normalize(dvec3(rays[i].dir));
      dvec3 nn(0.0, -1.0, 0.0);
      double c = glm::dot(nn, d);
      double kk = 1.0 - ior * ior * (1.0 - c * c);
      dvec3 refracted = sb::ref::refract(d, nn, ior);
      bool tir = glm::dot(refracted, refracted) <= 0.0;
      double f0 = (ior - 1.0) / (ior + 1.0);
      double reflected = 1.0;
      if (!tir) {
        double m = std::clamp(1.0 - std::clamp(-glm::dot(glm::normalize(refracted), nn), 0.0, 1.0),
                              0.0, 1.0);
        reflected = f0 * f0 + (1.0 - f0 * f0) * std::pow(m, 5.0);
      }
      if (std::abs(kk) > 1e-6 && (out[i].x > 0.5) != tir) ++disagree[k];
      max_colour[k] = std::max(max_colour[k], std::abs(out[i].y - reflected));
      if (i > 0)
        max_jump[k] = std::max(max_jump[k], static_cast<double>(std::abs(out[i].y - out[i - 1].y)));
    }
  }
  // The thesis has no formula of its own here (trace.glsl's refract and Schlick are shared).
  const std::string name = "TIR n=1.5 at 41.81 deg +- 1e-3 deg";
  check_row(name, "decisions differing where abs(k) > 1e-6", disagree[0], disagree[1], zero(),
            Thesis::Passes);
  Bound colour = at_most(1.0 / 255.0);
  colour.text = "<= 1/255";
  check_row(name, "max abs(reflected share - float64)", max_colour[0], max_colour[1], colour,
            Thesis::Passes);
  check_row(name, "max jump between neighbouring rays", max_jump[0], max_jump[1], colour,
            Thesis::Passes);
}

// ---- Fresnel: the shader's functions against the Fresnel equations ------------------------

// Unpolarised reflectance from the Fresnel equations for light arriving at cos_i from a medium
// of index 1 onto one of complex relative index eta (eta < 1: leaving glass; no TIR handling,
// callers stay below the critical angle). Written from the equations, not from fresnel.glsl.
double fresnel_exact(double cos_i, std::complex<double> eta) {
  const double sin2 = 1.0 - cos_i * cos_i;
  const std::complex<double> cos_t = std::sqrt(1.0 - sin2 / (eta * eta));
  const std::complex<double> rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const std::complex<double> rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5 * (std::norm(rs) + std::norm(rp));
}

// Fresnel at 0 deg, at grazing and at the critical angle, where the equations give values in
// closed form, and the approximations' largest error over every angle (Schlick's for glass,
// the two-term conductor form for gold), measured in float64 as 0.0357 and 0.0069.
TEST(StabilityFresnel, AgainstTheFresnelEquations) {
  const double ior = 1.5, f0 = std::pow((ior - 1.0) / (ior + 1.0), 2.0);  // 0.04
  const dvec3 gold_n(0.143, 0.374, 1.442), gold_k(3.983, 2.385, 1.603);   // variants/lite.json
  const int n = 4096;
  std::vector<ProbeRay> rays;
  for (int i = 0; i <= n; ++i) rays.push_back({vec3(static_cast<float>(i) / n, 0.0f, 0.0f), {}});
  ProbeParams p;
  p.mode = ProbeMode::Fresnel;
  p.a = vec4(vec3(gold_n), static_cast<float>(f0));
  p.b = vec4(vec3(gold_k), 0.0f);
  auto out = probe(Formulas::Robust, rays, p);
  auto report = [](const std::string& name, const std::string& figure, double v, Bound b) {
    check_row(name, figure, v, v, b, Thesis::Passes);  // one formula: the thesis's too
  };
  const double c_exact = 1e-6;  // closed-form points: float32 rounding only
  report("Fresnel glass n=1.5, 0 deg", "abs(R - ((n-1)/(n+1))^2)", std::abs(out[n].x - f0),
         at_most(c_exact));
  report("Fresnel glass n=1.5, 90 deg (grazing)", "abs(R - 1)", std::abs(out[0].x - 1.0),
         at_most(c_exact));
  double glass_worst = 0.0;
  dvec3 gold_worst(0.0), gold_0(0.0), gold_90(0.0);
  for (int i = 0; i <= n; ++i) {
    double c = rays[i].origin.x;
    glass_worst = std::max(glass_worst, std::abs(out[i].x - fresnel_exact(c, ior)));
    for (int ch = 0; ch < 3; ++ch) {
      double truth = fresnel_exact(c, {gold_n[ch], gold_k[ch]});
      gold_worst[ch] = std::max(gold_worst[ch], std::abs(out[i][ch + 1] - truth));
    }
  }
  for (int ch = 0; ch < 3; ++ch) {
    double nn = gold_n[ch], kk = gold_k[ch];
    gold_0[ch] = std::abs(out[n][ch + 1] -
                          ((nn - 1) * (nn - 1) + kk * kk) / ((nn + 1) * (nn + 1) + kk * kk));
    gold_90[ch] = std::abs(out[0][ch + 1] - 1.0);
  }
  report("Fresnel glass n=1.5, every angle", "max abs(Schlick - Fresnel equations)", glass_worst,
         at_most(0.036));
  report("Fresnel gold (lite.json), 0 deg", "max abs(R - ((n-1)^2+k^2)/((n+1)^2+k^2)), RGB",
         std::max({gold_0.x, gold_0.y, gold_0.z}), at_most(c_exact));
  report("Fresnel gold (lite.json), 90 deg (grazing)", "max abs(R - 1), RGB",
         std::max({gold_90.x, gold_90.y, gold_90.z}), at_most(c_exact));
  report("Fresnel gold (lite.json), every angle", "max abs(R - Fresnel equations), RGB",
         std::max({gold_worst.x, gold_worst.y, gold_worst.z}), at_most(0.0075));

  // Leaving glass (trace.glsl's exit: Schlick at the outside angle): just below the critical
  // angle the equations give 0.9913 (1e-6 rad below) and the reflected share must follow them
  // up towards 1; past it everything is reflected.
  const double critical = std::asin(1.0 / ior);
  const double below_critical[] = {1e-6, 1e-4, 1e-2, 0.3};
  std::vector<ProbeRay> exits;
  for (double d : below_critical) {
    double th = critical - d;
    exits.push_back(to_float(dvec3(0.0), dvec3(std::sin(th), std::cos(th), 0.0)));
  }
  exits.push_back(
      to_float(dvec3(0.0), dvec3(std::sin(critical + 1e-4), std::cos(critical + 1e-4), 0.0)));
  ProbeParams q;
  q.mode = ProbeMode::Refraction;
  q.a = vec4(static_cast<float>(ior), 0.0f, 0.0f, 0.0f);
  q.b = vec4(0.0f, -1.0f, 0.0f, 0.0f);
  auto exit_out = probe(Formulas::Robust, exits, q);
  double exit_worst = 0.0;
  for (std::size_t i = 0; i < std::size(below_critical); ++i) {
    double cos_i = glm::dot(glm::normalize(dvec3(exits[i].dir)), dvec3(0.0, 1.0, 0.0));
    exit_worst = std::max(exit_worst, std::abs(exit_out[i].y - fresnel_exact(cos_i, 1.0 / ior)));
  }
  report("Fresnel leaving glass, 1e-6..0.3 rad below the critical angle",
         "max abs(R - Fresnel equations)", exit_worst, at_most(0.036));
  report("Fresnel leaving glass, 1e-4 rad past the critical angle", "abs(R - 1) (TIR)",
         std::abs(exit_out.back().y - 1.0), zero());
  EXPECT_EQ(exit_out.back().x, 1.0f) << "past the critical angle the exit must be TIR";
}

// ---- two parallel mirrors -------------------------------------------------------------------

TEST(StabilityMirrors, InfinityMirrorAtDepth8) {
  const double spacing = 2.0;
  for (double offset : {0.0, 100.0, 1000.0}) {
    const dvec4 lower(0.0, 1.0, 0.0, offset);            // y = offset
    const dvec4 upper(0.0, 1.0, 0.0, offset + spacing);  // y = offset + spacing
    Rng rng(13);
    std::vector<ProbeRay> rays;
    while (rays.size() < 8192) {
      dvec3 d = rng.unit();
      if (std::abs(d.y) < 0.2) continue;
      dvec3 o(rng.uniform(-5, 5) + offset, offset + rng.uniform(0.2, 1.8),
              rng.uniform(-5, 5) - offset);
      rays.push_back(to_float(o, d));
    }
    ProbeParams p;
    p.mode = ProbeMode::Mirrors;
    p.a = vec4(lower);
    p.b = vec4(upper);
    p.count = 8;
    double drift[2] = {0, 0};
    int short_paths[2] = {0, 0};
    for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
      auto out = probe(f, rays, p);
      int k = f == Formulas::Robust;
      for (std::size_t i = 0; i < rays.size(); ++i) {
        // The same loop in float64 (robust offsets for the robust formulas, fixed for the
        // thesis's).
        auto r = widen(rays[i]);
        dvec3 pos = r.origin;
        int hits = 0;
        for (int b = 0; b < 8; ++b) {
          double ta = sb::ref::hit_plane(r, dvec4(p.a), 0.0),
                 tb = sb::ref::hit_plane(r, dvec4(p.b), 0.0);
          double t = std::min(ta, tb);
          if (t >= kRefInf) break;
          dvec3 normal = ta < tb ? dvec3(p.a) : dvec3(p.b);
          pos = r.origin + t * r.dir;
          dvec3 n = glm::dot(r.dir, normal) < 0.0 ? normal : -normal;
          ++hits;
          dvec3 o2 = k ? sb::ref::offset_origin(pos, n, r.origin, 0.0) : pos + n * 1e-4;
          r = {o2, glm::normalize(glm::reflect(r.dir, n))};
        }
        if (static_cast<int>(out[i].w) != hits) {
          ++short_paths[k];
          continue;
        }
        drift[k] = std::max(drift[k], glm::length(dvec3(vec3(out[i])) - pos) / spacing);
      }
    }
    std::string name = "two mirrors depth 8, offset " + std::to_string(static_cast<int>(offset));
    // Beyond ~100 units float32's own spacing (2^-24 * offset per coordinate, times the
    // bounces) exceeds 1e-4 of the spacing: reported, asserted near the origin only. The
    // thesis's fixed offset drifts no further than the robust one at these distances.
    if (offset <= 100.0) {
      check_row(name, "max hit-position drift / spacing", drift[0], drift[1], below(1e-4),
                Thesis::Passes);
    } else {
      print_row(name, "max hit-position drift / spacing", drift[0], drift[1], "< 1e-4",
                drift[1] < 1e-4 ? "pass" : "miss (float32 spacing, not asserted)");
    }
    check_row(name, "paths with a different number of bounces", short_paths[0], short_paths[1],
              zero(), Thesis::Passes);
  }
}

}  // namespace
}  // namespace sbst
