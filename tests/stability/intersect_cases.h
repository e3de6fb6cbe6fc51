// The stability suite, intersections: each case runs the shader's intersection code under
// OSMesa (probe.h) on rays rounded to float32, for the thesis's formulas and for the robust
// ones of shaders_src/intersect.glsl, and judges the float32 answers against float64 truth
// for the very same (float32) rays. Each case prints its figure for both (a STABILITY row)
// and asserts it (check_row): the robust figure within the threshold, the thesis figure on the
// side of it that the row claims. The cases, by subject: sphere_, torus_,
// plane_triangle_ and optics_stability_test.cpp; here, the pieces they share.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <random>
#include <vector>

#include "probe.h"
#include "reference/reference.h"

namespace sbst {

using glm::dmat3;
using glm::dvec3;
using glm::dvec4;
using glm::vec3;
using glm::vec4;

constexpr double kNoHit = 1.0e29;  // t at or above this is a miss (SB_INF is 1e30)

inline bool is_hit(double t) {
  return t < kNoHit;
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
ProbeRay to_float(const dvec3& o, const dvec3& d);
sb::ref::Ray widen(const ProbeRay& r);

// run_probe, failing the test (and returning NaN for every ray) when the probe fails.
std::vector<vec4> probe(Formulas f, const std::vector<ProbeRay>& rays, const ProbeParams& p);

// The q-quantile of v (0 for an empty v).
double percentile(std::vector<double> v, double q);

// A grid of n x n rays from eye, filling the cone towards centre that just holds a sphere
// of radius `radius` (times `margin`).
std::vector<ProbeRay> cone_rays(const dvec3& eye, const dvec3& centre, double radius, int n,
                                double margin);

}  // namespace sbst
