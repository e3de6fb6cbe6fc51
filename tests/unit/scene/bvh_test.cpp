// The BVH builder: every box holds what is under it, every primitive is in exactly one leaf of
// one kind, the skip links walk the tree in depth-first order, and the same input gives the
// same tree. The shader's traversal relies on each of these.
#include "scene/bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/bake.h"

namespace sb {
namespace {

using glm::dvec3;

// Random spheres and triangles, some coincident (the builder's fallback splits).
std::vector<BvhPrimitive> random_primitives(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-20.0, 20.0), size(0.05, 2.0);
  std::vector<BvhPrimitive> prims;
  for (int i = 0; i < n; ++i) {
    dvec3 c(pos(rng), pos(rng), pos(rng));
    if (i % 7 == 3) c = dvec3(1.0, 2.0, 3.0);  // a stack of objects in one place
    int kind = static_cast<int>(rng() % 3);
    Aabb box = kind == 0
                   ? sphere_bounds(c, size(rng))
                   : triangle_bounds({c, c + dvec3(size(rng), 0, 0), c + dvec3(0, size(rng), 0)});
    prims.push_back({box, kind, i});
  }
  return prims;
}

// The subtree of `node` ends at its skip link; its children are node + 1 and the next node
// after that child's subtree.
void check_subtree(const BvhTree& tree, const std::vector<BvhPrimitive>& prims, int node,
                   std::vector<int>& seen) {
  const BvhNode& n = tree.nodes[node];
  ASSERT_GT(n.skip, node);
  ASSERT_LE(n.skip, static_cast<int>(tree.nodes.size()));
  if (n.count > 0) {
    EXPECT_EQ(n.skip, node + 1);
    EXPECT_LE(n.count, BvhOptions{}.max_leaf);
    for (int i = n.first; i < n.first + n.count; ++i) {
      const BvhPrimitive& p = prims[tree.order[i]];
      EXPECT_EQ(p.kind, n.kind) << "a leaf mixes kinds";
      EXPECT_TRUE(n.box.contains(p.box)) << "leaf " << node << " does not hold primitive " << i;
      ++seen[tree.order[i]];
    }
    return;
  }
  int left = node + 1, right = tree.nodes[left].skip;
  ASSERT_LT(right, n.skip) << "interior node " << node << " has one child";
  EXPECT_EQ(tree.nodes[right].skip, n.skip);
  for (int child : {left, right}) {
    EXPECT_TRUE(n.box.contains(tree.nodes[child].box)) << node << " -> " << child;
    check_subtree(tree, prims, child, seen);
  }
}

TEST(BvhTest, BoxesHoldTheirPrimitivesAndEachIsInOneLeaf) {
  for (int n : {1, 2, 5, 64, 1000}) {
    auto prims = random_primitives(7u + n, n);
    BvhTree tree = build_bvh(prims);
    ASSERT_FALSE(tree.nodes.empty());
    std::vector<int> seen(prims.size(), 0);
    check_subtree(tree, prims, 0, seen);
    EXPECT_EQ(tree.nodes[0].skip, static_cast<int>(tree.nodes.size()));
    for (std::size_t i = 0; i < prims.size(); ++i) {
      EXPECT_EQ(seen[i], 1) << "primitive " << i << " of " << n;
    }
  }
}

// Each walk order threads the same tree: a permutation of its nodes whose skip links are a
// valid depth-first threading (check_subtree), with each interior node's nearer child first
// along the order's direction.
TEST(BvhTest, WalkOrdersThreadTheSameTreeNearerChildFirst) {
  auto prims = random_primitives(11u, 300);
  BvhTree tree = build_bvh(prims);
  for (int order = 0; order < kBvhWalkOrders; ++order) {
    SCOPED_TRACE("order " + std::to_string(order));
    std::vector<int> original;
    BvhTree walk{bvh_walk_order(tree, order, &original), tree.order, 0.0};
    ASSERT_EQ(walk.nodes.size(), tree.nodes.size());
    ASSERT_EQ(original.size(), tree.nodes.size());
    std::vector<int> hits(tree.nodes.size(), 0);
    for (std::size_t i = 0; i < original.size(); ++i) {
      ++hits[original[i]];
      const BvhNode &a = walk.nodes[i], &b = tree.nodes[original[i]];
      EXPECT_EQ(a.count, b.count);
      EXPECT_EQ(a.first, b.first);
      EXPECT_EQ(a.box.lo, b.box.lo);
    }
    EXPECT_EQ(hits, std::vector<int>(tree.nodes.size(), 1)) << "not a permutation";
    std::vector<int> seen(prims.size(), 0);
    check_subtree(walk, prims, 0, seen);
    EXPECT_EQ(seen, std::vector<int>(prims.size(), 1));
    const int axis = order / 2;
    const double sign = order % 2 == 1 ? -1.0 : 1.0;
    for (std::size_t i = 0; i < walk.nodes.size(); ++i) {
      if (walk.nodes[i].count > 0) continue;
      const BvhNode &near = walk.nodes[i + 1], &far = walk.nodes[near.skip];
      EXPECT_LE(sign * near.box.centre()[axis], sign * far.box.centre()[axis]) << "node " << i;
    }
  }
}

TEST(BvhTest, SameInputSameTree) {
  auto prims = random_primitives(42u, 500);
  BvhTree a = build_bvh(prims), b = build_bvh(prims);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.order, b.order);
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].skip, b.nodes[i].skip);
    EXPECT_EQ(a.nodes[i].first, b.nodes[i].first);
    EXPECT_EQ(a.nodes[i].box.lo, b.nodes[i].box.lo);
    EXPECT_EQ(a.nodes[i].box.hi, b.nodes[i].box.hi);
  }
}

