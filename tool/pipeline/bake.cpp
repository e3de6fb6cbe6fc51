#include "pipeline/bake.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/version.h"
#include "pipeline/glsl_literal.h"
#include "scene/bvh.h"

namespace sb {
namespace {

using glm::dvec3;
using glm::dvec4;

// Spheres per lookup where the tables are functions (a mat4 holds four rows).
constexpr std::size_t kSphereGroup = 4;

std::string vec3_literal(const dvec3& v) {
  return "vec3(" + glsl_float(v.x) + ", " + glsl_float(v.y) + ", " + glsl_float(v.z) + ")";
}

std::string vec4_literal(const dvec3& v, double w) {
  return "vec4(" + glsl_float(v.x) + ", " + glsl_float(v.y) + ", " + glsl_float(v.z) + ", " +
         glsl_float(w) + ")";
}

// Two unit vectors spanning the plane orthogonal to n.
void orthonormal_basis(const dvec3& n, dvec3* u, dvec3* v) {
  dvec3 helper = std::abs(n.y) < 0.9 ? dvec3(0.0, 1.0, 0.0) : dvec3(1.0, 0.0, 0.0);
  *u = glm::normalize(glm::cross(helper, n));
  *v = glm::cross(n, *u);
}

// One constant table: `const TYPE NAME[N] = TYPE[](rows);`, each row keeping its origin.
struct Table {
  std::string type;
  std::string name;
  std::vector<SourceLine> rows;
};

class SceneBaker {
 public:
  SceneBaker(const Scene& scene, const BakeOptions& options, BakedShader& out)
      : scene_(scene), options_(options), out_(out) {}
  std::vector<SourceLine> generate();
  FeatureFlags flags() const { return flags_; }
  int longest_table() const { return static_cast<int>(longest_table_); }

 private:
  void line(const std::string& text, const SourceLoc& loc) { lines_.push_back({text, loc}); }
  void emit_table(const Table& t);
  void emit_table_tree(const Table& t, std::size_t lo, std::size_t hi, const std::string& indent);
  void emit_count(const char* name, std::size_t n, const char* flag);
  void collect_objects();
  void emit_counts();
  std::vector<BvhPrimitive> bvh_primitives() const;
  void choose_acceleration();
  void reorder_for(BvhTree& tree, const std::vector<BvhPrimitive>& prims);
  double flat_key(const BvhPrimitive& p) const;
  void emit_hierarchy();
  void emit_geometry();
  void emit_materials();
  void emit_lights_and_glow();
  void emit_settings();
  void emit_textures();
  void emit_color_mode();
  bool material_casts(int m) const { return scene_.materials[m].kind != MaterialKind::Emissive; }
  int texture_slot(int texture);
  SourceLoc scene_loc() const { return SourceLoc{scene_.file, 1, 0}; }
  // A defaulted setting was not written anywhere: its lines come from the scene file as a whole.
  SourceLoc or_scene(const SourceLoc& loc) const { return loc.file.empty() ? scene_loc() : loc; }

