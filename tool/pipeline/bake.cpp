#include "pipeline/bake.h"

#include <algorithm>
#include <cstdlib>

#include "core/version.h"
#include "glsl/glsl_literal.h"
#include "pipeline/primitives.h"
#include "pipeline/scene_baker.h"
#include "runtime/live_settings.h"

namespace sb {

int SceneBaker::texture_slot(int texture) {
  if (texture < 0) return -1;
  for (std::size_t i = 0; i < used_textures_.size(); ++i) {
    if (used_textures_[i] == texture) return static_cast<int>(i);
  }
  used_textures_.push_back(texture);
  return static_cast<int>(used_textures_.size()) - 1;
}

void SceneBaker::emit_materials() {
  bool normal_maps = features_.has(Feature::kNormalMapsOn);
  bool any_normal_map = false;
  Table albedo{"vec4", "sb_mat_albedo", {}}, spec{"vec4", "sb_mat_spec", {}},
      n{"vec4", "sb_mat_n", {}}, k{"vec4", "sb_mat_k", {}};
  for (const auto& m : scene_.materials) {
    int tex = texture_slot(m.texture);
    int nmap = normal_maps ? texture_slot(m.normal_map) : -1;
    any_normal_map = any_normal_map || nmap >= 0;
    albedo.rows.push_back({vec4_literal(m.color, static_cast<double>(m.kind)), m.loc});
    spec.rows.push_back({"vec4(" + glsl_float(m.specular) + ", " + glsl_float(m.shininess) + ", " +
                             glsl_float(m.ior) + ", 0.0)",
                         m.loc});
    n.rows.push_back({vec4_literal(m.n, tex), m.loc});
    k.rows.push_back({vec4_literal(m.k, nmap), m.loc});
  }
  features_.set(Feature::kGlass, uses_material(scene_, MaterialKind::Glass));
  features_.set(Feature::kMetal, uses_material(scene_, MaterialKind::Metal));
  features_.set(Feature::kNormalMaps, any_normal_map);
  features_.set(Feature::kTextures, !used_textures_.empty());
  line("const int SB_NUM_MATERIALS = " + std::to_string(scene_.materials.size()) + ";",
       scene_loc());
  for (const Table* t : {&albedo, &spec, &n, &k}) emit_table(*t);
}

void SceneBaker::emit_lights_and_glow() {
  // Lights are read through functions, not tables: the light loop then stays a loop in
  // GLSL ES 1.00 (which has no constant arrays) instead of unrolling three copies of every
  // shadow ray.
  line("const int SB_NUM_LIGHTS = " + std::to_string(scene_.lights.size()) + ";", scene_loc());
  for (const char* field : {"pos", "color"}) {
    line(std::string("vec3 sb_light_") + field + "(int i) {", scene_loc());
    line("  vec3 v = vec3(0.0);", scene_loc());
    for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
      const Light& l = scene_.lights[i];
      line("  if (i == " + std::to_string(i) +
               ") v = " + vec3_literal(std::string(field) == "pos" ? l.position : l.color) + ";",
           l.loc);
    }
    line("  return v;", scene_loc());
    line("}", scene_loc());
  }
  line("const vec3 SB_AMBIENT = " + vec3_literal(scene_.ambient) + ";", scene_loc());
  line("const vec3 SB_BACKGROUND = " + vec3_literal(scene_.sky.color) + ";", scene_loc());

  Table gs{"vec4", "sb_glow_sphere", {}}, gc{"vec4", "sb_glow_color", {}};
  for (const GlowRow& g : layout_.glows) {
    gs.rows.push_back({vec4_literal(g.sphere), g.sphere_loc});
    gc.rows.push_back({vec4_literal(g.color), g.color_loc});
  }
  emit_count("SB_NUM_GLOWS", gs.rows.size(), Feature::kGlow);
  emit_table(gs);
  emit_table(gc);
}

