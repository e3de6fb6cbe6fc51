#if SB_HAS_BVH
// The scene loops through a baked bounding volume hierarchy (tool/scene/bvh.h), in place of
// scene.glsl's flat loops over the bounded objects; planes have no box and stay a flat loop,
// and so do tori: a SIMD rasteriser runs a leaf's every kind of test whenever one lane needs
// it, so a torus in the hierarchy made every leaf pay its quartic (pro 3.2x slower than flat).
//
// Nodes are in depth-first order with skip links, so a walk is one forward loop over node
// indices: a hit box goes on to the next node (its first child), a missed box or a tested leaf
// jumps to its skip link, and the walk ends past the last node. The loop's bound is the node
// count and the index only grows, which is all GLSL ES 1.00 (Appendix A) allows; the node is
// read through the baked sb_bvh_node_at(i) accessor like every other table.
//
// With SB_BVH_ORDERED the nodes are stored six times (tool/scene/bvh.h, bvh_walk_order): one per
// dominant axis and sign of the ray's direction, each with the nearer child first, so the walk
// meets near objects early and the far boxes fail the hit-so-far test. (One copy where more
// would cost: ES 1.00's constants are read through comparison trees.) Each copy's skip links
// count from its own start, so the loop index still only grows.
//
// SB_BVH_MAX_LEAF (baked: the builder's BvhOptions::max_leaf) bounds a leaf's objects.
//
// sb_bvh_node_at(i): mat3(box min, box max, vec3(link, leaf code, 0)); leaf code 0 is an
// interior node, whose link is its skip; else count + 8 * kind + 64 * leaf (the leaf's row in
// sb_bvh_keys), and the link is the leaf's first row (a leaf's skip is always the next node).
// sb_bvh_keys_at(leaf): the flat loops' order of the leaf's objects. The flat loops settle
// coincident hits by their order (sb_nearer: a later object must be nearer by the margin); the
// walk visits objects in another order, so it applies the order-free form of the same rule
// (sb_bvh_closer) and finds the very same hit.

// The leaf kinds: SB_BVH_SPHERE (rows of sb_sphere that cast shadows), SB_BVH_EMISSIVE_SPHERE
// (those that do not), SB_BVH_MOVING, SB_BVH_EMISSIVE_MOVING, SB_BVH_DISC, SB_BVH_TRIANGLE.
#include "sb:bvh_kinds"  // the baker's `const int`s, numbered by tool/pipeline/primitives.h

struct BvhLeaf {
  int kind;
  int count;
  int first;
  vec4 keys;
};

// The first node of the copy ordered for this direction: 0 for +x, then -x, +y, -y, +z, -z.
int sb_bvh_order(vec3 dir) {
#if SB_BVH_ORDERED
  vec3 a = abs(dir);
  int order = dir.z < 0.0 ? 5 : 4;
  if (a.x >= a.y && a.x >= a.z) {
    order = dir.x < 0.0 ? 1 : 0;
  } else if (a.y >= a.z) {
    order = dir.y < 0.0 ? 3 : 2;
  }
  return order * SB_BVH_NODES;
#else
  return 0;
#endif
}

// 1 / dir with no infinities (a zero component becomes 1 / SB_TINY of its sign), so the slab
// test never multiplies 0 by infinity.
vec3 sb_bvh_inverse(vec3 dir) {
  vec3 s = vec3(dir.x < 0.0 ? -1.0 : 1.0, dir.y < 0.0 ? -1.0 : 1.0, dir.z < 0.0 ? -1.0 : 1.0);
  return s / max(abs(dir), vec3(SB_TINY));
}

// The boxes are baked widened and rounded outwards (conservative_float_box), so a ray that hits
// an object always hits every box around it; max_t is inclusive for the same reason.
bool sb_bvh_box_hit(Ray ray, vec3 inv, mat3 node, float max_t) {
  vec3 a = (node[0] - ray.origin) * inv, b = (node[1] - ray.origin) * inv;
  vec3 near = min(a, b), far = max(a, b);
  float t0 = max(max(near.x, near.y), near.z), t1 = min(min(far.x, far.y), far.z);
  return t0 <= t1 && t1 >= 0.0 && t0 <= max_t;
}

BvhLeaf sb_bvh_leaf(mat3 node) {
  int code = int(node[2].y);
  int leaf = code / 64;
  int rest = code - 64 * leaf;
  int kind = rest / 8;
  return BvhLeaf(kind, rest - 8 * kind, int(node[2].x), sb_bvh_keys_at(leaf));
}

