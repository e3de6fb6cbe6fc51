// The constant tables and their accessors: `const T NAME[N]` with `T NAME_at(int i)`, or a tree
// of comparisons where the target has no constant arrays; the counts; the geometry's tables.
#include <algorithm>

#include "glsl/glsl_literal.h"
#include "pipeline/primitives.h"
#include "pipeline/scene_baker.h"

namespace sb {

using glm::dvec3;
using glm::dvec4;

std::string vec3_literal(const dvec3& v) {
  return "vec3(" + glsl_float(v.x) + ", " + glsl_float(v.y) + ", " + glsl_float(v.z) + ")";
}

std::string vec4_literal(const dvec3& v, double w) {
  return "vec4(" + glsl_float(v.x) + ", " + glsl_float(v.y) + ", " + glsl_float(v.z) + ", " +
         glsl_float(w) + ")";
}

std::string vec4_literal(const dvec4& v) {
  return vec4_literal(dvec3(v), v.w);
}

std::string mat3_literal(const dvec3& a, const dvec3& b, const dvec3& c) {
  return "mat3(" + vec3_literal(a) + ", " + vec3_literal(b) + ", " + vec3_literal(c) + ")";
}

// User text inside a `//` comment: printable ASCII without '\\' (a line continuation), so it
// cannot end the comment and become code, whatever the parser let through.
std::string comment_text(const std::string& text) {
  std::string out;
  for (char c : text) out += (c >= 0x20 && c < 0x7f && c != '\\') ? c : '?';
  return out;
}

void SceneBaker::emit_table(const Table& t) {
  if (t.rows.empty()) return;
  longest_table_ = std::max(longest_table_, t.rows.size());
  if (data_mode_) return emit_data_table(t);
  const SourceLoc& at = t.rows.front().origin;
  if (options_.table_functions) {
    line(t.type + " " + t.name + "_at(int i) {", at);
    emit_table_tree(t, 0, t.rows.size(), "  ", options_.structured_groups && t.type == "mat4");
    line("}", at);
    return;
  }
  line("const " + t.type + " " + t.name + "[" + std::to_string(t.rows.size()) + "] = " + t.type +
           "[](",
       at);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    line("  " + t.rows[i].text + (i + 1 < t.rows.size() ? "," : ");"), t.rows[i].origin);
  }
  line(t.type + " " + t.name + "_at(int i) { return " + t.name + "[i]; }", at);
}

// Rows lo..hi-1 as a tree of comparisons, every row once, on its own source line. The short
// form halves while more than four rows remain, then falls through a chain of early returns
// (about log2(N) + 3 comparisons a read). A table of groups (mat4 rows: four spheres a read,
// read in the shadow loop) is `structured` instead: halves down to single rows, every `if` with
// its `else` and nothing after a branch. With the short form there, AMD's compiler (ACO)
// carried a group around the trace loop (pro-glsl100es: 144 VGPRs on gfx6-gfx9, 20 spilled on
// gfx11; 128 and none structured); every table structured held 104 but took SwiftShader's
// first frame of pro 1.24x longer, and a single-exit form drew it 1.8x slower
// (bench/results/gpustats.md, "After, part 5"). Only at --opt none (BakeOptions).
void SceneBaker::emit_table_tree(const Table& t, std::size_t lo, std::size_t hi,
                                 const std::string& indent, bool structured) {
  if (structured && hi - lo == 1) {
    line(indent + "return " + t.rows[lo].text + ";", t.rows[lo].origin);
    return;
  }
  if (!structured && hi - lo <= 4) {
    for (std::size_t i = lo; i + 1 < hi; ++i) {
      line(indent + "if (i == " + std::to_string(i) + ") return " + t.rows[i].text + ";",
           t.rows[i].origin);
    }
    line(indent + "return " + t.rows[hi - 1].text + ";", t.rows[hi - 1].origin);
    return;
  }
  std::size_t mid = lo + (hi - lo) / 2;
  line(indent + "if (i < " + std::to_string(mid) + ") {", t.rows[lo].origin);
  emit_table_tree(t, lo, mid, indent + "  ", structured);
  if (structured) {
    line(indent + "} else {", t.rows[mid].origin);
    emit_table_tree(t, mid, hi, indent + "  ", structured);
    line(indent + "}", t.rows[hi - 1].origin);
  } else {
    line(indent + "}", t.rows[mid - 1].origin);
    emit_table_tree(t, mid, hi, indent, structured);
  }
}

void SceneBaker::emit_count(const char* name, std::size_t n) {
  if (n > 0) line("const int " + std::string(name) + " = " + std::to_string(n) + ";", scene_loc());
}

void SceneBaker::emit_count(const char* name, std::size_t n, Feature feature) {
  features_.set(feature, n > 0);
  emit_count(name, n);
}

