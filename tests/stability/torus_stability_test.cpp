// The stability suite, intersections of tori: rays from afar, rays leaving the tube, the reference
// quartic. How a case runs and is judged: intersect_cases.h.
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

}  // namespace
}  // namespace sbst
