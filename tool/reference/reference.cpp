// The float64 reference tracer. Read it beside shaders_src/: every function names the GLSL
// function it transcribes, and the statements follow the GLSL ones in order, so that a
// difference between this image and a variant's is float32 rounding, not a different tracer.
//
// The mirroring is deliberate: it is the one repetition the tree keeps (docs/architecture.md);
// `duplicates` pairs these functions with the GLSL ones they transcribe.
//
// Where it cannot be the same:
// - The scene's constants are the scene file's doubles; the baked shader has them rounded to
//   float32 (glsl_literal.h's glsl_float). That rounding is part of the float32 error we measure.
// - The camera is the float32 one the runtime uploads (sbrt::camera_look_at, as render.cpp
//   does), widened to double: both tracers trace the same primary rays.
// - Textures are sampled bilinearly with REPEAT and no mipmaps, as GL_LINEAR does, from the
//   same 8-bit texels, but with exact weights. llvmpipe (like most GPUs) quantises the
//   bilinear weights to 8 bits (1/256 steps) and interpolates in 8-bit fixed point for RGBA8
//   textures, so a textured pixel may differ by about 1/255 from this one even when the
//   texture coordinate agrees exactly.
// - The output is rounded as round(c * 255); drivers may round a value within ~1e-7 of a
//   half-step the other way.
#include "reference/reference.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "core/fsutil.h"
#include "runtime/camera.h"
#include "runtime/limits.h"
#include "runtime/live_settings.h"
#include "scene/scene_layout.h"
#include "scene/textures.h"