// Where the walk goes after a node: into it (the next node) when its box is hit, past its
// subtree (its skip) when missed; a leaf's subtree ends at the next node either way.
int sb_bvh_next(int node, mat3 n, bool hit) {
  return hit || n[2].y != 0.0 ? node + 1 : int(n[2].x);
}

// The margin within which two hits count as one surface (sb_nearer's).
float sb_bvh_margin(float hit_t, float origin_scale) {
  return SB_EPS_REL * max(hit_t, origin_scale);
}

// True when (t, key) wins over the hit so far as the flat loops would decide: nearer by more
// than the margin, or within it and earlier in the flat loops' order. For any two hits this
// gives the flat loops' answer whichever comes first, so the walk's order does not matter.
bool sb_bvh_closer(float t, float key, float hit_t, float hit_key, float origin_scale) {
  float margin = sb_bvh_margin(hit_t, origin_scale);
  return t < hit_t - margin || (t <= hit_t + margin && t < SB_INF && key < hit_key);
}

// The closest hit so far as the flat loops would leave it: the object's table and row, so
// its material is looked up once, after the walk.
struct BvhClosest {
  Hit hit;
  float key;
  int kind;
  int row;
};

void sb_bvh_take(inout BvhClosest c, float key, int kind, int row) {
  c.key = key;
  c.kind = kind;
  c.row = row;
}

// A static or moving sphere (both kinds of leaf hold sphere rows, of different tables).
vec4 sb_bvh_sphere(int kind, int row) {
  vec4 s = vec4(0.0);
#if SB_HAS_SPHERES
  if (kind <= SB_BVH_EMISSIVE_SPHERE) s = sb_sphere_at(row);
#endif
#if SB_HAS_MOVING
  if (kind >= SB_BVH_MOVING) s = sb_moving_sphere(row);
#endif
  return s;
}

void sb_bvh_test_leaf(Ray ray, BvhLeaf leaf, float origin_scale, inout BvhClosest c) {
  SB_UNROLL for (int k = 0; k < SB_BVH_MAX_LEAF; k++) {
    if (k < leaf.count) {
      int row = leaf.first + k;
      float key = leaf.keys[k];
#if SB_HAS_SPHERES || SB_HAS_MOVING
      if (leaf.kind <= SB_BVH_EMISSIVE_MOVING) {
        vec4 sphere = sb_bvh_sphere(leaf.kind, row);
        float t = sb_hit_sphere(ray, sphere, 0.0);
        if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale)) {
          sb_record_sphere(c.hit, ray, t, sphere, 0);
          sb_bvh_take(c, key, leaf.kind, row);
        }
      }
#endif
#if SB_HAS_DISCS
      if (leaf.kind == SB_BVH_DISC) {
        vec3 n = sb_disc_n_at(row);
        float t = sb_hit_disc(ray, sb_disc_at(row), n, 0.0);
        if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale)) {
          sb_record(c.hit, t, n, 0, vec2(0.0), vec3(1.0, 0.0, 0.0));
          sb_bvh_take(c, key, leaf.kind, row);
        }
      }
#endif
#if SB_HAS_TRIANGLES
      if (leaf.kind == SB_BVH_TRIANGLE) {
        mat3 tri = sb_tri_at(row);
        float t = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0);
        if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale)) {
          sb_record(c.hit, t, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
          sb_bvh_take(c, key, leaf.kind, row);
        }
      }
#endif
    }
  }
}

int sb_bvh_material(int kind, int row) {
  int m = 0;
#if SB_HAS_SPHERES
  if (kind == SB_BVH_SPHERE || kind == SB_BVH_EMISSIVE_SPHERE) m = sb_sphere_mat_at(row);
#endif
#if SB_HAS_MOVING
  if (kind == SB_BVH_MOVING || kind == SB_BVH_EMISSIVE_MOVING) m = sb_moving_mat_at(row);
#endif
#if SB_HAS_DISCS
  if (kind == SB_BVH_DISC) m = sb_disc_mat_at(row);
#endif
#if SB_HAS_TRIANGLES
  if (kind == SB_BVH_TRIANGLE) m = sb_tri_mat_at(row);
#endif
  return m;
}

