#include "scene/scene.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/fsutil.h"
#include "core/json_source.h"
#include "core/limits.h"
#include "runtime/live_settings.h"
#include "runtime/variant_manifest.h"
#include "scene/object_types.h"

namespace sb {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

// What a number may be once baked. Every value is a float32 in the shader: finite, and zero or
// normal (a denormal like 1e-320 flushes to zero on GPUs). A coordinate or length is also
// squared there (ray-sphere tests, distances), so its magnitude stays below kMaxCoordinate,
// where a squared difference of two still fits a float32.
enum class Range { Float32, Coordinate };
constexpr double kMaxCoordinate = 1e18;

std::string float32_problem(double v, Range range) {
  const double a = std::fabs(v);
  if (a > std::numeric_limits<float>::max()) return "overflows float32 (the shader's precision)";
  if (a != 0 && a < std::numeric_limits<float>::min()) {
    return "is too small for float32 (the shader's precision): use 0 or a magnitude of at least "
           "1.2e-38";
  }
  if (range == Range::Coordinate && a > kMaxCoordinate) {
    return "is beyond the coordinate limit of 1e18 (the shader squares coordinates and lengths "
           "in float32)";
  }
  return {};
}

// The scene file's key of a setting under "settings" ("max_depth", "shadows", ...).
const char* scene_key(sbrt::Setting s) {
  return sbrt::setting_info(s).scene_key.data();
}

// Scene names become file names and a shader comment; texture keys become GLSL identifiers
// (t_KEY), so both are restricted rather than escaped.
bool is_scene_name(const std::string& s) {
  if (s.empty() || s.size() > kMaxNameBytes || !std::isalnum(static_cast<unsigned char>(s[0]))) {
    return false;
  }
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}
bool is_texture_key(const std::string& s) {
  if (s.empty() || s.size() > 32 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return s.find("__") == std::string::npos;  // GLSL reserves identifiers holding "__"
}

// A value in the document with its JSON pointer, for error messages.
struct Node {
  const json* value = nullptr;
  std::string pointer;
};

// Reads typed fields and reports every problem at the user's line, naming the JSON path.
class Reader {
 public:
  Reader(const JsonDocument& doc, Diagnostics& diags) : doc_(doc), diags_(diags) {}

  void fail(const std::string& pointer, const std::string& message) {
    diags_.error(doc_.loc(pointer), (pointer.empty() ? "/" : pointer) + ": " + message);
  }
  SourceLoc loc(const Node& n) const { return doc_.loc(n.pointer); }

  bool expect_object(const Node& n, const std::vector<std::string_view>& allowed) {
    if (!n.value->is_object()) {
      fail(n.pointer, "expected an object");
      return false;
    }
    std::set<std::string> keys;
    for (std::string_view k : allowed) keys.emplace(k);
    bool ok = true;
    for (auto it = n.value->begin(); it != n.value->end(); ++it) {
      if (!keys.count(it.key())) {
        std::string list;
        for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
        fail(n.pointer + "/" + it.key(),
             "unknown field '" + it.key() + "' (expected one of: " + list + ")");
        ok = false;
      }
    }
    return ok;
  }

  std::optional<Node> field(const Node& n, const char* key, bool required) {
    if (n.value->is_object() && n.value->contains(key)) {
      return Node{&(*n.value)[key], n.pointer + "/" + key};
    }
    if (required) fail(n.pointer, std::string("missing required field '") + key + "'");
    return std::nullopt;
  }

  std::optional<double> number(const Node& n, Range range = Range::Float32) {
    if (!n.value->is_number()) {
      fail(n.pointer, "expected a number, got " + type_name(*n.value));
      return std::nullopt;
    }
    double v = n.value->get<double>();
    if (!std::isfinite(v)) {
      fail(n.pointer, "number is not finite");
      return std::nullopt;
    }
    if (auto problem = float32_problem(v, range); !problem.empty()) {
      fail(n.pointer, format(v) + " " + problem);
      return std::nullopt;
    }
    return v;
  }

  // Reads `key` into *out when present; a missing required field is an error.
  bool read_number(const Node& n, const char* key, double* out, bool required,
                   Range range = Range::Float32) {
    auto f = field(n, key, required);
    if (!f) return !required;
    auto v = number(*f, range);
    if (v) *out = *v;
    return v.has_value();
  }

  bool read_positive(const Node& n, const char* key, double* out, bool required,
                     Range range = Range::Float32) {
    auto f = field(n, key, required);
    if (!f) return !required;
    auto v = number(*f, range);
    if (!v) return false;
    if (*v <= 0.0) {
      fail(f->pointer, std::string(key) + " must be positive, got " + format(*v));
      return false;
    }
    *out = *v;
    return true;
  }

  std::optional<glm::dvec3> vec3(const Node& n, Range range = Range::Float32) {
    if (!n.value->is_array() || n.value->size() != 3) {
      fail(n.pointer, "expected an array of 3 numbers");
      return std::nullopt;
    }
    glm::dvec3 out(0.0);
    for (int i = 0; i < 3; ++i) {
      auto v = number(Node{&(*n.value)[i], n.pointer + "/" + std::to_string(i)}, range);
      if (!v) return std::nullopt;
      out[i] = *v;
    }
    return out;
  }

  bool read_vec3(const Node& n, const char* key, glm::dvec3* out, bool required,
                 Range range = Range::Float32) {
    auto f = field(n, key, required);
    if (!f) return !required;
    auto v = vec3(*f, range);
    if (v) *out = *v;
    return v.has_value();
  }

  bool read_direction(const Node& n, const char* key, glm::dvec3* out, bool required) {
    glm::dvec3 v = *out;
    if (!read_vec3(n, key, &v, required)) return false;
    if (glm::length(v) < 1e-12) {
      fail(n.pointer + "/" + key, std::string(key) + " must not be a zero vector");
      return false;
    }
    *out = glm::normalize(v);
    return true;
  }

  std::optional<std::string> string(const Node& n) {
    if (!n.value->is_string()) {
      fail(n.pointer, "expected a string, got " + type_name(*n.value));
      return std::nullopt;
    }
    return n.value->get<std::string>();
  }

  bool read_string(const Node& n, const char* key, std::string* out, bool required) {
    auto f = field(n, key, required);
    if (!f) return !required;
    auto v = string(*f);
    if (v) *out = *v;
    return v.has_value();
  }

  // An array or object of at most `limit` entries (see core/limits.h).
  bool within_limit(const Node& n, std::size_t limit, const char* what) {
    if (n.value->size() <= limit) return true;
    fail(n.pointer, std::to_string(n.value->size()) + " " + what + " is over the limit of " +
                        std::to_string(limit));
    return false;
  }

  static std::string type_name(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
  }
  static std::string format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

 private:
  const JsonDocument& doc_;
  Diagnostics& diags_;
};

}  // namespace

// One object's fields: the reader, the object's node and the object being filled.
class ObjectReader {
 public:
  Reader& r;
  const Node& n;
  Object& o;
};

namespace {

class SceneParser {
 public:
  SceneParser(const JsonDocument& doc, Diagnostics& diags) : r_(doc, diags), doc_(doc) {}

