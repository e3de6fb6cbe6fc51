#include "pipeline/bake.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>

#include "core/limits.h"
#include "core/version.h"
#include "glsl/glsl_literal.h"
#include "runtime/live_settings.h"
#include "scene/bvh.h"
#include "scene/scene_layout.h"

namespace sb {
namespace {

using glm::dvec3;
using glm::dvec4;

// Spheres per lookup where the tables are functions (a mat4 holds four rows).
constexpr std::size_t kSphereGroup = 4;

// Bounded objects above which "geometry": "auto" moves the tables into the data texture
// (bench/results/bvh.md: past this, constants cost more compile time than the texture's
// reads cost frame time).
constexpr std::size_t kAutoCodeObjects = 1024;

// The most objects in a BVH leaf. A SIMD rasteriser runs all of a leaf's slots whenever one
// lane of a block reaches a leaf, so in a data texture one object a leaf is fastest; in
// constants the longer node table costs more than that saves, so there it is 4
// (bench/results/bvh.md, "Leaf size").
constexpr int kTextureLeaf = 1;
constexpr int kCodeLeaf = 4;

// The numbers of a row's GLSL text ("mat3(vec3(1.5, 0.0, -2.0), ...)", "7"), in order. The
// text is the baker's own (glsl_float's shortest round-trip literals), so each parses back to
// the very float32 the constant would have been.
std::vector<float> literal_numbers(const std::string& text) {
  std::vector<float> out;
  const char* p = text.c_str();
  while (*p != '\0') {
    const auto c = static_cast<unsigned char>(*p);
    if (std::isalpha(c) || c == '_') {
      while (std::isalnum(static_cast<unsigned char>(*p)) || *p == '_') ++p;
      continue;
    }
    char* end = nullptr;
    const float v = std::strtof(p, &end);
    if (end != p && (std::isdigit(c) || c == '-' || c == '.')) {
      out.push_back(v);
      p = end;
    } else {
      ++p;
    }
  }
  return out;
}

// The BVH's node table: mat3(box min, box max, vec3(skip or first row, leaf code, 0)), whose
// last column's z is always 0, so that a node takes two texels in the data texture (its
// third column in their w), not three: one texture read less per node the walk visits.
const char* const kNodeTable = "sb_bvh_node";

// Texels per row of a table in the data texture, and the numbers a row holds.
int texels_per_row(const std::string& type, const std::string& name = "") {
  if (name == kNodeTable) return 2;
  return type == "mat3" ? 3 : type == "mat4" ? 4 : 1;
}

std::size_t numbers_per_row(const std::string& type) {
  if (type == "mat3") return 9;
  if (type == "mat4") return 16;
  if (type == "vec4") return 4;
  if (type == "vec3") return 3;
  if (type == "vec2") return 2;
  return 1;  // int, float
}

std::string vec3_literal(const dvec3& v) {
  return "vec3(" + glsl_float(v.x) + ", " + glsl_float(v.y) + ", " + glsl_float(v.z) + ")";
}

std::string vec4_literal(const dvec3& v, double w) {
  return "vec4(" + glsl_float(v.x) + ", " + glsl_float(v.y) + ", " + glsl_float(v.z) + ", " +
         glsl_float(w) + ")";
}

std::string vec4_literal(const dvec4& v) {
  return vec4_literal(dvec3(v), v.w);
}

std::string mat3_literal(const dvec3& a, const dvec3& b, const dvec3& c) {
  return "mat3(" + vec3_literal(a) + ", " + vec3_literal(b) + ", " + vec3_literal(c) + ")";
}

// User text inside a `//` comment: printable ASCII without '\\' (a line continuation), so it
// cannot end the comment and become code, whatever the parser let through.
std::string comment_text(const std::string& text) {
  std::string out;
  for (char c : text) out += (c >= 0x20 && c < 0x7f && c != '\\') ? c : '?';
  return out;
}

// One constant table: `const TYPE NAME[N] = TYPE[](rows);`, each row keeping its origin.
struct Table {
  std::string type;
  std::string name;
  std::vector<SourceLine> rows;
};

// A table with one row per layout row: `text` prints the row, which keeps its object's origin.
template <typename Row, typename Text>
Table table_of(const char* type, const char* name, const std::vector<Row>& rows, Text text) {
  Table t{type, name, {}};
  for (const Row& r : rows) t.rows.push_back({text(r), r.loc});
  return t;
}

template <typename Row>
Table material_table(const char* name, const std::vector<Row>& rows) {
  return table_of("int", name, rows, [](const Row& r) { return std::to_string(r.material); });
}

class SceneBaker {
 public:
  SceneBaker(const Scene& scene, const SceneLayout& layout, const BakeOptions& options,
             BakedShader& out)
      : scene_(scene), layout_(layout), options_(options), out_(out) {}
  std::vector<SourceLine> generate();
  const FeatureSet& features() const { return features_; }
  // Why the scene cannot be baked as asked (empty: it can), and where.
  const std::string& error() const { return error_; }
  const SourceLoc& error_loc() const { return error_loc_; }
  int longest_table() const { return static_cast<int>(longest_table_); }