// Each primitive's count (primitives.h), and its casters' where its shadow loop stops early.
void SceneBaker::emit_counts() {
  // Shadow loops stop at the casters (the emissives come after them in each table).
  const bool shadows = features_.has(Feature::kShadows);
  for (const PrimitiveInfo& p : primitive_table()) {
    emit_count(p.count, layout_rows(layout_, p.primitive), p.feature);
    if (p.caster_count) {
      emit_count(p.caster_count, shadows ? layout_casters(layout_, p.primitive) : 0,
                 p.caster_feature);
    }
    if (p.primitive == Primitive::kSphere && options_.table_functions && !bvh_) {
      auto groups = [](std::size_t n) { return (n + kSphereGroup - 1) / kSphereGroup; };
      emit_count("SB_NUM_SPHERE_GROUPS", groups(layout_.spheres.size()), Feature::kGroupedSpheres);
      // The shadow loop is there when SB_HAS_SPHERE_CASTERS is: no flag of its own.
      emit_count("SB_NUM_SPHERE_CASTER_GROUPS", shadows ? groups(layout_.sphere_casters) : 0);
    }
  }
}

void SceneBaker::emit_spheres() {
  const bool surface = surface_spheres(layout_);
  features_.set(Feature::kSurfaceSpheres, surface);
  Table sphere = table_of("vec4", "sb_sphere", layout_.spheres, [surface](const SphereRow& r) {
    return vec4_literal(surface ? sphere_surface_row(r.sphere) : r.sphere);
  });
  // Where the tables are functions, the spheres are also read four rows per lookup.
  Table sphere_group{"mat4", "sb_sphere_group", {}};
  if (features_.has(Feature::kGroupedSpheres)) {
    const std::size_t n = sphere.rows.size();
    for (std::size_t g = 0; g * kSphereGroup < n; ++g) {
      std::string row = "mat4(";
      for (std::size_t k = 0; k < kSphereGroup; ++k) {
        row += sphere.rows[std::min(g * kSphereGroup + k, n - 1)].text;
        row += k + 1 < kSphereGroup ? ", " : ")";
      }
      sphere_group.rows.push_back({row, sphere.rows[g * kSphereGroup].origin});
    }
  }
  using M = MovingSphereRow;
  for (const Table& t : {
           sphere,
           sphere_group,
           material_table("sb_sphere_mat", layout_.spheres),
           table_of("vec4", "sb_moving_base", layout_.moving,
                    [](const M& r) { return vec4_literal(r.base); }),
           table_of("vec4", "sb_moving_u", layout_.moving,
                    [](const M& r) { return vec4_literal(r.u); }),
           table_of("vec4", "sb_moving_v", layout_.moving,
                    [](const M& r) { return vec4_literal(r.v); }),
           material_table("sb_moving_mat", layout_.moving),
       }) {
    emit_table(t);
  }
}

void SceneBaker::emit_surfaces() {
  const SceneLayout& l = layout_;
  auto radii = [](const TorusRow& r) {
    return "vec2(" + glsl_float(r.radii.x) + ", " + glsl_float(r.radii.y) + ")";
  };
  for (const Table& t : {
           table_of("vec4", "sb_plane", l.planes,
                    [](const PlaneRow& r) { return vec4_literal(r.plane); }),
           table_of("vec4", "sb_plane_u", l.planes,
                    [](const PlaneRow& r) { return vec4_literal(r.u); }),
           table_of("vec4", "sb_plane_v", l.planes,
                    [](const PlaneRow& r) { return vec4_literal(r.v); }),
           material_table("sb_plane_mat", l.planes),
           table_of("vec4", "sb_disc", l.discs,
                    [](const DiscRow& r) { return vec4_literal(r.disc); }),
           table_of("vec3", "sb_disc_n", l.discs,
                    [](const DiscRow& r) { return vec3_literal(r.normal); }),
           material_table("sb_disc_mat", l.discs),
           // A triangle is one row, mat3(v0, e1, e2): one lookup per triangle.
           table_of("mat3", "sb_tri", l.triangles,
                    [](const TriangleRow& r) { return mat3_literal(r.v0, r.e1, r.e2); }),
           material_table("sb_tri_mat", l.triangles),
           table_of("vec3", "sb_torus_centre", l.tori,
                    [](const TorusRow& r) { return vec3_literal(r.centre); }),
           table_of(
               "mat3", "sb_torus_frame", l.tori,
               [](const TorusRow& r) { return mat3_literal(r.frame[0], r.frame[1], r.frame[2]); }),
           table_of("vec2", "sb_torus_radii", l.tori, radii),
           material_table("sb_torus_mat", l.tori),
       }) {
    emit_table(t);
  }
}

}  // namespace sb
