// Rendering the baked lite scene under OSMesa (llvmpipe): the live settings, the time and the
// views do what they say. Where a test needs to know what a pixel shows (sky, floor, mirror,
// moon), a small CPU ray caster classifies the pixel from the scene itself, and only pixels
// whose classification is stable under a small growth or shrinkage of every object count.
#include "render/render.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "pipeline/bake.h"
#include "runtime/camera.h"
#include "scene/scene.h"
#include "scene/scene_layout.h"
#include "support/render_request.h"

namespace sb {
namespace {

using glm::dvec3;

constexpr int kWidth = 160;
constexpr int kHeight = 120;

struct BakedScene {
  Scene scene;
  BakedShader shader;
};

const BakedScene& lite() {
  static const BakedScene baked = [] {
    BakedScene b;
    Diagnostics diags;
    auto scene = load_scene(std::string(SB_SOURCE_DIR) + "/variants/lite.json", diags);
    if (!scene) {
      ADD_FAILURE() << format_diagnostics(diags);
      return b;
    }
    b.scene = *scene;
    auto shader =
        bake_scene(b.scene, BakeOptions{std::string(SB_SOURCE_DIR) + "/shaders_src"}, diags);
    if (!shader) {
      ADD_FAILURE() << format_diagnostics(diags);
      return b;
    }
    b.shader = *shader;
    return b;
  }();
  return baked;
}

const CameraView& view(const std::string& name) {
  const CameraView* v = lite().scene.find_view(name);
  EXPECT_NE(v, nullptr) << "lite has no view " << name;
  return v ? *v : lite().scene.camera;
}

// lite's baked shader drawn from `v` at w x h.
RenderRequest lite_request(int w, int h, const CameraView& v) {
  return sb_test::render_request(lite().scene, lite().shader.vertex, lite().shader.fragment, w, h,
                                 v);
}

// Renders lite; renders are cached, since compiling the tracer dominates their cost.
const Image& render(const std::string& view_name, const std::map<std::string, int>& settings = {},
                    double time = 0.0) {
  static std::map<std::string, Image> cache;
  // The scene's live values, overridden: equal frames share one key.
  std::map<std::string, int> all = scene_setting_values(lite().scene);
  for (const auto& [k, v] : settings) all[k] = v;
  std::string key = view_name + "@" + std::to_string(time);
  for (const auto& [k, v] : all) key += " " + k + "=" + std::to_string(v);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  RenderRequest request = lite_request(kWidth, kHeight, view(view_name));
  request.time = time;
  request.settings = all;
  Diagnostics diags;
  auto result = render_osmesa(request, diags);
  if (!result) {
    ADD_FAILURE() << "render " << key << " failed:\n" << format_diagnostics(diags);
    Image empty;
    empty.width = kWidth;
    empty.height = kHeight;
    empty.rgba.assign(static_cast<std::size_t>(kWidth) * kHeight * 4, 0);
    return cache[key] = empty;
  }
  EXPECT_EQ(result->image.width, kWidth);
  EXPECT_EQ(result->image.height, kHeight);
  EXPECT_EQ(result->image.rgba.size(), static_cast<std::size_t>(kWidth) * kHeight * 4);
  return cache[key] = result->image;
}

struct Rgb {
  int r, g, b;
};

Rgb pixel(const Image& img, int i) {
  const auto* p = &img.rgba[static_cast<std::size_t>(i) * 4];
  return {p[0], p[1], p[2]};
}

int max_channel_diff(const Image& a, const Image& b, int i) {
  Rgb x = pixel(a, i), y = pixel(b, i);
  return std::max({std::abs(x.r - y.r), std::abs(x.g - y.g), std::abs(x.b - y.b)});
}

// ---------------------------------------------------------------------------------------------
// The CPU ray caster, for masks.

struct Ray3 {
  dvec3 origin, dir;
};

// The primary ray of pixel (x, y), row 0 at the top, as quad.vert and camera.glsl make it.
Ray3 primary_ray(const CameraView& v, int x, int y) {
  sbrt::CameraBasis c = sbrt::camera_look_at(glm::vec3(v.position), glm::vec3(v.target),
                                             static_cast<float>(v.fov_y_deg));
  double aspect = static_cast<double>(kWidth) / kHeight;
  double ndc_x = 2.0 * (x + 0.5) / kWidth - 1.0;
  double ndc_y = 1.0 - 2.0 * (y + 0.5) / kHeight;
  dvec3 d = dvec3(c.forward) * static_cast<double>(c.focal) + dvec3(c.right) * (aspect * ndc_x) +
            dvec3(c.up) * ndc_y;
  return {dvec3(c.eye), glm::normalize(d)};
}

constexpr double kNoHit = std::numeric_limits<double>::infinity();

double hit_sphere(const Ray3& r, const dvec3& centre, double radius) {
  dvec3 f = r.origin - centre;
  double b = glm::dot(f, r.dir);
  double c = glm::dot(f, f) - radius * radius;
  double disc = b * b - c;
  if (disc < 0) return kNoHit;
  double s = std::sqrt(disc);
  if (-b - s > 1e-9) return -b - s;
  if (-b + s > 1e-9) return -b + s;
  return kNoHit;
}

double hit_plane(const Ray3& r, const dvec3& n, const dvec3& p) {
  double denom = glm::dot(n, r.dir);
  if (std::abs(denom) < 1e-12) return kNoHit;
  double t = glm::dot(p - r.origin, n) / denom;
  return t > 1e-9 ? t : kNoHit;
}

// Triangle hit with the barycentric test widened (tol > 0) or narrowed (tol < 0).
double hit_triangle(const Ray3& r, const std::array<dvec3, 3>& v, double tol) {
  dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0];
  dvec3 p = glm::cross(r.dir, e2);
  double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12) return kNoHit;
  dvec3 s = r.origin - v[0];
  double u = glm::dot(s, p) / det;
  dvec3 q = glm::cross(s, e1);
  double w = glm::dot(r.dir, q) / det;
  double t = glm::dot(e2, q) / det;
  bool inside = u >= -tol && w >= -tol && u + w <= 1 + tol;
  return inside && t > 1e-9 ? t : kNoHit;
}

