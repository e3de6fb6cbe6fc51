#include "pipeline/primitives.h"

#include <cctype>
#include <stdexcept>

namespace sb {

const std::array<PrimitiveInfo, kPrimitiveCount>& primitive_table() {
  using F = Feature;
  using O = ObjectType;
  // Tori stay a flat loop beside the walk, as planes do (shaders_src/bvh.glsl): a SIMD
  // rasteriser would run their quartic in every leaf.
  // clang-format off
  static const std::array<PrimitiveInfo, kPrimitiveCount> kTable = {{
      // primitive, name, object types, count, feature, casters' count, casters' feature,
      // bounded, BVH kind, emissive BVH kind, cost
      {Primitive::kSphere, "sphere", {O::Sphere}, "SB_NUM_SPHERES", F::kSpheres,
       "SB_NUM_SPHERE_CASTERS", F::kSphereCasters, true,
       "SB_BVH_SPHERE", "SB_BVH_EMISSIVE_SPHERE", 1.0},
      {Primitive::kMoving, "moving sphere", {O::Sphere}, "SB_NUM_MOVING", F::kMoving,
       "SB_NUM_MOVING_CASTERS", F::kMovingCasters, true,
       "SB_BVH_MOVING", "SB_BVH_EMISSIVE_MOVING", 1.0},
      {Primitive::kPlane, "plane", {O::Plane}, "SB_NUM_PLANES", F::kPlanes,
       nullptr, F::kPlanes, false, nullptr, nullptr, 1.0},
      {Primitive::kDisc, "disc", {O::Disc}, "SB_NUM_DISCS", F::kDiscs,
       nullptr, F::kDiscs, true, "SB_BVH_DISC", nullptr, 1.0},
      {Primitive::kTriangle, "triangle", {O::Triangle, O::Box}, "SB_NUM_TRIANGLES", F::kTriangles,
       nullptr, F::kTriangles, true, "SB_BVH_TRIANGLE", nullptr, 1.5},
      {Primitive::kTorus, "torus", {O::Torus}, "SB_NUM_TORI", F::kTorus,
       nullptr, F::kTorus, true, nullptr, nullptr, 16.0},
  }};
  // clang-format on
  return kTable;
}

const PrimitiveInfo& primitive_info(Primitive p) {
  return primitive_table()[static_cast<std::size_t>(p)];
}

std::size_t layout_rows(const SceneLayout& l, Primitive p) {
  switch (p) {
    case Primitive::kSphere:
      return l.spheres.size();
    case Primitive::kMoving:
      return l.moving.size();
    case Primitive::kPlane:
      return l.planes.size();
    case Primitive::kDisc:
      return l.discs.size();
    case Primitive::kTriangle:
      return l.triangles.size();
    case Primitive::kTorus:
      return l.tori.size();
  }
  return 0;
}

std::size_t layout_casters(const SceneLayout& l, Primitive p) {
  if (p == Primitive::kSphere) return l.sphere_casters;
  if (p == Primitive::kMoving) return l.moving_casters;
  return layout_rows(l, p);
}

std::size_t flat_base(const SceneLayout& l, Primitive p) {
  std::size_t base = 0;
  for (const PrimitiveInfo& info : primitive_table()) {
    if (info.primitive == p) break;
    base += layout_rows(l, info.primitive);
  }
  return base;
}

int bvh_kind(Primitive p, bool emissive) {
  int kind = 0;
  for (const PrimitiveInfo& info : primitive_table()) {
    for (const char* name : {info.bvh_kind, info.bvh_emissive_kind}) {
      if (name == nullptr) continue;
      ++kind;
      if (info.primitive == p && (name == info.bvh_kind) != emissive) return kind;
    }
    // Rows without an emissive kind of their own are all of the casters' kind.
    if (info.primitive == p && info.bvh_kind != nullptr) return kind;
  }
  return 0;
}

int bvh_kind_count() {
  int n = 0;
  for (const PrimitiveInfo& info : primitive_table()) {
    n += (info.bvh_kind != nullptr) + (info.bvh_emissive_kind != nullptr);
  }
  return n;
}

Primitive bvh_kind_primitive(int kind) {
  for (const PrimitiveInfo& info : primitive_table()) {
    if (bvh_kind(info.primitive, false) == kind || bvh_kind(info.primitive, true) == kind) {
      return info.primitive;
    }
  }
  throw std::logic_error("no primitive has BVH kind " + std::to_string(kind));
}

std::vector<std::string> bvh_kind_lines() {
  std::vector<std::string> out;
  for (const PrimitiveInfo& info : primitive_table()) {
    if (info.bvh_kind) {
      out.push_back("const int " + std::string(info.bvh_kind) + " = " +
                    std::to_string(bvh_kind(info.primitive, false)) + ";");
    }
    if (info.bvh_emissive_kind) {
      out.push_back("const int " + std::string(info.bvh_emissive_kind) + " = " +
                    std::to_string(bvh_kind(info.primitive, true)) + ";");
    }
  }
  return out;
}

namespace {

Aabb row_bounds(const SphereRow& s) {
  return sphere_bounds(glm::dvec3(s.sphere), s.sphere.w);
}

Aabb row_bounds(const MovingSphereRow& m) {
  Motion path;
  path.base = glm::dvec3(m.base);
  path.u = glm::dvec3(m.u);
  path.v = glm::dvec3(m.v);
  return moving_sphere_bounds(path, m.base.w);
}

Aabb row_bounds(const DiscRow& d) {
  return disc_bounds(glm::dvec3(d.disc), d.normal, d.disc.w);
}

Aabb row_bounds(const TriangleRow& t) {
  return triangle_bounds({t.v0, t.v0 + t.e1, t.v0 + t.e2});
}

template <typename Row>
std::vector<BvhPrimitive> bvh_rows_of(const std::vector<Row>& rows, std::size_t casters,
                                      Primitive p) {
  std::vector<BvhPrimitive> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out.push_back({conservative_float_box(row_bounds(rows[i])), bvh_kind(p, i >= casters),
                   static_cast<int>(i)});
  }
  return out;
}

// Calls f(rows of `from`, rows of `to`) with the two layouts' tables of a BVH primitive.
template <typename From, typename To, typename F>
void with_bvh_tables(From& from, To& to, Primitive p, F f) {
  switch (p) {
    case Primitive::kSphere:
      return f(from.spheres, to.spheres);
    case Primitive::kMoving:
      return f(from.moving, to.moving);
    case Primitive::kDisc:
      return f(from.discs, to.discs);
    case Primitive::kTriangle:
      return f(from.triangles, to.triangles);
    default:
      throw std::logic_error(std::string(primitive_info(p).name) + " is not in the BVH");
  }
}

}  // namespace

