// The scene loops: the closest hit for traced rays, any hit for shadow rays. The loops run
// over the baked object tables with constant bounds.

#if SB_HAS_MOVING
vec4 sb_moving_sphere(int i) {
  float angle = sb_moving_u[i].w * u_time + sb_moving_v[i].w;
  return vec4(sb_moving_base[i].xyz + sb_moving_u[i].xyz * cos(angle) +
                  sb_moving_v[i].xyz * sin(angle),
              sb_moving_base[i].w);
}
#endif

void sb_record(inout Hit hit, float t, vec3 normal, int material, vec2 uv, vec3 tangent) {
  hit.t = t;
  hit.normal = normal;
  hit.material = material;
  hit.uv = uv;
  hit.tangent = tangent;
}

// Sphere texture coordinates come from the normal, so they are computed once for the
// closest hit (sb_finish_hit) rather than for every candidate.
void sb_record_sphere(inout Hit hit, Ray ray, float t, vec4 sphere, int material) {
  vec3 n = (ray.origin + t * ray.dir - sphere.xyz) / sphere.w;
  sb_record(hit, t, n, material, vec2(-1.0), vec3(0.0));
}

void sb_finish_hit(inout Hit hit) {
#if SB_HAS_TEXTURES
  if (hit.tangent == vec3(0.0)) {
    hit.uv = sb_direction_uv(hit.normal);
    hit.tangent = sb_sphere_tangent(hit.normal);
  }
#endif
}

Hit sb_find_closest(Ray ray) {
  Hit hit = sb_no_hit();
  float t_min = 0.0;
#if SB_HAS_SPHERES
  SB_UNROLL for (int i = 0; i < SB_NUM_SPHERES; i++) {
    float t = sb_hit_sphere(ray, sb_sphere[i], t_min);
    if (t < hit.t) sb_record_sphere(hit, ray, t, sb_sphere[i], sb_sphere_mat[i]);
  }
#endif
#if SB_HAS_MOVING
  SB_UNROLL for (int i = 0; i < SB_NUM_MOVING; i++) {
    vec4 sphere = sb_moving_sphere(i);
    float t = sb_hit_sphere(ray, sphere, t_min);
    if (t < hit.t) sb_record_sphere(hit, ray, t, sphere, sb_moving_mat[i]);
  }
#endif
#if SB_HAS_PLANES
  SB_UNROLL for (int i = 0; i < SB_NUM_PLANES; i++) {
    float t = sb_hit_plane(ray, sb_plane[i], t_min);
    if (t < hit.t) {
      vec3 p = ray.origin + t * ray.dir;
      vec2 uv = vec2(dot(p, sb_plane_u[i].xyz) + sb_plane_u[i].w,
                     dot(p, sb_plane_v[i].xyz) + sb_plane_v[i].w);
      sb_record(hit, t, sb_plane[i].xyz, sb_plane_mat[i], uv, normalize(sb_plane_u[i].xyz));
    }
  }
#endif
#if SB_HAS_DISCS
  SB_UNROLL for (int i = 0; i < SB_NUM_DISCS; i++) {
    float t = sb_hit_disc(ray, sb_disc[i], sb_disc_n[i], t_min);
    if (t < hit.t) sb_record(hit, t, sb_disc_n[i], sb_disc_mat[i], vec2(0.0), vec3(1.0, 0.0, 0.0));
  }
#endif
#if SB_HAS_TRIANGLES
  SB_UNROLL for (int i = 0; i < SB_NUM_TRIANGLES; i++) {
    float t = sb_hit_triangle(ray, sb_tri_v0[i], sb_tri_e1[i], sb_tri_e2[i], t_min);
    if (t < hit.t) {
      vec3 n = normalize(cross(sb_tri_e1[i], sb_tri_e2[i]));
      sb_record(hit, t, n, sb_tri_mat[i], vec2(0.0), normalize(sb_tri_e1[i]));
    }
  }
#endif
#if SB_HAS_TORUS
  SB_UNROLL for (int i = 0; i < SB_NUM_TORI; i++) {
    float t = sb_hit_torus(ray, sb_torus_centre[i], sb_torus_frame[i], sb_torus_radii[i].x,
                           sb_torus_radii[i].y, t_min);
    if (t < hit.t) {
      vec3 n = sb_torus_normal(ray.origin + t * ray.dir, sb_torus_centre[i], sb_torus_frame[i],
                               sb_torus_radii[i].x, sb_torus_radii[i].y);
      sb_record(hit, t, n, sb_torus_mat[i], vec2(0.0), vec3(1.0, 0.0, 0.0));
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
  SB_UNROLL for (int i = 0; i < SB_NUM_SPHERE_CASTERS; i++) {
    blocked = blocked || sb_hit_sphere(ray, sb_sphere[i], 0.0) < max_t;
  }
#endif
#if SB_HAS_MOVING_CASTERS
  SB_UNROLL for (int i = 0; i < SB_NUM_MOVING_CASTERS; i++) {
    blocked = blocked || sb_hit_sphere(ray, sb_moving_sphere(i), 0.0) < max_t;
  }
#endif
#if SB_HAS_PLANES
  SB_UNROLL for (int i = 0; i < SB_NUM_PLANES; i++) {
    blocked = blocked || sb_hit_plane(ray, sb_plane[i], 0.0) < max_t;
  }
#endif
#if SB_HAS_DISCS
  SB_UNROLL for (int i = 0; i < SB_NUM_DISCS; i++) {
    blocked = blocked || sb_hit_disc(ray, sb_disc[i], sb_disc_n[i], 0.0) < max_t;
  }
#endif
#if SB_HAS_TRIANGLES
  SB_UNROLL for (int i = 0; i < SB_NUM_TRIANGLES; i++) {
    blocked = blocked || sb_hit_triangle(ray, sb_tri_v0[i], sb_tri_e1[i], sb_tri_e2[i], 0.0) < max_t;
  }
#endif
#if SB_HAS_TORUS
  SB_UNROLL for (int i = 0; i < SB_NUM_TORI; i++) {
    blocked = blocked || sb_hit_torus(ray, sb_torus_centre[i], sb_torus_frame[i],
                                      sb_torus_radii[i].x, sb_torus_radii[i].y, 0.0) < max_t;
  }
#endif
  return blocked;
}
#endif
