#include "probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "pipeline/primitives.h"
#include "runtime/gl_program.h"
#include "runtime/hosts/osmesa_host.h"

namespace sbst {
namespace {

// The file's text, with the material kinds the baker would put in place of their include.
std::string read_source(const std::string& name) {
  std::ifstream in(std::string(SB_SOURCE_DIR) + "/shaders_src/" + name);
  std::string out, line;
  while (std::getline(in, line)) {
    if (line.rfind("#include \"sb:material_kinds\"", 0) == 0) {
      for (const std::string& kind : sb::material_kind_lines()) out += kind + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

const char* kVertex = R"(#version 450
layout(location = 0) in vec2 a_pos;
void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }
)";

// The probe's main: each mode calls the included shader functions exactly as scene.glsl and
// trace.glsl do.
const char* kProbeMain = R"(
// Moller-Trumbore as the master had it before the watertight test (det guard 1e-12), for the
// triangle case's before/after only.
float sb_hit_triangle_mt(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min) {
  vec3 p = cross(ray.dir, e2);
  float det = dot(e1, p);
  float t = SB_INF;
  if (abs(det) > 1.0e-12) {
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

layout(location = 0) out vec4 o_result;
uniform sampler2D u_origins;
uniform sampler2D u_dirs;
uniform int u_mode;
uniform vec4 u_a;
uniform vec4 u_b;
uniform vec3 u_v0, u_e1, u_e2, u_w0, u_f1, u_f2;
uniform float u_tmin;
uniform int u_count;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  Ray ray = Ray(texelFetch(u_origins, px, 0).xyz, texelFetch(u_dirs, px, 0).xyz);
  vec4 r = vec4(SB_INF, SB_INF, 0.0, 0.0);
  if (u_mode == 0) {
    r.x = sb_hit_sphere(ray, u_a, u_tmin);
  } else if (u_mode == 1) {
    r.x = sb_hit_plane(ray, u_a, u_tmin);
  } else if (u_mode == 2) {
    r.x = sb_hit_disc(ray, u_a, u_b.xyz, u_tmin);
  } else if (u_mode == 3) {
    r.x = sb_hit_triangle(ray, u_v0, u_e1, u_e2, u_tmin);
    r.y = sb_hit_triangle(ray, u_w0, u_f1, u_f2, u_tmin);
  } else if (u_mode == 4) {
    r.x = sb_hit_torus(ray, u_a.xyz, mat3(u_v0, u_e1, u_e2), u_b.x, u_b.y, u_tmin);
  } else if (u_mode == 5) {
    // trace.glsl: closest hit, n facing the ray, reflect, offset the new origin.
    vec3 p = ray.origin;
    float hits = 0.0;
    for (int i = 0; i < u_count; i++) {
      float ta = sb_hit_plane(ray, u_a, 0.0);
      float tb = sb_hit_plane(ray, u_b, 0.0);
      float t = min(ta, tb);
      if (t >= SB_INF) break;
      vec3 normal = ta < tb ? u_a.xyz : u_b.xyz;
      p = ray.origin + t * ray.dir;
      bool entering = dot(ray.dir, normal) < 0.0;
      vec3 n = entering ? normal : -normal;
      hits += 1.0;
      ray = Ray(SB_PROBE_OFFSET(p, n, 0.0), normalize(reflect(ray.dir, n)));
    }
    r = vec4(p, hits);
  } else if (u_mode == 7) {
    // A sphere hit, then trace.glsl's two secondary rays from it: the reflected one (must
    // leave a convex sphere: any hit is acne; r.w is the shadow test's answer for it, a shadow
    // ray leaving the same way) and the refracted one (must reach the far side).
    float t = sb_hit_sphere(ray, u_a, u_tmin);
    r = vec4(t, SB_INF, SB_INF, 0.0);
    if (t < SB_INF) {
      vec3 p = ray.origin + t * ray.dir;
      vec3 normal = normalize((p - u_a.xyz) + sb_sphere_arm(u_a));
      bool entering = dot(ray.dir, normal) < 0.0;
      vec3 n = entering ? normal : -normal;
      float scale = 0.0;  // scene.glsl's sb_record_sphere for rows (P, k)
      Ray reflected = Ray(SB_PROBE_OFFSET(p, n, scale), normalize(reflect(ray.dir, n)));
      r.y = sb_hit_sphere(reflected, u_a, 0.0);
      r.w = sb_hit_sphere_shadow(reflected, u_a, 0.0);
      vec3 refracted = refract(ray.dir, n, entering ? 1.0 / 1.5 : 1.5);
      if (dot(refracted, refracted) > 0.0) {
        r.z = sb_hit_sphere(Ray(SB_PROBE_OFFSET(p, -n, scale), normalize(refracted)), u_a, 0.0);
      }
    }
  } else if (u_mode == 8) {
    r.x = sb_hit_triangle_mt(ray, u_v0, u_e1, u_e2, u_tmin);
    r.y = sb_hit_triangle_mt(ray, u_w0, u_f1, u_f2, u_tmin);
  } else if (u_mode == 6) {
    // trace.glsl, a ray leaving glass (entering = false): eta = ior, TIR when refract()
    // returns zero, else the reflected share is Schlick's at the outside angle.
    float ior = u_a.x;
    vec3 n = u_b.xyz;
    vec3 refracted = refract(ray.dir, n, ior);
    float f0 = (ior - 1.0) / (ior + 1.0);
    if (dot(refracted, refracted) > 0.0) {
      float cos_f = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
      r = vec4(0.0, sb_fresnel_schlick(cos_f, vec3(f0 * f0)).x, 0.0, 0.0);
    } else {
      r = vec4(1.0, 1.0, 0.0, 0.0);
    }
  } else if (u_mode == 9) {
    // fresnel.glsl at cos(theta) = the ray origin's x: Schlick with f0 = u_a.w, and the
    // conductor with n = u_a.xyz, k = u_b.xyz.
    float c = ray.origin.x;
    r = vec4(sb_fresnel_schlick(c, vec3(u_a.w)).x, sb_fresnel_conductor(c, u_a.xyz, u_b.xyz));
  } else if (u_mode == 10) {
    // trace.glsl's offset: the hit point, the hit ray's origin and the hit's scale.
    float torus = sb_torus_scale(u_a.yz);
    r = vec4(sb_offset_length(ray.origin, ray.dir, u_a.x), torus,
             sb_offset_length(ray.origin, ray.dir, torus), 0.0);
  }
  o_result = r;
}
)";

std::string fragment_source(Formulas f) {
  // Sphere rows (P, k) (sb::sphere_surface_row), the form a scene with a ground sphere far
  // larger than its distance from the camera is baked in: the tests below probe that form.
  std::string s = "#version 450\n#define SB_HAS_TORUS 1\n#define SB_SURFACE_SPHERES 1\n";
  s += f == Formulas::Thesis
           ? "#define SB_PROBE_OFFSET(p, n, scale) ((p) + (n) * 1.0e-4)\n"
           : "#define SB_PROBE_OFFSET(p, n, scale) sb_offset_origin(p, n, ray.origin, scale)\n";
  s += read_source("common.glsl");
  s += read_source("torus.glsl");
  s += read_source(f == Formulas::Thesis ? "intersect_thesis.glsl" : "intersect.glsl");
  s += read_source("fresnel.glsl");
  s += kProbeMain;
  return s;
}

struct ProbeContext {
  std::unique_ptr<sbrt::OsmesaHost> host;
  std::map<Formulas, unsigned> programs;
  sbrt::FullscreenQuad quad;
  std::string error;
};

ProbeContext& context() {
  static ProbeContext* ctx = [] {
    auto* c = new ProbeContext;
    sbrt::OsmesaOptions options;
    options.width = 16;
    options.height = 16;
    c->host = sbrt::OsmesaHost::create(options, &c->error);
    if (!c->host) return c;
    const sbrt::GlApi& gl = c->host->gl();
    for (Formulas f : {Formulas::Thesis, Formulas::Robust}) {
      auto r = sbrt::compile_program(gl, kVertex, fragment_source(f),
                                     {{"a_pos", sbrt::FullscreenQuad::kPositionLocation}});
      if (!r.ok) {
        c->error = std::string("probe (") + formulas_name(f) + ") failed to compile:\n" + r.log;
        c->host.reset();
        return c;
      }
      c->programs[f] = r.program;
    }
    if (!c->quad.create(gl, &c->error)) c->host.reset();
    return c;
  }();
  return *ctx;
}

unsigned float_texture(const sbrt::GlApi& gl, int w, int h, const std::vector<float>& data) {
  unsigned tex = 0;
  gl.GenTextures(1, &tex);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, w, h, 0, GL_RGBA, GL_FLOAT,
                data.empty() ? nullptr : data.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return tex;
}

}  // namespace

const char* formulas_name(Formulas f) {
  return f == Formulas::Thesis ? "thesis" : "robust";
}

std::vector<glm::vec4> run_probe(Formulas formulas, const std::vector<ProbeRay>& rays,
                                 const ProbeParams& p, std::string* error) {
  ProbeContext& c = context();
  if (!c.host) {
    *error = c.error;
    return {};
  }
  if (rays.empty()) return {};
  const sbrt::GlApi& gl = c.host->gl();
  const int w = 256;
  const int h = static_cast<int>((rays.size() + w - 1) / w);
  std::vector<float> origins(static_cast<std::size_t>(w) * h * 4, 0.0f);
  std::vector<float> dirs(origins.size(), 0.0f);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      origins[i * 4 + k] = rays[i].origin[k];
      dirs[i * 4 + k] = rays[i].dir[k];
    }
  }
  unsigned program = c.programs.at(formulas);
  gl.UseProgram(program);
  gl.ActiveTexture(GL_TEXTURE0);
  unsigned t_origins = float_texture(gl, w, h, origins);
  gl.ActiveTexture(GL_TEXTURE1);
  unsigned t_dirs = float_texture(gl, w, h, dirs);
  gl.ActiveTexture(GL_TEXTURE2);
  unsigned t_out = float_texture(gl, w, h, {});
  gl.ActiveTexture(GL_TEXTURE0);
  unsigned fbo = 0;
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t_out, 0);
  std::vector<glm::vec4> out;
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    *error = "probe: the RGBA32F framebuffer is incomplete";
  } else {
    auto loc = [&](const char* name) { return gl.GetUniformLocation(program, name); };
    gl.Uniform1i(loc("u_origins"), 0);
    gl.Uniform1i(loc("u_dirs"), 1);
    gl.Uniform1i(loc("u_mode"), static_cast<int>(p.mode));
    gl.Uniform4f(loc("u_a"), p.a.x, p.a.y, p.a.z, p.a.w);
    gl.Uniform4f(loc("u_b"), p.b.x, p.b.y, p.b.z, p.b.w);
    const std::pair<const char*, const glm::vec3*> vecs[] = {{"u_v0", &p.v0}, {"u_e1", &p.e1},
                                                             {"u_e2", &p.e2}, {"u_w0", &p.w0},
                                                             {"u_f1", &p.f1}, {"u_f2", &p.f2}};
    for (const auto& [name, v] : vecs) gl.Uniform3f(loc(name), v->x, v->y, v->z);
    gl.Uniform1f(loc("u_tmin"), p.t_min);
    gl.Uniform1i(loc("u_count"), p.count);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, t_origins);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, t_dirs);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.Viewport(0, 0, w, h);
    c.quad.draw(gl);
    gl.Finish();
    std::vector<float> result(static_cast<std::size_t>(w) * h * 4, 0.0f);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, result.data());
    if (gl.GetError() != GL_NO_ERROR) {
      *error = "probe: reading the results back failed";
    } else {
      out.resize(rays.size());
      for (std::size_t i = 0; i < rays.size(); ++i) {
        out[i] = glm::vec4(result[i * 4], result[i * 4 + 1], result[i * 4 + 2], result[i * 4 + 3]);
      }
    }
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteFramebuffers(1, &fbo);
  unsigned textures[] = {t_origins, t_dirs, t_out};
  gl.DeleteTextures(3, textures);
  return out;
}