namespace sb {
namespace ref {

using glm::dmat3;
using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

namespace {
constexpr double kPi = 3.14159265358979;        // SB_PI
constexpr double kEps = 1.0e-30;                // SB_EPS (highp: no absolute floor)
constexpr double kEpsRel = 3.814697265625e-06;  // SB_EPS_REL
double sign_of(double x) {
  return x >= 0.0 ? 1.0 : -1.0;
}
}  // namespace

// ---- common.glsl ----------------------------------------------------------------------------

// sb_offset_origin
dvec3 offset_origin(const dvec3& p, const dvec3& n, const dvec3& from, double scale) {
  dvec3 m = glm::max(glm::abs(p), glm::abs(from));
  return p + n * std::max(kEps, kEpsRel * std::max(std::max(m.x, std::max(m.y, m.z)), scale));
}

// scene.glsl: sb_nearer (coincident surfaces: the earlier object wins within 2^-18)
namespace {
bool nearer(double t, double best_t, double origin_scale) {
  return t < best_t - kEpsRel * std::max(best_t, origin_scale);
}
}  // namespace

dvec3 refract(const dvec3& i, const dvec3& n, double eta) {
  double ni = glm::dot(n, i);
  double k = 1.0 - eta * eta * (1.0 - ni * ni);
  if (k < 0.0) return dvec3(0.0);
  return eta * i - (eta * ni + std::sqrt(k)) * n;
}

// ---- intersect.glsl -------------------------------------------------------------------------

// sb_ray_point: f + s dir. The shader splits s dir into an exact product and a remainder so
// that float32 keeps the point on the ray; in double the plain sum is that point.
namespace {
dvec3 ray_point(const dvec3& f, const dvec3& dir, double s) {
  return f + s * dir;
}
}  // namespace

// sb_hit_sphere: Ray Tracing Gems ch. 7.
double hit_sphere(const Ray& ray, const dvec4& sphere, double t_min) {
  dvec3 f = ray.origin - dvec3(sphere);
  double b = -glm::dot(f, ray.dir);
  dvec3 perp = ray_point(f, ray.dir, b);
  double r2 = sphere.w * sphere.w;
  double disc = r2 - glm::dot(perp, perp);
  double t = kRefInf;
  if (disc >= 0.0) {
    double c = glm::dot(f, f) - r2;
    double q = b + sign_of(b) * std::sqrt(disc);
    double t0 = q != 0.0 ? c / q : 0.0;
    double t1 = q;
    double near_t = std::min(t0, t1);
    double far_t = std::max(t0, t1);
    t = near_t > t_min ? near_t : (far_t > t_min ? far_t : kRefInf);
  }
  return t;
}

// sb_hit_plane
double hit_plane(const Ray& ray, const dvec4& plane, double t_min) {
  double denom = glm::dot(dvec3(plane), ray.dir);
  double t = kRefInf;
  if (std::abs(denom) > 1.0e-12) {
    double tp = (plane.w - glm::dot(dvec3(plane), ray.origin)) / denom;
    t = tp > t_min ? tp : kRefInf;
  }
  return t;
}

// sb_hit_disc
double hit_disc(const Ray& ray, const dvec4& centre_radius, const dvec3& normal, double t_min) {
  dvec3 c(centre_radius);
  double t = hit_plane(ray, dvec4(normal, glm::dot(normal, c)), t_min);
  if (t < kRefInf) {
    dvec3 q = ray.origin - c + t * ray.dir;
    t = glm::dot(q, q) <= centre_radius.w * centre_radius.w ? t : kRefInf;
  }
  return t;
}

namespace {
// sb_permute
dvec3 permute(const dvec3& v, int kz) {
  return kz == 0 ? dvec3(v.y, v.z, v.x) : (kz == 1 ? dvec3(v.z, v.x, v.y) : v);
}
dvec3 swap_xy(const dvec3& v) {
  return dvec3(v.y, v.x, v.z);
}
// sb_edge
double edge(const dvec2& p, const dvec2& q) {
  bool swap = p.x > q.x || (p.x == q.x && p.y > q.y);
  dvec2 lo = swap ? q : p;
  dvec2 hi = swap ? p : q;
  double e = lo.x * hi.y - lo.y * hi.x;
  return swap ? -e : e;
}
}  // namespace

// sb_hit_triangle (Woop, Benthin, Wald 2013)
double hit_triangle(const Ray& ray, const dvec3& v0, const dvec3& e1, const dvec3& e2,
                    double t_min) {
  dvec3 ad = glm::abs(ray.dir);
  int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  dvec3 d = permute(ray.dir, kz);
  dvec3 a = permute(v0 - ray.origin, kz);
  dvec3 b = a + permute(e1, kz);
  dvec3 c = a + permute(e2, kz);
  if (d.z < 0.0) {
    d = swap_xy(d);
    a = swap_xy(a);
    b = swap_xy(b);
    c = swap_xy(c);
  }
  double sx = d.x / d.z;
  double sy = d.y / d.z;
  double sz = 1.0 / d.z;
  dvec2 a2 = dvec2(a) - dvec2(sx, sy) * a.z;
  dvec2 b2 = dvec2(b) - dvec2(sx, sy) * b.z;
  dvec2 c2 = dvec2(c) - dvec2(sx, sy) * c.z;
  double u = edge(c2, b2);
  double v = edge(a2, c2);
  double w = edge(b2, a2);
  double t = kRefInf;
  bool outside = (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0);
  double det = u + v + w;
  if (!outside && det != 0.0) {
    double tt = (u * a.z + v * b.z + w * c.z) * sz / det;
    t = tt > t_min ? tt : kRefInf;
  }
  return t;
}

namespace {

// torus.glsl: sb_torus_roots
dvec4 torus_roots(const dvec3& ro, const dvec3& rd, double big_r, double small_r) {
  double po = 1.0;
  double big_r2 = big_r * big_r;
  double small_r2 = small_r * small_r;
  double m = glm::dot(ro, ro);
  double n = glm::dot(ro, rd);
  double k = (m - small_r2 - big_r2) * 0.5;
  double k3 = n;
  double k2 = n * n + big_r2 * rd.z * rd.z + k;
  double k1 = k * n + big_r2 * ro.z * rd.z;
  double k0 = k * k + big_r2 * ro.z * ro.z - big_r2 * small_r2;
  if (std::abs(k3 * (k3 * k3 - k2) + k1) < 0.01) {
    po = -1.0;
    double tmp = k1;
    k1 = k3;
    k3 = tmp;
    k0 = 1.0 / k0;
    k1 = k1 * k0;
    k2 = k2 * k0;
    k3 = k3 * k0;
  }
  double c2 = (2.0 * k2 - 3.0 * k3 * k3) / 3.0;
  double c1 = 2.0 * (k3 * (k3 * k3 - k2) + k1);
  double c0 = (k3 * (k3 * (-3.0 * k3 * k3 + 4.0 * k2) - 8.0 * k1) + 4.0 * k0) / 3.0;
  double qq = c2 * c2 + c0;
  double rr = 3.0 * c0 * c2 - c2 * c2 * c2 - c1 * c1;
  double h = rr * rr - qq * qq * qq;
  double z = 0.0;
  if (h < 0.0) {
    double sq = std::sqrt(qq);
    z = 2.0 * sq * std::cos(std::acos(std::clamp(rr / (sq * qq), -1.0, 1.0)) / 3.0);
  } else {
    double sq = std::pow(std::sqrt(h) + std::abs(rr), 1.0 / 3.0);
    z = sign_of(rr) * std::abs(sq + qq / sq);
  }
  z = c2 - z;
  double d1 = z - 3.0 * c2;
  double d2 = z * z - 3.0 * c0;
  dvec4 roots(kRefInf);
  bool valid = true;
  if (std::abs(d1) < 1.0e-4) {
    valid = d2 >= 0.0;
    d2 = std::sqrt(std::max(d2, 0.0));
  } else {
    valid = d1 >= 0.0;
    d1 = std::sqrt(std::max(d1, 0.0) * 0.5);
    d2 = d1 != 0.0 ? c1 / d1 : 0.0;
  }
  if (valid) {
    double h1 = d1 * d1 - z + d2;
    if (h1 > 0.0) {
      h1 = std::sqrt(h1);
      roots.x = -d1 - h1 - k3;
      roots.y = -d1 + h1 - k3;
    }
    double h2 = d1 * d1 - z - d2;
    if (h2 > 0.0) {
      h2 = std::sqrt(h2);
      roots.z = d1 - h2 - k3;
      roots.w = d1 + h2 - k3;
    }
    if (po < 0.0) {
      for (int i = 0; i < 4; ++i) roots[i] = roots[i] < kRefInf ? 2.0 / roots[i] : kRefInf;
    }
  }
  return roots;
}

// GLSL's `v * m` (row vector times matrix): the components of v along m's columns.
dvec3 to_local(const dvec3& v, const dmat3& frame) {
  return dvec3(glm::dot(v, frame[0]), glm::dot(v, frame[1]), glm::dot(v, frame[2]));
}

// sb_torus_newton
double torus_newton(const dvec3& ro, const dvec3& rd, double big_r, double small_r, double t) {
  dvec3 p = ro + t * rd;
  double big_r2 = big_r * big_r;
  double k = glm::dot(p, p) + big_r2 - small_r * small_r;
  double f = k * k - 4.0 * big_r2 * glm::dot(dvec2(p), dvec2(p));
  double df = 4.0 * k * glm::dot(p, rd) - 8.0 * big_r2 * glm::dot(dvec2(p), dvec2(rd));
  double dt = df != 0.0 ? f / df : 0.0;
  return std::abs(dt) < 0.1 * small_r ? t - dt : t;
}

// sb_torus_take
double torus_take(double best, const dvec3& ro, const dvec3& rd, double big_r, double small_r,
                  double t, double t_min) {
  double tr = t;
  if (t < kRefInf) {
    tr = torus_newton(ro, rd, big_r, small_r, t);
    tr = torus_newton(ro, rd, big_r, small_r, tr);
  }
  return tr > t_min ? std::min(best, tr) : best;
}

}  // namespace

// sb_hit_torus
double hit_torus(const Ray& ray, const dvec3& centre, const dmat3& frame, double big_r,
                 double small_r, double t_min) {
  dvec3 f = ray.origin - centre;
  double bound = big_r + 2.0 * small_r;
  double b = glm::dot(f, ray.dir);
  dvec3 perp = f - b * ray.dir;
  double disc = bound * bound - glm::dot(perp, perp);
  double t = kRefInf;
  if (disc > 0.0) {
    double sq = std::sqrt(disc);
    double shift = -b - sq;
    // In units of R, as the shader.
    double inv_r = 1.0 / big_r;
    double s = small_r * inv_r;
    dvec3 ro = to_local(ray_point(f, ray.dir, shift), frame) * inv_r;
    dvec3 rd = to_local(ray.dir, frame);
    dvec4 roots = torus_roots(ro, rd, 1.0, s);
    double tl_min = (t_min - shift) * inv_r;
    double tl = kRefInf;
    for (int i = 0; i < 4; ++i) tl = torus_take(tl, ro, rd, 1.0, s, roots[i], tl_min);
    t = tl < kRefInf ? tl * big_r + shift : kRefInf;
  }
  return t;
}

// sb_torus_scale
double torus_scale(const dvec2& radii) {
  return std::min(32.0 * (radii.x + radii.y), 1024.0 * radii.y);
}

// sb_torus_normal
dvec3 torus_normal(const dvec3& p_world, const dvec3& centre, const dmat3& frame, double big_r,
                   double small_r) {
  double inv_r = 1.0 / big_r;
  dvec3 p = to_local(p_world - centre, frame) * inv_r;
  double s = small_r * inv_r;
  dvec3 n = p * (glm::dot(p, p) - s * s - dvec3(1.0, 1.0, -1.0));
  return glm::normalize(frame * n);
}

double torus_signed_distance(const dvec3& p_world, const dvec3& centre, const dmat3& frame,
                             double big_r, double small_r) {
  dvec3 p = to_local(p_world - centre, frame);
  dvec2 q(std::hypot(p.x, p.y) - big_r, p.z);
  return glm::length(q) - small_r;
}

double hit_torus_exact(const Ray& ray, const dvec3& centre, const dmat3& frame, double big_r,
                       double small_r, double t_min) {
  // Clip the ray to the bounding sphere of radius R + r (plus a margin), then step by the
  // exact distance; the step never overshoots the surface.
  dvec3 ro = to_local(ray.origin - centre, frame);
  dvec3 rd = to_local(ray.dir, frame);
  double bound = (big_r + small_r) * 1.01;
  double b = glm::dot(ro, rd);
  dvec3 perp = ro - b * rd;
  double disc = bound * bound - glm::dot(perp, perp);
  if (disc <= 0.0) return kRefInf;
  double s = std::sqrt(disc);
  double t_exit = -b + s;
  double t = std::max(-b - s, t_min);
  if (t >= t_exit) return kRefInf;
  double scale = std::max(glm::length(ro), big_r + small_r);
  double tol = 1e-13 * scale;
  auto sdf = [&](double tt) {
    dvec3 p = ro + tt * rd;
    return glm::length(dvec2(std::hypot(p.x, p.y) - big_r, p.z)) - small_r;
  };
  double start = sdf(t);
  double side = start < 0.0 ? -1.0 : 1.0;  // inside the tube: find the way out
  if (std::abs(start) <= tol) t += 4.0 * tol;
  for (int i = 0; i < 200000 && t < t_exit; ++i) {
    double d = side * sdf(t);
    if (d <= tol) return t > t_min ? t : kRefInf;
    t += d;
  }
  return kRefInf;
}

}  // namespace ref

namespace {

using glm::dmat3;
using glm::dvec2;
using glm::dvec3;
using glm::dvec4;
using ref::kRefInf;
using ref::Ray;

constexpr double kPi = 3.14159265358979;  // SB_PI

struct RefHit {  // common.glsl's Hit
  double t = kRefInf;
  dvec3 normal{0.0, 1.0, 0.0};
  int material = -1;
  dvec2 uv{0.0};
  dvec3 tangent{1.0, 0.0, 0.0};
  double scale = 0.0;
};

struct Texture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// The scene as the baker lays it out (layout_scene: the same rows in the same order; hits
// within 2^-18 of each other go to the earlier object, as in the shader's sb_nearer), its
// textures, and its settings.
struct RefScene {
  SceneLayout layout;
  const Scene* scene = nullptr;
  std::vector<Texture> textures;  // by scene texture index; empty when unused
  // Settings, resolved as the baked shader resolves them: pinned values, or the live
  // uniform's value.
  bool shadows = true, glow = true, normal_maps = true;
  int depth = sbrt::kMaxDepth;
  ColorMode color_mode = ColorMode::RGB;
  double time = 0.0;
};

// Generating the demo textures takes longer than a small reference render: keep them.
const Image& cached_texture(TextureKind kind, int width, int height) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, int>, Image> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto key = std::make_tuple(static_cast<int>(kind), width, height);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, generate_texture(kind, width, height)).first;
  return it->second;
}

