// Local shading: ambient + Blinn-Phong per point light, with shadow rays; the sky; the glow.

vec3 sb_background(vec3 dir) {
#if SB_HAS_SKY_TEXTURE
  return sb_sample_sky(sb_direction_uv(dir));
#else
  return SB_BACKGROUND;
#endif
}

// above: where the shadow rays leave from (p lifted along n, as the reflected ray is).
vec3 sb_shade(vec3 dir, vec3 p, vec3 n, vec3 above, Material m, vec3 albedo) {
  if (m.kind == SB_KIND_EMISSIVE) return albedo;
  vec3 diffuse_weight = m.kind == SB_KIND_DIFFUSE ? albedo : vec3(0.0);
  vec3 color = SB_AMBIENT * diffuse_weight;
  for (int i = 0; i < SB_NUM_LIGHTS; i++) {
    vec3 to_light = sb_light_pos(i) - p;
    float dist = length(to_light);
    vec3 l = to_light / dist;
    float ndl = dot(n, l);
    if (ndl > 0.0) {
      float visible = 1.0;
#if SB_SHADOWS
      if (sb_on(cfg_shadows) && sb_occluded(Ray(above, l), dist)) visible = 0.0;
#endif
      vec3 h = normalize(l - dir);
      float spec = m.specular * pow(max(dot(n, h), 0.0), m.shininess);
      color += visible * sb_light_color(i) * (diffuse_weight * ndl + vec3(spec));
    }
  }
  return color;
}

#if SB_HAS_GLOW
// The halo around a glowing sphere (the sun): light scattered towards rays that pass near
// it, falling off with the distance of closest approach; only in front of the hit.
vec3 sb_glow(Ray ray, float hit_t) {
  vec3 glow = vec3(0.0);
  SB_SCENE_LOOP for (int i = 0; i < SB_NUM_GLOWS; i++) {
    vec4 sphere = sb_glow_sphere_at(i), color = sb_glow_color_at(i);
    vec3 to_centre = sphere.xyz - ray.origin;
    float t_close = dot(to_centre, ray.dir);
    if (t_close > 0.0 && t_close < hit_t + sphere.w) {
      vec3 perp = to_centre - t_close * ray.dir;
      float d = max(length(perp) - sphere.w, 0.0);
      float x = clamp(1.0 - d / color.w, 0.0, 1.0);
      glow += color.rgb * (x * x * x);
    }
  }
  return glow;
}
#endif
