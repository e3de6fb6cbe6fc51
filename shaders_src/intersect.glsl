// Ray/primitive intersections. Each returns the nearest t in (t_min, t_max), or SB_INF.
// Rays are normalised (|dir| = 1).

// f + s dir (f = origin - centre), to float32's precision at the result's own magnitude. For a
// far camera or a far object f and s dir are large and nearly cancel, and rounding s dir at
// their magnitude (2^-24 |s|: 6e-4 at 1e4) would move the point off the ray. So s dir is split
// into s_hi dir_hi, exact in float32 (s_hi has at most 11 significant bits, dir_hi at most 13),
// and a small remainder; f + s_hi dir_hi is a difference of two nearby floats and itself exact
// (Sterbenz). Only floor and powers of two: no fma, no `precise`, nothing a compiler may
// reassociate, so it holds on every target (a fused multiply-add gives the same result). f
// itself is exact when origin and centre are close or one of them is 0 or coarse, which the
// camera-relative baking (scene "origin") makes the rule.
vec3 sb_ray_point(vec3 f, vec3 dir, float s) {
  float as = abs(s);
  float q = as < 2048.0 ? 1.0 : (as < 32768.0 ? 16.0 : (as < 524288.0 ? 256.0 : 4096.0));
  float s_hi = floor(s / q) * q;
  vec3 d_hi = floor(dir * 4096.0) * (1.0 / 4096.0);
  return (f + s_hi * d_hi) + (s_hi * (dir - d_hi) + (s - s_hi) * dir);
}

#if !SB_SURFACE_SPHERES
// Sphere, in the Ray Tracing Gems (2019) ch. 7 form: the discriminant is computed as
// r^2 - |f - (f.d)d|^2, which does not cancel catastrophically for far spheres, and the
// two roots come from the stable q = b' + sign(b') sqrt(disc).
float sb_sphere_roots(vec3 f, vec3 perp, float b, float r2, float t_min) {
  float disc = r2 - dot(perp, perp);
  float t = SB_INF;
  if (disc >= 0.0) {
    float c = dot(f, f) - r2;
    float q = b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
    float t0 = q != 0.0 ? c / q : 0.0;
    float t1 = q;
    float near_t = min(t0, t1);
    float far_t = max(t0, t1);
    t = near_t > t_min ? near_t : (far_t > t_min ? far_t : SB_INF);
  }
  return t;
}

float sb_hit_sphere(Ray ray, vec4 sphere, float t_min) {
  vec3 f = ray.origin - sphere.xyz;
  float b = -dot(f, ray.dir);
  return sb_sphere_roots(f, sb_ray_point(f, ray.dir, b), b, sphere.w * sphere.w, t_min);
}

// Shadow rays, the hottest loop (every caster for every light): the same test with the plain
// f + b dir. A shadow ray starts on a surface of the (camera-relative) scene, so b is the
// distance to a nearby occluder and b dir rounds at its small magnitude; an occluder far away
// subtends too small an angle for a 2^-24 |b| error in its silhouette to show.
float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min) {
  vec3 f = ray.origin - sphere.xyz;
  float b = -dot(f, ray.dir);
  return sb_sphere_roots(f, f + b * ray.dir, b, sphere.w * sphere.w, t_min);
}
#else
// The same tests on rows (P, k) (common.glsl): c = |f|^2 - r^2 is measured from the surface
// point P, with fp = origin - P and arm = P - C: c = fp.(fp + 2 arm), which does not cancel
// where |f|^2 and r^2 do (an origin near a sphere far larger than the scene: |f|^2 - r^2 at
// r = 6.4e6 rounds at 2.4e6, and the ground moved by 0.2 units). With c exact, b^2 - c is the
// better discriminant where b^2 < r^2 (the ray's closest approach is nearer than a radius: a
// ground near the horizon, where r^2 - |perp|^2 rounds at r^2 and put hit points 0.05 units
// below the surface at r = 1e6); a far small sphere keeps r^2 - |perp|^2. The shadow test
// takes the plain f + b dir, as above.
float sb_sphere_surface_test(Ray ray, vec4 sphere, bool shadow, float t_min) {
  vec3 fp = ray.origin - sphere.xyz;
  vec3 arm = sb_sphere_arm(sphere);
  vec3 f = fp + arm;
  float b = -dot(f, ray.dir);
  float c = dot(fp, f + arm);
  float r2 = dot(arm, arm);
  vec3 perp = shadow ? f + b * ray.dir : sb_ray_point(f, ray.dir, b);
  float disc = b * b < r2 ? b * b - c : r2 - dot(perp, perp);
  float t = SB_INF;
  if (disc >= 0.0) {
    float q = b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc);
    float t0 = q != 0.0 ? c / q : 0.0;
    float t1 = q;
    float near_t = min(t0, t1);
    float far_t = max(t0, t1);
    t = near_t > t_min ? near_t : (far_t > t_min ? far_t : SB_INF);
  }
  return t;
}