// The settings as the baked shader resolves them: the pinned value, or the live uniform's (the
// scene's value unless the request overrides it).
void resolve_settings(const Scene& scene, const std::map<std::string, int>& overrides,
                      RefScene* s) {
  auto value = [&](sbrt::Setting which) {
    const SettingState st = setting_state(scene.settings, which);
    auto it = overrides.find(sbrt::setting_uniform(which));
    return st.live && it != overrides.end() ? it->second : st.value;
  };
  s->shadows = value(sbrt::Setting::kShadows) != 0;
  s->glow = value(sbrt::Setting::kGlow) != 0;
  s->normal_maps = value(sbrt::Setting::kNormalMaps) != 0;
  s->depth = value(sbrt::Setting::kDepth);
  s->color_mode = static_cast<ColorMode>(value(sbrt::Setting::kColorMode));
}

// The textures the shader samples: materials' colour maps, normal maps when the feature is
// in, and the sky.
void load_textures(const Scene& scene, RefScene* s) {
  const Setting<bool>& normal_maps = scene.settings.normal_maps;
  const bool normal_map_feature = normal_maps.live || normal_maps.value;
  std::vector<bool> used(scene.textures.size(), false);
  for (const auto& m : scene.materials) {
    if (m.texture >= 0) used[m.texture] = true;
    if (normal_map_feature && m.normal_map >= 0) used[m.normal_map] = true;
  }
  if (scene.sky.texture >= 0) used[scene.sky.texture] = true;
  s->textures.resize(scene.textures.size());
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    if (!used[i]) continue;
    auto kind = texture_kind_from_name(scene.textures[i].generator);
    if (!kind) continue;
    const Image& img = cached_texture(*kind, scene.textures[i].width, scene.textures[i].height);
    s->textures[i] = {img.width, img.height, img.rgba};
  }
}

