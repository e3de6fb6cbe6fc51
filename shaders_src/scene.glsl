// The scene loops: the closest hit for traced rays, any hit for shadow rays. The loops run
// over the baked object tables with constant bounds, reading them through the baked NAME_at(i)
// accessors: a constant array where the target has them, a function of constants where it
// does not (GLSL ES 1.00), so the loops stay loops there instead of unrolling every object.

#if SB_HAS_MOVING
vec4 sb_moving_sphere(int i) {
  vec4 base = sb_moving_base_at(i), u = sb_moving_u_at(i), v = sb_moving_v_at(i);
  float angle = u.w * u_time + v.w;
  return sb_sphere_row(base.xyz + u.xyz * cos(angle) + v.xyz * sin(angle), base.w);
}
#endif

void sb_record(inout Hit hit, float t, vec3 normal, int material, vec2 uv, vec3 tangent) {
  hit.t = t;
  hit.normal = normal;
  hit.material = material;
  hit.uv = uv;
  hit.tangent = tangent;
  hit.scale = 0.0;
}

// Coincident surfaces (a box's bottom in the floor plane, touching objects): a candidate
// replaces the hit so far only when it is nearer by more than SB_EPS_REL (64 float32 ulps) of
// the larger of that hit's t and the ray origin's largest coordinate, the same spacing
// sb_offset_length treats as one point. Within it the earlier object wins, in the loops'
// fixed order: spheres, moving spheres, planes, discs, triangles, tori, each table in scene
// order. float32 and the float64 reference apply the same rule, so both pick the same surface
// instead of whichever rounding puts in front, pixel by pixel.
bool sb_nearer(float t, float best_t, float origin_scale) {
  return t < best_t - SB_EPS_REL * max(best_t, origin_scale);
}

// Sphere texture coordinates come from the normal, so they are computed once for the
// closest hit (sb_finish_hit) rather than for every candidate.
void sb_record_sphere(inout Hit hit, Ray ray, float t, vec4 sphere, int material) {
#if SB_SURFACE_SPHERES
  vec3 n = normalize((ray.origin - sphere.xyz + t * ray.dir) + sb_sphere_arm(sphere));
  sb_record(hit, t, n, material, vec2(-1.0), vec3(0.0));
#else
  vec3 n = (ray.origin + t * ray.dir - sphere.xyz) / sphere.w;
  sb_record(hit, t, n, material, vec2(-1.0), vec3(0.0));
  hit.scale = sphere.w;
#endif
}

void sb_finish_hit(inout Hit hit) {
#if SB_HAS_TEXTURES
  if (hit.tangent == vec3(0.0)) {
    hit.uv = sb_direction_uv(hit.normal);
    hit.tangent = sb_sphere_tangent(hit.normal);
  }
#endif
}

#if !SB_HAS_BVH
Hit sb_find_closest(Ray ray) {
  Hit hit = sb_no_hit();
  float t_min = 0.0;
  vec3 ao = abs(ray.origin);
  float origin_scale = max(ao.x, max(ao.y, ao.z));
#if SB_HAS_SPHERES
  // The material is looked up once, after the loop: where the tables are functions (GLSL ES
  // 1.00) a lookup is a tree of comparisons, and one in the loop body would run every time.
  int sphere_hit = -1;
#if SB_GROUPED_SPHERES
  // Four spheres per lookup (sb_sphere_group_at(g) holds rows 4g..4g+3, the last group padded
  // with its last row), so the lookup tree is walked a quarter as often.
  SB_SCENE_LOOP for (int g = 0; g < SB_NUM_SPHERE_GROUPS; g++) {
    mat4 group = sb_sphere_group_at(g);
    SB_UNROLL for (int k = 0; k < 4; k++) {
      float t = sb_hit_sphere(ray, group[k], t_min);
      if (sb_nearer(t, hit.t, origin_scale)) {
        sb_record_sphere(hit, ray, t, group[k], 0);
        sphere_hit = 4 * g + k;
      }
    }
  }
#else
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_SPHERES; i++) {
    vec4 sphere = sb_sphere_at(i);
    float t = sb_hit_sphere(ray, sphere, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      sb_record_sphere(hit, ray, t, sphere, 0);
      sphere_hit = i;
    }
  }
#endif
  // The spheres come first, so a hit so far is theirs.
  if (sphere_hit >= 0) hit.material = sb_sphere_mat_at(sphere_hit);
#endif
#if SB_HAS_MOVING
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_MOVING; i++) {
    vec4 sphere = sb_moving_sphere(i);
    float t = sb_hit_sphere(ray, sphere, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) sb_record_sphere(hit, ray, t, sphere, sb_moving_mat_at(i));
  }
