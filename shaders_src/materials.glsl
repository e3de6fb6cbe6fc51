// Materials: read from the baked tables through their NAME_at(id) accessors (a function of
// constants on GLSL ES 1.00, which may not index arrays by a computed id).

struct Material {
  vec3 albedo;
  float kind;
  float specular;
  float shininess;
  float ior;
  vec3 n;  // metal: real part of the complex index, per channel
  vec3 k;  // metal: extinction coefficient, per channel
  int texture;
  int normal_map;
};

Material sb_material(int id) {
  Material m = Material(vec3(0.0), SB_KIND_DIFFUSE, 0.0, 1.0, 1.0, vec3(1.0), vec3(0.0), -1, -1);
  if (id >= 0 && id < SB_NUM_MATERIALS) {
    vec4 albedo = sb_mat_albedo_at(id), spec = sb_mat_spec_at(id);
    vec4 n = sb_mat_n_at(id), k = sb_mat_k_at(id);
    m = Material(albedo.rgb, albedo.w, spec.x, spec.y, spec.z, n.rgb, k.rgb, int(n.w), int(k.w));
  }
  return m;
}