// The index of the object a ray sees first (-1: none), every object grown by `grow` (world
// units; triangles by grow / 10 in barycentric terms). Boxes, planes and tori are not needed
// for lite.
int first_hit(const Scene& s, const Ray3& r, double time, double grow) {
  int best = -1;
  double best_t = kNoHit;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const Object& o = s.objects[i];
    double t = kNoHit;
    switch (o.type) {
      case ObjectType::Sphere: {
        dvec3 c = o.motion.type == MotionType::None ? o.centre : o.motion.at(time);
        t = hit_sphere(r, c, o.radius + grow);
        break;
      }
      case ObjectType::Disc: {
        t = hit_plane(r, o.normal, o.centre);
        if (t < kNoHit) {
          dvec3 q = r.origin + t * r.dir - o.centre;
          if (glm::length(q) > o.radius + grow) t = kNoHit;
        }
        break;
      }
      case ObjectType::Triangle:
        t = hit_triangle(r, o.vertices, grow / 10);
        break;
      default:
        ADD_FAILURE() << "the mask caster does not handle this object type";
    }
    if (t < best_t) {
      best_t = t;
      best = static_cast<int>(i);
    }
  }
  return best;
}

constexpr int kAmbiguous = -2;

// What pixel (x, y) shows, or kAmbiguous when that changes with a 0.05 growth or shrinkage.
int classify(const CameraView& v, int x, int y, double time) {
  Ray3 r = primary_ray(v, x, y);
  int shrunk = first_hit(lite().scene, r, time, -0.05);
  int grown = first_hit(lite().scene, r, time, 0.05);
  return shrunk == grown ? shrunk : kAmbiguous;
}

// The pixel indices for which `keep(object)` holds.
std::vector<int> mask(const std::string& view_name, double time,
                      const std::function<bool(int object)>& keep) {
  std::vector<int> out;
  const CameraView& v = view(view_name);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      int c = classify(v, x, y, time);
      if (c != kAmbiguous && keep(c)) out.push_back(y * kWidth + x);
    }
  }
  return out;
}

bool is_material(int object, const char* material) {
  if (object < 0) return false;
  const Scene& s = lite().scene;
  return s.materials[s.objects[object].material].name == material;
}

bool is_type(int object, ObjectType type) {
  return object >= 0 && lite().scene.objects[object].type == type;
}

int count_changed(const Image& a, const Image& b, const std::vector<int>& pixels,
                  int threshold = 2) {
  int n = 0;
  for (int i : pixels) n += max_channel_diff(a, b, i) > threshold;
  return n;
}

// ---------------------------------------------------------------------------------------------