float sb_hit_sphere(Ray ray, vec4 sphere, float t_min) {
  return sb_sphere_surface_test(ray, sphere, false, t_min);
}

float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min) {
  return sb_sphere_surface_test(ray, sphere, true, t_min);
}
#endif

// Plane dot(n, p) = d. Rays parallel to the plane miss (no division by zero).
float sb_hit_plane(Ray ray, vec4 plane, float t_min) {
  float denom = dot(plane.xyz, ray.dir);
  float t = SB_INF;
  if (abs(denom) > 1.0e-12) {
    float tp = (plane.w - dot(plane.xyz, ray.origin)) / denom;
    t = tp > t_min ? tp : SB_INF;
  }
  return t;
}

// Disc: the plane through the centre, then the distance test in plane coordinates.
float sb_hit_disc(Ray ray, vec4 centre_radius, vec3 normal, float t_min) {
  float t = sb_hit_plane(ray, vec4(normal, dot(normal, centre_radius.xyz)), t_min);
  if (t < SB_INF) {
    vec3 q = ray.origin - centre_radius.xyz + t * ray.dir;
    t = dot(q, q) <= centre_radius.w * centre_radius.w ? t : SB_INF;
  }
  return t;
}

// Triangle: the watertight test of Woop, Benthin and Wald (JCGT 2013). The vertices are
// taken relative to the ray origin and sheared so that the ray runs along +z; the three edge
// functions then depend only on the two vertices of their edge, so two triangles sharing an
// edge (the two halves of a baked quad share v0 and the diagonal, bit for bit) never both
// miss a ray through it. Moller-Trumbore computes the shared edge's barycentric differently
// for each triangle and leaks there (tests/stability). Both sides hit. The axis permutation
// is done with swizzles (no dynamic vector indexing, which GLSL ES 1.00 lacks).
vec3 sb_permute(vec3 v, int kz) {
  return kz == 0 ? v.yzx : (kz == 1 ? v.zxy : v);
}

// The 2D edge function p x q, made exactly antisymmetric: the pair is put in a fixed order
// first, so edge(q, p) is bit for bit -edge(p, q) even where the compiler fuses the products
// into an fma (llvmpipe does), and a shared edge's two triangles cannot both reject a ray.
float sb_edge(vec2 p, vec2 q) {
  bool swap = p.x > q.x || (p.x == q.x && p.y > q.y);
  vec2 lo = swap ? q : p;
  vec2 hi = swap ? p : q;
  float e = lo.x * hi.y - lo.y * hi.x;
  return swap ? -e : e;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min) {
  vec3 ad = abs(ray.dir);
  int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  vec3 d = sb_permute(ray.dir, kz);
  vec3 a = sb_permute(v0 - ray.origin, kz);
  vec3 b = a + sb_permute(e1, kz);
  vec3 c = a + sb_permute(e2, kz);
  // Keep the winding: a negative z component swaps x and y.
  if (d.z < 0.0) {
    d = d.yxz;
    a = a.yxz;
    b = b.yxz;
    c = c.yxz;
  }
  float sx = d.x / d.z;
  float sy = d.y / d.z;
  float sz = 1.0 / d.z;
  vec2 a2 = a.xy - vec2(sx, sy) * a.z;
  vec2 b2 = b.xy - vec2(sx, sy) * b.z;
  vec2 c2 = c.xy - vec2(sx, sy) * c.z;
  float u = sb_edge(c2, b2);
  float v = sb_edge(a2, c2);
  float w = sb_edge(b2, a2);
  float t = SB_INF;
  bool outside = (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0);
  float det = u + v + w;
  if (!outside && det != 0.0) {
    float tt = (u * a.z + v * b.z + w * c.z) * sz / det;
    t = tt > t_min ? tt : SB_INF;
  }
  return t;
}