  const Scene& scene_;
  const BakeOptions& options_;
  BakedShader& out_;
  FeatureFlags flags_;
  std::vector<SourceLine> lines_;
  std::vector<const Object*> spheres_, moving_, planes_, discs_, tris_, tori_;
  std::vector<const Object*> glow_spheres_;  // spheres_ in the flat loops' order
  std::optional<BvhTree> bvh_;
  std::vector<dvec4> bvh_keys_;  // per leaf: its objects' places in the flat loops' order
  std::vector<std::array<dvec3, 3>> tri_vertices_;
  std::vector<int> tri_materials_;
  std::vector<SourceLoc> tri_locs_;
  std::vector<int> used_textures_;  // scene texture index per sampler slot
  std::size_t sphere_casters_ = 0, moving_casters_ = 0;
  std::size_t longest_table_ = 0;
};

void SceneBaker::emit_table(const Table& t) {
  if (t.rows.empty()) return;
  longest_table_ = std::max(longest_table_, t.rows.size());
  const SourceLoc& at = t.rows.front().origin;
  if (options_.table_functions) {
    line(t.type + " " + t.name + "_at(int i) {", at);
    emit_table_tree(t, 0, t.rows.size(), "  ");
    line("}", at);
    return;
  }
  line("const " + t.type + " " + t.name + "[" + std::to_string(t.rows.size()) + "] = " + t.type +
           "[](",
       at);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    line("  " + t.rows[i].text + (i + 1 < t.rows.size() ? "," : ");"), t.rows[i].origin);
  }
  line(t.type + " " + t.name + "_at(int i) { return " + t.name + "[i]; }", at);
}

// Rows lo..hi-1 as comparisons: halves while more than four rows remain, then a short chain.
// About log2(N) + 3 comparisons per read; every row appears once, on its own source line.
void SceneBaker::emit_table_tree(const Table& t, std::size_t lo, std::size_t hi,
                                 const std::string& indent) {
  if (hi - lo <= 4) {
    for (std::size_t i = lo; i + 1 < hi; ++i) {
      line(indent + "if (i == " + std::to_string(i) + ") return " + t.rows[i].text + ";",
           t.rows[i].origin);
    }
    line(indent + "return " + t.rows[hi - 1].text + ";", t.rows[hi - 1].origin);
    return;
  }
  std::size_t mid = lo + (hi - lo) / 2;
  line(indent + "if (i < " + std::to_string(mid) + ") {", t.rows[lo].origin);
  emit_table_tree(t, lo, mid, indent + "  ");
  line(indent + "}", t.rows[mid - 1].origin);
  emit_table_tree(t, mid, hi, indent);
}

void SceneBaker::emit_count(const char* name, std::size_t n, const char* flag) {
  if (flag != nullptr) flags_[flag] = n > 0;
  if (n > 0) line("const int " + std::string(name) + " = " + std::to_string(n) + ";", scene_loc());
}

void SceneBaker::collect_objects() {
  // Emissive objects go last in each table so shadow loops can stop before them.
  std::vector<const Object*> emissive_spheres, emissive_moving;
  for (const auto& o : scene_.objects) {
    switch (o.type) {
      case ObjectType::Sphere: {
        bool moving = o.motion.type != MotionType::None;
        auto& list = material_casts(o.material) ? (moving ? moving_ : spheres_)
                                                : (moving ? emissive_moving : emissive_spheres);
        list.push_back(&o);
        break;
      }
      case ObjectType::Plane:
        planes_.push_back(&o);
        break;
      case ObjectType::Disc:
        discs_.push_back(&o);
        break;
      case ObjectType::Torus:
        tori_.push_back(&o);
        break;
      case ObjectType::Triangle:
        tri_vertices_.push_back(o.vertices);
        tri_materials_.push_back(o.material);
        tri_locs_.push_back(o.loc);
        break;
      case ObjectType::Box: {
        for (const auto& tri : box_triangles(o)) {
          tri_vertices_.push_back(tri);
          tri_materials_.push_back(o.material);
          tri_locs_.push_back(o.loc);
        }
        break;
      }
    }
  }
  sphere_casters_ = spheres_.size();
  moving_casters_ = moving_.size();
  spheres_.insert(spheres_.end(), emissive_spheres.begin(), emissive_spheres.end());
  moving_.insert(moving_.end(), emissive_moving.begin(), emissive_moving.end());
  glow_spheres_ = spheres_;
  choose_acceleration();
  emit_counts();
}

void SceneBaker::emit_counts() {
  const std::size_t sphere_casters = sphere_casters_, moving_casters = moving_casters_;
  bool shadows = flags_["SB_SHADOWS"];
  emit_count("SB_NUM_SPHERES", spheres_.size(), "SB_HAS_SPHERES");
  emit_count("SB_NUM_SPHERE_CASTERS", shadows ? sphere_casters : 0, "SB_HAS_SPHERE_CASTERS");
  if (options_.table_functions && !bvh_) {
    auto groups = [](std::size_t n) { return (n + kSphereGroup - 1) / kSphereGroup; };
    emit_count("SB_NUM_SPHERE_GROUPS", groups(spheres_.size()), "SB_GROUPED_SPHERES");
    // The shadow loop is there when SB_HAS_SPHERE_CASTERS is: no flag of its own.
    emit_count("SB_NUM_SPHERE_CASTER_GROUPS", shadows ? groups(sphere_casters) : 0, nullptr);
  } else {
    flags_["SB_GROUPED_SPHERES"] = false;
  }
  emit_count("SB_NUM_MOVING", moving_.size(), "SB_HAS_MOVING");
  emit_count("SB_NUM_MOVING_CASTERS", shadows ? moving_casters : 0, "SB_HAS_MOVING_CASTERS");
  emit_count("SB_NUM_PLANES", planes_.size(), "SB_HAS_PLANES");
  emit_count("SB_NUM_DISCS", discs_.size(), "SB_HAS_DISCS");
  emit_count("SB_NUM_TRIANGLES", tri_vertices_.size(), "SB_HAS_TRIANGLES");
  emit_count("SB_NUM_TORI", tori_.size(), "SB_HAS_TORUS");
}

// The leaf kinds of shaders_src/bvh.glsl (SB_BVH_SPHERE ...): one per table, the emissive
// spheres apart because they cast no shadow.
enum BvhKind { kSphere = 1, kEmissiveSphere, kMoving, kEmissiveMoving, kDisc, kTriangle, kTorus };

// Every bounded object, in the flat loops' order, so a primitive's index is its tie-break key.
std::vector<BvhPrimitive> SceneBaker::bvh_primitives() const {
  std::vector<BvhPrimitive> prims;
  auto add = [&](const Aabb& box, int kind, std::size_t row) {
    prims.push_back({conservative_float_box(box), kind, static_cast<int>(row)});
  };
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    add(sphere_bounds(spheres_[i]->centre, spheres_[i]->radius),
        i < sphere_casters_ ? kSphere : kEmissiveSphere, i);
  }
  for (std::size_t i = 0; i < moving_.size(); ++i) {
    add(moving_sphere_bounds(moving_[i]->motion, moving_[i]->radius),
        i < moving_casters_ ? kMoving : kEmissiveMoving, i);
  }
  for (std::size_t i = 0; i < discs_.size(); ++i) {
    add(disc_bounds(discs_[i]->centre, discs_[i]->normal, discs_[i]->radius), kDisc, i);
  }
  for (std::size_t i = 0; i < tri_vertices_.size(); ++i) {
    add(triangle_bounds(tri_vertices_[i]), kTriangle, i);
  }
  for (std::size_t i = 0; i < tori_.size(); ++i) {
    const Object& t = *tori_[i];
    add(torus_bounds(t.centre, t.normal, t.major_radius, t.minor_radius), kTorus, i);
  }
  return prims;
}

