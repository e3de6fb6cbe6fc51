#include "gensuite/scene_gen.h"

#include <algorithm>
#include <cmath>

namespace sb::gen {
namespace {

using nlohmann::json;

// splitmix64: a small, fully specified generator, so a seed means the same scene everywhere.
class Rng {
 public:
  // The seed is mixed first, so that neighbouring seeds start unrelated streams (a plain
  // seed * increment would make seed s + 1's stream seed s's, shifted by one).
  explicit Rng(std::uint64_t seed) : state_(mix(seed ^ 0x632BE59BD9B4E019ull)) {}
  std::uint64_t next() { return mix(state_ += 0x9E3779B97F4A7C15ull); }
  // Uniform in [0, 1) with 53 bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return unit() < p; }
  template <typename T>
  const T& pick(const std::vector<T>& v) {
    return v[next() % v.size()];
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

// Numbers are rounded to 6 significant digits, so that the scene text is short and a shrunk
// failure reads well; the rounded value is what the scene holds.
double round6(double x) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  double scale = std::pow(10.0, 5 - static_cast<int>(std::floor(std::log10(std::fabs(x)))));
  return std::round(x * scale) / scale;
}

json vec(double x, double y, double z) {
  return json::array({round6(x), round6(y), round6(z)});
}

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator*(V3 a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
double length(V3 a) {
  return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
}
json vec(V3 v) {
  return vec(v.x, v.y, v.z);
}

V3 random_direction(Rng& rng) {
  for (;;) {
    V3 d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    double l = length(d);
    if (l > 0.1 && l <= 1.0) return d * (1.0 / l);
  }
}

V3 random_point(Rng& rng, double extent, double y_lo) {
  return {rng.uniform(-extent, extent), rng.uniform(y_lo, y_lo + extent),
          rng.uniform(-extent, extent)};
}

json colour(Rng& rng) {
  return vec(rng.uniform(0.05, 1), rng.uniform(0.05, 1), rng.uniform(0.05, 1));
}

struct Builder {
  Rng rng;
  json scene;
  std::vector<std::string> materials;  // names of every material
  std::vector<std::string> solid;      // non-emissive materials
  SceneTraits traits;
  bool has_plane_ground = false;
  double offset = 0.0;  // every position is moved by (offset, 0, offset): a scene far away

  explicit Builder(std::uint64_t seed) : rng(seed) {}

  json at(V3 p) const { return vec(p.x + offset, p.y, p.z + offset); }

  void add_material(const std::string& name, json m) {
    scene["materials"][name] = std::move(m);
    materials.push_back(name);
    if (scene["materials"][name]["type"] != "emissive") solid.push_back(name);
  }

  void add_texture(const std::string& name, const std::string& generator) {
    int w = 1 << rng.integer(4, 7), h = 1 << rng.integer(4, 7);
    scene["textures"][name] = {{"generator", generator}, {"width", w}, {"height", h}};
  }

  void make_settings() {
    json s;
    auto mode = [&] { return rng.chance(0.4) ? "live" : "pinned"; };
    s["max_depth"] = {{"value", rng.integer(1, 6)}, {"mode", mode()}};
    s["shadows"] = {{"value", rng.chance(0.8)}, {"mode", mode()}};
    s["glow"] = {{"value", rng.chance(0.7)}, {"mode", mode()}};
    s["normal_maps"] = {{"value", rng.chance(0.7)}, {"mode", mode()}};
    static const std::vector<std::string> kModes = {"RGB", "RGB", "BRB", "BRR", "RBB", "GGR"};
    s["color_mode"] = {{"value", rng.pick(kModes)}, {"mode", mode()}};
    scene["settings"] = s;
  }

  void make_materials() {
    add_texture("checker", "checker");
    if (rng.chance(0.5)) add_texture("marble", "marble");
    add_texture("earth", "earth");
    add_texture("earth_normal", "earth_normal");
    if (rng.chance(0.4)) {
      add_texture("sky", "sky");
      scene["sky"] = {{"texture", "sky"}};
    } else {
      scene["sky"] = {{"color", colour(rng)}};
    }
    scene["ambient"] = vec(rng.uniform(0, 0.2), rng.uniform(0, 0.2), rng.uniform(0, 0.2));
    auto diffuse = [&] {
      return json{{"type", "diffuse"},
                  {"color", colour(rng)},
                  {"specular", round6(rng.uniform(0, 1))},
                  {"shininess", round6(rng.log_uniform(2, 200))}};
    };
    add_material("matte", diffuse());
    json floor = diffuse();
    floor["texture"] =
        scene["textures"].contains("marble") && rng.chance(0.5) ? "marble" : "checker";
    add_material("floor", floor);
    json planet = diffuse();
    planet["texture"] = "earth";
    planet["normal_map"] = "earth_normal";
    add_material("planet", planet);
    add_material("mirror", {{"type", "mirror"}, {"color", colour(rng)}});
    add_material("glass",
                 {{"type", "glass"},
                  {"ior", round6(rng.uniform(1.05, 2.4))},
                  {"color", vec(rng.uniform(0.7, 1), rng.uniform(0.7, 1), rng.uniform(0.7, 1))}});
    add_material("gold", {{"type", "metal"},
                          {"n", vec(0.143, 0.374, 1.442)},
                          {"k", vec(3.983, 2.385, 1.603)},
                          {"specular", round6(rng.uniform(0, 1))}});
    json emit = {{"type", "emissive"}, {"color", colour(rng)}};
    if (rng.chance(0.6))
      emit["glow"] = {{"color", colour(rng)}, {"extent", round6(rng.uniform(0.2, 4))}};
    add_material("lamp", emit);
  }

  std::string solid_material() { return rng.pick(solid); }

  void add_object(json o) { scene["objects"].push_back(std::move(o)); }

  void sphere(V3 c, double r, const std::string& m) {
    add_object({{"type", "sphere"}, {"centre", at(c)}, {"radius", round6(r)}, {"material", m}});
  }

  void make_ground() {
    int kind = rng.integer(0, 4);
    if (kind <= 1) {
      has_plane_ground = true;
      add_object({{"type", "plane"},
                  {"point", at({0, 0, 0})},
                  {"normal", vec(0, 1, 0)},
                  {"uv_scale", round6(rng.log_uniform(0.1, 2))},
                  {"material", rng.chance(0.7) ? "floor" : solid_material()}});
    } else if (kind == 2) {
      // A planet-sized ground: its top at y = 0.
      double r = rng.pick(std::vector<double>{1e3, 5e3, 2e4});
      sphere({0, -r, 0}, r, rng.chance(0.5) ? "planet" : "matte");
      traits.patterns.push_back("planet_ground");
    } else if (kind == 3) {
      V3 n = random_direction(rng);
      if (n.y < 0.3) n.y = 0.3 + std::fabs(n.y);
      add_object({{"type", "plane"},
                  {"point", at({0, rng.uniform(-1, 0), 0})},
                  {"normal", vec(n)},
                  {"material", solid_material()}});
      traits.patterns.push_back("tilted_plane");
    }  // kind 4: no ground, the sky all round
  }

  void random_object() {
    V3 c = random_point(rng, 4, 0);
    std::string m = rng.chance(0.1) ? "lamp" : rng.pick(materials);
    switch (rng.integer(0, 6)) {
      case 0:
      case 1: {
        double r = rng.chance(0.1) ? rng.log_uniform(1e-3, 1e-2) : rng.log_uniform(0.1, 2);
        json o = {{"type", "sphere"}, {"centre", at(c)}, {"radius", round6(r)}, {"material", m}};
        if (rng.chance(0.25)) {
          double period = round6(rng.uniform(0.5, 6));
          if (rng.chance(0.5)) {
            o["motion"] = {{"type", "orbit"},
                           {"period", period},
                           {"around", at({0, c.y, 0})},
                           {"axis", vec(random_direction(rng))},
                           {"phase", round6(rng.uniform(-3, 3))}};
          } else {
            o["motion"] = {{"type", "bob"},
                           {"period", period},
                           {"amplitude", round6(rng.uniform(0.1, 1.5))},
                           {"axis", vec(random_direction(rng))}};
          }
          traits.patterns.push_back("motion");
        }
        add_object(o);
        break;
      }
      case 2:
        add_object({{"type", "disc"},
                    {"centre", at(c)},
                    {"normal", vec(random_direction(rng))},
                    {"radius", round6(rng.log_uniform(0.2, 2))},
                    {"material", m}});
        break;
      case 3: {
        V3 a = c + random_direction(rng) * rng.uniform(0.3, 2);
        V3 b = c + random_direction(rng) * rng.uniform(0.3, 2);
        V3 d = c + random_direction(rng) * rng.uniform(0.3, 2);
        add_object({{"type", "triangle"}, {"vertices", {at(a), at(b), at(d)}}, {"material", m}});
        break;
      }
      case 4:
        add_object(
            {{"type", "box"},
             {"centre", at(c)},
             {"size", vec(rng.uniform(0.2, 2.5), rng.uniform(0.2, 2.5), rng.uniform(0.2, 2.5))},
             {"material", m}});
        break;
      default:
        torus(c, m);
        break;
    }
  }

  void torus(V3 c, const std::string& m) {
    double R = rng.uniform(0.4, 2);
    add_object({{"type", "torus"},
                {"centre", at(c)},
                {"axis", vec(random_direction(rng))},
                {"major_radius", round6(R)},
                {"minor_radius", round6(R * rng.uniform(0.05, 0.6))},
                {"material", m}});
    traits.patterns.push_back("tilted_torus");
  }

  // The nasty arrangements: each one a case the float32 tracer has got wrong before.
  void make_patterns() {
    if (has_plane_ground && rng.chance(0.35)) {  // a box standing on the floor: coplanar bottom
      double h = rng.uniform(0.3, 2);
      add_object({{"type", "box"},
                  {"centre", at({rng.uniform(-3, 3), h / 2, rng.uniform(-3, 3)})},
                  {"size", vec(rng.uniform(0.3, 2), h, rng.uniform(0.3, 2))},
                  {"material", solid_material()}});
      traits.patterns.push_back("box_on_plane");
    }
    if (has_plane_ground && rng.chance(0.25)) {  // a disc lying in the floor
      add_object({{"type", "disc"},
                  {"centre", at({rng.uniform(-3, 3), 0, rng.uniform(-3, 3)})},
                  {"normal", vec(0, 1, 0)},
                  {"radius", round6(rng.uniform(0.3, 2))},
                  {"material", solid_material()}});
      traits.patterns.push_back("disc_in_plane");
    }
    if (rng.chance(0.3)) {  // two spheres touching
      V3 c = random_point(rng, 3, 0.5);
      double r1 = rng.uniform(0.2, 1.2), r2 = rng.uniform(0.2, 1.2);
      V3 d = random_direction(rng);
      sphere(c, r1, solid_material());
      sphere(c + d * (r1 + r2), r2, solid_material());
      traits.patterns.push_back("touching_spheres");
    }
    if (rng.chance(0.3)) {  // nested glass: a sphere inside a glass sphere
      V3 c = random_point(rng, 3, 1);
      double r = rng.uniform(0.5, 1.5);
      sphere(c, r, "glass");
      sphere(c, r * rng.uniform(0.2, 0.8), rng.chance(0.5) ? "glass" : solid_material());
      traits.patterns.push_back("nested_glass");
    }
    if (rng.chance(0.25)) {  // a tilted torus inside a glass box
      V3 c = random_point(rng, 3, 1.5);
      double R = rng.uniform(0.4, 1);
      add_object({{"type", "box"},
                  {"centre", at(c)},
                  {"size", vec(2.6 * R, 2.6 * R, 2.6 * R)},
                  {"material", "glass"}});
      add_object({{"type", "torus"},
                  {"centre", at(c)},
                  {"axis", vec(random_direction(rng))},
                  {"major_radius", round6(R)},
                  {"minor_radius", round6(R * rng.uniform(0.1, 0.4))},
                  {"material", rng.chance(0.5) ? "gold" : solid_material()}});
      traits.patterns.push_back("torus_in_glass");
    }
  }

  json camera(V3 eye, V3 target) {
    return {{"position", at(eye)}, {"target", at(target)}, {"fov_y", round6(rng.uniform(20, 90))}};
  }

  void make_camera() {
    V3 target{rng.uniform(-1, 1), rng.uniform(0, 1.5), rng.uniform(-1, 1)};
    V3 eye = target + random_direction(rng) * rng.uniform(4, 14);
    eye.y = std::max(eye.y, rng.uniform(0.2, 1.5));
    int kind = rng.integer(0, 9);
    if (kind == 0) {  // the camera inside a glass sphere
      sphere(eye, rng.uniform(0.3, 1), "glass");
      traits.patterns.push_back("camera_in_glass");
    } else if (kind == 1) {  // a metal torus just in front of the camera
      V3 d = target - eye;
      V3 c = eye + d * (rng.uniform(0.3, 1.0) / length(d));
      double R = rng.uniform(0.2, 0.6);
      add_object({{"type", "torus"},
                  {"centre", at(c)},
                  {"axis", vec(random_direction(rng))},
                  {"major_radius", round6(R)},
                  {"minor_radius", round6(R * rng.uniform(0.2, 0.5))},
                  {"material", rng.chance(0.5) ? "gold" : "mirror"}});
      traits.patterns.push_back("torus_at_camera");
    } else if (kind == 2) {  // the camera inside a box
      add_object({{"type", "box"},
                  {"centre", at(eye)},
                  {"size", vec(rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2))},
                  {"material", rng.chance(0.5) ? "glass" : solid_material()}});
      traits.patterns.push_back("camera_in_box");
    }
    scene["camera"] = camera(eye, target);
    int views = rng.integer(0, 2);
    for (int i = 0; i < views; ++i) {
      V3 t{rng.uniform(-2, 2), rng.uniform(0, 2), rng.uniform(-2, 2)};
      V3 e = t + random_direction(rng) * rng.uniform(1, 12);
      e.y = std::max(e.y, 0.1);
      scene["views"]["v" + std::to_string(i)] = camera(e, t);
    }
  }

  void make_lights() {
    int n = rng.integer(1, 3);
    for (int i = 0; i < n; ++i) {
      V3 p = random_point(rng, 8, 2);
      double s = rng.uniform(0.3, 1);
      scene["lights"].push_back(
          {{"position", at(p)},
           {"color", vec(s * rng.uniform(0.5, 1), s, s * rng.uniform(0.5, 1))}});
    }
  }

  void make_origin() {
    if (rng.chance(0.2)) {
      offset = rng.log_uniform(1e3, 1e5);
      traits.patterns.push_back("far_from_origin");
    }
    int kind = rng.integer(0, 5);
    if (kind == 4) {
      scene["origin"] = "world";
    } else if (kind == 5) {
      scene["origin"] =
          vec(offset + rng.uniform(-5, 5), rng.uniform(-5, 5), offset + rng.uniform(-5, 5));
    }  // otherwise the default, "camera"
  }
};

}  // namespace

json generate_scene(std::uint64_t seed, SceneTraits* traits) {
  Builder b(seed);
  b.scene["name"] = "gen" + std::to_string(seed);
  b.scene["objects"] = json::array();
  b.make_origin();
  b.make_settings();
  b.make_materials();
  b.make_lights();
  b.make_ground();
  int n = b.rng.integer(1, 10);
  for (int i = 0; i < n; ++i) b.random_object();
  b.make_patterns();
  b.make_camera();
  static const std::vector<std::string> kAcceleration = {"none", "none", "auto", "bvh", "bvh"};
  b.scene["acceleration"] = b.rng.pick(kAcceleration);
  if (traits) *traits = b.traits;
  return b.scene;
}

std::string generate_scene_text(std::uint64_t seed, SceneTraits* traits) {
  return generate_scene(seed, traits).dump(2) + "\n";
}

}  // namespace sb::gen
