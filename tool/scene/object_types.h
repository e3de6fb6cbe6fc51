// The scene file's object types and material kinds, each in one table (defined in scene.cpp,
// beside the parsers). What an object type becomes in the shader (its tables, feature flag and
// BVH leaf kind) is pipeline/primitives.h's table, keyed by these types.
#pragma once

#include <vector>

namespace sb {

enum class ObjectType;  // scene.h
class ObjectReader;     // scene.cpp: one object's node, the reader and the Object it fills

// One row per "type" of the scene file's objects; parse_object dispatches through it.
struct ObjectTypeInfo {
  ObjectType type;
  const char* json;                     // the scene file's "type": "sphere"
  void (*parse)(ObjectReader& fields);  // reads the type's fields (not "type", "material")
};
const std::vector<ObjectTypeInfo>& object_types();

// scene.h's MaterialKind values are 0 .. kMaterialKindCount - 1, named by material_kind_name();
// the numbers are the shader's (the w of sb_mat_albedo), which the baker emits as the
// SB_KIND_* constants of shaders_src/common.glsl (a static_assert in scene.cpp keeps the count).
constexpr int kMaterialKindCount = 5;

}  // namespace sb