// Where the flat loops meet an object: spheres, moving spheres, planes, discs, triangles, tori.
double SceneBaker::flat_key(const BvhPrimitive& p) const {
  std::size_t base = 0;
  switch (p.kind) {
    case kTorus:
      base += tri_vertices_.size();
      [[fallthrough]];
    case kTriangle:
      base += discs_.size();
      [[fallthrough]];
    case kDisc:
      base += planes_.size() + moving_.size();
      [[fallthrough]];
    case kMoving:
    case kEmissiveMoving:
      base += spheres_.size();
      break;
    default:
      break;
  }
  return static_cast<double>(base + p.row);
}

void SceneBaker::emit_hierarchy() {
  if (!bvh_) return;
  const SourceLoc at = or_scene(scene_.acceleration.loc);
  line("const int SB_BVH_NODES = " + std::to_string(bvh_->nodes.size()) + ";", at);
  line("const int SB_BVH_PLANE_KEY = " + std::to_string(spheres_.size() + moving_.size()) + ";",
       at);
  Table nodes{"mat3", "sb_bvh_node", {}}, keys{"vec4", "sb_bvh_keys", {}};
  int leaf = 0;
  for (const BvhNode& n : bvh_->nodes) {
    int code = n.count == 0 ? 0 : n.count + 8 * n.kind + 64 * leaf++;
    nodes.rows.push_back({"mat3(" + vec3_literal(n.box.lo) + ", " + vec3_literal(n.box.hi) +
                              ", vec3(" + std::to_string(n.skip) + ".0, " +
                              std::to_string(n.first) + ".0, " + std::to_string(code) + ".0))",
                          at});
  }
  for (const dvec4& k : bvh_keys_) keys.rows.push_back({vec4_literal(dvec3(k), k.w), at});
  emit_table(nodes);
  emit_table(keys);
}