std::vector<BvhPrimitive> bvh_rows(const SceneLayout& l, Primitive p) {
  if (!primitive_info(p).bvh_kind) return {};
  std::vector<BvhPrimitive> out;
  with_bvh_tables(l, l, p, [&](const auto& rows, const auto&) {
    out = bvh_rows_of(rows, layout_casters(l, p), p);
  });
  return out;
}

std::size_t move_row(const SceneLayout& from, SceneLayout& to, Primitive p, std::size_t row) {
  std::size_t at = 0;
  with_bvh_tables(from, to, p, [&](const auto& src, auto& dst) {
    dst.push_back(src[row]);
    at = dst.size() - 1;
  });
  return at;
}

void take_bvh_tables(SceneLayout& to, SceneLayout& from) {
  for (const PrimitiveInfo& info : primitive_table()) {
    if (!info.bvh_kind) continue;
    with_bvh_tables(from, to, info.primitive, [](auto& src, auto& dst) { dst = std::move(src); });
  }
}

std::vector<std::string> material_kind_lines() {
  std::vector<std::string> out;
  for (int k = 0; k < kMaterialKindCount; ++k) {
    std::string name(material_kind_name(static_cast<MaterialKind>(k)));
    for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    out.push_back("const float SB_KIND_" + name + " = " + std::to_string(k) + ".0;");
  }
  return out;
}

}  // namespace sb