void SceneBaker::emit_settings() {
  const Settings& s = scene_.settings;
  auto boolean = [&](const Setting<bool>& setting, sbrt::Setting which, Feature feature) {
    const std::string name = sbrt::setting_uniform(which);
    features_.set(feature, setting.live || setting.value);
    if (setting.live) {
      line("uniform int " + name + ";  // 0 or 1", or_scene(setting.loc));
      out_.live_settings.push_back(name);
      out_.uniforms.push_back({name, "int", "setting"});
    } else if (setting.value) {
      line("const bool " + name + " = true;", or_scene(setting.loc));
    }
  };
  boolean(s.shadows, sbrt::Setting::kShadows, Feature::kShadows);
  boolean(s.glow, sbrt::Setting::kGlow, Feature::kGlowOn);
  boolean(s.normal_maps, sbrt::Setting::kNormalMaps, Feature::kNormalMapsOn);
  out_.max_depth = layout_.max_depth;
  const std::string depth = sbrt::setting_uniform(sbrt::Setting::kDepth);
  if (s.max_depth.live) {
    line("uniform int " + depth + ";", or_scene(s.max_depth.loc));
    out_.live_settings.push_back(depth);
    out_.uniforms.push_back({depth, "int", "setting"});
  } else {
    line("const int " + depth + " = " + std::to_string(s.max_depth.value) + ";",
         or_scene(s.max_depth.loc));
  }
  line("const int SB_MAX_DEPTH = " + std::to_string(layout_.max_depth) + ";",
       or_scene(s.max_depth.loc));
  line("const int SB_STACK_SIZE = " + std::to_string(layout_.stack_size) + ";",
       or_scene(s.max_depth.loc));
}

void SceneBaker::emit_textures() {
  std::size_t material_slots = used_textures_.size();
  int sky_slot = texture_slot(scene_.sky.texture);
  features_.set(Feature::kSkyTexture, sky_slot >= 0);
  features_.set(Feature::kMediump, options_.mediump);
  features_.set(Feature::kDiscardNan, options_.discard_nan);
  for (std::size_t i = 0; i < used_textures_.size(); ++i) {
    const TextureDef& t = scene_.textures[used_textures_[i]];
    std::string uniform = "t_" + t.name;
    line("uniform sampler2D " + uniform + ";", t.loc);
    out_.samplers.push_back({uniform, t.name, static_cast<int>(i)});
    out_.uniforms.push_back({uniform, "sampler2D", "texture"});
  }
  if (sky_slot >= 0) {
    line("vec3 sb_sample_sky(vec2 uv) { return texture(t_" +
             scene_.textures[scene_.sky.texture].name + ", uv).rgb; }",
         scene_.textures[scene_.sky.texture].loc);
  }
  if (!features_.has(Feature::kTextures)) return;
  // A sampler cannot be indexed in GLSL ES 1.00 / 1.20: select it by a constant chain.
  line("vec3 sb_sample_texture(int slot, vec2 uv) {", scene_loc());
  line("  vec3 c = vec3(1.0);", scene_loc());
  for (std::size_t i = 0; i < used_textures_.size(); ++i) {
    if (i >= material_slots) continue;  // the sky's own texture, sampled by sb_sample_sky
    const TextureDef& t = scene_.textures[used_textures_[i]];
    line("  if (slot == " + std::to_string(i) + ") c = texture(t_" + t.name + ", uv).rgb;", t.loc);
  }
  line("  return c;", scene_loc());
  line("}", scene_loc());
}

void SceneBaker::emit_color_mode() {
  // A colour mode's name in lower case is its swizzle (BRB: c.brb).
  auto swizzle = [](std::size_t i) {
    std::string text(sbrt::kColorModeNames[i]);
    for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return text;
  };
  auto mode = scene_.settings.color_mode;
  mode.loc = or_scene(mode.loc);
  if (!mode.live) {
    line(std::string("vec3 sb_apply_color_mode(vec3 c) { return c.") +
             swizzle(static_cast<std::size_t>(mode.value)) + "; }",
         mode.loc);
    return;
  }
  const std::string uniform = sbrt::setting_uniform(sbrt::Setting::kColorMode);
  line("uniform int " + uniform + ";", mode.loc);
  out_.live_settings.push_back(uniform);
  out_.uniforms.push_back({uniform, "int", "setting"});
  line("vec3 sb_apply_color_mode(vec3 c) {", mode.loc);
  line("  vec3 r = c;", mode.loc);
  for (std::size_t i = 1; i < sbrt::kColorModeNames.size(); ++i) {
    line("  if (" + uniform + " == " + std::to_string(i) + ") r = c." + swizzle(i) + ";", mode.loc);
  }
  line("  return r;", mode.loc);
  line("}", mode.loc);
}