// Relative cost of one intersection test per leaf kind (a sphere test is 1): the torus solves a
// quartic. SIMD rasterisers (llvmpipe, SwiftShader) run every kind's branch of a leaf test
// for every leaf a ray reaches, so a leaf costs the sum over the kinds in the hierarchy; the
// flat loops pay each object's own test. Measured: pro (a torus among 110 spheres) renders
// 3.5x slower through a BVH at glsl330, lattice100 2.5x faster.
double kind_cost(int kind) {
  switch (kind) {
    case kTriangle:
      return 1.5;
    case kTorus:
      return 16.0;
    default:
      return 1.0;
  }
}

// "auto" takes the hierarchy where its expected cost per ray (SAH) is well below the flat
// loops' (bvh_pays_off); "bvh" and "none" force the choice.
void SceneBaker::choose_acceleration() {
  std::vector<BvhPrimitive> prims = bvh_primitives();
  Acceleration mode = scene_.acceleration.value;
  if (mode != Acceleration::None && !prims.empty()) {
    double flat_cost = 0.0;
    std::vector<bool> present(kTorus + 1, false);
    BvhOptions options;
    options.primitive_cost = 0.0;
    for (const BvhPrimitive& p : prims) {
      flat_cost += kind_cost(p.kind);
      if (!present[p.kind]) options.primitive_cost += kind_cost(p.kind);
      present[p.kind] = true;
    }
    BvhTree tree = build_bvh(prims, options);
    // The SAH weighs boxes as if rays came from outside the root box; from a camera inside it
    // (pro) it underrates the leaves, and with a torus in the hierarchy every leaf pays the
    // quartic: pro measured 3.5x slower through the BVH, so "auto" keeps such scenes flat.
    bool torus_in_leaves = present[kTorus];
    if (mode == Acceleration::Bvh ||
        (!torus_in_leaves && bvh_pays_off(tree, prims.size(), flat_cost))) {
      reorder_for(tree, prims);
      bvh_ = std::move(tree);
    }
  }
  flags_["SB_HAS_BVH"] = bvh_.has_value();
  out_.acceleration = bvh_ ? "bvh" : "flat";
  out_.bvh_nodes = bvh_ ? static_cast<int>(bvh_->nodes.size()) : 0;
}

// The tables are rewritten in leaf order, so that a leaf's objects are consecutive rows of
// their table; a leaf's `first` becomes its first row there.
void SceneBaker::reorder_for(BvhTree& tree, const std::vector<BvhPrimitive>& prims) {
  std::vector<const Object*> spheres, moving, discs, tori;
  std::vector<std::array<dvec3, 3>> tri_vertices;
  std::vector<int> tri_materials;
  std::vector<SourceLoc> tri_locs;
  auto append = [&](const BvhPrimitive& p) -> std::size_t {
    switch (p.kind) {
      case kSphere:
      case kEmissiveSphere:
        spheres.push_back(spheres_[p.row]);
        return spheres.size() - 1;
      case kMoving:
      case kEmissiveMoving:
        moving.push_back(moving_[p.row]);
        return moving.size() - 1;
      case kDisc:
        discs.push_back(discs_[p.row]);
        return discs.size() - 1;
      case kTriangle:
        tri_vertices.push_back(tri_vertices_[p.row]);
        tri_materials.push_back(tri_materials_[p.row]);
        tri_locs.push_back(tri_locs_[p.row]);
        return tri_vertices.size() - 1;
      default:
        tori.push_back(tori_[p.row]);
        return tori.size() - 1;
    }
  };
  for (BvhNode& n : tree.nodes) {
    if (n.count == 0) continue;
    dvec4 keys(0.0);
    int first_row = 0;
    for (int k = 0; k < n.count; ++k) {
      int p = tree.order[n.first + k];
      std::size_t row = append(prims[p]);
      if (k == 0) first_row = static_cast<int>(row);
      keys[k] = flat_key(prims[p]);
    }
    n.first = first_row;
    bvh_keys_.push_back(keys);
  }
  spheres_ = spheres;
  moving_ = moving;
  discs_ = discs;
  tri_vertices_ = tri_vertices;
  tri_materials_ = tri_materials;
  tri_locs_ = tri_locs;
  tori_ = tori;
}