RefScene build_scene(const Scene& scene, const std::map<std::string, int>& overrides, double time) {
  RefScene s;
  s.layout = layout_scene(scene);
  s.scene = &scene;
  s.time = time;
  resolve_settings(scene, overrides, &s);
  load_textures(scene, &s);
  return s;
}

// texture(sampler, uv).rgb with GL_LINEAR and GL_REPEAT, no mipmaps, exact weights.
dvec3 sample_bilinear(const Texture& t, const dvec2& uv) {
  if (t.width <= 0 || t.height <= 0 || !std::isfinite(uv.x) || !std::isfinite(uv.y)) {
    return dvec3(0.0);
  }
  double x = uv.x * t.width - 0.5, y = uv.y * t.height - 0.5;
  double fx = std::floor(x), fy = std::floor(y);
  double ax = x - fx, ay = y - fy;
  auto wrap = [](double i, int n) {
    double k = std::fmod(i, static_cast<double>(n));
    return std::clamp(static_cast<int>(k < 0.0 ? k + n : k), 0, n - 1);
  };
  int x0 = wrap(fx, t.width), x1 = wrap(fx + 1.0, t.width);
  int y0 = wrap(fy, t.height), y1 = wrap(fy + 1.0, t.height);
  auto texel = [&](int xi, int yi) {
    const std::uint8_t* p = &t.rgba[(static_cast<std::size_t>(yi) * t.width + xi) * 4];
    return dvec3(p[0], p[1], p[2]) / 255.0;
  };
  dvec3 top = glm::mix(texel(x0, y0), texel(x1, y0), ax);
  dvec3 bottom = glm::mix(texel(x0, y1), texel(x1, y1), ax);
  return glm::mix(top, bottom, ay);
}

