// A bounding volume hierarchy over the scene's bounded primitives, built at bake time.
//
// The shader walks it in one forward loop (shaders_src/bvh.glsl): nodes are stored in
// depth-first order, so a node's first child is the next node and `skip` is the node after its
// subtree (where a ray goes when it misses the node's box, or when it has tested a leaf). A
// walk never goes backwards, which is what GLSL ES 1.00's constant loop bounds need.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "scene/scene.h"

namespace sb {

struct Aabb {
  glm::dvec3 lo{1e300}, hi{-1e300};

  void grow(const Aabb& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  void grow(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return lo.x > hi.x; }
  double area() const;  // half the surface area: all SAH needs is proportions
  glm::dvec3 centre() const { return (lo + hi) * 0.5; }
  bool contains(const Aabb& b) const;
};

// What a primitive is to the builder: its box, which table it lives in (`kind`, one per table;
// a leaf holds one kind only) and its row there.
struct BvhPrimitive {
  Aabb box;
  int kind = 0;
  int row = 0;
};

struct BvhNode {
  Aabb box;
  int skip = 0;   // the node after this subtree
  int first = 0;  // leaf: its first primitive in BvhTree::order
  int count = 0;  // leaf: how many primitives (one kind); 0 for an interior node
  int kind = 0;   // leaf: the primitives' kind
};

struct BvhTree {
  std::vector<BvhNode> nodes;  // depth-first; nodes[0] is the root
  // The primitives in leaf order: a leaf holds order[first .. first + count).
  std::vector<int> order;  // indices into the builder's input
  double sah_cost = 0.0;   // expected box and primitive tests per ray (cost model, bvh.h)
};

struct BvhOptions {
  int max_leaf = 4;  // the most objects in a leaf: the shader's leaf loop bound (SB_BVH_MAX_LEAF)
  int bins = 12;     // SAH candidate planes per axis
  double box_cost = 1.0;
  double primitive_cost = 2.0;  // relative to a box test
};

// Binned SAH; deterministic (no hashing, no parallelism, ties settled by input order).
BvhTree build_bvh(const std::vector<BvhPrimitive>& prims, const BvhOptions& options = {});

// The walk orders: rays are sorted by their dominant axis and its sign (+x, -x, +y, -y, +z,
// -z), and each order threads the same tree depth-first with the nearer child first along that
// direction, so a walk meets near boxes first and skips the far ones its hit has passed.
inline constexpr int kBvhWalkOrders = 6;

// The tree's nodes threaded for one walk order (0 .. kBvhWalkOrders - 1): the same nodes,
// depth-first with the nearer child first, skip links renumbered. `original` receives each
// node's index in tree.nodes.
std::vector<BvhNode> bvh_walk_order(const BvhTree& tree, int order, std::vector<int>* original);

// The cost model behind "acceleration": "auto": the walk pays for itself when its expected
// cost per ray (SAH, tree built with primitive_cost = the leaf test's cost) is under half the
// flat loops' (flat_cost, in the same units), and the scene has enough objects that the walk's
// fixed cost (its loop, node reads) does not dominate.
bool bvh_pays_off(const BvhTree& tree, std::size_t primitives, double flat_cost);

// Boxes of the scene's bounded objects (planes have none), in the scene's coordinates.
Aabb sphere_bounds(const glm::dvec3& centre, double radius);
// A moving sphere's whole path p(t) = base + u cos + v sin, so one box serves every frame.
Aabb moving_sphere_bounds(const Motion& motion, double radius);
Aabb disc_bounds(const glm::dvec3& centre, const glm::dvec3& normal, double radius);
Aabb triangle_bounds(const std::array<glm::dvec3, 3>& v);
Aabb torus_bounds(const glm::dvec3& centre, const glm::dvec3& axis, double major, double minor);

// The box as the shader should see it: widened by a relative margin and rounded outwards to
// float32, so that no ray the intersection code hits can miss its box through rounding.
Aabb conservative_float_box(const Aabb& box);

}  // namespace sb