#if SB_HAS_TORUS
// One Newton step on the torus's implicit quartic along the ray,
// f(t) = (|p|^2 + R^2 - r^2)^2 - 4 R^2 |p.xy|^2 with p = ro + t rd: the analytic solver's
// roots carry its cancellation; sb_torus_take's two steps take t to nearly float32's own
// precision, even from a root of a close pair (a ray leaving the tube at a grazing angle).
float sb_torus_newton(vec3 ro, vec3 rd, float big_r, float small_r, float t) {
  vec3 p = ro + t * rd;
  float big_r2 = big_r * big_r;
  float k = dot(p, p) + big_r2 - small_r * small_r;
  float f = k * k - 4.0 * big_r2 * dot(p.xy, p.xy);
  float df = 4.0 * k * dot(p, rd) - 8.0 * big_r2 * dot(p.xy, rd.xy);
  float dt = df != 0.0 ? f / df : 0.0;
  return abs(dt) < 0.1 * small_r ? t - dt : t;
}

// The nearer of `best` and root t (refined) beyond t_min. Every root is refined before it is
// judged: a ray that starts on the tube (a reflection, a shadow ray) has a root at about
// -offset, which the solver's error may put on either side of 0; refined, it lands where it
// belongs, behind the origin, and the next root is taken (no self-hit; tests/stability).
float sb_torus_take(float best, vec3 ro, vec3 rd, float big_r, float small_r, float t,
                    float t_min) {
  float tr = t;
  if (t < SB_INF) {
    tr = sb_torus_newton(ro, rd, big_r, small_r, t);
    tr = sb_torus_newton(ro, rd, big_r, small_r, tr);
  }
  return tr > t_min ? min(best, tr) : best;
}

// A torus at `centre` whose local frame is (axis_x, axis_y, axis_z = the symmetry axis).
// The ray origin moves to the bounding sphere's entry point (radius R + 2r) before the
// quartic, forwards for a far origin and backwards for one inside the sphere: the quartic is
// then always solved from a point at least r from the tube. From an origin on the tube (every
// secondary ray the torus spawns) one root is about 0 and Quilez's solver loses the others in
// float32 (6% of such rays misclassified, tests/stability). f + shift dir is computed by
// sb_ray_point so that the shifted origin is a small vector exact to its own precision, and
// rotating it into the frame loses nothing.
float sb_hit_torus(Ray ray, vec3 centre, mat3 frame, float big_r, float small_r, float t_min) {
  vec3 f = ray.origin - centre;
  float bound = big_r + 2.0 * small_r;
  float b = dot(f, ray.dir);
  vec3 perp = f - b * ray.dir;
  float disc = bound * bound - dot(perp, perp);
  float t = SB_INF;
  if (disc > 0.0) {
    float sq = sqrt(disc);
    float shift = -b - sq;
    // In units of R (a torus of major radius 1): the quartic's coefficients grow like R^12
    // in absolute units (qq^3 passes float32's range near R = 1.7e3) and the solver's
    // thresholds are absolute; in units of R they are relative to the torus's own size.
    float inv_r = 1.0 / big_r;
    float s = small_r * inv_r;
    vec3 ro = (sb_ray_point(f, ray.dir, shift) * frame) * inv_r;
    vec3 rd = ray.dir * frame;
    vec4 roots = sb_torus_roots(ro, rd, 1.0, s);
    float tl_min = (t_min - shift) * inv_r;
    float tl = sb_torus_take(SB_INF, ro, rd, 1.0, s, roots.x, tl_min);
    tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.y, tl_min);
    tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.z, tl_min);
    tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.w, tl_min);
    t = tl < SB_INF ? tl * big_r + shift : SB_INF;
  }
  return t;
}
#endif