  std::optional<Scene> parse();

 private:
  void parse_acceleration(const Node& n);
  void parse_geometry(const Node& n);
  // A setting that is one of a few names: the value named, or `message` at the node.
  template <typename E>
  void parse_choice(const Node& n, std::initializer_list<std::pair<const char*, E>> names,
                    Setting<E>* setting, const char* message) {
    setting->loc = r_.loc(n);
    for (const auto& [name, value] : names) {
      if (n.value->is_string() && *n.value == name) {
        setting->value = value;
        return;
      }
    }
    r_.fail(n.pointer, message);
  }
  void parse_camera(const Node& n, CameraView* view);
  void parse_settings(const Node& n);
  void parse_textures(const Node& n);
  void parse_materials(const Node& n);
  void parse_material(const Node& n, Material* m);
  void parse_lights(const Node& n);
  void parse_objects(const Node& n);
  void parse_object(const Node& n);
  void parse_sky(const Node& n);
  int texture_index(const Node& n, const char* key);
  int material_index(const Node& n);
  template <typename T, typename F>
  void parse_setting(const Node& settings, const char* key, Setting<T>* out, F read_value,
                     const std::vector<std::string_view>& keys = {"value", "mode"});
  void parse_depth_limit(const Node& settings);

  Reader r_;
  const JsonDocument& doc_;
  Scene scene_;
};

std::optional<Scene> SceneParser::parse() {
  Node root{&doc_.root, ""};
  scene_.file = doc_.file;
  if (!r_.expect_object(
          root, {"$schema", "name", "camera", "views", "settings", "textures", "materials",
                 "lights", "objects", "sky", "ambient", "origin", "acceleration", "geometry"})) {
    if (!root.value->is_object()) return std::nullopt;
  }
  if (r_.read_string(root, "name", &scene_.name, true) && !is_scene_name(scene_.name)) {
    r_.fail("/name", "a scene name is 1.." + std::to_string(kMaxNameBytes) +
                         " letters, digits, '_' and '-', starting with a letter or digit (it "
                         "names files and shader code)");
  }
  if (auto cam = r_.field(root, "camera", true)) {
    scene_.camera.name = "default";
    parse_camera(*cam, &scene_.camera);
  }
  if (auto views = r_.field(root, "views", false)) {
    if (!views->value->is_object()) {
      r_.fail(views->pointer, "expected an object of named views");
    } else {
      if (!r_.within_limit(*views, kMaxViews, "views")) return std::nullopt;
      for (auto it = views->value->begin(); it != views->value->end(); ++it) {
        CameraView view = scene_.camera;
        view.name = it.key();
        parse_camera(Node{&it.value(), views->pointer + "/" + it.key()}, &view);
        scene_.views.push_back(view);
      }
    }
  }
  if (auto s = r_.field(root, "settings", false)) parse_settings(*s);
  if (auto t = r_.field(root, "textures", false)) parse_textures(*t);
  if (auto m = r_.field(root, "materials", true)) parse_materials(*m);
  if (auto l = r_.field(root, "lights", true)) parse_lights(*l);
  if (auto sky = r_.field(root, "sky", false)) parse_sky(*sky);
  r_.read_vec3(root, "ambient", &scene_.ambient, false);
  if (auto o = r_.field(root, "objects", true)) parse_objects(*o);
  glm::dvec3 origin = scene_.camera.position;
  if (auto n = r_.field(root, "origin", false)) {
    if (n->value->is_string() && *n->value == "camera") {
      origin = scene_.camera.position;
    } else if (n->value->is_string() && *n->value == "world") {
      origin = glm::dvec3(0.0);
    } else if (n->value->is_string()) {
      r_.fail(n->pointer, "origin must be \"camera\", \"world\" or a position [x, y, z]");
    } else if (auto v = r_.vec3(*n, Range::Coordinate)) {
      origin = *v;
    }
  }
  set_origin(scene_, origin);
  if (auto n = r_.field(root, "acceleration", false)) parse_acceleration(*n);
  if (auto n = r_.field(root, "geometry", false)) parse_geometry(*n);
  return scene_;
}

void SceneParser::parse_acceleration(const Node& n) {
  parse_choice(
      n, {{"auto", Acceleration::Auto}, {"bvh", Acceleration::Bvh}, {"none", Acceleration::None}},
      &scene_.acceleration, "acceleration must be \"auto\", \"bvh\" or \"none\"");
}

void SceneParser::parse_geometry(const Node& n) {
  parse_choice(n,
               {{"auto", Geometry::Auto}, {"code", Geometry::Code}, {"texture", Geometry::Texture}},
               &scene_.geometry, "geometry must be \"auto\", \"code\" or \"texture\"");
}

void SceneParser::parse_camera(const Node& n, CameraView* view) {
  if (!r_.expect_object(n, {"position", "target", "fov_y"})) return;
  view->loc = r_.loc(n);
  r_.read_vec3(n, "position", &view->position, view->name == "default", Range::Coordinate);
  r_.read_vec3(n, "target", &view->target, view->name == "default", Range::Coordinate);
  double fov = view->fov_y_deg;
  if (r_.read_positive(n, "fov_y", &fov, false)) {
    if (fov >= 179.0) r_.fail(n.pointer + "/fov_y", "fov_y must be below 179 degrees");
    view->fov_y_deg = fov;
  }
  if (glm::length(view->target - view->position) < 1e-9) {
    r_.fail(n.pointer, "camera target must differ from its position");
  }
}

template <typename T, typename F>
void SceneParser::parse_setting(const Node& settings, const char* key, Setting<T>* out,
                                F read_value, const std::vector<std::string_view>& keys) {
  auto f = r_.field(settings, key, false);
  if (!f) return;
  out->loc = r_.loc(*f);
  if (!r_.expect_object(*f, keys)) return;
  if (auto v = r_.field(*f, "value", true)) read_value(*v, &out->value);
  std::string mode = "pinned";
  if (r_.read_string(*f, "mode", &mode, false)) {
    if (mode != "pinned" && mode != "live") {
      r_.fail(f->pointer + "/mode", "mode must be \"pinned\" or \"live\", got \"" + mode + "\"");
    }
    out->live = mode == "live";
  }
}

// max_depth's optional "max" (a live depth only): at least its value, at most the runtime's.
void SceneParser::parse_depth_limit(const Node& settings) {
  auto f = r_.field(settings, scene_key(sbrt::Setting::kDepth), false);
  if (!f || !f->value->is_object()) return;
  auto v = r_.field(*f, "max", false);
  if (!v) return;
  auto d = r_.number(*v);
  if (!d) return;
  Setting<int>& depth = scene_.settings.max_depth;
  if (*d != std::floor(*d) || !sbrt::depth_in_range(*d)) {
    r_.fail(v->pointer,
            "max must be an integer in " + sbrt::depth_range() + ", got " + Reader::format(*d));
  } else if (!depth.live) {
    r_.fail(v->pointer, std::string("max applies to a live ") + scene_key(sbrt::Setting::kDepth) +
                            " only (a pinned depth is its value)");
  } else if (*d < depth.value) {
    r_.fail(v->pointer, "max (" + Reader::format(*d) + ") is below the depth's value (" +
                            std::to_string(depth.value) + ")");
  } else {
    scene_.settings.max_depth_limit = static_cast<int>(*d);
  }
}

void SceneParser::parse_settings(const Node& n) {
  std::vector<std::string_view> keys;
  for (const sbrt::SettingInfo& info : sbrt::kSettings) keys.push_back(info.scene_key);
  if (!r_.expect_object(n, keys)) return;
  auto read_bool = [this](const Node& v, bool* out) {
    if (!v.value->is_boolean()) {
      r_.fail(v.pointer, "expected true or false, got " + Reader::type_name(*v.value));
      return;
    }
    *out = v.value->get<bool>();
  };
  parse_setting(n, scene_key(sbrt::Setting::kDepth), &scene_.settings.max_depth,
                [this](const Node& v, int* out) {
                  auto d = r_.number(v);
                  if (!d) return;
                  if (*d != std::floor(*d) || !sbrt::depth_in_range(*d)) {
                    r_.fail(v.pointer, std::string(scene_key(sbrt::Setting::kDepth)) +
                                           " must be an integer in " + sbrt::depth_range() +
                                           ", got " + Reader::format(*d));
                    return;
                  }
                  *out = static_cast<int>(*d);
                },
                {"value", "mode", "max"});
  parse_depth_limit(n);
  parse_setting(n, scene_key(sbrt::Setting::kShadows), &scene_.settings.shadows, read_bool);
  parse_setting(n, scene_key(sbrt::Setting::kGlow), &scene_.settings.glow, read_bool);
  parse_setting(n, scene_key(sbrt::Setting::kNormalMaps), &scene_.settings.normal_maps, read_bool);
  parse_setting(n, scene_key(sbrt::Setting::kColorMode), &scene_.settings.color_mode,
                [this](const Node& v, ColorMode* out) {
                  auto s = r_.string(v);
                  if (!s) return;
                  auto m = color_mode_from_name(*s);
                  if (!m) {
                    r_.fail(v.pointer, sbrt::unknown_value_message(sbrt::Setting::kColorMode, *s));
                    return;
                  }
                  *out = *m;
                });
}

void SceneParser::parse_textures(const Node& n) {
  if (!n.value->is_object()) {
    r_.fail(n.pointer, "expected an object of named textures");
    return;
  }
  if (!r_.within_limit(n, kMaxTextures, "textures")) return;
  std::uint64_t bytes = 0;
  static const std::set<std::string> kGenerators = {"earth", "earth_normal", "moon",  "moon_normal",
                                                    "sky",   "checker",      "marble"};
  for (auto it = n.value->begin(); it != n.value->end(); ++it) {
    Node t{&it.value(), n.pointer + "/" + it.key()};
    TextureDef def;
    def.name = it.key();
    if (!is_texture_key(def.name)) {
      r_.fail(t.pointer,
              "a texture name is 1..32 letters, digits and single '_', starting with a "
              "letter (it becomes the GLSL sampler t_NAME)");
    }
    def.loc = r_.loc(t);
    if (!r_.expect_object(t, {"generator", "width", "height"})) continue;
    if (r_.read_string(t, "generator", &def.generator, true) && !kGenerators.count(def.generator)) {
      r_.fail(t.pointer + "/generator", "unknown texture generator \"" + def.generator +
                                            "\" (expected earth, earth_normal, moon, "
                                            "moon_normal, sky, checker or marble)");
    }
    double w = def.width, h = def.height;
    r_.read_positive(t, "width", &w, false);
    r_.read_positive(t, "height", &h, false);
    if (w > kMaxTextureSide || h > kMaxTextureSide || w != std::floor(w) || h != std::floor(h)) {
      r_.fail(t.pointer,
              "texture size must be whole pixels up to " + std::to_string(kMaxTextureSide));
    }
    auto power_of_two = [](double v) {
      return v >= 1 && (static_cast<long>(v) & (static_cast<long>(v) - 1)) == 0;
    };
    // GLSL ES 1.00 hosts (WebGL 1) can only repeat power-of-two textures.
    if (!power_of_two(w) || !power_of_two(h)) {
      r_.fail(t.pointer, "texture size must be a power of two in both axes");
    }
    def.width = static_cast<int>(w);
    def.height = static_cast<int>(h);
    bytes += static_cast<std::uint64_t>(def.width) * static_cast<std::uint64_t>(def.height) * 4;
    if (bytes > kMaxTextureBytes) {
      r_.fail(t.pointer, "the textures up to this one take " + std::to_string(bytes >> 20) +
                             " MiB, over the limit of " + std::to_string(kMaxTextureBytes >> 20) +
                             " MiB of RGBA for all of a scene's textures");
      return;
    }
    scene_.textures.push_back(def);
  }
}

int SceneParser::texture_index(const Node& n, const char* key) {
  auto f = r_.field(n, key, false);
  if (!f) return -1;
  auto name = r_.string(*f);
  if (!name) return -1;
  for (std::size_t i = 0; i < scene_.textures.size(); ++i) {
    if (scene_.textures[i].name == *name) return static_cast<int>(i);
  }
  r_.fail(f->pointer, "unknown texture \"" + *name + "\"");
  return -1;
}

void SceneParser::parse_materials(const Node& n) {
  if (!n.value->is_object() || n.value->empty()) {
    r_.fail(n.pointer, "expected a non-empty object of named materials");
    return;
  }
  if (!r_.within_limit(n, kMaxMaterials, "materials")) return;
  for (auto it = n.value->begin(); it != n.value->end(); ++it) {
    Material m;
    m.name = it.key();
    parse_material(Node{&it.value(), n.pointer + "/" + it.key()}, &m);
    scene_.materials.push_back(m);
  }
}

void SceneParser::parse_material(const Node& n, Material* m) {
  m->loc = r_.loc(n);
  if (!r_.expect_object(n, {"type", "color", "specular", "shininess", "ior", "n", "k", "texture",
                            "normal_map", "glow"})) {
    return;
  }
  std::string type;
  if (r_.read_string(n, "type", &type, true)) {
    std::string names;
    bool found = false;
    for (int k = 0; k < kMaterialKindCount; ++k) {
      const std::string_view name = material_kind_name(static_cast<MaterialKind>(k));
      names += (k == 0 ? "" : k + 1 < kMaterialKindCount ? ", " : " or ") + std::string(name);
      if (type == name) {
        m->kind = static_cast<MaterialKind>(k);
        found = true;
      }
    }
    if (!found) {
      r_.fail(n.pointer + "/type",
              "unknown material type \"" + type + "\" (expected " + names + ")");
    }
  }
  if (m->kind != MaterialKind::Diffuse) m->color = glm::dvec3(1.0);
  r_.read_vec3(n, "color", &m->color, false);
  r_.read_number(n, "specular", &m->specular, false);
  r_.read_positive(n, "shininess", &m->shininess, false);
  if (r_.field(n, "ior", false) && m->kind != MaterialKind::Glass) {
    r_.fail(n.pointer + "/ior", "ior applies to glass only");
  }
  r_.read_positive(n, "ior", &m->ior, false);
  if (m->kind == MaterialKind::Metal) {
    r_.read_vec3(n, "n", &m->n, true);
    r_.read_vec3(n, "k", &m->k, true);
  }
  m->texture = texture_index(n, "texture");
  m->normal_map = texture_index(n, "normal_map");
  if (auto g = r_.field(n, "glow", false)) {
    if (m->kind != MaterialKind::Emissive) r_.fail(g->pointer, "glow applies to emissive only");
    if (r_.expect_object(*g, {"color", "extent"})) {
      Glow glow;
      r_.read_vec3(*g, "color", &glow.color, false);
      r_.read_positive(*g, "extent", &glow.extent, true, Range::Coordinate);
      m->glow = glow;
    }
  }
}

void SceneParser::parse_lights(const Node& n) {
  if (!n.value->is_array() || n.value->empty()) {
    r_.fail(n.pointer, "expected a non-empty array of point lights");
    return;
  }
  if (!r_.within_limit(n, kMaxLights, "lights")) return;
  for (std::size_t i = 0; i < n.value->size(); ++i) {
    Node l{&(*n.value)[i], n.pointer + "/" + std::to_string(i)};
    Light light;
    light.loc = r_.loc(l);
    if (!r_.expect_object(l, {"position", "color"})) continue;
    r_.read_vec3(l, "position", &light.position, true, Range::Coordinate);
    r_.read_vec3(l, "color", &light.color, false);
    scene_.lights.push_back(light);
  }
}

void SceneParser::parse_sky(const Node& n) {
  if (!r_.expect_object(n, {"texture", "color"})) return;
  scene_.sky.texture = texture_index(n, "texture");
  r_.read_vec3(n, "color", &scene_.sky.color, false);
}

int SceneParser::material_index(const Node& n) {
  auto f = r_.field(n, "material", true);
  if (!f) return 0;
  auto name = r_.string(*f);
  if (!name) return 0;
  for (std::size_t i = 0; i < scene_.materials.size(); ++i) {
    if (scene_.materials[i].name == *name) return static_cast<int>(i);
  }
  r_.fail(f->pointer, "unknown material \"" + *name + "\"");
  return 0;
}

void SceneParser::parse_objects(const Node& n) {
  if (!n.value->is_array()) {
    r_.fail(n.pointer, "expected an array of objects");
    return;
  }
  if (!r_.within_limit(n, kMaxObjects, "objects")) return;
  for (std::size_t i = 0; i < n.value->size(); ++i) {
    parse_object(Node{&(*n.value)[i], n.pointer + "/" + std::to_string(i)});
  }
}

void SceneParser::parse_object(const Node& n) {
  Object o;
  o.loc = r_.loc(n);
  if (!n.value->is_object()) {
    r_.fail(n.pointer, "expected an object");
    return;
  }
  std::string type;
  if (!r_.read_string(n, "type", &type, true)) return;
  const ObjectTypeInfo* info = nullptr;
  std::string names;
  for (const ObjectTypeInfo& t : object_types()) {
    if (type == t.json) info = &t;
    names += std::string(names.empty()                  ? ""
                         : &t == &object_types().back() ? " or "
                                                        : ", ") +
             t.json;
  }
  if (!info) {
    r_.fail(n.pointer + "/type", "unknown object type \"" + type + "\" (expected " + names + ")");
    return;
  }
  o.type = info->type;
  ObjectReader reader{r_, n, o};
  info->parse(reader);
  o.material = material_index(n);
  scene_.objects.push_back(o);
}

void parse_motion(Reader& r_, const Node& n, Object* o) {
  if (!r_.expect_object(n, {"type", "around", "axis", "period", "phase", "amplitude"})) return;
  std::string type;
  if (!r_.read_string(n, "type", &type, true)) return;
  double period = 10.0, phase = 0.0;
  if (r_.read_positive(n, "period", &period, true) &&
      !float32_problem(2.0 * kPi / period, Range::Float32).empty()) {
    r_.fail(n.pointer + "/period", "period " + Reader::format(period) +
                                       " is too short: the angular speed 2*pi/period " +
                                       float32_problem(2.0 * kPi / period, Range::Float32));
  }
  r_.read_number(n, "phase", &phase, false);
  glm::dvec3 axis(0.0, 1.0, 0.0);
  r_.read_direction(n, "axis", &axis, false);
  Motion& m = o->motion;
  m.omega = 2.0 * kPi / period;
  m.phase = phase;
  if (type == "orbit") {
    // Rotation of the centre about the axis through `around`.
    glm::dvec3 around(0.0);
    r_.read_vec3(n, "around", &around, true, Range::Coordinate);
    glm::dvec3 rel = o->centre - around;
    glm::dvec3 along = axis * glm::dot(rel, axis);
    m.type = MotionType::Orbit;
    m.base = around + along;
    m.u = rel - along;
    m.v = glm::cross(axis, m.u);
  } else if (type == "bob") {
    double amplitude = 1.0;
    r_.read_number(n, "amplitude", &amplitude, true, Range::Coordinate);
    m.type = MotionType::Bob;
    m.base = o->centre;
    m.u = glm::dvec3(0.0);
    m.v = axis * amplitude;
  } else {
    r_.fail(n.pointer + "/type", "unknown motion \"" + type + "\" (expected orbit or bob)");
  }
}

void parse_sphere(ObjectReader& in) {
  Reader& r = in.r;
  r.expect_object(in.n, {"type", "material", "centre", "radius", "motion"});
  r.read_vec3(in.n, "centre", &in.o.centre, true, Range::Coordinate);
  r.read_positive(in.n, "radius", &in.o.radius, true, Range::Coordinate);
  if (auto m = r.field(in.n, "motion", false)) parse_motion(r, *m, &in.o);
}

void parse_plane(ObjectReader& in) {
  Reader& r = in.r;
  Object& o = in.o;
  r.expect_object(in.n, {"type", "material", "point", "normal", "uv_scale"});
  r.read_vec3(in.n, "point", &o.point, true, Range::Coordinate);
  r.read_direction(in.n, "normal", &o.normal, true);
  // Baked as the texture plane's offset, dot(u, point) * uv_scale: a coordinate too.
  if (r.read_positive(in.n, "uv_scale", &o.uv_scale, false) &&
      !float32_problem(glm::length(o.point) * o.uv_scale, Range::Coordinate).empty()) {
    r.fail(in.n.pointer + "/uv_scale",
           "uv_scale times the distance of point from the origin " +
               float32_problem(glm::length(o.point) * o.uv_scale, Range::Coordinate));
  }
}

void parse_disc(ObjectReader& in) {
  Reader& r = in.r;
  r.expect_object(in.n, {"type", "material", "centre", "normal", "radius"});
  r.read_vec3(in.n, "centre", &in.o.centre, true, Range::Coordinate);
  r.read_direction(in.n, "normal", &in.o.normal, true);
  r.read_positive(in.n, "radius", &in.o.radius, true, Range::Coordinate);
}

void parse_triangle(ObjectReader& in) {
  Reader& r = in.r;
  Object& o = in.o;
  r.expect_object(in.n, {"type", "material", "vertices"});
  auto v = r.field(in.n, "vertices", true);
  if (!v) return;
  if (!v->value->is_array() || v->value->size() != 3) {
    r.fail(v->pointer, "expected an array of 3 vertices");
    return;
  }
  for (int i = 0; i < 3; ++i) {
    auto p = r.vec3(Node{&(*v->value)[i], v->pointer + "/" + std::to_string(i)}, Range::Coordinate);
    if (p) o.vertices[i] = *p;
  }
  glm::dvec3 c = glm::cross(o.vertices[1] - o.vertices[0], o.vertices[2] - o.vertices[0]);
  if (glm::length(c) < 1e-12) r.fail(v->pointer, "degenerate triangle (zero area)");
}

void parse_box(ObjectReader& in) {
  Reader& r = in.r;
  Object& o = in.o;
  r.expect_object(in.n, {"type", "material", "centre", "size"});
  r.read_vec3(in.n, "centre", &o.centre, true, Range::Coordinate);
  if (r.read_vec3(in.n, "size", &o.size, true, Range::Coordinate) &&
      (o.size.x <= 0 || o.size.y <= 0 || o.size.z <= 0)) {
    r.fail(in.n.pointer + "/size", "box size must be positive in every axis");
  }
}

void parse_torus(ObjectReader& in) {
  Reader& r = in.r;
  Object& o = in.o;
  r.expect_object(in.n, {"type", "material", "centre", "axis", "major_radius", "minor_radius"});
  r.read_vec3(in.n, "centre", &o.centre, true, Range::Coordinate);
  o.normal = glm::dvec3(0.0, 0.0, 1.0);
  r.read_direction(in.n, "axis", &o.normal, false);
  r.read_positive(in.n, "major_radius", &o.major_radius, true, Range::Coordinate);
  r.read_positive(in.n, "minor_radius", &o.minor_radius, true, Range::Coordinate);
  if (o.minor_radius >= o.major_radius) {
    r.fail(in.n.pointer + "/minor_radius", "minor_radius must be below major_radius");
  }
}

}  // namespace

glm::dvec3 Motion::at(double t) const {
  double a = omega * t + phase;
  return base + u * std::cos(a) + v * std::sin(a);
}

static_assert(static_cast<int>(MaterialKind::Emissive) + 1 == kMaterialKindCount,
              "object_types.h's kMaterialKindCount counts scene.h's MaterialKind");

std::string_view material_kind_name(MaterialKind k) {
  static const char* kNames[kMaterialKindCount] = {"diffuse", "mirror", "glass", "metal",
                                                   "emissive"};
  return kNames[static_cast<int>(k)];
}

const std::vector<ObjectTypeInfo>& object_types() {
  static const std::vector<ObjectTypeInfo> kTypes = {
      {ObjectType::Sphere, "sphere", parse_sphere},
      {ObjectType::Plane, "plane", parse_plane},
      {ObjectType::Disc, "disc", parse_disc},
      {ObjectType::Triangle, "triangle", parse_triangle},
      {ObjectType::Box, "box", parse_box},
      {ObjectType::Torus, "torus", parse_torus},
  };
  return kTypes;
}

void set_origin(Scene& scene, const glm::dvec3& world_origin) {
  const glm::dvec3 d = scene.origin - world_origin;
  for (auto& o : scene.objects) {
    o.centre += d;
    o.point += d;
    for (auto& v : o.vertices) v += d;
    o.motion.base += d;
  }
  for (auto& l : scene.lights) l.position += d;
  for (CameraView* v : {&scene.camera}) {
    v->position += d;
    v->target += d;
  }
  for (auto& v : scene.views) {
    v.position += d;
    v.target += d;
  }
  scene.origin = world_origin;
}

std::array<std::array<glm::dvec3, 3>, 12> box_triangles(const Object& box) {
  const glm::dvec3 h = box.size * 0.5;
  auto corner = [&](int i) {
    return box.centre +
           glm::dvec3((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
  };
  static const int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                   {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::array<std::array<glm::dvec3, 3>, 12> out;
  for (int f = 0; f < 6; ++f) {
    const int* q = kFaces[f];
    out[2 * f] = {corner(q[0]), corner(q[1]), corner(q[2])};
    out[2 * f + 1] = {corner(q[0]), corner(q[2]), corner(q[3])};
  }
  return out;
}

const CameraView* Scene::find_view(std::string_view name) const {
  if (name == "default") return &camera;
  for (const auto& v : views) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

std::optional<Scene> parse_scene(const std::string& text, const std::string& file,
                                 Diagnostics& diags) {
  Diagnostics local;
  auto doc = parse_json(text, file, local);
  if (!doc) {
    diags.append(local);
    return std::nullopt;
  }
  auto scene = SceneParser(*doc, local).parse();
  diags.append(local);
  if (local.has_errors()) return std::nullopt;
  if (scene) scene->sha256 = sbrt::sha256_hex(text.data(), text.size());
  return scene;
}

std::optional<Scene> load_scene(const std::filesystem::path& path, Diagnostics& diags) {
  std::string error;
  auto text = read_file(path, &error);
  if (!text) {
    diags.error(SourceLoc{}, error);
    return std::nullopt;
  }
  return parse_scene(*text, path.string(), diags);
}

}  // namespace sb