class Tracer {
 public:
  explicit Tracer(const RefScene& s) : s_(s), l_(s.layout), surface_(surface_spheres(l_)) {}
  dvec3 trace(Ray primary) const;
  dvec3 apply_color_mode(const dvec3& c) const;

 private:
  // scene.glsl
  dvec4 moving_sphere(std::size_t i) const;
  RefHit find_closest(const Ray& ray) const;
  bool occluded(const Ray& ray, double max_t) const;
  // shading.glsl
  dvec3 background(const dvec3& dir) const;
  dvec3 shade(const Ray& ray, const dvec3& p, const dvec3& n, double scale, const Material& m,
              const dvec3& albedo) const;
  dvec3 glow(const Ray& ray, double hit_t) const;
  dvec3 sample_texture(int texture, const dvec2& uv) const {
    return sample_bilinear(s_.textures[texture], uv);
  }
  const RefScene& s_;
  const SceneLayout& l_;
  bool surface_;  // the shader's sphere rows are (P, k) (SB_SURFACE_SPHERES)
};

// textures.glsl: sb_direction_uv
dvec2 direction_uv(const dvec3& d) {
  return dvec2(0.5 + std::atan2(d.z, d.x) / (2.0 * kPi),
               std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi);
}

// textures.glsl: sb_sphere_tangent
dvec3 sphere_tangent(const dvec3& n) {
  dvec3 t(-n.z, 0.0, n.x);
  double len2 = glm::dot(t, t);
  return len2 > 1.0e-12 ? t / std::sqrt(len2) : dvec3(1.0, 0.0, 0.0);
}

// textures.glsl: sb_apply_normal_map
dvec3 apply_normal_map(const dvec3& n, const dvec3& tangent, const dvec3& encoded) {
  dvec3 m = glm::normalize(encoded * 2.0 - 1.0);
  dvec3 t = glm::normalize(tangent - n * glm::dot(n, tangent));
  dvec3 b = glm::cross(t, n);
  return glm::normalize(t * m.x + b * m.y + n * m.z);
}

// fresnel.glsl: sb_fresnel_schlick
dvec3 fresnel_schlick(double cos_theta, const dvec3& f0) {
  double m = std::clamp(1.0 - cos_theta, 0.0, 1.0);
  double m2 = m * m;
  return f0 + (dvec3(1.0) - f0) * (m2 * m2 * m);
}

// fresnel.glsl: sb_fresnel_conductor
dvec3 fresnel_conductor(double cos_theta, const dvec3& n, const dvec3& k) {
  double c = std::clamp(cos_theta, 0.0, 1.0);
  double c2 = c * c;
  dvec3 nk2 = n * n + k * k;
  dvec3 two_nc = 2.0 * n * c;
  dvec3 rs = (nk2 - two_nc + c2) / (nk2 + two_nc + c2);
  dvec3 rp = (nk2 * c2 - two_nc + 1.0) / (nk2 * c2 + two_nc + 1.0);
  return 0.5 * (rs + rp);
}

// scene.glsl: sb_moving_sphere
dvec4 Tracer::moving_sphere(std::size_t i) const {
  const MovingSphereRow& m = l_.moving[i];
  double angle = m.u.w * s_.time + m.v.w;
  return dvec4(dvec3(m.base) + dvec3(m.u) * std::cos(angle) + dvec3(m.v) * std::sin(angle),
               m.base.w);
}

