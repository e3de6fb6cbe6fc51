// The baker's own header (private to tool/pipeline): the class that writes a scene's GLSL
// lines, shared by its rooms. bake.cpp runs it (generate, the materials, lights, textures and
// settings); bake_tables.cpp writes the constant tables and their accessors; bake_data.cpp
// moves the tables into the data texture; bake_bvh.cpp builds the hierarchy and its leaves.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/baked.h"
#include "scene/bvh.h"
#include "scene/scene.h"
#include "scene/scene_layout.h"

namespace sb {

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

// The BVH's node table: mat3(box min, box max, vec3(skip or first row, leaf code, 0)), whose
// last column's z is always 0, so that a node takes two texels in the data texture (its
// third column in their w), not three: one texture read less per node the walk visits.
inline constexpr const char* kNodeTable = "sb_bvh_node";

// Texels per row of a table in the data texture (bake_data.cpp).
int texels_per_row(const std::string& type, const std::string& name = "");

// GLSL literals of the baker's numbers (glsl_float's shortest round-trip text).
std::string vec3_literal(const glm::dvec3& v);
std::string vec4_literal(const glm::dvec3& v, double w);
std::string vec4_literal(const glm::dvec4& v);
std::string mat3_literal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// User text inside a `//` comment: printable ASCII without '\\' (a line continuation), so it
// cannot end the comment and become code, whatever the parser let through.
std::string comment_text(const std::string& text);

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
  // bake_tables.cpp
  void emit_table(const Table& t);
  void emit_table_tree(const Table& t, std::size_t lo, std::size_t hi, const std::string& indent,
                       bool structured);
  void emit_count(const char* name, std::size_t n);
  void emit_count(const char* name, std::size_t n, Feature feature);
  void emit_counts();
  void emit_spheres();
  void emit_surfaces();
  // bake_data.cpp
  void choose_geometry();
  void emit_data_table(const Table& t);
  void finish_data_texture();
  // bake_bvh.cpp
  std::vector<BvhPrimitive> bvh_primitives() const;
  int walk_orders() const;
  void choose_acceleration();
  int max_leaf() const { return data_mode_ ? kTextureLeaf : kCodeLeaf; }
  void reorder_for(BvhTree& tree, const std::vector<BvhPrimitive>& prims);
  double flat_key(const BvhPrimitive& p) const;
  void emit_hierarchy();
  // bake.cpp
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
  std::vector<glm::dvec4> bvh_keys_;  // per leaf: its objects' places in the flat loops' order
  std::vector<int> used_textures_;    // scene texture index per sampler slot
  std::size_t longest_table_ = 0;
  bool data_mode_ = false;       // the tables are rows of the data texture
  std::size_t data_texels_ = 0;  // texels the tables take so far
  std::size_t data_rows_line_ = 0;
  std::vector<float> data_;  // their numbers, four per texel
  std::string error_;
  SourceLoc error_loc_;
};

}  // namespace sb