std::vector<SourceLine> SceneBaker::generate() {
  SourceLoc at = scene_loc();
  line("// Scene \"" + comment_text(scene_.name) + "\", baked by shaderbake " +
           std::string(kVersion) + ".",
       at);
  // The compile stage defines SB_UNROLL for targets that need the scene loops unrolled.
  line("#ifndef SB_UNROLL", at);
  line("#define SB_UNROLL", at);
  line("#endif", at);
  // Loops over the scene's tables: unrolled with the others unless the tables are functions.
  line(options_.table_functions ? "#define SB_SCENE_LOOP" : "#define SB_SCENE_LOOP SB_UNROLL", at);
  line("uniform vec3 u_eye;", scene_.camera.loc);
  out_.uniforms.push_back({"u_eye", "vec3", "camera"});
  emit_settings();
  choose_geometry();
  choose_acceleration();
  emit_counts();
  if (features_.has(Feature::kMoving)) {
    line("uniform float u_time;", at);
    out_.uniforms.push_back({"u_time", "float", "time"});
  }
  emit_spheres();
  emit_surfaces();
  emit_hierarchy();
  emit_materials();
  emit_lights_and_glow();
  emit_textures();
  emit_color_mode();
  finish_data_texture();
  return lines_;
}

std::filesystem::path default_shader_dir() {
  if (const char* env = std::getenv("SHADERBAKE_SHADER_DIR")) return env;
  // An installed tool finds the master beside it (PREFIX/bin/shaderbake ->
  // PREFIX/share/shaderbake/shaders_src); a build tree uses the source tree's.
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    auto installed = exe.parent_path().parent_path() / "share/shaderbake/shaders_src";
    if (std::filesystem::is_regular_file(installed / "tracer.frag", ec)) return installed;
  }
  return SHADERBAKE_SOURCE_SHADER_DIR;
}

std::optional<BakedShader> bake_scene(const Scene& scene, const BakeOptions& options,
                                      Diagnostics& diags) {
  BakedShader out;
  const SceneLayout layout = layout_scene(scene);
  SceneBaker baker(scene, layout, options, out);
  std::vector<SourceLine> generated = baker.generate();
  if (!baker.error().empty()) {
    diags.error(baker.error_loc(), baker.error());
    return std::nullopt;
  }
  out.features = baker.features();
  out.trace_steps = layout.trace_steps;
  out.max_loop_trips = std::max(out.trace_steps, static_cast<int>(scene.lights.size()));
  out.max_loop_trips = std::max(out.max_loop_trips, out.bvh_nodes);
  if (options.table_functions) {
    // The scene loops stay loops too; their bound is the longest table's length.
    out.max_loop_trips = std::max(out.max_loop_trips, baker.longest_table());
  }
  generated.push_back({"const int SB_TRACE_STEPS = " + std::to_string(out.trace_steps) + ";",
                       SourceLoc{scene.file, 1, 0}});

  // The kind numbers the master tests come from the tables (primitives.h), not from its text.
  auto lines_of = [&](const std::vector<std::string>& texts) {
    std::vector<SourceLine> out_lines;
    for (const std::string& text : texts) out_lines.push_back({text, SourceLoc{scene.file, 1, 0}});
    return out_lines;
  };
  VirtualInclude vi = [&](const std::string& name) -> std::optional<std::vector<SourceLine>> {
    if (name == "scene") return generated;
    if (name == "bvh_kinds") return lines_of(bvh_kind_lines());
    if (name == "material_kinds") return lines_of(material_kind_lines());
    return std::nullopt;
  };
  const FeatureFlags flags = out.features.flags();
  auto frag = preprocess(options.shader_dir / "tracer.frag", flags, vi, diags);
  auto vert = preprocess(options.shader_dir / "quad.vert", flags, vi, diags);
  if (!frag || !vert) return std::nullopt;
  SourceLoc version_loc{(options.shader_dir / "tracer.frag").string(), 1, 0};
  out.fragment.lines.push_back({"#version 450", version_loc});
  out.fragment.lines.insert(out.fragment.lines.end(), frag->lines.begin(), frag->lines.end());
  out.fragment.dependencies = frag->dependencies;
  out.vertex = *vert;
  for (const char* name : {"u_forward", "u_right", "u_up"}) {
    out.uniforms.push_back({name, "vec3", "camera"});
  }
  out.uniforms.push_back({"u_focal", "float", "camera"});
  out.uniforms.push_back({"u_aspect", "float", "camera"});
  return out;
}

}  // namespace sb