// scene.glsl: sb_find_closest (with sb_record_sphere and sb_finish_hit)
RefHit Tracer::find_closest(const Ray& ray) const {
  RefHit hit;
  double t_min = 0.0;
  dvec3 ao = glm::abs(ray.origin);
  double origin_scale = std::max(ao.x, std::max(ao.y, ao.z));
  bool sphere_hit = false;
  auto record_sphere = [&](double t, const dvec4& sphere, int material) {
    hit.t = t;
    hit.normal = (ray.origin + t * ray.dir - dvec3(sphere)) / sphere.w;
    hit.material = material;
    hit.uv = dvec2(-1.0);
    hit.tangent = dvec3(0.0);
    hit.scale = surface_ ? 0.0 : sphere.w;  // rows (P, k): common.glsl
    sphere_hit = true;
  };
  auto record = [&](double t, const dvec3& normal, int material, const dvec2& uv,
                    const dvec3& tangent) {
    hit = RefHit{t, normal, material, uv, tangent};
    sphere_hit = false;
  };
  for (const SphereRow& sp : l_.spheres) {
    double t = ref::hit_sphere(ray, sp.sphere, t_min);
    if (ref::nearer(t, hit.t, origin_scale)) record_sphere(t, sp.sphere, sp.material);
  }
  for (std::size_t i = 0; i < l_.moving.size(); ++i) {
    dvec4 sphere = moving_sphere(i);
    double t = ref::hit_sphere(ray, sphere, t_min);
    if (ref::nearer(t, hit.t, origin_scale)) record_sphere(t, sphere, l_.moving[i].material);
  }
  for (const PlaneRow& pl : l_.planes) {
    double t = ref::hit_plane(ray, pl.plane, t_min);
    if (ref::nearer(t, hit.t, origin_scale)) {
      dvec3 p = ray.origin + t * ray.dir;
      dvec2 uv(glm::dot(p, dvec3(pl.u)) + pl.u.w, glm::dot(p, dvec3(pl.v)) + pl.v.w);
      record(t, dvec3(pl.plane), pl.material, uv, glm::normalize(dvec3(pl.u)));
    }
  }
  for (const DiscRow& d : l_.discs) {
    double t = ref::hit_disc(ray, d.disc, d.normal, t_min);
    if (ref::nearer(t, hit.t, origin_scale))
      record(t, d.normal, d.material, dvec2(0.0), dvec3(1.0, 0.0, 0.0));
  }
  for (const TriangleRow& tr : l_.triangles) {
    double t = ref::hit_triangle(ray, tr.v0, tr.e1, tr.e2, t_min);
    if (ref::nearer(t, hit.t, origin_scale)) {
      dvec3 n = glm::normalize(glm::cross(tr.e1, tr.e2));
      record(t, n, tr.material, dvec2(0.0), glm::normalize(tr.e1));
    }
  }
  for (const TorusRow& to : l_.tori) {
    double t = ref::hit_torus(ray, to.centre, to.frame, to.radii.x, to.radii.y, t_min);
    if (ref::nearer(t, hit.t, origin_scale)) {
      dvec3 n =
          ref::torus_normal(ray.origin + t * ray.dir, to.centre, to.frame, to.radii.x, to.radii.y);
      record(t, n, to.material, dvec2(0.0), dvec3(1.0, 0.0, 0.0));
      hit.scale = ref::torus_scale(to.radii);
    }
  }
  // sb_finish_hit: only scenes with textures compute sphere uv and tangents; without textures
  // the shader leaves them unused.
  if (sphere_hit) {
    hit.uv = direction_uv(hit.normal);
    hit.tangent = sphere_tangent(hit.normal);
  }
  return hit;
}

// scene.glsl: sb_occluded
bool Tracer::occluded(const Ray& ray, double max_t) const {
  bool blocked = false;
  for (std::size_t i = 0; i < l_.sphere_casters; ++i) {
    blocked = blocked || ref::hit_sphere(ray, l_.spheres[i].sphere, 0.0) < max_t;
  }
  for (std::size_t i = 0; i < l_.moving_casters; ++i) {
    blocked = blocked || ref::hit_sphere(ray, moving_sphere(i), 0.0) < max_t;
  }
  for (const PlaneRow& pl : l_.planes) {
    blocked = blocked || ref::hit_plane(ray, pl.plane, 0.0) < max_t;
  }
  for (const DiscRow& d : l_.discs) {
    blocked = blocked || ref::hit_disc(ray, d.disc, d.normal, 0.0) < max_t;
  }
  for (const TriangleRow& tr : l_.triangles) {
    blocked = blocked || ref::hit_triangle(ray, tr.v0, tr.e1, tr.e2, 0.0) < max_t;
  }
  for (const TorusRow& to : l_.tori) {
    blocked =
        blocked || ref::hit_torus(ray, to.centre, to.frame, to.radii.x, to.radii.y, 0.0) < max_t;
  }
  return blocked;
}

// shading.glsl: sb_background
dvec3 Tracer::background(const dvec3& dir) const {
  if (s_.scene->sky.texture >= 0) return sample_texture(s_.scene->sky.texture, direction_uv(dir));
  return s_.scene->sky.color;
}

