// The hierarchy: the bounded rows as BVH primitives, whether it pays off, the tables rewritten
// in leaf order, and the node and key tables with their leaf codes (shaders_src/bvh.glsl).
#include <string>

#include "core/limits.h"
#include "pipeline/scene_baker.h"

namespace sb {

using glm::dvec3;
using glm::dvec4;

namespace {

// The leaf kinds of shaders_src/bvh.glsl (SB_BVH_SPHERE ...): one per table, the emissive
// spheres apart because they cast no shadow.
enum BvhKind { kSphere = 1, kEmissiveSphere, kMoving, kEmissiveMoving, kDisc, kTriangle };

// Relative cost of one intersection test per leaf kind (a sphere test is 1). SIMD rasterisers
// (llvmpipe, SwiftShader) run every kind's branch of a leaf test for every leaf a ray
// reaches, so a leaf costs the sum over the kinds in the hierarchy; the flat loops pay each
// object's own test. (The torus, 16 spheres' worth, stays out of the hierarchy.)
double kind_cost(int kind) {
  return kind == kTriangle ? 1.5 : 1.0;
}

}  // namespace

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

}  // namespace sb