void SceneBaker::emit_geometry() {
  Table sphere{"vec4", "sb_sphere", {}}, sphere_mat{"int", "sb_sphere_mat", {}};
  for (const Object* o : spheres_) {
    sphere.rows.push_back({vec4_literal(o->centre, o->radius), o->loc});
    sphere_mat.rows.push_back({std::to_string(o->material), o->loc});
  }
  Table mb{"vec4", "sb_moving_base", {}}, mu{"vec4", "sb_moving_u", {}},
      mv{"vec4", "sb_moving_v", {}}, mm{"int", "sb_moving_mat", {}};
  for (const Object* o : moving_) {
    mb.rows.push_back({vec4_literal(o->motion.base, o->radius), o->loc});
    mu.rows.push_back({vec4_literal(o->motion.u, o->motion.omega), o->loc});
    mv.rows.push_back({vec4_literal(o->motion.v, o->motion.phase), o->loc});
    mm.rows.push_back({std::to_string(o->material), o->loc});
  }
  Table plane{"vec4", "sb_plane", {}}, pu{"vec4", "sb_plane_u", {}}, pv{"vec4", "sb_plane_v", {}},
      pm{"int", "sb_plane_mat", {}};
  for (const Object* o : planes_) {
    dvec3 u, v;
    orthonormal_basis(o->normal, &u, &v);
    plane.rows.push_back({vec4_literal(o->normal, glm::dot(o->normal, o->point)), o->loc});
    // Texture coordinates are measured from the plane's point, so they move with the scene
    // (and do not depend on where its origin is).
    pu.rows.push_back(
        {vec4_literal(u * o->uv_scale, -glm::dot(u, o->point) * o->uv_scale), o->loc});
    pv.rows.push_back(
        {vec4_literal(v * o->uv_scale, -glm::dot(v, o->point) * o->uv_scale), o->loc});
    pm.rows.push_back({std::to_string(o->material), o->loc});
  }
  Table disc{"vec4", "sb_disc", {}}, dn{"vec3", "sb_disc_n", {}}, dm{"int", "sb_disc_mat", {}};
  for (const Object* o : discs_) {
    disc.rows.push_back({vec4_literal(o->centre, o->radius), o->loc});
    dn.rows.push_back({vec3_literal(o->normal), o->loc});
    dm.rows.push_back({std::to_string(o->material), o->loc});
  }
  // A triangle is one row, mat3(v0, e1, e2): one lookup per triangle.
  Table tri{"mat3", "sb_tri", {}}, tm{"int", "sb_tri_mat", {}};
  for (std::size_t i = 0; i < tri_vertices_.size(); ++i) {
    const auto& v = tri_vertices_[i];
    tri.rows.push_back({"mat3(" + vec3_literal(v[0]) + ", " + vec3_literal(v[1] - v[0]) + ", " +
                            vec3_literal(v[2] - v[0]) + ")",
                        tri_locs_[i]});
    tm.rows.push_back({std::to_string(tri_materials_[i]), tri_locs_[i]});
  }
  Table tc{"vec3", "sb_torus_centre", {}}, tf{"mat3", "sb_torus_frame", {}},
      tr{"vec2", "sb_torus_radii", {}}, tom{"int", "sb_torus_mat", {}};
  for (const Object* o : tori_) {
    dvec3 x, y;
    orthonormal_basis(o->normal, &x, &y);
    tc.rows.push_back({vec3_literal(o->centre), o->loc});
    tf.rows.push_back(
        {"mat3(" + vec3_literal(x) + ", " + vec3_literal(y) + ", " + vec3_literal(o->normal) + ")",
         o->loc});
    tr.rows.push_back(
        {"vec2(" + glsl_float(o->major_radius) + ", " + glsl_float(o->minor_radius) + ")", o->loc});
    tom.rows.push_back({std::to_string(o->material), o->loc});
  }
  // Where the tables are functions, the spheres are also read four rows per lookup.
  Table sphere_group{"mat4", "sb_sphere_group", {}};
  if (flags_["SB_GROUPED_SPHERES"]) {
    const std::size_t n = sphere.rows.size();
    for (std::size_t g = 0; g * kSphereGroup < n; ++g) {
      std::string row = "mat4(";
      for (std::size_t k = 0; k < kSphereGroup; ++k) {
        row += sphere.rows[std::min(g * kSphereGroup + k, n - 1)].text;
        row += k + 1 < kSphereGroup ? ", " : ")";
      }
      sphere_group.rows.push_back({row, sphere.rows[g * kSphereGroup].origin});
    }
  }
  for (const Table* t :
       {&sphere, &sphere_group, &sphere_mat, &mb, &mu,  &mv, &mm, &plane, &pu, &pv,
        &pm,     &disc,         &dn,         &dm, &tri, &tm, &tc, &tf,    &tr, &tom}) {
    emit_table(*t);
  }
}

