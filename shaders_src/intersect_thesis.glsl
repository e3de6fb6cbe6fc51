// The thesis's intersection formulas (3.5), kept as the baseline the stability suite and the
// frame-time benchmark measure the robust forms of intersect.glsl against. Same functions,
// same signatures: tests/stability/ includes one or the other, and the benchmark swaps this
// file's lines in for intersect.glsl's in a baked master. Not used by any variant.

// Sphere: the textbook quadratic, b^2 - c. c = |f|^2 - r^2 cancels catastrophically when
// the sphere is far away compared with its radius.
float sb_hit_sphere(Ray ray, vec4 sphere, float t_min) {
  vec3 f = ray.origin - sphere.xyz;
  float b = dot(f, ray.dir);
  float c = dot(f, f) - sphere.w * sphere.w;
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
// Quilez's quartic as-is: the ray origin stays where it is, so the coefficients grow as the
// fourth power of the camera's distance.
float sb_torus_quartic(vec3 ro, vec3 rd, float big_r, float small_r) {
  float po = 1.0;
  float big_r2 = big_r * big_r;
  float small_r2 = small_r * small_r;
  float m = dot(ro, ro);
  float n = dot(ro, rd);
  float k = (m - small_r2 - big_r2) * 0.5;
  float k3 = n;
  float k2 = n * n + big_r2 * rd.z * rd.z + k;
  float k1 = k * n + big_r2 * ro.z * rd.z;
  float k0 = k * k + big_r2 * ro.z * ro.z - big_r2 * small_r2;
  if (abs(k3 * (k3 * k3 - k2) + k1) < 0.01) {
    po = -1.0;
    float tmp = k1;
    k1 = k3;
    k3 = tmp;
    k0 = 1.0 / k0;
    k1 = k1 * k0;
    k2 = k2 * k0;
    k3 = k3 * k0;
  }
  float c2 = (2.0 * k2 - 3.0 * k3 * k3) / 3.0;
  float c1 = 2.0 * (k3 * (k3 * k3 - k2) + k1);
  float c0 = (k3 * (k3 * (-3.0 * k3 * k3 + 4.0 * k2) - 8.0 * k1) + 4.0 * k0) / 3.0;
  float qq = c2 * c2 + c0;
  float rr = 3.0 * c0 * c2 - c2 * c2 * c2 - c1 * c1;
  float h = rr * rr - qq * qq * qq;
  float z = 0.0;
  if (h < 0.0) {
    float sq = sqrt(qq);
    z = 2.0 * sq * cos(acos(clamp(rr / (sq * qq), -1.0, 1.0)) / 3.0);
  } else {
    float sq = pow(sqrt(h) + abs(rr), 1.0 / 3.0);
    z = (rr >= 0.0 ? 1.0 : -1.0) * abs(sq + qq / sq);
  }
  z = c2 - z;
  float d1 = z - 3.0 * c2;
  float d2 = z * z - 3.0 * c0;
  float result = SB_INF;
  bool valid = true;
  if (abs(d1) < 1.0e-4) {
    valid = d2 >= 0.0;
    d2 = sqrt(max(d2, 0.0));
  } else {
    valid = d1 >= 0.0;
    d1 = sqrt(max(d1, 0.0) * 0.5);
    d2 = d1 != 0.0 ? c1 / d1 : 0.0;
  }
  if (valid) {
    float h1 = d1 * d1 - z + d2;
    if (h1 > 0.0) {
      h1 = sqrt(h1);
      float t1 = -d1 - h1 - k3;
      float t2 = -d1 + h1 - k3;
      t1 = po < 0.0 ? 2.0 / t1 : t1;
      t2 = po < 0.0 ? 2.0 / t2 : t2;
      if (t1 > 0.0) result = t1;
      if (t2 > 0.0) result = min(result, t2);
    }
    float h2 = d1 * d1 - z - d2;
    if (h2 > 0.0) {
      h2 = sqrt(h2);
      float t1 = d1 - h2 - k3;
      float t2 = d1 + h2 - k3;
      t1 = po < 0.0 ? 2.0 / t1 : t1;
      t2 = po < 0.0 ? 2.0 / t2 : t2;
      if (t1 > 0.0) result = min(result, t1);
      if (t2 > 0.0) result = min(result, t2);
    }
  }
  return result;
}

float sb_hit_torus(Ray ray, vec3 centre, mat3 frame, float big_r, float small_r, float t_min) {
  vec3 ro = (ray.origin - centre) * frame;
  vec3 rd = ray.dir * frame;
  float t = sb_torus_quartic(ro, rd, big_r, small_r);
  return t < SB_INF && t > t_min ? t : SB_INF;
}

vec3 sb_torus_normal(vec3 p_world, vec3 centre, mat3 frame, float big_r, float small_r) {
  vec3 p = (p_world - centre) * frame;
  vec3 n = p * (dot(p, p) - small_r * small_r - big_r * big_r * vec3(1.0, 1.0, -1.0));
  return normalize(frame * n);
}
#endif
