#include "intersect_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace sbst {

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

}  // namespace sbst