Hit sb_find_closest(Ray ray) {
  BvhClosest c = BvhClosest(sb_no_hit(), 0.0, 0, 0);
  vec3 inv = sb_bvh_inverse(ray.dir);
  vec3 ao = abs(ray.origin);
  float origin_scale = max(ao.x, max(ao.y, ao.z));
  int base = sb_bvh_order(ray.dir);
  int node = 0;
  for (int step = 0; step < SB_BVH_NODES; step++) {
    if (node >= SB_BVH_NODES) break;
    mat3 n = sb_bvh_node_at(base + node);
    // A box just beyond the hit so far can still hold an earlier object within the margin.
    bool hit = sb_bvh_box_hit(ray, inv, n, c.hit.t + sb_bvh_margin(c.hit.t, origin_scale));
    if (hit && n[2].y != 0.0) sb_bvh_test_leaf(ray, sb_bvh_leaf(n), origin_scale, c);
    node = sb_bvh_next(node, n, hit);
  }
#if SB_HAS_PLANES
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_PLANES; i++) {
    vec4 plane = sb_plane_at(i);
    float t = sb_hit_plane(ray, plane, 0.0);
    float key = float(SB_BVH_PLANE_KEY + i);
    if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale)) {
      vec3 p = ray.origin + t * ray.dir;
      vec4 pu = sb_plane_u_at(i), pv = sb_plane_v_at(i);
      vec2 uv = vec2(dot(p, pu.xyz) + pu.w, dot(p, pv.xyz) + pv.w);
      sb_record(c.hit, t, plane.xyz, sb_plane_mat_at(i), uv, normalize(pu.xyz));
      sb_bvh_take(c, key, 0, 0);
    }
  }
#endif
#if SB_HAS_TORUS
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TORI; i++) {
    vec3 centre = sb_torus_centre_at(i);
    mat3 frame = sb_torus_frame_at(i);
    vec2 radii = sb_torus_radii_at(i);
    float t = sb_hit_torus(ray, centre, frame, radii.x, radii.y, 0.0);
    float key = float(SB_BVH_TORUS_KEY + i);
    if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale)) {
      vec3 n = sb_torus_normal(ray.origin + t * ray.dir, centre, frame, radii.x, radii.y);
      sb_record(c.hit, t, n, sb_torus_mat_at(i), vec2(0.0), vec3(1.0, 0.0, 0.0));
      c.hit.scale = sb_torus_scale(radii);  // as the flat loop: offsets follow the torus's size
      sb_bvh_take(c, key, 0, 0);
    }
  }
#endif
  if (c.kind > 0) c.hit.material = sb_bvh_material(c.kind, c.row);
  sb_finish_hit(c.hit);
  return c.hit;
}

#if SB_SHADOWS
bool sb_bvh_leaf_blocks(Ray ray, BvhLeaf leaf, float max_t) {
  bool blocked = false;
  SB_UNROLL for (int k = 0; k < SB_BVH_MAX_LEAF; k++) {
    if (k < leaf.count) {
      int row = leaf.first + k;
#if SB_HAS_SPHERES
      if (leaf.kind == SB_BVH_SPHERE) {
        blocked = blocked || sb_hit_sphere_shadow(ray, sb_sphere_at(row), 0.0) < max_t;
      }
#endif
#if SB_HAS_MOVING
      if (leaf.kind == SB_BVH_MOVING) {
        blocked = blocked || sb_hit_sphere_shadow(ray, sb_moving_sphere(row), 0.0) < max_t;
      }
#endif
#if SB_HAS_DISCS
      if (leaf.kind == SB_BVH_DISC) {
        blocked = blocked || sb_hit_disc(ray, sb_disc_at(row), sb_disc_n_at(row), 0.0) < max_t;
      }
#endif
#if SB_HAS_TRIANGLES
      if (leaf.kind == SB_BVH_TRIANGLE) {
        mat3 tri = sb_tri_at(row);
        blocked = blocked || sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
      }
#endif
    }
  }
  return blocked;
}

// Any hit, leaving at the first: emissive objects are their own leaves and cast no shadow.
bool sb_occluded(Ray ray, float max_t) {
  bool blocked = false;
#if SB_HAS_PLANES
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_PLANES; i++) {
    blocked = blocked || sb_hit_plane(ray, sb_plane_at(i), 0.0) < max_t;
  }
#endif
#if SB_HAS_TORUS
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TORI; i++) {
    vec2 radii = sb_torus_radii_at(i);
    blocked = blocked || sb_hit_torus(ray, sb_torus_centre_at(i), sb_torus_frame_at(i), radii.x,
                                      radii.y, 0.0) < max_t;
  }
#endif
  vec3 inv = sb_bvh_inverse(ray.dir);
  int base = sb_bvh_order(ray.dir);
  int node = 0;
  for (int step = 0; step < SB_BVH_NODES; step++) {
    if (blocked || node >= SB_BVH_NODES) break;
    mat3 n = sb_bvh_node_at(base + node);
    bool hit = sb_bvh_box_hit(ray, inv, n, max_t);
    if (hit && n[2].y != 0.0) blocked = sb_bvh_leaf_blocks(ray, sb_bvh_leaf(n), max_t);
    node = sb_bvh_next(node, n, hit);
  }
  return blocked;
}
#endif
#endif