#endif
#if SB_HAS_PLANES
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_PLANES; i++) {
    vec4 plane = sb_plane_at(i);
    float t = sb_hit_plane(ray, plane, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      vec3 p = ray.origin + t * ray.dir;
      vec4 pu = sb_plane_u_at(i), pv = sb_plane_v_at(i);
      vec2 uv = vec2(dot(p, pu.xyz) + pu.w, dot(p, pv.xyz) + pv.w);
      sb_record(hit, t, plane.xyz, sb_plane_mat_at(i), uv, normalize(pu.xyz));
    }
  }
#endif
#if SB_HAS_DISCS
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_DISCS; i++) {
    vec3 n = sb_disc_n_at(i);
    float t = sb_hit_disc(ray, sb_disc_at(i), n, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) sb_record(hit, t, n, sb_disc_mat_at(i), vec2(0.0), vec3(1.0, 0.0, 0.0));
  }
#endif
#if SB_HAS_TRIANGLES
  // A triangle is one row (v0, e1, e2); its material is looked up after the loop, as above.
  int tri_hit = -1;
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TRIANGLES; i++) {
    mat3 tri = sb_tri_at(i);
    float t = sb_hit_triangle(ray, tri[0], tri[1], tri[2], t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      sb_record(hit, t, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
      tri_hit = i;
    }
  }
  // No other loop ran since, so if a triangle was recorded the hit is still that triangle.
  if (tri_hit >= 0) hit.material = sb_tri_mat_at(tri_hit);
#endif
#if SB_HAS_TORUS
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TORI; i++) {
    vec3 centre = sb_torus_centre_at(i);
    mat3 frame = sb_torus_frame_at(i);
    vec2 radii = sb_torus_radii_at(i);
    float t = sb_hit_torus(ray, centre, frame, radii.x, radii.y, t_min);
    if (sb_nearer(t, hit.t, origin_scale)) {
      vec3 n = sb_torus_normal(ray.origin + t * ray.dir, centre, frame, radii.x, radii.y);
      sb_record(hit, t, n, sb_torus_mat_at(i), vec2(0.0), vec3(1.0, 0.0, 0.0));
      hit.scale = sb_torus_scale(radii);
    }
  }
#endif
  sb_finish_hit(hit);
  return hit;
}

#if SB_SHADOWS
// True when something opaque lies between the ray origin and max_t. Emissive objects are
// baked last in each table and cast no shadow (a light sits inside the sun).
bool sb_occluded(Ray ray, float max_t) {
  bool blocked = false;
#if SB_HAS_SPHERE_CASTERS
#if SB_GROUPED_SPHERES
  SB_SCENE_LOOP for (int g = 0; g < SB_NUM_SPHERE_CASTER_GROUPS; g++) {
    mat4 group = sb_sphere_group_at(g);
    SB_UNROLL for (int k = 0; k < 4; k++) {
      // The casters are the table's first rows: a group may run into the emissive ones.
      if (4 * g + k < SB_NUM_SPHERE_CASTERS) {
        blocked = blocked || sb_hit_sphere_shadow(ray, group[k], 0.0) < max_t;
      }
    }
  }
#else
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_SPHERE_CASTERS; i++) {
    blocked = blocked || sb_hit_sphere_shadow(ray, sb_sphere_at(i), 0.0) < max_t;
  }
#endif
#endif
#if SB_HAS_MOVING_CASTERS
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_MOVING_CASTERS; i++) {
    blocked = blocked || sb_hit_sphere_shadow(ray, sb_moving_sphere(i), 0.0) < max_t;
  }
#endif
#if SB_HAS_PLANES
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_PLANES; i++) {
    blocked = blocked || sb_hit_plane(ray, sb_plane_at(i), 0.0) < max_t;
  }
#endif
#if SB_HAS_DISCS
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_DISCS; i++) {
    blocked = blocked || sb_hit_disc(ray, sb_disc_at(i), sb_disc_n_at(i), 0.0) < max_t;
  }
#endif
#if SB_HAS_TRIANGLES
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TRIANGLES; i++) {
    mat3 tri = sb_tri_at(i);
    blocked = blocked || sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
  }
#endif
#if SB_HAS_TORUS
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_TORI; i++) {
    vec2 radii = sb_torus_radii_at(i);
    blocked = blocked || sb_hit_torus(ray, sb_torus_centre_at(i), sb_torus_frame_at(i), radii.x,
                                      radii.y, 0.0) < max_t;
  }
#endif
  return blocked;
}
#endif
#endif