TEST(RenderTest, SkyViewShowsTheSkyTexture) {
  const Image& sky = render("sky");
  const Image& front = render("front");
  // Every pixel of the sky view sees nothing but the sky.
  const std::vector<int> sky_pixels = mask("sky", 0.0, [](int o) { return o == -1; });
  EXPECT_EQ(sky_pixels.size(), static_cast<std::size_t>(kWidth) * kHeight);

  // The floor's colour, from the front view: the median over pixels that show the disc.
  std::vector<int> floor = mask("front", 0.0, [](int o) { return is_type(o, ObjectType::Disc); });
  ASSERT_GT(floor.size(), 500u);
  std::vector<int> r, g, b;
  for (int i : floor) {
    Rgb p = pixel(front, i);
    r.push_back(p.r);
    g.push_back(p.g);
    b.push_back(p.b);
  }
  for (auto* v : {&r, &g, &b}) std::nth_element(v->begin(), v->begin() + v->size() / 2, v->end());
  const Rgb floor_grey{r[r.size() / 2], g[g.size() / 2], b[b.size() / 2]};
  ASSERT_GT(std::max({floor_grey.r, floor_grey.g, floor_grey.b}), 60) << "the floor should be lit";

  auto near = [](Rgb p, Rgb q) {
    return std::abs(p.r - q.r) <= 10 && std::abs(p.g - q.g) <= 10 && std::abs(p.b - q.b) <= 10;
  };
  // SB_BACKGROUND, the sky colour shown when there is no sky texture: (0.6, 0.75, 0.9).
  const Rgb background{153, 191, 229};
  int dark = 0, bright = 0, floor_like = 0, background_like = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int i = y * kWidth + x;
      Rgb p = pixel(sky, i);
      int m = std::max({p.r, p.g, p.b});
      dark += m < 48;
      bright += m > 96;
      background_like += near(p, background);
      // A star may happen to have the floor's grey in one pixel; a surface covers blocks.
      if (x + 1 < kWidth && y + 1 < kHeight) {
        floor_like += near(p, floor_grey) && near(pixel(sky, i + 1), floor_grey) &&
                      near(pixel(sky, i + kWidth), floor_grey) &&
                      near(pixel(sky, i + kWidth + 1), floor_grey);
      }
    }
  }
  const int total = kWidth * kHeight;
  EXPECT_GT(dark, total * 9 / 10) << "space should be dark";
  EXPECT_GE(bright, 3) << "some stars should show";
  EXPECT_EQ(floor_like, 0) << "2x2 blocks of floor grey (" << floor_grey.r << ", " << floor_grey.g
                           << ", " << floor_grey.b << ") in the sky view";
  EXPECT_EQ(background_like, 0) << "the plain background colour instead of the sky texture";
}

TEST(RenderTest, ShadowsChangeTheFloorButNotTheSky) {
  const Image& on = render("front", {{"cfg_shadows", 1}});
  const Image& off = render("front", {{"cfg_shadows", 0}});
  const std::vector<int> sky = mask("front", 0.0, [](int o) { return o == -1; });
  const std::vector<int> floor =
      mask("front", 0.0, [](int o) { return is_type(o, ObjectType::Disc); });
  ASSERT_GT(sky.size(), 300u);
  ASSERT_GT(floor.size(), 500u);
  EXPECT_EQ(count_changed(on, off, sky, 0), 0) << "shadows changed the sky";
  const int changed = count_changed(on, off, floor);
  EXPECT_GT(changed, static_cast<int>(floor.size()) / 20)
      << changed << " of " << floor.size() << " floor pixels changed";
  // Shadows only darken.
  int brighter_with_shadows = 0;
  for (int i : floor) {
    Rgb a = pixel(on, i), b = pixel(off, i);
    brighter_with_shadows += a.r > b.r + 1 || a.g > b.g + 1 || a.b > b.b + 1;
  }
  EXPECT_EQ(brighter_with_shadows, 0);
}

TEST(RenderTest, DepthChangesTheMirror) {
  const Image& d1 = render("mirror", {{"cfg_depth", 1}});
  const Image& d8 = render("mirror", {{"cfg_depth", 5}});  // lite's "max"
  const std::vector<int> mirror =
      mask("mirror", 0.0, [](int o) { return is_type(o, ObjectType::Triangle); });
  ASSERT_GT(mirror.size(), 1000u);
  const int changed = count_changed(d1, d8, mirror);
  EXPECT_GT(changed, static_cast<int>(mirror.size()) * 3 / 4)
      << changed << " of " << mirror.size() << " mirror pixels changed";
  // A diffuse surface seen directly spawns no secondary rays: the floor does not change.
  const std::vector<int> floor =
      mask("mirror", 0.0, [](int o) { return is_type(o, ObjectType::Disc); });
  ASSERT_GT(floor.size(), 300u);
  EXPECT_EQ(count_changed(d1, d8, floor, 0), 0);
}

