// Materials: read from the baked tables through their NAME_at(id) accessors (a function of
// constants on GLSL ES 1.00, which may not index arrays by a computed id).

// What shading reads. What only the next ray reads (a glass's ior, a metal's n and k) is read
// after the shadow rays, so that the registers do not hold it across them (sb_ior, sb_metal_n,
// sb_metal_k).
struct Material {
  vec3 albedo;
  float kind;
  float specular;
  float shininess;
  int texture;
  int normal_map;
};

bool sb_material_known(int id) { return id >= 0 && id < SB_NUM_MATERIALS; }

Material sb_material(int id) {
  Material m = Material(vec3(0.0), SB_KIND_DIFFUSE, 0.0, 1.0, -1, -1);
  if (sb_material_known(id)) {
    vec4 albedo = sb_mat_albedo_at(id), spec = sb_mat_spec_at(id);
    m = Material(albedo.rgb, albedo.w, spec.x, spec.y, int(sb_mat_n_at(id).w), int(sb_mat_k_at(id).w));
  }
  return m;
}

float sb_ior(int id) { return sb_material_known(id) ? sb_mat_spec_at(id).z : 1.0; }
// A metal's complex index of refraction per channel: real part n, extinction k.
vec3 sb_metal_n(int id) { return sb_material_known(id) ? sb_mat_n_at(id).rgb : vec3(1.0); }
vec3 sb_metal_k(int id) { return sb_material_known(id) ? sb_mat_k_at(id).rgb : vec3(0.0); }