TEST(BvhTest, SahCostFarBelowFlatForALattice) {
  std::vector<BvhPrimitive> prims;
  for (int x = 0; x < 10; ++x) {
    for (int z = 0; z < 10; ++z)
      prims.push_back({sphere_bounds(dvec3(x, 0.5, z), 0.4), 0, x * 10 + z});
  }
  BvhTree tree = build_bvh(prims);
  double flat = 100 * BvhOptions{}.primitive_cost;
  EXPECT_LT(tree.sah_cost, 0.25 * flat);
  EXPECT_TRUE(bvh_pays_off(tree, prims.size(), flat));
  EXPECT_FALSE(bvh_pays_off(tree, prims.size(), 1.5 * tree.sah_cost));
}

// A point on an object's surface is inside its box, give or take double rounding.
bool holds(const Aabb& box, const dvec3& p) {
  return box.contains(Aabb{p + dvec3(1e-12), p - dvec3(1e-12)});
}

TEST(BvhTest, BoundsHoldTheirObjects) {
  // A moving sphere's box holds it at every time; a tilted torus's and disc's boxes hold
  // points sampled on them.
  Motion m{MotionType::Orbit, dvec3(1, 2, 3), dvec3(2, 0, 1), dvec3(0, 1.5, 0), 0.7, 0.3};
  Aabb moving = moving_sphere_bounds(m, 0.5);
  dvec3 axis = glm::normalize(dvec3(1, 2, 0.5)),
        x = glm::normalize(glm::cross(axis, dvec3(0, 0, 1)));
  dvec3 y = glm::cross(axis, x);
  Aabb torus = torus_bounds(dvec3(0), axis, 2.0, 0.5), disc = disc_bounds(dvec3(0), axis, 2.0);
  for (int i = 0; i < 360; ++i) {
    double a = i * M_PI / 180.0;
    Aabb at = sphere_bounds(m.at(a * 3.0), 0.5);
    EXPECT_TRUE(moving.contains(at)) << a;
    for (int j = 0; j < 36; ++j) {
      double b = j * M_PI / 18.0;
      dvec3 ring = x * std::cos(a) + y * std::sin(a);
      dvec3 p = ring * (2.0 + 0.5 * std::cos(b)) + axis * (0.5 * std::sin(b));
      EXPECT_TRUE(holds(torus, p));
    }
    dvec3 rim = (x * std::cos(a) + y * std::sin(a)) * 2.0;
    EXPECT_TRUE(holds(disc, rim));
  }
  Aabb box{dvec3(1e4, -3, 0.1), dvec3(1e4 + 1e-3, 3, 0.2)};
  EXPECT_TRUE(conservative_float_box(box).contains(box));
}

// "auto" keeps lite flat (13 objects) and pro flat (its camera is inside the hierarchy's box);
// "bvh" forces the walk, whose size the baked shader reports.
TEST(BvhTest, AccelerationSettingChoosesTheWalk) {
  for (auto [name, mode, expect] : {std::tuple{"lite", Acceleration::Auto, "flat"},
                                    std::tuple{"pro", Acceleration::Auto, "flat"},
                                    std::tuple{"pro", Acceleration::Bvh, "bvh"}}) {
    Diagnostics diags;
    auto scene = load_scene(std::string(SB_SOURCE_DIR) + "/variants/" + name + ".json", diags);
    ASSERT_TRUE(scene) << format_diagnostics(diags);
    scene->acceleration.value = mode;
    auto baked = bake_scene(*scene, BakeOptions{default_shader_dir()}, diags);
    ASSERT_TRUE(baked) << format_diagnostics(diags);
    EXPECT_EQ(baked->acceleration, expect) << name;
    EXPECT_EQ(baked->features.has(Feature::kBvh), std::string(expect) == "bvh");
    EXPECT_EQ(baked->bvh_nodes > 0, std::string(expect) == "bvh");
  }
}

}  // namespace
}  // namespace sb
