// The iterative Whitted trace (thesis 3.4.3): one loop with an explicit stack of pending
// rays. A surface that both reflects and refracts pushes the refracted ray and goes on with
// the reflected one; the loop ends when the current ray dies and the stack is empty.
// Written for GLSL ES 1.00: the loop has a constant bound (a ray tree of depth D has at most
// 2^D - 1 segments), and the stack is read and written through constant-bound select loops.
// Every stack entry lives in registers, so it holds what it must and no more: SB_STACK_SIZE is
// SB_MAX_DEPTH - 1 (scene_layout.h says why that is enough), and an entry keeps no level.

#if SB_HAS_GLASS
// A refracted ray waiting for its turn. The levels of the rays waiting rise strictly from the
// bottom of the stack to its top, each in 2..SB_MAX_DEPTH, so their set says each one's level:
// pending_levels holds it as a sum of 2^level, and the top's level is its highest bit.
struct Pending {
  Ray ray;
  vec3 coeff;
};

// 2^level (level in 0..SB_MAX_DEPTH), with GLSL ES 1.00's integer arithmetic.
int sb_level_bit(int level) {
  int bit = 1;
  SB_UNROLL for (int k = 1; k < SB_MAX_DEPTH + 1; k++) {
    if (k <= level) bit *= 2;
  }
  return bit;
}
#endif

vec3 sb_trace(Ray primary) {
#if !(SB_HAS_SPHERES || SB_HAS_MOVING || SB_HAS_PLANES || SB_HAS_DISCS || SB_HAS_TRIANGLES || SB_HAS_TORUS)
  // Nothing to hit (and so no glow, which needs a sphere): the loop below would return the
  // background on its first step, and this is that value without the loop, the hit record and
  // the material tables.
  return sb_background(primary.dir);
#else
  vec3 color = vec3(0.0);
  Ray ray = primary;
  vec3 coeff = vec3(1.0);
  int level = 1;
#if SB_HAS_GLASS
  Pending stack[SB_STACK_SIZE];
  SB_UNROLL for (int i = 0; i < SB_STACK_SIZE; i++) {
    stack[i] = Pending(Ray(vec3(0.0), vec3(0.0, 0.0, 1.0)), vec3(0.0));
  }
  int stack_size = 0;
  int pending_levels = 0;
#endif
  for (int step = 0; step < SB_TRACE_STEPS; step++) {
    bool alive = false;
    Hit hit = sb_find_closest(ray);
#if SB_HAS_GLOW
    if (sb_on(cfg_glow)) color += coeff * sb_glow(ray, hit.t);
#endif
    if (hit.material < 0) {
      color += coeff * sb_background(ray.dir);
    } else {
      Material m = sb_material(hit.material);
      vec3 p = ray.origin + hit.t * ray.dir;
      bool entering = dot(ray.dir, hit.normal) < 0.0;
      vec3 n = entering ? hit.normal : -hit.normal;
      vec3 albedo = m.albedo;
#if SB_HAS_TEXTURES
      if (m.texture >= 0) albedo *= sb_sample_texture(m.texture, hit.uv);
#endif
#if SB_HAS_NORMAL_MAPS
      if (sb_on(cfg_normal_maps) && m.normal_map >= 0) {
        n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
      }
#endif
      float lift = sb_offset_length(p, ray.origin, hit.scale);
      color += coeff * sb_shade(ray.dir, p, n, p + n * lift, m, albedo);
      float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
      if (level < cfg_depth && m.kind != SB_KIND_DIFFUSE && m.kind != SB_KIND_EMISSIVE) {
        alive = true;
        level++;
        vec3 reflected = reflect(ray.dir, n);
#if SB_HAS_GLASS
        if (m.kind == SB_KIND_GLASS) {
          float ior = sb_ior(hit.material);
          float eta = entering ? 1.0 / ior : ior;
          vec3 refracted = refract(ray.dir, n, eta);
          // Total internal reflection: refract() returns the zero vector.
          if (dot(refracted, refracted) > 0.0) {
            float f0 = (ior - 1.0) / (ior + 1.0);
            // Leaving the dense medium, Schlick needs the angle on the outside.
            float cos_f = entering ? cos_i : clamp(-dot(normalize(refracted), n), 0.0, 1.0);
            vec3 fresnel = sb_fresnel_schlick(cos_f, vec3(f0 * f0));
            Pending next = Pending(Ray(p + -n * lift, normalize(refracted)),
                                   coeff * (vec3(1.0) - fresnel) * albedo);
            SB_UNROLL for (int i = 0; i < SB_STACK_SIZE; i++) {
              if (i == stack_size) stack[i] = next;
            }
            stack_size++;
            pending_levels += sb_level_bit(level);
            coeff *= fresnel;
          }
        }
#endif
        if (m.kind == SB_KIND_MIRROR) coeff *= sb_fresnel_schlick(cos_i, albedo);
#if SB_HAS_METAL
        if (m.kind == SB_KIND_METAL) coeff *= sb_fresnel_conductor(cos_i, sb_metal_n(hit.material), sb_metal_k(hit.material));
#endif
        ray = Ray(p + n * lift, normalize(reflected));
      }
    }
    if (!alive) {
#if SB_HAS_GLASS
      if (stack_size == 0) break;
      stack_size--;
      SB_UNROLL for (int i = 0; i < SB_STACK_SIZE; i++) {
        if (i == stack_size) {
          ray = stack[i].ray;
          coeff = stack[i].coeff;
        }
      }
      // The top's level: the highest bit of pending_levels.
      int top_bit = 0;
      SB_UNROLL for (int k = 2; k < SB_MAX_DEPTH + 1; k++) {
        int bit = sb_level_bit(k);
        if (pending_levels >= bit) {
          level = k;
          top_bit = bit;
        }
      }
      pending_levels -= top_bit;
#else
      break;
#endif
    }
  }
  return color;
#endif
}