// shading.glsl: sb_shade
dvec3 Tracer::shade(const Ray& ray, const dvec3& p, const dvec3& n, double scale, const Material& m,
                    const dvec3& albedo) const {
  if (m.kind == MaterialKind::Emissive) return albedo;
  dvec3 diffuse_weight = m.kind == MaterialKind::Diffuse ? albedo : dvec3(0.0);
  dvec3 color = s_.scene->ambient * diffuse_weight;
  for (const Light& light : s_.scene->lights) {
    dvec3 to_light = light.position - p;
    double dist = glm::length(to_light);
    dvec3 l = to_light / dist;
    double ndl = glm::dot(n, l);
    if (ndl > 0.0) {
      double visible = 1.0;
      if (s_.shadows && occluded(Ray{ref::offset_origin(p, n, ray.origin, scale), l}, dist))
        visible = 0.0;
      dvec3 h = glm::normalize(l - ray.dir);
      double spec = m.specular * std::pow(std::max(glm::dot(n, h), 0.0), m.shininess);
      color += visible * light.color * (diffuse_weight * ndl + dvec3(spec));
    }
  }
  return color;
}

// shading.glsl: sb_glow
dvec3 Tracer::glow(const Ray& ray, double hit_t) const {
  dvec3 g(0.0);
  for (const GlowRow& row : l_.glows) {
    const dvec4& gs = row.sphere;
    const dvec4& gc = row.color;
    dvec3 to_centre = dvec3(gs) - ray.origin;
    double t_close = glm::dot(to_centre, ray.dir);
    if (t_close > 0.0 && t_close < hit_t + gs.w) {
      dvec3 perp = to_centre - t_close * ray.dir;
      double d = std::max(glm::length(perp) - gs.w, 0.0);
      double x = std::clamp(1.0 - d / gc.w, 0.0, 1.0);
      g += dvec3(gc) * (x * x * x);
    }
  }
  return g;
}

// trace.glsl: sb_trace
dvec3 Tracer::trace(Ray primary) const {
  struct Pending {
    Ray ray;
    dvec3 coeff;
    int level;
  };
  dvec3 color(0.0);
  Ray ray = primary;
  dvec3 coeff(1.0);
  int level = 1;
  // Unbounded, and each entry keeps its level: the shader's fixed stack without levels
  // (trace.glsl) must match this plain form, not share its bound.
  std::vector<Pending> stack;
  for (int step = 0; step < l_.trace_steps; step++) {
    bool alive = false;
    RefHit hit = find_closest(ray);
    if (s_.glow) color += coeff * glow(ray, hit.t);
    if (hit.material < 0) {
      color += coeff * background(ray.dir);
    } else {
      const Material& m = s_.scene->materials[hit.material];
      dvec3 p = ray.origin + hit.t * ray.dir;
      bool entering = glm::dot(ray.dir, hit.normal) < 0.0;
      dvec3 n = entering ? hit.normal : -hit.normal;
      dvec3 albedo = m.color;
      if (m.texture >= 0) albedo *= sample_texture(m.texture, hit.uv);
      if (s_.normal_maps && m.normal_map >= 0) {
        n = apply_normal_map(n, hit.tangent, sample_texture(m.normal_map, hit.uv));
      }
      color += coeff * shade(ray, p, n, hit.scale, m, albedo);
      double cos_i = std::clamp(-glm::dot(ray.dir, n), 0.0, 1.0);
      if (level < s_.depth && m.kind != MaterialKind::Diffuse && m.kind != MaterialKind::Emissive) {
        alive = true;
        level++;
        dvec3 reflected = glm::reflect(ray.dir, n);
        if (m.kind == MaterialKind::Glass) {
          double eta = entering ? 1.0 / m.ior : m.ior;
          dvec3 refracted = ref::refract(ray.dir, n, eta);
          // Total internal reflection: refract() returns the zero vector.
          if (glm::dot(refracted, refracted) > 0.0) {
            double f0 = (m.ior - 1.0) / (m.ior + 1.0);
            double cos_f =
                entering ? cos_i : std::clamp(-glm::dot(glm::normalize(refracted), n), 0.0, 1.0);
            dvec3 fresnel = fresnel_schlick(cos_f, dvec3(f0 * f0));
            Pending next{
                Ray{ref::offset_origin(p, -n, ray.origin, hit.scale), glm::normalize(refracted)},
                coeff * (dvec3(1.0) - fresnel) * albedo, level};
            stack.push_back(next);
            coeff *= fresnel;
          }
        }
        if (m.kind == MaterialKind::Mirror) coeff *= fresnel_schlick(cos_i, albedo);
        if (m.kind == MaterialKind::Metal) coeff *= fresnel_conductor(cos_i, m.n, m.k);
        ray = Ray{ref::offset_origin(p, n, ray.origin, hit.scale), glm::normalize(reflected)};
      }
    }
    if (!alive) {
      if (stack.empty()) break;
      ray = stack.back().ray;
      coeff = stack.back().coeff;
      level = stack.back().level;
      stack.pop_back();
    }
  }
  return color;
}

