// The primitives as the shader sees them, in one table: one row per table kind of the scene
// layout, in the flat loops' order (shaders_src/scene.glsl), which is also the order of the
// tie-break keys. A row names the scene file's object types it comes from (object_types.h's
// object_types(), which parses them), its count constant, its feature flag and its BVH leaf
// kinds. The leaf kinds' numbers are the rows' order; the baker emits them as the GLSL
// constants shaders_src/bvh.glsl tests (`#include "sb:bvh_kinds"`), so no copy is kept by hand.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/features.h"
#include "scene/bvh.h"
#include "scene/object_types.h"
#include "scene/scene.h"
#include "scene/scene_layout.h"

namespace sb {

enum class Primitive { kSphere, kMoving, kPlane, kDisc, kTriangle, kTorus };

struct PrimitiveInfo {
  Primitive primitive;
  const char* name;                 // "moving sphere"
  std::vector<ObjectType> objects;  // the scene file's object types whose rows these are
  const char* count;                // the count constant: "SB_NUM_MOVING"
  Feature feature;                  // on when the scene has a row (SB_HAS_MOVING)
  const char* caster_count;         // the casters' count ("SB_NUM_MOVING_CASTERS"), or nullptr
  Feature caster_feature;           // on when that count is (used only with caster_count)
  bool bounded;                     // has a box: counts toward "geometry"'s threshold
  // The BVH leaf kinds' GLSL names, the casters' and the emissives' (a kind of its own where the
  // shadow walk must skip them), nullptr when the rows stay out of the hierarchy.
  const char* bvh_kind;
  const char* bvh_emissive_kind;
  // One intersection test's cost relative to a sphere's. SIMD rasterisers (llvmpipe,
  // SwiftShader) run every kind's branch of a leaf test for every leaf a ray reaches, so a
  // leaf costs the sum over the kinds in the hierarchy; the flat loops pay each object's own.
  double cost;
};

constexpr std::size_t kPrimitiveCount = static_cast<std::size_t>(Primitive::kTorus) + 1;

// Every primitive, in enum order (the flat loops' order).
const std::array<PrimitiveInfo, kPrimitiveCount>& primitive_table();
const PrimitiveInfo& primitive_info(Primitive p);

// The layout's rows of a primitive, and how many of them cast shadows (the casters come first).
std::size_t layout_rows(const SceneLayout& layout, Primitive p);
std::size_t layout_casters(const SceneLayout& layout, Primitive p);
// Where the flat loops meet the primitive's first row: the rows of every primitive before it.
std::size_t flat_base(const SceneLayout& layout, Primitive p);

// The BVH leaf kind of a primitive's caster or emissive rows (1, 2, ...: numbered in table
// order, 0 is never a kind), 0 when it is not in the hierarchy; and the primitive of a kind.
int bvh_kind(Primitive p, bool emissive);
Primitive bvh_kind_primitive(int kind);
int bvh_kind_count();  // the largest kind
// `const int SB_BVH_SPHERE = 1;` ...: every kind, as shaders_src/bvh.glsl reads them.
std::vector<std::string> bvh_kind_lines();

// The primitive's rows as BVH primitives (box, kind, row), in row order; none when it is not
// in the hierarchy.
std::vector<BvhPrimitive> bvh_rows(const SceneLayout& layout, Primitive p);

// Moves row `row` of primitive p's table in `from` to the end of the same table in `to`;
// returns its new row.
std::size_t move_row(const SceneLayout& from, SceneLayout& to, Primitive p, std::size_t row);
// Every BVH primitive's table of `from` replaces the same table of `to`.
void take_bvh_tables(SceneLayout& to, SceneLayout& from);

// The material kinds, `const float SB_KIND_DIFFUSE = 0.0;` ...: as shaders_src/common.glsl
// reads them (`#include "sb:material_kinds"`), from scene.h's MaterialKind.
std::vector<std::string> material_kind_lines();

}  // namespace sb
