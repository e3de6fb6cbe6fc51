// The hierarchy: the bounded rows as BVH primitives, whether it pays off, the tables rewritten
// in leaf order, and the node and key tables with their leaf codes (shaders_src/bvh.glsl).
#include <cctype>
#include <string>

#include "core/limits.h"
#include "pipeline/primitives.h"
#include "pipeline/scene_baker.h"

namespace sb {

using glm::dvec4;

// Every bounded object in the hierarchy (primitives.h: the rows with a BVH kind), in the flat
// loops' order, so a primitive's index is its tie-break key.
std::vector<BvhPrimitive> SceneBaker::bvh_primitives() const {
  std::vector<BvhPrimitive> prims;
  for (const PrimitiveInfo& info : primitive_table()) {
    const std::vector<BvhPrimitive> rows = bvh_rows(layout_, info.primitive);
    prims.insert(prims.end(), rows.begin(), rows.end());
  }
  return prims;
}

// Where the flat loops meet an object: the rows of every primitive before its own, and its row.
double SceneBaker::flat_key(const BvhPrimitive& p) const {
  return static_cast<double>(flat_base(layout_, bvh_kind_primitive(p.kind)) +
                             static_cast<std::size_t>(p.row));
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
  // The flat loops beside the walk (the primitives without a BVH kind: SB_BVH_PLANE_KEY ...).
  for (const PrimitiveInfo& p : primitive_table()) {
    if (p.bvh_kind) continue;
    std::string name = p.name;
    for (char& c : name)
      c = c == ' ' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    line("const int SB_BVH_" + name + "_KEY = " + std::to_string(flat_base(layout_, p.primitive)) +
             ";",
         at);
  }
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
    std::vector<bool> present(static_cast<std::size_t>(bvh_kind_count()) + 1, false);
    BvhOptions options;
    options.max_leaf = max_leaf();
    options.primitive_cost = 0.0;
    for (const BvhPrimitive& p : prims) {
      const double cost = primitive_info(bvh_kind_primitive(p.kind)).cost;
      flat_cost += cost;
      if (!present[p.kind]) options.primitive_cost += cost;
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
  SceneLayout sorted;
  for (BvhNode& n : tree.nodes) {
    if (n.count == 0) continue;
    dvec4 keys(0.0);
    int first_row = 0;
    for (int k = 0; k < n.count; ++k) {
      int p = tree.order[n.first + k];
      std::size_t row = move_row(layout_, sorted, bvh_kind_primitive(prims[p].kind), prims[p].row);
      if (k == 0) first_row = static_cast<int>(row);
      keys[k] = flat_key(prims[p]);
    }
    n.first = first_row;
    bvh_keys_.push_back(keys);
  }
  take_bvh_tables(layout_, sorted);
}

}  // namespace sb