// The baked sb_apply_color_mode: the mode's name is the swizzle (BRB: c.brb).
dvec3 Tracer::apply_color_mode(const dvec3& c) const {
  const std::string_view swizzle = color_mode_name(s_.color_mode);
  dvec3 out(0.0);
  for (int i = 0; i < 3; ++i)
    out[i] = c[static_cast<int>(std::string_view("RGB").find(swizzle[i]))];
  return out;
}

}  // namespace

std::optional<ReferenceResult> render_reference(const ReferenceRequest& request,
                                                Diagnostics& diags) {
  if (!request.scene) {
    diags.error({}, "reference: no scene");
    return std::nullopt;
  }
  if (request.width <= 0 || request.height <= 0 || request.width > sbrt::kMaxImageSide ||
      request.height > sbrt::kMaxImageSide) {
    diags.error({}, "reference: image size must be 1.." + std::to_string(sbrt::kMaxImageSide) +
                        " in each direction");
    return std::nullopt;
  }
  for (const auto& [name, value] : request.settings) {
    const auto which = sbrt::setting_from_uniform(name);
    if (!which) continue;
    const sbrt::SettingInfo& info = sbrt::setting_info(*which);
    if (value < info.min || value > info.max) {
      diags.error({}, "reference: " + std::string(info.name) + " must be in " +
                          std::to_string(info.min) + ".." + std::to_string(info.max) + ", got " +
                          std::to_string(value));
      return std::nullopt;
    }
  }
  if (std::string deep = depth_override_error(*request.scene, request.settings); !deep.empty()) {
    diags.error({}, "reference: " + deep);
    return std::nullopt;
  }
  auto start = std::chrono::steady_clock::now();
  RefScene scene = build_scene(*request.scene, request.settings, request.time);
  Tracer tracer(scene);

  // The camera the runtime uploads (float32), and quad.vert's interpolated ray at each pixel
  // centre: v_ray = forward * focal + right * (aspect * x) + up * y.
  sbrt::CameraBasis cam =
      sbrt::camera_look_at(glm::vec3(request.view.position), glm::vec3(request.view.target),
                           static_cast<float>(request.view.fov_y_deg));
  double aspect =
      static_cast<double>(static_cast<float>(request.width) / static_cast<float>(request.height));
  dvec3 eye(cam.eye), forward(cam.forward), right(cam.right), up(cam.up);
  double focal = cam.focal;

  const int w = request.width, h = request.height;
  ReferenceResult result;
  result.linear_rgb.assign(static_cast<std::size_t>(w) * h * 3, 0.0f);
  result.image.width = w;
  result.image.height = h;
  result.image.rgba.assign(static_cast<std::size_t>(w) * h * 4, 255);
  auto render_rows = [&](int first, int stride) {
    for (int y = first; y < h; y += stride) {
      double ndc_y = 1.0 - 2.0 * (y + 0.5) / h;  // image row 0 is the top
      for (int x = 0; x < w; ++x) {
        double ndc_x = 2.0 * (x + 0.5) / w - 1.0;
        dvec3 v_ray = forward * focal + right * (aspect * ndc_x) + up * ndc_y;
        // camera.glsl: sb_camera_ray; tracer.frag: main
        dvec3 c = tracer.trace(Ray{eye, glm::normalize(v_ray)});
        c = tracer.apply_color_mode(glm::clamp(c, 0.0, 1.0));
        std::size_t i = static_cast<std::size_t>(y) * w + x;
        for (int k = 0; k < 3; ++k) {
          result.linear_rgb[i * 3 + k] = static_cast<float>(c[k]);
          result.image.rgba[i * 4 + k] = static_cast<std::uint8_t>(std::lround(c[k] * 255.0));
        }
      }
    }
  };
  int threads = std::clamp(request.threads, 1, 64);
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(render_rows, i, threads);
  render_rows(0, threads);
  for (auto& t : pool) t.join();
  result.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

bool write_float_image_atomic(const std::filesystem::path& path, int width, int height,
                              const std::vector<float>& rgb, std::string* error) {
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3) {
    if (error) *error = "float image has the wrong size";
    return false;
  }
  std::string ext = path.extension().string();
  std::string out;
  auto append_row = [&](int y) {
    const char* p = reinterpret_cast<const char*>(&rgb[static_cast<std::size_t>(y) * width * 3]);
    out.append(p, static_cast<std::size_t>(width) * 3 * sizeof(float));
  };
  static_assert(sizeof(float) == 4, "IEEE float32 expected");
  if (ext == ".pfm") {
    // Little-endian hosts only (x86, ARM): scale -1 marks little-endian.
    out = "PF\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
    for (int y = height - 1; y >= 0; --y) append_row(y);
  } else if (ext == ".f32") {
    for (int y = 0; y < height; ++y) append_row(y);
  } else {
    if (error) *error = "raw output must end in .pfm or .f32, got \"" + path.string() + "\"";
    return false;
  }
  return write_file_atomic(path, out, error);
}

}  // namespace sb
