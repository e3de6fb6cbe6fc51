// The scene model: what a scene file says, checked and resolved (names to indices).
#pragma once

#include <array>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "runtime/live_settings.h"

namespace sb {

enum class MaterialKind { Diffuse = 0, Mirror = 1, Glass = 2, Metal = 3, Emissive = 4 };
enum class ObjectType { Sphere, Plane, Disc, Triangle, Box, Torus };
enum class MotionType { None, Orbit, Bob };
// The colour modes and their names: the runtime's settings table (runtime/live_settings.h).
using sbrt::color_mode_from_name;
using sbrt::color_mode_name;
using sbrt::ColorMode;
// How the shader finds hits: a bounding volume hierarchy (scene/bvh.h), the flat loops over
// every object, or whichever the baker's cost model expects to be faster.
enum class Acceleration { Auto, Bvh, None };
// Where the baked shader keeps its tables: as constants in the code, or as rows of a float
// data texture (large scenes; docs/scene-format.md "Geometry").
enum class Geometry { Auto, Code, Texture };

std::string_view material_kind_name(MaterialKind k);

// A setting is pinned (baked as a constant) or live (a uniform the runtime can change).
template <typename T>
struct Setting {
  T value{};
  bool live = false;
  SourceLoc loc;
};

struct Settings {
  Setting<int> max_depth{8, false, {}};
  // max_depth's "max": the deepest a live max_depth may be set to. It sizes the trace stack
  // (scene_layout.h), so a scene that never needs depth 8 keeps fewer rays in registers.
  int max_depth_limit = 8;
  Setting<bool> shadows{true, false, {}};
  Setting<bool> glow{true, false, {}};
  Setting<bool> normal_maps{true, false, {}};
  Setting<ColorMode> color_mode{ColorMode::RGB, false, {}};
};

struct TextureDef {
  std::string name;
  std::string generator;  // a procedural texture kind ("earth", "moon_normal", ...)
  int width = 512;
  int height = 256;
  SourceLoc loc;
};

struct Glow {
  glm::dvec3 color{1.0, 0.8, 0.4};
  double extent = 1.0;  // how far beyond the surface the halo reaches
};

struct Material {
  std::string name;
  MaterialKind kind = MaterialKind::Diffuse;
  glm::dvec3 color{0.8};
  double specular = 0.5;
  double shininess = 30.0;
  double ior = 1.5;
  glm::dvec3 n{1.0};
  glm::dvec3 k{0.0};
  int texture = -1;     // index into Scene::textures
  int normal_map = -1;  // index into Scene::textures
  std::optional<Glow> glow;
  SourceLoc loc;
};

// Position over time: p(t) = base + u cos(w t + phase) + v sin(w t + phase).
struct Motion {
  MotionType type = MotionType::None;
  glm::dvec3 base{0.0}, u{0.0}, v{0.0};
  double omega = 0.0;
  double phase = 0.0;

  glm::dvec3 at(double t) const;
};

struct Object {
  ObjectType type = ObjectType::Sphere;
  int material = 0;
  glm::dvec3 centre{0.0};                // sphere, disc, box, torus
  double radius = 1.0;                   // sphere, disc
  glm::dvec3 normal{0.0, 1.0, 0.0};      // plane, disc; torus: symmetry axis
  glm::dvec3 point{0.0};                 // plane
  double uv_scale = 1.0;                 // plane
  std::array<glm::dvec3, 3> vertices{};  // triangle
  glm::dvec3 size{1.0};                  // box (edge lengths)
  double major_radius = 1.0;             // torus
  double minor_radius = 0.25;            // torus
  Motion motion;
  SourceLoc loc;
};

struct Light {
  glm::dvec3 position{0.0};
  glm::dvec3 color{1.0};
  SourceLoc loc;
};

struct CameraView {
  std::string name;
  glm::dvec3 position{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0};
  double fov_y_deg = 36.8698976458;  // 2 * atan(1/3): the thesis's canvas
  SourceLoc loc;
};

struct Sky {
  int texture = -1;  // equirectangular texture, or the background colour when -1
  glm::dvec3 color{0.6, 0.75, 0.9};
};

struct Scene {
  std::string name;
  std::string file;
  // The sha256 of exactly the text this scene was parsed from: the cache keys it (cache.h), so
  // a file saved after the load never names this scene's shader.
  std::string sha256;
  CameraView camera;
  std::vector<CameraView> views;
  Settings settings;
  std::vector<TextureDef> textures;
  std::vector<Material> materials;
  std::vector<Light> lights;
  std::vector<Object> objects;
  Sky sky;
  glm::dvec3 ambient{0.1};
  // The world position of the scene's (0, 0, 0). The loader moves every position above by
  // -origin; the default origin is the default camera's position, so the baked float32
  // constants and the shader's arithmetic are camera-relative and a scene modelled far from
  // the world origin keeps float32's precision where the camera looks ("origin": "camera" |
  // "world" | [x, y, z] in the scene file).
  glm::dvec3 origin{0.0};
  Setting<Acceleration> acceleration{Acceleration::Auto, false, {}};
  Setting<Geometry> geometry{Geometry::Auto, false, {}};

  const CameraView* find_view(std::string_view name) const;
};

// Re-measures every position (objects, lights, camera, views) from `world_origin`: the
// scene is unchanged in the world, its coordinates become p + scene.origin - world_origin.
// The subtraction is done in double, before anything is rounded to float32.
void set_origin(Scene& scene, const glm::dvec3& world_origin);

std::optional<Scene> load_scene(const std::filesystem::path& path, Diagnostics& diags);

// A box as the 12 triangles the tracer draws (two per face, wound outwards), vertices in
// order. The scene layout's triangle rows come from it (scene_layout.h).
std::array<std::array<glm::dvec3, 3>, 12> box_triangles(const Object& box);
std::optional<Scene> parse_scene(const std::string& text, const std::string& file,
                                 Diagnostics& diags);

}  // namespace sb