int SceneBaker::texture_slot(int texture) {
  if (texture < 0) return -1;
  for (std::size_t i = 0; i < used_textures_.size(); ++i) {
    if (used_textures_[i] == texture) return static_cast<int>(i);
  }
  used_textures_.push_back(texture);
  return static_cast<int>(used_textures_.size()) - 1;
}

void SceneBaker::emit_materials() {
  bool normal_maps = flags_["SB_NORMAL_MAPS_ON"];
  bool any_normal_map = false;
  Table albedo{"vec4", "sb_mat_albedo", {}}, spec{"vec4", "sb_mat_spec", {}},
      n{"vec4", "sb_mat_n", {}}, k{"vec4", "sb_mat_k", {}};
  bool glass = false, metal = false;
  for (const auto& m : scene_.materials) {
    int tex = texture_slot(m.texture);
    int nmap = normal_maps ? texture_slot(m.normal_map) : -1;
    any_normal_map = any_normal_map || nmap >= 0;
    glass = glass || m.kind == MaterialKind::Glass;
    metal = metal || m.kind == MaterialKind::Metal;
    albedo.rows.push_back({vec4_literal(m.color, static_cast<double>(m.kind)), m.loc});
    spec.rows.push_back({"vec4(" + glsl_float(m.specular) + ", " + glsl_float(m.shininess) + ", " +
                             glsl_float(m.ior) + ", 0.0)",
                         m.loc});
    n.rows.push_back({vec4_literal(m.n, tex), m.loc});
    k.rows.push_back({vec4_literal(m.k, nmap), m.loc});
  }
  flags_["SB_HAS_GLASS"] = glass;
  flags_["SB_HAS_METAL"] = metal;
  flags_["SB_HAS_NORMAL_MAPS"] = any_normal_map;
  flags_["SB_HAS_TEXTURES"] = !used_textures_.empty();
  line("const int SB_NUM_MATERIALS = " + std::to_string(scene_.materials.size()) + ";",
       scene_loc());
  for (const Table* t : {&albedo, &spec, &n, &k}) emit_table(*t);
}

void SceneBaker::emit_lights_and_glow() {
  // Lights are read through functions, not tables: the light loop then stays a loop in
  // GLSL ES 1.00 (which has no constant arrays) instead of unrolling three copies of every
  // shadow ray.
  line("const int SB_NUM_LIGHTS = " + std::to_string(scene_.lights.size()) + ";", scene_loc());
  for (const char* field : {"pos", "color"}) {
    line(std::string("vec3 sb_light_") + field + "(int i) {", scene_loc());
    line("  vec3 v = vec3(0.0);", scene_loc());
    for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
      const Light& l = scene_.lights[i];
      line("  if (i == " + std::to_string(i) +
               ") v = " + vec3_literal(std::string(field) == "pos" ? l.position : l.color) + ";",
           l.loc);
    }
    line("  return v;", scene_loc());
    line("}", scene_loc());
  }
  line("const vec3 SB_AMBIENT = " + vec3_literal(scene_.ambient) + ";", scene_loc());
  line("const vec3 SB_BACKGROUND = " + vec3_literal(scene_.sky.color) + ";", scene_loc());

  Table gs{"vec4", "sb_glow_sphere", {}}, gc{"vec4", "sb_glow_color", {}};
  if (flags_["SB_GLOW_ON"]) {
    for (const Object* o : glow_spheres_) {
      const Material& m = scene_.materials[o->material];
      if (!m.glow) continue;
      gs.rows.push_back({vec4_literal(o->centre, o->radius), o->loc});
      gc.rows.push_back({vec4_literal(m.glow->color, m.glow->extent), m.loc});
    }
  }
  emit_count("SB_NUM_GLOWS", gs.rows.size(), "SB_HAS_GLOW");
  emit_table(gs);
  emit_table(gc);
}

