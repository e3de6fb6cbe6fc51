// The stability suite, intersections of glass (total internal reflection), Fresnel, two parallel
// mirrors. How a case runs and is judged: intersect_cases.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iterator>
#include <string>
#include <vector>

#include "intersect_cases.h"

namespace sbst {
namespace {

using sb::ref::kRefInf;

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
