// docs/fidelity.md's offset rule at its documented numbers, written here rather than read from
// the shader or the reference: a secondary ray leaves from 2^-18 of the largest length its hit
// point was computed from (the point's coordinates, the hit ray's origin, the hit's own scale),
// with no absolute floor; a torus's scale makes that 2^-13 (R + r), capped at 2^-8 r. Held for
// the shader's own functions (common.glsl's sb_offset_length, torus.glsl's sb_torus_scale, run
// by Mesa through the probe) and for the float64 reference's (ref::offset_origin,
// ref::torus_scale).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "intersect_cases.h"
#include "probe.h"
#include "reference/reference.h"

namespace sbst {
namespace {

struct OffsetCase {
  const char* what;
  dvec3 p, from;
  double scale;        // the hit's scale (a sphere's radius; 0 for a plane, triangle, row)
  glm::dvec2 radii;    // a torus (R, r), for the torus columns
  double length;       // the offset for `scale`
  double torus_scale;  // sb_torus_scale: the length whose 2^-18 is the torus hit's offset
  double torus;        // the offset for the torus's scale
};

constexpr double kE = 1.0 / 262144.0;  // 2^-18

const OffsetCase kCases[] = {
    // p and from small: the torus's own scale decides, 2^-13 (R + r) for a fat ring, 2^-8 r
    // for a thin one, at any size.
    {"a point's coordinate", {1000, -3, 2}, {0, 0, 0}, 0.0, {1, 0.25}, 1000 * kE, 40, 1000 * kE},
    {"the hit ray's origin", {1, 2, -3}, {0, -5000, 0}, 0.0, {1, 0.25}, 5000 * kE, 40, 5000 * kE},
    {"a sphere's radius", {1, 2, 3}, {0, 0, 1}, 7e4, {1, 0.25}, 7e4 * kE, 40, 40 * kE},
    {"no absolute floor",
     {1e-6, 0, 0},
     {0, 0, 5e-7},
     0.0,
     {1e-4, 2e-5},
     1e-6 * kE,
     32 * 1.2e-4,
     std::ldexp(1.2e-4, -13)},
    {"a fat ring",
     {0.01, 0, 0},
     {0, 0, 0.02},
     0.0,
     {1, 0.25},
     0.02 * kE,
     40,
     std::ldexp(1.25, -13)},
    {"a thin ring",
     {0.01, 0, 0},
     {0, 0, 0.02},
     0.0,
     {1, 1e-3},
     0.02 * kE,
     1.024,
     std::ldexp(1e-3, -8)},
    {"a big fat ring",
     {0.01, 0, 0},
     {0, 0, 0.02},
     0.0,
     {1e4, 2.5e3},
     0.02 * kE,
     4e5,
     std::ldexp(1.25e4, -13)},
};

void expect_near_rel(double got, double want, double rel, const std::string& what) {
  EXPECT_LE(std::abs(got - want), rel * want) << what << ": " << got << ", documented " << want;
}

TEST(StabilityOffset, TheRuleAtItsDocumentedConstants) {
  // One probe run per case: the scale and radii are uniforms.
  for (const OffsetCase& c : kCases) {
    ProbeParams params;
    params.mode = ProbeMode::Offset;
    params.a = vec4(static_cast<float>(c.scale), static_cast<float>(c.radii.x),
                    static_cast<float>(c.radii.y), 0.0f);
    const vec4 r = probe(Formulas::Robust, {ProbeRay{vec3(c.p), vec3(c.from)}}, params)[0];
    // float32: each input is within 2^-24 of its double, so the shader's lengths are too.
    expect_near_rel(r.x, c.length, 1e-6, std::string("shader, ") + c.what);
    expect_near_rel(r.y, c.torus_scale, 1e-6, std::string("shader torus scale, ") + c.what);
    expect_near_rel(r.z, c.torus, 1e-6, std::string("shader torus offset, ") + c.what);
    // The reference, in double: the point moved along +z by the offset.
    const dvec3 n(0, 0, 1);
    expect_near_rel(sb::ref::offset_origin(c.p, n, c.from, c.scale).z - c.p.z, c.length, 1e-9,
                    std::string("reference, ") + c.what);
    expect_near_rel(sb::ref::torus_scale(c.radii), c.torus_scale, 1e-12,
                    std::string("reference torus scale, ") + c.what);
    expect_near_rel(sb::ref::offset_origin(c.p, n, c.from, sb::ref::torus_scale(c.radii)).z - c.p.z,
                    c.torus, 1e-9, std::string("reference torus offset, ") + c.what);
  }
}

}  // namespace
}  // namespace sbst