void SceneBaker::emit_settings() {
  const Settings& s = scene_.settings;
  auto boolean = [&](const Setting<bool>& setting, const char* name, const char* flag) {
    flags_[flag] = setting.live || setting.value;
    if (setting.live) {
      line(std::string("uniform int ") + name + ";  // 0 or 1", or_scene(setting.loc));
      out_.live_settings.push_back(name);
      out_.uniforms.push_back({name, "int", "setting"});
    } else if (setting.value) {
      line(std::string("const bool ") + name + " = true;", or_scene(setting.loc));
    }
  };
  boolean(s.shadows, "cfg_shadows", "SB_SHADOWS");
  boolean(s.glow, "cfg_glow", "SB_GLOW_ON");
  boolean(s.normal_maps, "cfg_normal_maps", "SB_NORMAL_MAPS_ON");
  out_.max_depth = s.max_depth.live ? 8 : s.max_depth.value;
  if (s.max_depth.live) {
    line("uniform int cfg_depth;", or_scene(s.max_depth.loc));
    out_.live_settings.push_back("cfg_depth");
    out_.uniforms.push_back({"cfg_depth", "int", "setting"});
  } else {
    line("const int cfg_depth = " + std::to_string(s.max_depth.value) + ";",
         or_scene(s.max_depth.loc));
  }
  line("const int SB_STACK_SIZE = " + std::to_string(out_.max_depth) + ";",
       or_scene(s.max_depth.loc));
}

void SceneBaker::emit_textures() {
  std::size_t material_slots = used_textures_.size();
  int sky_slot = texture_slot(scene_.sky.texture);
  flags_["SB_HAS_SKY_TEXTURE"] = sky_slot >= 0;
  flags_["SB_MEDIUMP"] = options_.mediump;
  for (std::size_t i = 0; i < used_textures_.size(); ++i) {
    const TextureDef& t = scene_.textures[used_textures_[i]];
    std::string uniform = "t_" + t.name;
    line("uniform sampler2D " + uniform + ";", t.loc);
    out_.samplers.push_back({uniform, t.name, static_cast<int>(i)});
    out_.uniforms.push_back({uniform, "sampler2D", "texture"});
  }
  if (sky_slot >= 0) {
    line("vec3 sb_sample_sky(vec2 uv) { return texture(t_" +
             scene_.textures[scene_.sky.texture].name + ", uv).rgb; }",
         scene_.textures[scene_.sky.texture].loc);
  }
  if (!flags_["SB_HAS_TEXTURES"]) return;
  // A sampler cannot be indexed in GLSL ES 1.00 / 1.20: select it by a constant chain.
  line("vec3 sb_sample_texture(int slot, vec2 uv) {", scene_loc());
  line("  vec3 c = vec3(1.0);", scene_loc());
  for (std::size_t i = 0; i < used_textures_.size(); ++i) {
    if (i >= material_slots) continue;  // the sky's own texture, sampled by sb_sample_sky
    const TextureDef& t = scene_.textures[used_textures_[i]];
    line("  if (slot == " + std::to_string(i) + ") c = texture(t_" + t.name + ", uv).rgb;", t.loc);
  }
  line("  return c;", scene_loc());
  line("}", scene_loc());
}

void SceneBaker::emit_color_mode() {
  static const char* kSwizzles[] = {"rgb", "brb", "brr", "rbb", "ggr"};
  auto mode = scene_.settings.color_mode;
  mode.loc = or_scene(mode.loc);
  if (!mode.live) {
    line(std::string("vec3 sb_apply_color_mode(vec3 c) { return c.") +
             kSwizzles[static_cast<int>(mode.value)] + "; }",
         mode.loc);
    return;
  }
  line("uniform int cfg_color_mode;", mode.loc);
  out_.live_settings.push_back("cfg_color_mode");
  out_.uniforms.push_back({"cfg_color_mode", "int", "setting"});
  line("vec3 sb_apply_color_mode(vec3 c) {", mode.loc);
  line("  vec3 r = c;", mode.loc);
  for (int i = 1; i < 5; ++i) {
    line("  if (cfg_color_mode == " + std::to_string(i) + ") r = c." + kSwizzles[i] + ";",
         mode.loc);
  }
  line("  return r;", mode.loc);
  line("}", mode.loc);
}