namespace {

std::string format_limit(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

void print_line(const std::string& name, const std::string& figure, double thesis, double robust,
                const std::string& threshold, const std::string& status, const std::string& claim) {
  std::printf("STABILITY | %s | %s | %.6g | %.6g | %s | %s | %s\n", name.c_str(), figure.c_str(),
              thesis, robust, threshold.c_str(), status.c_str(), claim.c_str());
  std::fflush(stdout);
}

}  // namespace

bool Bound::holds(double v) const {
  if (std::isnan(v)) return false;
  if (lower) return strict ? v > limit : v >= limit;
  return strict ? v < limit : v <= limit;
}

Bound zero() {
  return {0.0, false, false, "== 0"};
}
Bound at_most(double limit) {
  return {limit, false, false, "<= " + format_limit(limit)};
}
Bound below(double limit) {
  return {limit, false, true, "< " + format_limit(limit)};
}
Bound at_least(double limit) {
  return {limit, true, false, ">= " + format_limit(limit)};
}

void check_row(const std::string& name, const std::string& figure, double thesis, double robust,
               const Bound& bound, Thesis claim) {
  const bool robust_ok = bound.holds(robust), thesis_ok = bound.holds(thesis);
  const bool claim_ok = (claim == Thesis::Passes) == thesis_ok;
  print_line(name, figure, thesis, robust, bound.text, robust_ok ? "pass" : "FAIL",
             std::string(claim == Thesis::Fails ? "thesis fails" : "thesis passes") +
                 (claim_ok ? "" : " (CLAIM WRONG)"));
  EXPECT_TRUE(robust_ok) << name << ", " << figure << ": robust " << robust << ", bound "
                         << bound.text;
  EXPECT_TRUE(claim_ok) << name << ", " << figure << ": thesis " << thesis << ", bound "
                        << bound.text << ", claimed to "
                        << (claim == Thesis::Fails ? "fail" : "pass");
}

void print_row(const std::string& name, const std::string& figure, double thesis, double robust,
               const std::string& threshold, const std::string& status) {
  print_line(name, figure, thesis, robust, threshold, status, "not claimed");
}

}  // namespace sbst
