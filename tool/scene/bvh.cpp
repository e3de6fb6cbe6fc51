#include "scene/bvh.h"

#include <algorithm>
#include <cmath>

namespace sb {
namespace {

using glm::dvec3;

struct Split {
  int axis = -1;
  double plane = 0.0;  // centroids below it go left
  double cost = 0.0;
};

class Builder {
 public:
  Builder(const std::vector<BvhPrimitive>& prims, const BvhOptions& options)
      : prims_(prims), options_(options) {}

  BvhTree run() {
    tree_.order.resize(prims_.size());
    for (std::size_t i = 0; i < prims_.size(); ++i) tree_.order[i] = static_cast<int>(i);
    if (!prims_.empty()) build(0, static_cast<int>(prims_.size()));
    tree_.sah_cost = sah_cost();
    return std::move(tree_);
  }

 private:
  const BvhPrimitive& prim(int slot) const { return prims_[tree_.order[slot]]; }
  void build(int begin, int end);
  bool one_kind(int begin, int end) const;
  Split best_split(int begin, int end, const Aabb& centroids) const;
  int partition(int begin, int end, const Aabb& centroids);
  double sah_cost() const;

  const std::vector<BvhPrimitive>& prims_;
  const BvhOptions& options_;
  BvhTree tree_;
};

bool Builder::one_kind(int begin, int end) const {
  for (int i = begin + 1; i < end; ++i) {
    if (prim(i).kind != prim(begin).kind) return false;
  }
  return true;
}

// The cheapest binned SAH plane over the three axes; the first found wins a tie, so the
// result depends on the input order only.
Split Builder::best_split(int begin, int end, const Aabb& centroids) const {
  const int bins = options_.bins;
  Split best;
  for (int axis = 0; axis < 3; ++axis) {
    double lo = centroids.lo[axis], extent = centroids.hi[axis] - lo;
    if (!(extent > 0.0)) continue;
    std::vector<Aabb> box(bins);
    std::vector<int> count(bins, 0);
    auto bin_of = [&](const BvhPrimitive& p) {
      int b = static_cast<int>((p.box.centre()[axis] - lo) / extent * bins);
      return std::clamp(b, 0, bins - 1);
    };
    for (int i = begin; i < end; ++i) {
      int b = bin_of(prim(i));
      box[b].grow(prim(i).box);
      ++count[b];
    }
    // right[b]: bins b.. together.
    std::vector<double> right_area(bins + 1, 0.0);
    std::vector<int> right_count(bins + 1, 0);
    Aabb acc;
    for (int b = bins - 1; b > 0; --b) {
      acc.grow(box[b]);
      right_area[b] = acc.empty() ? 0.0 : acc.area();
      right_count[b] = right_count[b + 1] + count[b];
    }
    Aabb left;
    int left_count = 0;
    for (int b = 1; b < bins; ++b) {
      left.grow(box[b - 1]);
      left_count += count[b - 1];
      if (left_count == 0 || right_count[b] == 0) continue;
      double cost = left.area() * left_count + right_area[b] * right_count[b];
      if (best.axis < 0 || cost < best.cost) best = {axis, lo + extent * b / bins, cost};
    }
  }
  return best;
}

// Splits [begin, end) in two non-empty, order-keeping halves; returns where the right starts.
int Builder::partition(int begin, int end, const Aabb& centroids) {
  auto first = tree_.order.begin() + begin, last = tree_.order.begin() + end;
  Split split = best_split(begin, end, centroids);
  int mid = begin;
  if (split.axis >= 0) {
    mid = static_cast<int>(
        std::stable_partition(
            first, last, [&](int p) { return prims_[p].box.centre()[split.axis] < split.plane; }) -
        tree_.order.begin());
  } else if (!one_kind(begin, end)) {
    // Every centroid in one place (a stack of coincident objects): split by kind.
    int kind = prim(begin).kind;
    mid = static_cast<int>(
        std::stable_partition(first, last, [&](int p) { return prims_[p].kind == kind; }) -
        tree_.order.begin());
  }
  if (mid <= begin || mid >= end) mid = begin + (end - begin) / 2;
  return mid;
}

void Builder::build(int begin, int end) {
  int index = static_cast<int>(tree_.nodes.size());
  tree_.nodes.emplace_back();
  Aabb box, centroids;
  for (int i = begin; i < end; ++i) {
    box.grow(prim(i).box);
    centroids.grow(prim(i).box.centre());
  }
  if (end - begin <= options_.max_leaf && one_kind(begin, end)) {
    tree_.nodes[index] = {box, index + 1, begin, end - begin, prim(begin).kind};
    return;
  }
  int mid = partition(begin, end, centroids);
  build(begin, mid);
  build(mid, end);
  tree_.nodes[index].box = box;
  tree_.nodes[index].skip = static_cast<int>(tree_.nodes.size());
}

// The expected cost of one ray that reaches the root's box: a child's box is tested when its
// parent's is hit, a leaf's primitives when its own is, each with probability area / root's.
double Builder::sah_cost() const {
  if (tree_.nodes.empty()) return 0.0;
  double root = std::max(tree_.nodes[0].box.area(), 1e-300);
  double cost = options_.box_cost;
  for (const BvhNode& n : tree_.nodes) {
    double p = n.box.area() / root;
    cost += n.count > 0 ? p * n.count * options_.primitive_cost : 2.0 * p * options_.box_cost;
  }
  return cost;
}

// |sin| of the angle between a unit axis and each coordinate axis: how far a circle of radius
// 1 around `axis` reaches along each coordinate.
dvec3 circle_reach(const dvec3& axis) {
  dvec3 n = glm::normalize(axis);
  return glm::sqrt(glm::max(dvec3(1.0) - n * n, dvec3(0.0)));
}

// Appends the subtree at `node` of the depth-first `nodes`, nearer child first along `axis`
// (towards -axis when `negative`).
void thread(const std::vector<BvhNode>& nodes, int node, int axis, bool negative,
            std::vector<BvhNode>* out, std::vector<int>* original) {
  const int index = static_cast<int>(out->size());
  out->push_back(nodes[node]);
  original->push_back(node);
  if (nodes[node].count == 0) {
    int a = node + 1, b = nodes[a].skip;
    double ca = nodes[a].box.centre()[axis], cb = nodes[b].box.centre()[axis];
    if (negative ? cb > ca : cb < ca) std::swap(a, b);
    thread(nodes, a, axis, negative, out, original);
    thread(nodes, b, axis, negative, out, original);
  }
  (*out)[index].skip = static_cast<int>(out->size());
}

}  // namespace

std::vector<BvhNode> bvh_walk_order(const BvhTree& tree, int order, std::vector<int>* original) {
  std::vector<BvhNode> out;
  out.reserve(tree.nodes.size());
  original->clear();
  if (!tree.nodes.empty()) thread(tree.nodes, 0, order / 2, order % 2 == 1, &out, original);
  return out;
}

double Aabb::area() const {
  dvec3 d = glm::max(hi - lo, dvec3(0.0));
  return d.x * d.y + d.y * d.z + d.z * d.x;
}

bool Aabb::contains(const Aabb& b) const {
  return lo.x <= b.lo.x && lo.y <= b.lo.y && lo.z <= b.lo.z && hi.x >= b.hi.x && hi.y >= b.hi.y &&
         hi.z >= b.hi.z;
}

BvhTree build_bvh(const std::vector<BvhPrimitive>& prims, const BvhOptions& options) {
  return Builder(prims, options).run();
}

bool bvh_pays_off(const BvhTree& tree, std::size_t primitives, double flat_cost) {
  // Below this many objects the flat loops are a few tests and always win (lite has 13).
  constexpr std::size_t kMinPrimitives = 24;
  return primitives >= kMinPrimitives && tree.sah_cost < 0.5 * flat_cost;
}

Aabb sphere_bounds(const dvec3& centre, double radius) {
  return {centre - dvec3(radius), centre + dvec3(radius)};
}

Aabb moving_sphere_bounds(const Motion& m, double radius) {
  // |u_j cos a + v_j sin a| <= sqrt(u_j^2 + v_j^2) for every angle a.
  dvec3 reach = glm::sqrt(m.u * m.u + m.v * m.v) + dvec3(radius);
  return {m.base - reach, m.base + reach};
}

Aabb disc_bounds(const dvec3& centre, const dvec3& normal, double radius) {
  dvec3 reach = circle_reach(normal) * radius;
  return {centre - reach, centre + reach};
}

Aabb triangle_bounds(const std::array<dvec3, 3>& v) {
  Aabb box;
  for (const dvec3& p : v) box.grow(p);
  return box;
}

Aabb torus_bounds(const dvec3& centre, const dvec3& axis, double major, double minor) {
  dvec3 reach = circle_reach(axis) * major + dvec3(minor);
  return {centre - reach, centre + reach};
}

Aabb conservative_float_box(const Aabb& box) {
  // 2^-16 of the box's size and of its distance from the origin: many float32 ulps of every
  // coordinate the intersection code computes with, far below anything that shows.
  dvec3 size = box.hi - box.lo;
  double scale = std::max({size.x, size.y, size.z, glm::length(box.lo), glm::length(box.hi)});
  double margin = scale * 1.52587890625e-05 + 1e-6;
  Aabb out;
  for (int a = 0; a < 3; ++a) {
    out.lo[a] = std::nextafter(static_cast<float>(box.lo[a] - margin), -INFINITY);
    out.hi[a] = std::nextafter(static_cast<float>(box.hi[a] + margin), INFINITY);
  }
  return out;
}

}  // namespace sb
