// Texture coordinates and normal mapping. Equirectangular textures use
// u = 0.5 + atan(d.z, d.x) / (2 pi), v = acos(d.y) / pi (v = 0 at +Y, the top image row).

vec2 sb_direction_uv(vec3 d) {
  return vec2(0.5 + atan(d.z, d.x) / (2.0 * SB_PI), acos(clamp(d.y, -1.0, 1.0)) / SB_PI);
}

// The direction of increasing u on a sphere, for its tangent frame.
vec3 sb_sphere_tangent(vec3 n) {
  vec3 t = vec3(-n.z, 0.0, n.x);
  float len2 = dot(t, t);
  return len2 > 1.0e-12 ? t * inversesqrt(len2) : vec3(1.0, 0.0, 0.0);
}

#if SB_HAS_NORMAL_MAPS
// n = normalize(2 * map - 1) in the tangent frame (T along +u, B towards the image top).
vec3 sb_apply_normal_map(vec3 n, vec3 tangent, vec3 encoded) {
  vec3 m = normalize(encoded * 2.0 - 1.0);
  vec3 t = normalize(tangent - n * dot(n, tangent));
  vec3 b = cross(t, n);
  return normalize(t * m.x + b * m.y + n * m.z);
}
#endif