 private:
  void line(const std::string& text, const SourceLoc& loc) { lines_.push_back({text, loc}); }
  void emit_table(const Table& t);
  void choose_geometry();
  void emit_data_table(const Table& t);
  void finish_data_texture();
  void emit_table_tree(const Table& t, std::size_t lo, std::size_t hi, const std::string& indent);
  void emit_count(const char* name, std::size_t n);
  void emit_count(const char* name, std::size_t n, Feature feature);
  void emit_counts();
  std::vector<BvhPrimitive> bvh_primitives() const;
  int walk_orders() const;
  void choose_acceleration();
  int max_leaf() const { return data_mode_ ? kTextureLeaf : kCodeLeaf; }
  void reorder_for(BvhTree& tree, const std::vector<BvhPrimitive>& prims);
  double flat_key(const BvhPrimitive& p) const;
  void emit_hierarchy();
  void emit_spheres();
  void emit_surfaces();
  void emit_materials();
  void emit_lights_and_glow();
  void emit_settings();
  void emit_textures();
  void emit_color_mode();
  int texture_slot(int texture);
  SourceLoc scene_loc() const { return SourceLoc{scene_.file, 1, 0}; }
  // A defaulted setting was not written anywhere: its lines come from the scene file as a whole.
  SourceLoc or_scene(const SourceLoc& loc) const { return loc.file.empty() ? scene_loc() : loc; }

