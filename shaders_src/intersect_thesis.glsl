// The thesis's intersection formulas (3.5), kept as the baseline the stability suite and the
// frame-time benchmark measure the robust forms of intersect.glsl against. Same functions,
// same signatures: tests/stability/ includes one or the other, and the benchmark swaps this
// file's lines in for intersect.glsl's in a baked master. Not used by any variant.

// Sphere: the textbook quadratic, b^2 - c. c = |f|^2 - r^2 cancels catastrophically when
// the sphere is far away compared with its radius.
// A row (P, k) (common.glsl, SB_SURFACE_SPHERES) is read back as the centre (1 + k) P and the
// radius |k| |P|.
float sb_hit_sphere(Ray ray, vec4 sphere, float t_min) {
#if SB_SURFACE_SPHERES
  vec3 centre = sphere.xyz - sb_sphere_arm(sphere);
  float radius = abs(sphere.w) * length(sphere.xyz);
#else
  vec3 centre = sphere.xyz;
  float radius = sphere.w;
#endif
  vec3 f = ray.origin - centre;
  float b = dot(f, ray.dir);
  float c = dot(f, f) - radius * radius;
  float disc = b * b - c;
  float t = SB_INF;
  if (disc >= 0.0) {
    float s = sqrt(disc);
    float t0 = -b - s;
    float t1 = -b + s;
    t = t0 > t_min ? t0 : (t1 > t_min ? t1 : SB_INF);
  }
  return t;
}

// The thesis had one sphere test for every ray.
float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min) {
  return sb_hit_sphere(ray, sphere, t_min);
}

// Plane: divides by d.n without a guard (d.n = 0 gives Inf or NaN).
float sb_hit_plane(Ray ray, vec4 plane, float t_min) {
  float tp = (plane.w - dot(plane.xyz, ray.origin)) / dot(plane.xyz, ray.dir);
  return tp > t_min ? tp : SB_INF;
}

// Disc: the plane hit, then the distance of the world-space hit point to the centre.
float sb_hit_disc(Ray ray, vec4 centre_radius, vec3 normal, float t_min) {
  float t = sb_hit_plane(ray, vec4(normal, dot(normal, centre_radius.xyz)), t_min);
  if (t < SB_INF) {
    vec3 p = ray.origin + t * ray.dir;
    t = distance(p, centre_radius.xyz) <= centre_radius.w ? t : SB_INF;
  }
  return t;
}

// Moller-Trumbore with the classic absolute epsilon on the determinant.
float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min) {
  vec3 p = cross(ray.dir, e2);
  float det = dot(e1, p);
  float t = SB_INF;
  if (abs(det) > 1.0e-6) {
    float inv_det = 1.0 / det;
    vec3 s = ray.origin - v0;
    float u = dot(s, p) * inv_det;
    vec3 q = cross(s, e1);
    float v = dot(ray.dir, q) * inv_det;
    float tt = dot(e2, q) * inv_det;
    bool inside = u >= 0.0 && v >= 0.0 && u + v <= 1.0;
    t = inside && tt > t_min ? tt : SB_INF;
  }
  return t;
}

#if SB_HAS_TORUS
// Quilez's quartic as-is (torus.glsl's solver, the nearest positive root): the ray origin
// stays where it is, so the coefficients grow as the fourth power of the camera's distance.
float sb_hit_torus(Ray ray, vec3 centre, mat3 frame, float big_r, float small_r, float t_min) {
  vec3 ro = (ray.origin - centre) * frame;
  vec3 rd = ray.dir * frame;
  vec4 roots = sb_torus_roots(ro, rd, big_r, small_r);
  float t = SB_INF;
  if (roots.x > 0.0) t = roots.x;
  if (roots.y > 0.0) t = min(t, roots.y);
  if (roots.z > 0.0) t = min(t, roots.z);
  if (roots.w > 0.0) t = min(t, roots.w);
  return t < SB_INF && t > t_min ? t : SB_INF;
}
#endif