TEST(RenderTest, DepthAboveTheScenesMaxIsRefused) {
  // lite's live depth has "max": 5 (its trace stack holds 4 waiting rays): depth 6 would lose
  // rays, so it is an error, not a wrong picture.
  RenderRequest request = lite_request(8, 6, view("mirror"));
  request.settings = {{"cfg_depth", 6}};
  Diagnostics diags;
  EXPECT_FALSE(render_osmesa(request, diags));
  EXPECT_NE(format_diagnostics(diags).find("depth 6 is deeper than scene \"lite\" allows"),
            std::string::npos)
      << format_diagnostics(diags);
}

void expect_swizzle(const Image& rgb, const Image& out, const char* mode,
                    const std::function<Rgb(Rgb)>& swizzle) {
  ASSERT_EQ(rgb.rgba.size(), out.rgba.size());
  int bad = 0, first = -1;
  for (int i = 0; i < kWidth * kHeight; ++i) {
    Rgb want = swizzle(pixel(rgb, i)), got = pixel(out, i);
    bool ok = std::abs(want.r - got.r) <= 1 && std::abs(want.g - got.g) <= 1 &&
              std::abs(want.b - got.b) <= 1;
    if (!ok && first < 0) first = i;
    bad += !ok;
  }
  EXPECT_EQ(bad, 0) << mode << ": " << bad
                    << " pixels are not the swizzled RGB render, the first at (" << first % kWidth
                    << ", " << first / kWidth << ")";
}

TEST(RenderTest, ColourModesSwizzleTheOutput) {
  const Image& rgb = render("front", {{"cfg_color_mode", 0}});
  // The image must have colour for the test to mean anything.
  int coloured = 0;
  for (int i = 0; i < kWidth * kHeight; ++i) {
    Rgb p = pixel(rgb, i);
    coloured += std::abs(p.r - p.b) > 20 || std::abs(p.r - p.g) > 20;
  }
  ASSERT_GT(coloured, 200);
  expect_swizzle(rgb, render("front", {{"cfg_color_mode", 1}}), "BRB", [](Rgb c) {
    return Rgb{c.b, c.r, c.b};
  });
  expect_swizzle(rgb, render("front", {{"cfg_color_mode", 2}}), "BRR", [](Rgb c) {
    return Rgb{c.b, c.r, c.r};
  });
  expect_swizzle(rgb, render("front", {{"cfg_color_mode", 3}}), "RBB", [](Rgb c) {
    return Rgb{c.r, c.b, c.b};
  });
  expect_swizzle(rgb, render("front", {{"cfg_color_mode", 4}}), "GGR", [](Rgb c) {
    return Rgb{c.g, c.g, c.r};
  });
}

TEST(RenderTest, TheMoonMovesWithTime) {
  const Image& t0 = render("front", {}, 0.0);
  const Image& t5 = render("front", {}, 5.0);
  // Pixels showing the moon at time 0 (and not at time 5, a quarter orbit later).
  const std::vector<int> moon0 = mask("front", 0.0, [](int o) { return is_material(o, "moon"); });
  ASSERT_GT(moon0.size(), 40u);
  std::vector<int> left;
  const CameraView& v = view("front");
  for (int i : moon0) {
    if (!is_material(classify(v, i % kWidth, i / kWidth, 5.0), "moon")) left.push_back(i);
  }
  ASSERT_GT(left.size(), moon0.size() / 2);
  // Nearly all: where the moon's unlit rim gave way to dark sky, a pixel may stay the same.
  const int changed = count_changed(t0, t5, left);
  EXPECT_GE(changed, static_cast<int>(left.size()) * 9 / 10)
      << changed << " of " << left.size() << " pixels the moon left changed";
  // The sky does not move.
  const std::vector<int> sky = mask("front", 0.0, [](int o) { return o == -1; });
  std::vector<int> sky_both;
  for (int i : sky) {
    if (classify(v, i % kWidth, i / kWidth, 5.0) == -1) sky_both.push_back(i);
  }
  EXPECT_EQ(count_changed(t0, t5, sky_both, 0), 0);
}

TEST(RenderTest, SameTimeRendersIdentically) {
  RenderRequest request = lite_request(kWidth, kHeight, view("front"));
  request.time = 5.0;
  Diagnostics diags;
  auto a = render_osmesa(request, diags);
  ASSERT_TRUE(a) << format_diagnostics(diags);
  // The cached render of the same frame came from another context.
  const Image& b = render("front", {}, 5.0);
  ASSERT_EQ(a->image.rgba.size(), b.rgba.size());
  EXPECT_TRUE(a->image.rgba == b.rgba) << "two renders of the same frame differ";
}

}  // namespace
}  // namespace sb