std::vector<SourceLine> SceneBaker::generate() {
  SourceLoc at = scene_loc();
  line("// Scene \"" + scene_.name + "\", baked by shaderbake " + std::string(kVersion) + ".", at);
  // The compile stage defines SB_UNROLL for targets that need the scene loops unrolled.
  line("#ifndef SB_UNROLL", at);
  line("#define SB_UNROLL", at);
  line("#endif", at);
  // Loops over the scene's tables: unrolled with the others unless the tables are functions.
  line(options_.table_functions ? "#define SB_SCENE_LOOP" : "#define SB_SCENE_LOOP SB_UNROLL", at);
  line("uniform vec3 u_eye;", scene_.camera.loc);
  out_.uniforms.push_back({"u_eye", "vec3", "camera"});
  emit_settings();
  collect_objects();
  if (flags_["SB_HAS_MOVING"]) {
    line("uniform float u_time;", at);
    out_.uniforms.push_back({"u_time", "float", "time"});
  }
  emit_geometry();
  emit_hierarchy();
  emit_materials();
  emit_lights_and_glow();
  emit_textures();
  emit_color_mode();
  return lines_;
}

int trace_steps(const FeatureFlags& flags, int max_depth) {
  // A ray tree of depth D has at most 2^D - 1 segments when surfaces split rays.
  return flags.at("SB_HAS_GLASS") ? (1 << max_depth) - 1 : max_depth;
}

}  // namespace

std::filesystem::path default_shader_dir() {
  if (const char* env = std::getenv("SHADERBAKE_SHADER_DIR")) return env;
  // An installed tool finds the master beside it (PREFIX/bin/shaderbake ->
  // PREFIX/share/shaderbake/shaders_src); a build tree uses the source tree's.
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    auto installed = exe.parent_path().parent_path() / "share/shaderbake/shaders_src";
    if (std::filesystem::is_regular_file(installed / "tracer.frag", ec)) return installed;
  }
  return SHADERBAKE_SOURCE_SHADER_DIR;
}

std::optional<BakedShader> bake_scene(const Scene& scene, const BakeOptions& options,
                                      Diagnostics& diags) {
  BakedShader out;
  SceneBaker baker(scene, options, out);
  std::vector<SourceLine> generated = baker.generate();
  out.features = baker.flags();
  out.trace_steps = trace_steps(out.features, out.max_depth);
  out.max_loop_trips = std::max(out.trace_steps, static_cast<int>(scene.lights.size()));
  out.max_loop_trips = std::max(out.max_loop_trips, out.bvh_nodes);
  if (options.table_functions) {
    // The scene loops stay loops too; their bound is the longest table's length.
    out.max_loop_trips = std::max(out.max_loop_trips, baker.longest_table());
  }
  generated.push_back({"const int SB_TRACE_STEPS = " + std::to_string(out.trace_steps) + ";",
                       SourceLoc{scene.file, 1, 0}});

  VirtualInclude vi = [&](const std::string& name) -> std::optional<std::vector<SourceLine>> {
    if (name == "scene") return generated;
    return std::nullopt;
  };
  auto frag = preprocess(options.shader_dir / "tracer.frag", out.features, vi, diags);
  auto vert = preprocess(options.shader_dir / "quad.vert", out.features, vi, diags);
  if (!frag || !vert) return std::nullopt;
  SourceLoc version_loc{(options.shader_dir / "tracer.frag").string(), 1, 0};
  out.fragment.lines.push_back({"#version 450", version_loc});
  out.fragment.lines.insert(out.fragment.lines.end(), frag->lines.begin(), frag->lines.end());
  out.fragment.dependencies = frag->dependencies;
  out.vertex = *vert;
  for (const char* name : {"u_forward", "u_right", "u_up"}) {
    out.uniforms.push_back({name, "vec3", "camera"});
  }
  out.uniforms.push_back({"u_focal", "float", "camera"});
  out.uniforms.push_back({"u_aspect", "float", "camera"});
  return out;
}

}  // namespace sb
