#if SB_HAS_TORUS
// The torus's quartic solver and normal, shared by intersect.glsl and the thesis baseline
// intersect_thesis.glsl (the two differ in where the ray origin is put and in which root they
// take, not in the solver). Inside the #if: a scene without a torus bakes none of it.
// The real roots t of |ro + t rd| on the torus around the local z axis (major radius R,
// minor radius r), solved analytically after Inigo Quilez; SB_INF where a pair of roots is
// complex. Roots of either sign are returned: the caller decides which it may take.
vec4 sb_torus_roots(vec3 ro, vec3 rd, float big_r, float small_r) {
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
  // Keep |c1| away from zero by solving for 1/t instead.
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
  vec4 roots = vec4(SB_INF);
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
      roots.xy = vec2(-d1 - h1 - k3, -d1 + h1 - k3);
    }
    float h2 = d1 * d1 - z - d2;
    if (h2 > 0.0) {
      h2 = sqrt(h2);
      roots.zw = vec2(d1 - h2 - k3, d1 + h2 - k3);
    }
    // Solved for 1/t: back to t (a pair left at SB_INF stays there).
    if (po < 0.0) roots = vec4(roots.x < SB_INF ? 2.0 / roots.x : SB_INF,
                               roots.y < SB_INF ? 2.0 / roots.y : SB_INF,
                               roots.z < SB_INF ? 2.0 / roots.z : SB_INF,
                               roots.w < SB_INF ? 2.0 / roots.w : SB_INF);
  }
  return roots;
}

// The hit's scale for sb_offset_length: the solver's roots, refined, are good to about 2^-13
// of the torus's size (R + r), not to float32's 2^-24, so its secondary rays leave from
// 2^-13 (R + r) off the surface, capped at 2^-8 of the tube's radius for a thin ring. Both in
// units of the torus: the same at any scale.
float sb_torus_scale(vec2 radii) {
  return min(32.0 * (radii.x + radii.y), 1024.0 * radii.y);
}

// The gradient in units of R, as the intersection (its R^3 factor would overflow float32's
// squares near R = 1e13 and underflow them for a tiny torus).
vec3 sb_torus_normal(vec3 p_world, vec3 centre, mat3 frame, float big_r, float small_r) {
  float inv_r = 1.0 / big_r;
  vec3 p = ((p_world - centre) * frame) * inv_r;
  float s = small_r * inv_r;
  vec3 n = p * (dot(p, p) - s * s - vec3(1.0, 1.0, -1.0));
  return normalize(frame * n);
}
#endif
