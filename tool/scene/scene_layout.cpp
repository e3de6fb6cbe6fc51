#include "scene/scene_layout.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "runtime/live_settings.h"

namespace sb {
namespace {

using glm::dvec3;
using glm::dvec4;

bool casts_shadow(const Scene& scene, const Object& o) {
  return scene.materials[o.material].kind != MaterialKind::Emissive;
}

// Rows for the objects matching `keep`, casters first; returns the number of casters.
template <typename Row, typename Keep, typename MakeRow>
std::size_t casters_first(const Scene& scene, Keep keep, MakeRow make_row, std::vector<Row>* rows) {
  std::vector<Row> emissive;
  for (const Object& o : scene.objects) {
    if (!keep(o)) continue;
    (casts_shadow(scene, o) ? *rows : emissive).push_back(make_row(o));
  }
  std::size_t casters = rows->size();
  rows->insert(rows->end(), emissive.begin(), emissive.end());
  return casters;
}

void add_spheres(const Scene& scene, SceneLayout* out) {
  auto is_static = [](const Object& o) {
    return o.type == ObjectType::Sphere && o.motion.type == MotionType::None;
  };
  auto is_moving = [](const Object& o) {
    return o.type == ObjectType::Sphere && o.motion.type != MotionType::None;
  };
  out->sphere_casters = casters_first(
      scene, is_static,
      [](const Object& o) {
        return SphereRow{dvec4(o.centre, o.radius), o.material, o.loc};
      },
      &out->spheres);
  out->moving_casters = casters_first(
      scene, is_moving,
      [](const Object& o) {
        const Motion& m = o.motion;
        return MovingSphereRow{dvec4(m.base, o.radius), dvec4(m.u, m.omega), dvec4(m.v, m.phase),
                               o.material, o.loc};
      },
      &out->moving);
}

PlaneRow plane_row(const Object& o) {
  dvec3 u, v;
  orthonormal_basis(o.normal, &u, &v);
  return {dvec4(o.normal, glm::dot(o.normal, o.point)),
          dvec4(u * o.uv_scale, -glm::dot(u, o.point) * o.uv_scale),
          dvec4(v * o.uv_scale, -glm::dot(v, o.point) * o.uv_scale), o.material, o.loc};
}

TorusRow torus_row(const Object& o) {
  dvec3 x, y;
  orthonormal_basis(o.normal, &x, &y);
  return {o.centre, glm::dmat3(x, y, o.normal), glm::dvec2(o.major_radius, o.minor_radius),
          o.material, o.loc};
}

TriangleRow triangle_row(const std::array<dvec3, 3>& v, const Object& o) {
  return {v[0], v[1] - v[0], v[2] - v[0], o.material, o.loc};
}

// Planes, discs, triangles (boxes as theirs) and tori, in scene order.
void add_surfaces(const Scene& scene, SceneLayout* out) {
  for (const Object& o : scene.objects) {
    switch (o.type) {
      case ObjectType::Sphere:
        break;
      case ObjectType::Plane:
        out->planes.push_back(plane_row(o));
        break;
      case ObjectType::Disc:
        out->discs.push_back({dvec4(o.centre, o.radius), o.normal, o.material, o.loc});
        break;
      case ObjectType::Triangle:
        out->triangles.push_back(triangle_row(o.vertices, o));
        break;
      case ObjectType::Box:
        for (const auto& tri : box_triangles(o)) out->triangles.push_back(triangle_row(tri, o));
        break;
      case ObjectType::Torus:
        out->tori.push_back(torus_row(o));
        break;
    }
  }
}

void add_glows(const Scene& scene, SceneLayout* out) {
  const Setting<bool>& glow = scene.settings.glow;
  if (!glow.live && !glow.value) return;
  for (const SphereRow& s : out->spheres) {
    const Material& m = scene.materials[s.material];
    if (m.glow)
      out->glows.push_back({s.sphere, dvec4(m.glow->color, m.glow->extent), s.loc, m.loc});
  }
}

}  // namespace

bool uses_material(const Scene& scene, MaterialKind kind) {
  for (const Material& m : scene.materials) {
    if (m.kind == kind) return true;
  }
  return false;
}

void orthonormal_basis(const dvec3& n, dvec3* u, dvec3* v) {
  dvec3 helper = std::abs(n.y) < 0.9 ? dvec3(0.0, 1.0, 0.0) : dvec3(1.0, 0.0, 0.0);
  *u = glm::normalize(glm::cross(helper, n));
  *v = glm::cross(n, *u);
}

dvec4 sphere_surface_row(const dvec4& sphere) {
  const dvec3 c(sphere);
  const double r = sphere.w, lc = glm::length(c);
  const double eps = std::max(r * 0x1p-40, 1e-30);
  double s = lc - r;
  if (std::abs(s) < eps) s = -eps;
  const dvec3 e = lc > 0.0 ? c / lc : dvec3(0.0, 1.0, 0.0);
  return dvec4(e * s, r / s);
}

bool surface_spheres(const SceneLayout& layout) {
  for (const SphereRow& s : layout.spheres) {
    const double height = std::abs(glm::length(dvec3(s.sphere)) - s.sphere.w);
    if (s.sphere.w > kSurfaceSphereRatio * height) return true;
  }
  return false;
}

SceneLayout layout_scene(const Scene& scene) {
  SceneLayout out;
  add_spheres(scene, &out);
  add_surfaces(scene, &out);
  add_glows(scene, &out);
  const Setting<int>& depth = scene.settings.max_depth;
  out.max_depth = depth.live ? scene.settings.max_depth_limit : depth.value;
  out.stack_size = std::max(1, out.max_depth - 1);
  out.trace_steps =
      uses_material(scene, MaterialKind::Glass) ? (1 << out.max_depth) - 1 : out.max_depth;
  return out;
}

SettingState setting_state(const Settings& s, sbrt::Setting which) {
  auto state = [](const auto& setting, int value) { return SettingState{value, setting.live}; };
  switch (which) {
    case sbrt::Setting::kDepth:
      return state(s.max_depth, s.max_depth.value);
    case sbrt::Setting::kShadows:
      return state(s.shadows, s.shadows.value ? 1 : 0);
    case sbrt::Setting::kGlow:
      return state(s.glow, s.glow.value ? 1 : 0);
    case sbrt::Setting::kNormalMaps:
      return state(s.normal_maps, s.normal_maps.value ? 1 : 0);
    case sbrt::Setting::kColorMode:
      return state(s.color_mode, static_cast<int>(s.color_mode.value));
  }
  return {};
}

std::map<std::string, int> scene_setting_values(const Scene& scene) {
  std::map<std::string, int> out;
  for (const sbrt::SettingInfo& info : sbrt::kSettings) {
    const SettingState st = setting_state(scene.settings, info.setting);
    if (st.live) out[std::string(info.uniform)] = st.value;
  }
  return out;
}

namespace {

// p / q as a fraction a / b with b <= 1000 (continued fractions), if one is within 1e-9.
bool small_ratio(double x, long long* a, long long* b) {
  long long h0 = 1, h1 = 0, k0 = 0, k1 = 1;  // convergents h/k
  double r = x;
  for (int i = 0; i < 32; ++i) {
    double f = std::floor(r);
    if (f > 1e9) return false;
    long long ai = static_cast<long long>(f);
    long long h = ai * h0 + h1, k = ai * k0 + k1;
    if (k > 1000) return false;
    h1 = h0, h0 = h, k1 = k0, k0 = k;
    if (std::abs(static_cast<double>(h) / static_cast<double>(k) - x) <= 1e-9 * x) {
      *a = h;
      *b = k;
      return true;
    }
    if (r - f <= 0.0) return false;
    r = 1.0 / (r - f);
  }
  return false;
}

}  // namespace

double time_period(const Scene& scene) {
  std::vector<double> periods;
  for (const Object& o : scene.objects) {
    if (o.motion.type != MotionType::None && o.motion.omega > 0.0)
      periods.push_back(2.0 * 3.14159265358979323846 / o.motion.omega);
  }
  if (periods.empty()) return 0.0;
  // Every period as a whole multiple n_i of unit = periods[0] / lcm(b_i); then the common
  // period is unit * lcm(n_i).
  std::vector<std::pair<long long, long long>> ratios;
  long long den = 1;
  for (double p : periods) {
    long long a = 0, b = 0;
    if (!small_ratio(p / periods[0], &a, &b)) return 0.0;
    ratios.emplace_back(a, b);
    den = std::lcm(den, b);
    if (den > 1000000) return 0.0;
  }
  long long multiple = 1;
  for (auto [a, b] : ratios) {
    multiple = std::lcm(multiple, a * (den / b));
    if (static_cast<double>(multiple) * periods[0] / static_cast<double>(den) > kMaxTimePeriod)
      return 0.0;
  }
  return static_cast<double>(multiple) * periods[0] / static_cast<double>(den);
}

std::string depth_override_error(const Scene& scene, const std::map<std::string, int>& settings) {
  auto it = settings.find(sbrt::setting_uniform(sbrt::Setting::kDepth));
  const Setting<int>& depth = scene.settings.max_depth;
  if (it == settings.end() || !depth.live || it->second <= scene.settings.max_depth_limit) {
    return {};
  }
  return "depth " + std::to_string(it->second) + " is deeper than scene \"" + scene.name +
         "\" allows: its max_depth has \"max\": " + std::to_string(scene.settings.max_depth_limit);
}

}  // namespace sb
