// Fresnel reflectance: what share of light a surface reflects at a given angle. Scene-free
// (no tables), so the stability probe (tests/stability) runs these very functions against
// analytic values.

// Schlick's approximation for dielectrics and for tinted mirrors (f0 per channel).
vec3 sb_fresnel_schlick(float cos_theta, vec3 f0) {
  float m = clamp(1.0 - cos_theta, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (vec3(1.0) - f0) * (m2 * m2 * m);
}

// Fresnel reflectance of a conductor with complex index n + ik, unpolarised light: this is
// what makes gold look like gold rather than like a yellow mirror.
vec3 sb_fresnel_conductor(float cos_theta, vec3 n, vec3 k) {
  float c = clamp(cos_theta, 0.0, 1.0);
  float c2 = c * c;
  vec3 nk2 = n * n + k * k;
  vec3 two_nc = 2.0 * n * c;
  vec3 rs = (nk2 - two_nc + c2) / (nk2 + two_nc + c2);
  vec3 rp = (nk2 * c2 - two_nc + 1.0) / (nk2 * c2 + two_nc + 1.0);
  return 0.5 * (rs + rp);
}