  const Scene& scene_;
  SceneLayout layout_;  // a copy: a BVH reorders its rows into leaf order
  const BakeOptions& options_;
  BakedShader& out_;
  FeatureSet features_;
  std::vector<SourceLine> lines_;
  std::optional<BvhTree> bvh_;
  std::vector<dvec4> bvh_keys_;     // per leaf: its objects' places in the flat loops' order
  std::vector<int> used_textures_;  // scene texture index per sampler slot
  std::size_t longest_table_ = 0;
  bool data_mode_ = false;       // the tables are rows of the data texture
  std::size_t data_texels_ = 0;  // texels the tables take so far
  std::size_t data_rows_line_ = 0;
  std::vector<float> data_;  // their numbers, four per texel
  std::string error_;
  SourceLoc error_loc_;
};

void SceneBaker::emit_table(const Table& t) {
  if (t.rows.empty()) return;
  longest_table_ = std::max(longest_table_, t.rows.size());
  if (data_mode_) return emit_data_table(t);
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

// "texture" moves every table into the data texture, and so does "auto" past kAutoCodeObjects
// bounded objects. The flat loops over 10^4 rows would be unusable, so the hierarchy comes
// with it.
void SceneBaker::choose_geometry() {
  const SceneLayout& l = layout_;
  const std::size_t bounded =
      l.spheres.size() + l.moving.size() + l.discs.size() + l.triangles.size() + l.tori.size();
  const Geometry mode = scene_.geometry.value;
  data_mode_ = mode == Geometry::Texture || (mode == Geometry::Auto && bounded > kAutoCodeObjects);
  const SourceLoc at = or_scene(scene_.geometry.loc);
  if (mode == Geometry::Code && bounded > kMaxCodeObjects) {
    error_loc_ = at;
    error_ = "\"geometry\": \"code\" with " + std::to_string(bounded) +
             " bounded objects, over the limit of " + std::to_string(kMaxCodeObjects) +
             " in code (\"auto\" or \"texture\" puts them in a data texture)";
    return;
  }
  if (!data_mode_) return;
  if (scene_.acceleration.value == Acceleration::None) {
    error_loc_ = or_scene(scene_.acceleration.loc);
    error_ = "geometry in a texture needs the BVH, and acceleration is \"none\" (" +
             std::to_string(bounded) + " bounded objects; up to " +
             std::to_string(kAutoCodeObjects) + " stay in the code)";
    return;
  }
  if (options_.mediump) {
    error_loc_ = at;
    error_ = "geometry in a texture needs highp to address it; a mediump variant cannot";
    return;
  }
  line("uniform sampler2D sb_data;", at);
  line("const float SB_DATA_W = " + std::to_string(kDataTextureWidth) + ".0;", at);
  data_rows_line_ = lines_.size();
  line("", at);  // SB_DATA_H, once the tables' size is known (finish_data_texture)
  line("vec4 sb_data_at(int i) {", at);
  line("  float f = float(i);", at);
  line("  float y = floor(f / SB_DATA_W);", at);
  line(
      "  return texture(sb_data, vec2((f - y * SB_DATA_W + 0.5) / SB_DATA_W, "
      "(y + 0.5) / SB_DATA_H));",
      at);
  line("}", at);
}

// NAME_at(i) reads the table's rows from the texture: one texel per row, three for a mat3.
void SceneBaker::emit_data_table(const Table& t) {
  const SourceLoc& at = t.rows.front().origin;
  const int texels = texels_per_row(t.type, t.name);
  const std::size_t numbers = numbers_per_row(t.type);
  const std::string base = std::to_string(data_texels_);
  const bool nodes = t.name == kNodeTable;
  for (const SourceLine& row : t.rows) {
    std::vector<float> v = literal_numbers(row.text);
    v.resize(numbers, 0.0f);
    if (nodes) {
      data_.insert(data_.end(), {v[0], v[1], v[2], v[6], v[3], v[4], v[5], v[7]});
    } else if (t.type == "mat3") {
      for (int c = 0; c < 3; ++c) {
        data_.insert(data_.end(), v.begin() + 3 * c, v.begin() + 3 * c + 3);
        data_.push_back(0.0f);
      }
    } else {
      v.resize(static_cast<std::size_t>(texels) * 4, 0.0f);
      data_.insert(data_.end(), v.begin(), v.end());
    }
  }
  data_texels_ += t.rows.size() * static_cast<std::size_t>(texels);
  const std::string head = t.type + " " + t.name + "_at(int i) { ";
  if (nodes) {
    line(head + "int k = " + base + " + 2 * i; vec4 a = sb_data_at(k), b = sb_data_at(k + 1); " +
             "return mat3(a.xyz, b.xyz, vec3(a.w, b.w, 0.0)); }",
         at);
  } else if (t.type == "mat3") {
    line(head + "int k = " + base + " + 3 * i; return mat3(sb_data_at(k).xyz, " +
             "sb_data_at(k + 1).xyz, sb_data_at(k + 2).xyz); }",
         at);
  } else if (t.type == "mat4") {
    line(head + "int k = " + base + " + 4 * i; return mat4(sb_data_at(k), sb_data_at(k + 1), " +
             "sb_data_at(k + 2), sb_data_at(k + 3)); }",
         at);
  } else {
    static const std::pair<const char*, const char*> kRead[] = {
        {"vec4", ""}, {"vec3", ".xyz"}, {"vec2", ".xy"}, {"float", ".x"}};
    std::string read = "int(sb_data_at(" + base + " + i).x)";  // int
    for (const auto& [type, swizzle] : kRead) {
      if (t.type == type) read = "sb_data_at(" + base + " + i)" + swizzle;
    }
    line(head + "return " + read + "; }", at);
  }
}

// The texture's size (rows: a power of two, so that every coordinate is exact) and its sampler.
void SceneBaker::finish_data_texture() {
  if (!data_mode_ || !error_.empty()) return;
  const std::size_t w = kDataTextureWidth;
  std::size_t rows = 1;
  while (rows * w < data_texels_) rows *= 2;
  if (rows > static_cast<std::size_t>(kMaxDataTextureRows)) {
    error_loc_ = or_scene(scene_.geometry.loc);
    error_ = "the scene's tables need " + std::to_string(data_texels_) +
             " texels, more than the data texture's " + std::to_string(w) + "x" +
             std::to_string(kMaxDataTextureRows);
    return;
  }
  lines_[data_rows_line_].text = "const float SB_DATA_H = " + std::to_string(rows) + ".0;";
  DataTexture& d = out_.data;
  d.uniform = "sb_data";
  d.unit = static_cast<int>(out_.samplers.size());
  d.width = static_cast<int>(w);
  d.height = static_cast<int>(rows);
  d.rgba = std::move(data_);
  d.rgba.resize(w * rows * 4, 0.0f);
  out_.uniforms.push_back({d.uniform, "sampler2D", "data"});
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

void SceneBaker::emit_count(const char* name, std::size_t n) {
  if (n > 0) line("const int " + std::string(name) + " = " + std::to_string(n) + ";", scene_loc());
}

void SceneBaker::emit_count(const char* name, std::size_t n, Feature feature) {
  features_.set(feature, n > 0);
  emit_count(name, n);
}

void SceneBaker::emit_counts() {
  const SceneLayout& l = layout_;
  // Shadow loops stop at the casters (the emissives come after them in each table).
  bool shadows = features_.has(Feature::kShadows);
  emit_count("SB_NUM_SPHERES", l.spheres.size(), Feature::kSpheres);
  emit_count("SB_NUM_SPHERE_CASTERS", shadows ? l.sphere_casters : 0, Feature::kSphereCasters);
  if (options_.table_functions && !bvh_) {
    auto groups = [](std::size_t n) { return (n + kSphereGroup - 1) / kSphereGroup; };
    emit_count("SB_NUM_SPHERE_GROUPS", groups(l.spheres.size()), Feature::kGroupedSpheres);
    // The shadow loop is there when SB_HAS_SPHERE_CASTERS is: no flag of its own.
    emit_count("SB_NUM_SPHERE_CASTER_GROUPS", shadows ? groups(l.sphere_casters) : 0);
  }
  emit_count("SB_NUM_MOVING", l.moving.size(), Feature::kMoving);
  emit_count("SB_NUM_MOVING_CASTERS", shadows ? l.moving_casters : 0, Feature::kMovingCasters);
  emit_count("SB_NUM_PLANES", l.planes.size(), Feature::kPlanes);
  emit_count("SB_NUM_DISCS", l.discs.size(), Feature::kDiscs);
  emit_count("SB_NUM_TRIANGLES", l.triangles.size(), Feature::kTriangles);
  emit_count("SB_NUM_TORI", l.tori.size(), Feature::kTorus);
}

// The leaf kinds of shaders_src/bvh.glsl (SB_BVH_SPHERE ...): one per table, the emissive
// spheres apart because they cast no shadow.
enum BvhKind { kSphere = 1, kEmissiveSphere, kMoving, kEmissiveMoving, kDisc, kTriangle };

// Every bounded object but the tori, in the flat loops' order, so a primitive's index is its
// tie-break key. Tori stay a flat loop beside the walk, as planes do (shaders_src/bvh.glsl).
std::vector<BvhPrimitive> SceneBaker::bvh_primitives() const {
  const SceneLayout& l = layout_;
  std::vector<BvhPrimitive> prims;
  auto add = [&](const Aabb& box, int kind, std::size_t row) {
    prims.push_back({conservative_float_box(box), kind, static_cast<int>(row)});
  };
  for (std::size_t i = 0; i < l.spheres.size(); ++i) {
    const dvec4& s = l.spheres[i].sphere;
    add(sphere_bounds(dvec3(s), s.w), i < l.sphere_casters ? kSphere : kEmissiveSphere, i);
  }
  for (std::size_t i = 0; i < l.moving.size(); ++i) {
    const MovingSphereRow& m = l.moving[i];
    Motion path;
    path.base = dvec3(m.base);
    path.u = dvec3(m.u);
    path.v = dvec3(m.v);
    add(moving_sphere_bounds(path, m.base.w), i < l.moving_casters ? kMoving : kEmissiveMoving, i);
  }
  for (std::size_t i = 0; i < l.discs.size(); ++i) {
    const DiscRow& d = l.discs[i];
    add(disc_bounds(dvec3(d.disc), d.normal, d.disc.w), kDisc, i);
  }
  for (std::size_t i = 0; i < l.triangles.size(); ++i) {
    const TriangleRow& t = l.triangles[i];
    add(triangle_bounds({t.v0, t.v0 + t.e1, t.v0 + t.e2}), kTriangle, i);
  }
  return prims;
}

// Where the flat loops meet an object: spheres, moving spheres, planes, discs, triangles, tori.
double SceneBaker::flat_key(const BvhPrimitive& p) const {
  const SceneLayout& l = layout_;
  std::size_t base = 0;
  switch (p.kind) {
    case kTriangle:
      base += l.discs.size();
      [[fallthrough]];
    case kDisc:
      base += l.planes.size() + l.moving.size();
      [[fallthrough]];
    case kMoving:
    case kEmissiveMoving:
      base += l.spheres.size();
      break;
    default:
      break;
  }
  return static_cast<double>(base + p.row);
}

// How many walk orders the nodes are stored in (bvh.h, kBvhWalkOrders): six in a data texture,
// unless the copies would fill it past half its limit; one in constants, where the copies cost
// more first-frame time than they save frame time (bench/results/bvh.md).
int SceneBaker::walk_orders() const {
  if (!data_mode_) return 1;
  const std::size_t texels =
      bvh_->nodes.size() * kBvhWalkOrders * texels_per_row("mat3", kNodeTable);
  const std::size_t limit = static_cast<std::size_t>(kDataTextureWidth) * kMaxDataTextureRows;
  return texels > limit / 2 ? 1 : kBvhWalkOrders;
}

void SceneBaker::emit_hierarchy() {
  if (!bvh_) return;
  const SourceLoc at = or_scene(scene_.acceleration.loc);
  line("const int SB_BVH_NODES = " + std::to_string(bvh_->nodes.size()) + ";", at);
  line("const int SB_BVH_MAX_LEAF = " + std::to_string(max_leaf()) + ";", at);
  const SceneLayout& l = layout_;
  line("const int SB_BVH_PLANE_KEY = " + std::to_string(l.spheres.size() + l.moving.size()) + ";",
       at);
  line("const int SB_BVH_TORUS_KEY = " +
           std::to_string(l.spheres.size() + l.moving.size() + l.planes.size() + l.discs.size() +
                          l.triangles.size()) +
           ";",
       at);
  // A leaf's row in sb_bvh_keys: its place among the leaves of the tree's own order.
  std::vector<int> leaf_of(bvh_->nodes.size(), 0);
  for (std::size_t i = 0, leaf = 0; i < bvh_->nodes.size(); ++i) {
    if (bvh_->nodes[i].count > 0) leaf_of[i] = static_cast<int>(leaf++);
  }
  const int orders = walk_orders();
  Table nodes{"mat3", kNodeTable, {}}, keys{"vec4", "sb_bvh_keys", {}};
  for (int order = 0; order < orders; ++order) {
    std::vector<int> original(bvh_->nodes.size());
    for (std::size_t i = 0; i < original.size(); ++i) original[i] = static_cast<int>(i);
    std::vector<BvhNode> threaded =
        orders == 1 ? bvh_->nodes : bvh_walk_order(*bvh_, order, &original);
    for (std::size_t i = 0; i < threaded.size(); ++i) {
      const BvhNode& n = threaded[i];
      // A leaf's skip is always the next node, so its slot holds the leaf's first row.
      int code = n.count == 0 ? 0 : n.count + 8 * n.kind + 64 * leaf_of[original[i]];
      int link = n.count == 0 ? n.skip : n.first;
      nodes.rows.push_back({"mat3(" + vec3_literal(n.box.lo) + ", " + vec3_literal(n.box.hi) +
                                ", vec3(" + std::to_string(link) + ".0, " + std::to_string(code) +
                                ".0, 0.0))",
                            at});
    }
  }
  for (const dvec4& k : bvh_keys_) keys.rows.push_back({vec4_literal(k), at});
  emit_table(nodes);
  emit_table(keys);
}

// Relative cost of one intersection test per leaf kind (a sphere test is 1). SIMD rasterisers
// (llvmpipe, SwiftShader) run every kind's branch of a leaf test for every leaf a ray
// reaches, so a leaf costs the sum over the kinds in the hierarchy; the flat loops pay each
// object's own test. (The torus, 16 spheres' worth, stays out of the hierarchy.)
double kind_cost(int kind) {
  return kind == kTriangle ? 1.5 : 1.0;
}

// "auto" takes the hierarchy where its expected cost per ray (SAH) is well below the flat
// loops' (bvh_pays_off); "bvh" and "none" force the choice.
void SceneBaker::choose_acceleration() {
  std::vector<BvhPrimitive> prims = bvh_primitives();
  Acceleration mode = scene_.acceleration.value;
  if (mode != Acceleration::None && !prims.empty()) {
    double flat_cost = 0.0;
    std::vector<bool> present(kTriangle + 1, false);
    BvhOptions options;
    options.max_leaf = max_leaf();
    options.primitive_cost = 0.0;
    for (const BvhPrimitive& p : prims) {
      flat_cost += kind_cost(p.kind);
      if (!present[p.kind]) options.primitive_cost += kind_cost(p.kind);
      present[p.kind] = true;
    }
    BvhTree tree = build_bvh(prims, options);
    // The SAH weighs boxes as if rays came from outside the root box. From a camera inside it
    // (pro) most rays start among the objects, and the BVH is slower than the flat loops
    // (bench/results/bvh.md, "What it says"), so "auto" keeps such scenes flat.
    const bool camera_inside =
        tree.nodes[0].box.contains(Aabb{scene_.camera.position, scene_.camera.position});
    if (mode == Acceleration::Bvh || data_mode_ ||
        (!camera_inside && bvh_pays_off(tree, prims.size(), flat_cost))) {
      reorder_for(tree, prims);
      bvh_ = std::move(tree);
    }
  }
  features_.set(Feature::kBvh, bvh_.has_value());
  features_.set(Feature::kBvhOrdered, bvh_ && walk_orders() > 1);
  out_.acceleration = bvh_ ? "bvh" : "flat";
  out_.bvh_nodes = bvh_ ? static_cast<int>(bvh_->nodes.size()) : 0;
}

// The tables are rewritten in leaf order, so that a leaf's objects are consecutive rows of
// their table; a leaf's `first` becomes its first row there. (The glow rows stay as they are:
// they are their own table.)
void SceneBaker::reorder_for(BvhTree& tree, const std::vector<BvhPrimitive>& prims) {
  SceneLayout& l = layout_;
  SceneLayout sorted;
  auto append = [&](const BvhPrimitive& p) -> std::size_t {
    auto take = [&](auto& to, const auto& from) {
      to.push_back(from[p.row]);
      return to.size() - 1;
    };
    switch (p.kind) {
      case kSphere:
      case kEmissiveSphere:
        return take(sorted.spheres, l.spheres);
      case kMoving:
      case kEmissiveMoving:
        return take(sorted.moving, l.moving);
      case kDisc:
        return take(sorted.discs, l.discs);
      default:
        return take(sorted.triangles, l.triangles);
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
  l.spheres = std::move(sorted.spheres);
  l.moving = std::move(sorted.moving);
  l.discs = std::move(sorted.discs);
  l.triangles = std::move(sorted.triangles);
}

void SceneBaker::emit_spheres() {
  const bool surface = surface_spheres(layout_);
  features_.set(Feature::kSurfaceSpheres, surface);
  Table sphere = table_of("vec4", "sb_sphere", layout_.spheres, [surface](const SphereRow& r) {
    return vec4_literal(surface ? sphere_surface_row(r.sphere) : r.sphere);
  });
  // Where the tables are functions, the spheres are also read four rows per lookup.
  Table sphere_group{"mat4", "sb_sphere_group", {}};
  if (features_.has(Feature::kGroupedSpheres)) {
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
  using M = MovingSphereRow;
  for (const Table& t : {
           sphere,
           sphere_group,
           material_table("sb_sphere_mat", layout_.spheres),
           table_of("vec4", "sb_moving_base", layout_.moving,
                    [](const M& r) { return vec4_literal(r.base); }),
           table_of("vec4", "sb_moving_u", layout_.moving,
                    [](const M& r) { return vec4_literal(r.u); }),
           table_of("vec4", "sb_moving_v", layout_.moving,
                    [](const M& r) { return vec4_literal(r.v); }),
           material_table("sb_moving_mat", layout_.moving),
       }) {
    emit_table(t);
  }
}

void SceneBaker::emit_surfaces() {
  const SceneLayout& l = layout_;
  auto radii = [](const TorusRow& r) {
    return "vec2(" + glsl_float(r.radii.x) + ", " + glsl_float(r.radii.y) + ")";
  };
  for (const Table& t : {
           table_of("vec4", "sb_plane", l.planes,
                    [](const PlaneRow& r) { return vec4_literal(r.plane); }),
           table_of("vec4", "sb_plane_u", l.planes,
                    [](const PlaneRow& r) { return vec4_literal(r.u); }),
           table_of("vec4", "sb_plane_v", l.planes,
                    [](const PlaneRow& r) { return vec4_literal(r.v); }),
           material_table("sb_plane_mat", l.planes),
           table_of("vec4", "sb_disc", l.discs,
                    [](const DiscRow& r) { return vec4_literal(r.disc); }),
           table_of("vec3", "sb_disc_n", l.discs,
                    [](const DiscRow& r) { return vec3_literal(r.normal); }),
           material_table("sb_disc_mat", l.discs),
           // A triangle is one row, mat3(v0, e1, e2): one lookup per triangle.
           table_of("mat3", "sb_tri", l.triangles,
                    [](const TriangleRow& r) { return mat3_literal(r.v0, r.e1, r.e2); }),
           material_table("sb_tri_mat", l.triangles),
           table_of("vec3", "sb_torus_centre", l.tori,
                    [](const TorusRow& r) { return vec3_literal(r.centre); }),
           table_of(
               "mat3", "sb_torus_frame", l.tori,
               [](const TorusRow& r) { return mat3_literal(r.frame[0], r.frame[1], r.frame[2]); }),
           table_of("vec2", "sb_torus_radii", l.tori, radii),
           material_table("sb_torus_mat", l.tori),
       }) {
    emit_table(t);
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
  bool normal_maps = features_.has(Feature::kNormalMapsOn);
  bool any_normal_map = false;
  Table albedo{"vec4", "sb_mat_albedo", {}}, spec{"vec4", "sb_mat_spec", {}},
      n{"vec4", "sb_mat_n", {}}, k{"vec4", "sb_mat_k", {}};
  for (const auto& m : scene_.materials) {
    int tex = texture_slot(m.texture);
    int nmap = normal_maps ? texture_slot(m.normal_map) : -1;
    any_normal_map = any_normal_map || nmap >= 0;
    albedo.rows.push_back({vec4_literal(m.color, static_cast<double>(m.kind)), m.loc});
    spec.rows.push_back({"vec4(" + glsl_float(m.specular) + ", " + glsl_float(m.shininess) + ", " +
                             glsl_float(m.ior) + ", 0.0)",
                         m.loc});
    n.rows.push_back({vec4_literal(m.n, tex), m.loc});
    k.rows.push_back({vec4_literal(m.k, nmap), m.loc});
  }
  features_.set(Feature::kGlass, uses_material(scene_, MaterialKind::Glass));
  features_.set(Feature::kMetal, uses_material(scene_, MaterialKind::Metal));
  features_.set(Feature::kNormalMaps, any_normal_map);
  features_.set(Feature::kTextures, !used_textures_.empty());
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
  for (const GlowRow& g : layout_.glows) {
    gs.rows.push_back({vec4_literal(g.sphere), g.sphere_loc});
    gc.rows.push_back({vec4_literal(g.color), g.color_loc});
  }
  emit_count("SB_NUM_GLOWS", gs.rows.size(), Feature::kGlow);
  emit_table(gs);
  emit_table(gc);
}

void SceneBaker::emit_settings() {
  const Settings& s = scene_.settings;
  auto boolean = [&](const Setting<bool>& setting, sbrt::Setting which, Feature feature) {
    const std::string name = sbrt::setting_uniform(which);
    features_.set(feature, setting.live || setting.value);
    if (setting.live) {
      line("uniform int " + name + ";  // 0 or 1", or_scene(setting.loc));
      out_.live_settings.push_back(name);
      out_.uniforms.push_back({name, "int", "setting"});
    } else if (setting.value) {
      line("const bool " + name + " = true;", or_scene(setting.loc));
    }
  };
  boolean(s.shadows, sbrt::Setting::kShadows, Feature::kShadows);
  boolean(s.glow, sbrt::Setting::kGlow, Feature::kGlowOn);
  boolean(s.normal_maps, sbrt::Setting::kNormalMaps, Feature::kNormalMapsOn);
  out_.max_depth = layout_.max_depth;
  const std::string depth = sbrt::setting_uniform(sbrt::Setting::kDepth);
  if (s.max_depth.live) {
    line("uniform int " + depth + ";", or_scene(s.max_depth.loc));
    out_.live_settings.push_back(depth);
    out_.uniforms.push_back({depth, "int", "setting"});
  } else {
    line("const int " + depth + " = " + std::to_string(s.max_depth.value) + ";",
         or_scene(s.max_depth.loc));
  }
  line("const int SB_MAX_DEPTH = " + std::to_string(layout_.max_depth) + ";",
       or_scene(s.max_depth.loc));
  line("const int SB_STACK_SIZE = " + std::to_string(layout_.stack_size) + ";",
       or_scene(s.max_depth.loc));
}

void SceneBaker::emit_textures() {
  std::size_t material_slots = used_textures_.size();
  int sky_slot = texture_slot(scene_.sky.texture);
  features_.set(Feature::kSkyTexture, sky_slot >= 0);
  features_.set(Feature::kMediump, options_.mediump);
  features_.set(Feature::kDiscardNan, options_.discard_nan);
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
  if (!features_.has(Feature::kTextures)) return;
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
  // A colour mode's name in lower case is its swizzle (BRB: c.brb).
  auto swizzle = [](std::size_t i) {
    std::string text(sbrt::kColorModeNames[i]);
    for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return text;
  };
  auto mode = scene_.settings.color_mode;
  mode.loc = or_scene(mode.loc);
  if (!mode.live) {
    line(std::string("vec3 sb_apply_color_mode(vec3 c) { return c.") +
             swizzle(static_cast<std::size_t>(mode.value)) + "; }",
         mode.loc);
    return;
  }
  const std::string uniform = sbrt::setting_uniform(sbrt::Setting::kColorMode);
  line("uniform int " + uniform + ";", mode.loc);
  out_.live_settings.push_back(uniform);
  out_.uniforms.push_back({uniform, "int", "setting"});
  line("vec3 sb_apply_color_mode(vec3 c) {", mode.loc);
  line("  vec3 r = c;", mode.loc);
  for (std::size_t i = 1; i < sbrt::kColorModeNames.size(); ++i) {
    line("  if (" + uniform + " == " + std::to_string(i) + ") r = c." + swizzle(i) + ";", mode.loc);
  }
  line("  return r;", mode.loc);
  line("}", mode.loc);
}

std::vector<SourceLine> SceneBaker::generate() {
  SourceLoc at = scene_loc();
  line("// Scene \"" + comment_text(scene_.name) + "\", baked by shaderbake " +
           std::string(kVersion) + ".",
       at);
  // The compile stage defines SB_UNROLL for targets that need the scene loops unrolled.
  line("#ifndef SB_UNROLL", at);
  line("#define SB_UNROLL", at);
  line("#endif", at);
  // Loops over the scene's tables: unrolled with the others unless the tables are functions.
  line(options_.table_functions ? "#define SB_SCENE_LOOP" : "#define SB_SCENE_LOOP SB_UNROLL", at);
  line("uniform vec3 u_eye;", scene_.camera.loc);
  out_.uniforms.push_back({"u_eye", "vec3", "camera"});
  emit_settings();
  choose_geometry();
  choose_acceleration();
  emit_counts();
  if (features_.has(Feature::kMoving)) {
    line("uniform float u_time;", at);
    out_.uniforms.push_back({"u_time", "float", "time"});
  }
  emit_spheres();
  emit_surfaces();
  emit_hierarchy();
  emit_materials();
  emit_lights_and_glow();
  emit_textures();
  emit_color_mode();
  finish_data_texture();
  return lines_;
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
  const SceneLayout layout = layout_scene(scene);
  SceneBaker baker(scene, layout, options, out);
  std::vector<SourceLine> generated = baker.generate();
  if (!baker.error().empty()) {
    diags.error(baker.error_loc(), baker.error());
    return std::nullopt;
  }
  out.features = baker.features();
  out.trace_steps = layout.trace_steps;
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
  const FeatureFlags flags = out.features.flags();
  auto frag = preprocess(options.shader_dir / "tracer.frag", flags, vi, diags);
  auto vert = preprocess(options.shader_dir / "quad.vert", flags, vi, diags);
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
