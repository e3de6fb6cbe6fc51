// Baking: the shipped scenes bake, unused features leave no code behind, the source map leads
// every line back to where it was written, and errors in the master shader are reported at
// their own file and line.
#include "pipeline/bake.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "pipeline/primitives.h"
#include "render/render.h"
#include "scene/object_types.h"
#include "scene/scene.h"
#include "support/render_request.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;
const fs::path kShaderDir = kSourceDir / "shaders_src";

Scene load(const std::string& name) {
  Diagnostics diags;
  auto scene = load_scene(kSourceDir / "variants" / (name + ".json"), diags);
  EXPECT_TRUE(scene) << format_diagnostics(diags);
  return scene ? *scene : Scene{};
}

std::optional<BakedShader> bake(const Scene& scene, Diagnostics& diags,
                                const fs::path& shader_dir = kShaderDir) {
  return bake_scene(scene, BakeOptions{shader_dir}, diags);
}

std::string bake_text(const Scene& scene) {
  Diagnostics diags;
  auto baked = bake(scene, diags);
  EXPECT_TRUE(baked) << format_diagnostics(diags);
  return baked ? baked->fragment.str() : std::string();
}

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// The 1-based number of the first line of `text` that contains `what`, or 0.
int line_of(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (contains(line, what)) return n;
  }
  return 0;
}

// A private copy of the master shader directory, removed at the end of the test.
class ShaderCopy {
 public:
  ShaderCopy() {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("shaderbake_bake_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const auto& entry : fs::directory_iterator(kShaderDir)) {
      fs::copy(entry.path(), dir_ / entry.path().filename(), fs::copy_options::recursive);
    }
  }
  ~ShaderCopy() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const fs::path& dir() const { return dir_; }
  fs::path file(const std::string& name) const { return dir_ / name; }
  // The name the preprocessor reports for a file of this directory.
  std::string reported(const std::string& name) const {
    return (dir_ / name).lexically_normal().string();
  }
  // Replaces the first occurrence of `from` in `name`; returns its 1-based line.
  int edit(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = read_text(file(name));
    auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << name << " has no '" << from << "'";
    if (at == std::string::npos) return 0;
    int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    text.replace(at, from.size(), to);
    write_text(file(name), text);
    return line;
  }

 private:
  fs::path dir_;
};

const Diagnostic* find_error(const Diagnostics& diags, const std::string& fragment) {
  for (const auto& d : diags.all()) {
    if (d.severity == Severity::Error && contains(d.message, fragment)) return &d;
  }
  return nullptr;
}

TEST(BakeTest, LiteAndProBake) {
  for (const char* name : {"lite", "pro"}) {
    SCOPED_TRACE(name);
    Scene scene = load(name);
    Diagnostics diags;
    auto baked = bake(scene, diags);
    ASSERT_TRUE(baked) << format_diagnostics(diags);
    EXPECT_FALSE(diags.has_errors()) << format_diagnostics(diags);
    EXPECT_EQ(baked->fragment.lines.front().text, "#version 450");
    EXPECT_FALSE(baked->vertex.lines.empty());
    EXPECT_TRUE(contains(baked->fragment.str(), "void main()"));
    EXPECT_TRUE(contains(baked->fragment.str(), "// Scene \"" + std::string(name) + "\""));
  }
}

TEST(BakeTest, LiteHasNoTorusOrBoxCode) {
  const std::string text = bake_text(load("lite"));
  ASSERT_FALSE(text.empty());
  std::string lower = text;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  EXPECT_FALSE(contains(lower, "torus"));
  EXPECT_FALSE(contains(text, "SB_NUM_TORI"));
  // A box would add 12 triangles: only the mirror's 2 are there.
  EXPECT_TRUE(contains(text, "const int SB_NUM_TRIANGLES = 2;"));
  EXPECT_TRUE(contains(text, "const mat3 sb_tri[2] = mat3[]("));
  // No plane in lite either.
  EXPECT_FALSE(contains(text, "sb_plane"));
}

TEST(BakeTest, ProHasTorusCode) {
  const std::string text = bake_text(load("pro"));
  EXPECT_TRUE(contains(text, "float sb_hit_torus("));
  EXPECT_TRUE(contains(text, "vec3 sb_torus_normal("));
  EXPECT_TRUE(contains(text, "const int SB_NUM_TORI = 1;"));
  // The box is baked as 12 triangles after the mirror's 2.
  EXPECT_TRUE(contains(text, "const int SB_NUM_TRIANGLES = 14;"));
  EXPECT_TRUE(contains(text, "const int SB_NUM_SPHERES = 108;"));
  EXPECT_TRUE(contains(text, "const int SB_NUM_MOVING = 2;"));
}

// GLSL ES 1.00's tables are functions, and the spheres are read four rows per lookup: pro's
// 108 spheres are 27 groups, the shadow loop's 107 casters too, and every row is in a group.
TEST(BakeTest, TableFunctionsReadSpheresFourAtATime) {
  Scene scene = load("pro");
  BakeOptions options{kShaderDir};
  options.table_functions = true;
  options.structured_groups = true;  // as compile bakes glsl100es at --opt none
  Diagnostics diags;
  auto baked = bake_scene(scene, options, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  const std::string text = baked->fragment.str();
  EXPECT_TRUE(contains(text, "const int SB_NUM_SPHERE_GROUPS = 27;"));
  EXPECT_TRUE(contains(text, "const int SB_NUM_SPHERE_CASTER_GROUPS = 27;"));
  EXPECT_TRUE(contains(text, "mat4 sb_sphere_group_at(int i) {"));
  EXPECT_FALSE(contains(text, "const vec4 sb_sphere["));  // no constant arrays in ES 1.00
  EXPECT_TRUE(contains(text, "mat3 sb_tri_at(int i) {"));
  // One leaf per group in the lookup tree, which is structured: every `if` has its `else`, so
  // no leaf falls through to the next rows (with fall-through, AMD's compiler kept a group alive
  // across the trace loop: GpuStats.ShippedVariantsRunTwoWavesOnGcnWithoutSpills).
  const std::size_t begin = text.find("mat4 sb_sphere_group_at(int i) {");
  const std::string body = text.substr(begin, text.find("\n}\n", begin) - begin);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = body.find(what); at != std::string::npos; at = body.find(what, at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count("return mat4("), 27u);
  EXPECT_EQ(count("if ("), 26u);
  EXPECT_EQ(count("} else {"), 26u);
  // The other tables keep the short form: a chain of early returns.
  EXPECT_TRUE(contains(text, "if (i == 0) return 2;")) << "sb_sphere_mat_at";
  // So do the groups at the levels that inline (size, speed).
  options.structured_groups = false;
  baked = bake_scene(scene, options, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  const std::string inlined = baked->fragment.str();
  const std::size_t from = inlined.find("mat4 sb_sphere_group_at(int i) {");
  ASSERT_NE(from, std::string::npos);
  const std::string group = inlined.substr(from, inlined.find("\n}\n", from) - from);
  EXPECT_FALSE(contains(group, "else")) << group;
  EXPECT_TRUE(contains(group, "if (i == 1) return mat4(")) << group;
}

TEST(BakeTest, ShadowsPinnedOffRemoveTheShadowCode) {
  Scene scene = load("lite");
  const std::string live = bake_text(scene);
  ASSERT_TRUE(contains(live, "bool sb_occluded("));
  ASSERT_TRUE(contains(live, "uniform int cfg_shadows;") ||
              contains(live, "uniform bool cfg_shadows;"));

  scene.settings.shadows = {false, false, {}};
  const std::string off = bake_text(scene);
  ASSERT_FALSE(off.empty());
  EXPECT_FALSE(contains(off, "sb_occluded"));
  EXPECT_FALSE(contains(off, "cfg_shadows"));
  EXPECT_FALSE(contains(off, "SB_NUM_SPHERE_CASTERS"));

  scene.settings.shadows = {true, false, {}};
  const std::string on = bake_text(scene);
  EXPECT_TRUE(contains(on, "const bool cfg_shadows = true;"));
  EXPECT_TRUE(contains(on, "bool sb_occluded("));
}

TEST(BakeTest, PinnedSettingsBecomeConstants) {
  Scene scene = load("lite");
  scene.settings.max_depth = {3, false, {}};
  scene.settings.color_mode = {ColorMode::GGR, false, {}};
  scene.settings.glow = {false, false, {}};
  Diagnostics diags;
  auto baked = bake(scene, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  const std::string text = baked->fragment.str();
  EXPECT_TRUE(contains(text, "const int cfg_depth = 3;"));
  EXPECT_TRUE(contains(text, "const int SB_MAX_DEPTH = 3;"));
  EXPECT_TRUE(contains(text, "const int SB_STACK_SIZE = 2;"));   // levels 2 and 3 may wait
  EXPECT_TRUE(contains(text, "const int SB_TRACE_STEPS = 7;"));  // glass: 2^3 - 1
  EXPECT_TRUE(contains(text, "vec3 sb_apply_color_mode(vec3 c) { return c.ggr; }"));
  EXPECT_FALSE(contains(text, "cfg_color_mode"));
  EXPECT_FALSE(contains(text, "cfg_glow"));
  EXPECT_FALSE(contains(text, "sb_glow"));
  for (const auto& name : baked->live_settings) {
    EXPECT_NE(name, "cfg_depth");
    EXPECT_NE(name, "cfg_color_mode");
  }
}

TEST(BakeTest, SceneWithoutTexturesHasNoSampler) {
  Scene scene = load("lite");
  ASSERT_TRUE(contains(bake_text(scene), "sampler2D"));
  scene.textures.clear();
  scene.sky.texture = -1;
  for (auto& m : scene.materials) m.texture = m.normal_map = -1;
  Diagnostics diags;
  auto baked = bake(scene, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  const std::string text = baked->fragment.str();
  EXPECT_FALSE(contains(text, "sampler2D"));
  EXPECT_FALSE(contains(text, "texture("));
  EXPECT_FALSE(contains(text, "sb_sample_sky"));
  EXPECT_TRUE(baked->samplers.empty());
}

TEST(BakeTest, SourceMapCoversEveryLine) {
  for (const char* name : {"lite", "pro"}) {
    SCOPED_TRACE(name);
    Scene scene = load(name);
    Diagnostics diags;
    auto baked = bake(scene, diags);
    ASSERT_TRUE(baked) << format_diagnostics(diags);
    for (std::size_t i = 0; i < baked->fragment.lines.size(); ++i) {
      const SourceLine& l = baked->fragment.lines[i];
      EXPECT_FALSE(l.origin.file.empty()) << "line " << i + 1 << ": " << l.text;
      EXPECT_GE(l.origin.line, 1) << "line " << i + 1 << ": " << l.text;
    }
    for (std::size_t i = 0; i < baked->vertex.lines.size(); ++i) {
      EXPECT_FALSE(baked->vertex.lines[i].origin.file.empty()) << "vertex line " << i + 1;
    }
  }
}

TEST(BakeTest, SourceMapLeadsSphereRowsToTheSceneFile) {
  Scene scene = load("lite");
  Diagnostics diags;
  auto baked = bake(scene, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  const std::string json = read_text(kSourceDir / "variants" / "lite.json");
  // The earth: {"type": "sphere", "centre": [0, 1.6, 0], "radius": 1.5, ...}, baked relative
  // to the default camera at (0, 3, 12).
  const int scene_line = line_of(json, "\"centre\": [0, 1.6, 0], \"radius\": 1.5");
  ASSERT_GT(scene_line, 0);
  const std::string row = "  vec4(0.0, -1.4, -12.0, 1.5),";
  int baked_line = 0;
  for (std::size_t i = 0; i < baked->fragment.lines.size(); ++i) {
    if (baked->fragment.lines[i].text == row) baked_line = static_cast<int>(i) + 1;
  }
  ASSERT_GT(baked_line, 0) << "no sphere row '" << row << "'";
  SourceLoc origin = baked->fragment.origin(baked_line, 7);
  EXPECT_EQ(origin.file, scene.file);
  EXPECT_EQ(origin.line, scene_line);
  EXPECT_EQ(origin.column, 7);  // a compiler's column is kept

  // The moon's orbit rows map to the moon's object, whose "{" is four lines above its material.
  const int moon_line = line_of(json, "\"material\": \"moon\"") - 4;
  int moving_line = 0;
  for (std::size_t i = 0; i < baked->fragment.lines.size(); ++i) {
    if (baked->fragment.lines[i].text == "  vec4(0.0, -0.8, -12.0, 0.4),")
      moving_line = static_cast<int>(i) + 1;
  }
  ASSERT_GT(moving_line, 0);
  EXPECT_EQ(baked->fragment.origin(moving_line).line, moon_line);

  // Lines from the master shader map to their include file and line.
  const std::string intersect = read_text(kShaderDir / "intersect.glsl");
  const std::string fn = "float sb_hit_sphere(Ray ray, vec4 sphere, float t_min) {";
  int fn_line = 0;
  for (std::size_t i = 0; i < baked->fragment.lines.size(); ++i) {
    if (baked->fragment.lines[i].text == fn) fn_line = static_cast<int>(i) + 1;
  }
  ASSERT_GT(fn_line, 0);
  EXPECT_EQ(baked->fragment.origin(fn_line).file,
            (kShaderDir / "intersect.glsl").lexically_normal().string());
  EXPECT_EQ(baked->fragment.origin(fn_line).line, line_of(intersect, fn));
}

// Lines baked from settings the scene leaves out have no origin: emit_settings and
// emit_color_mode use Setting::loc, which stays empty for a defaulted setting (bake.cpp).
// Enable once those lines fall back to the scene file.
TEST(BakeTest, DefaultedSettingsStillHaveAnOrigin) {
  Diagnostics diags;
  auto scene = parse_scene(R"({
  "name": "t",
  "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
  "materials": {"m": {"type": "diffuse"}},
  "lights": [{"position": [0, 5, 0]}],
  "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}]
})",
                           "defaults.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  auto baked = bake(*scene, diags);
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  for (std::size_t i = 0; i < baked->fragment.lines.size(); ++i) {
    const SourceLine& l = baked->fragment.lines[i];
    EXPECT_FALSE(l.origin.file.empty()) << "line " << i + 1 << ": " << l.text;
  }
}

TEST(BakeTest, GlslErrorInAnIncludeIsReportedThere) {
  ShaderCopy copy;
  const int broken = copy.edit("intersect.glsl", "float disc = r2 - dot(perp, perp);",
                               "float disc = r2 - * dot(perp, perp);");
  ASSERT_GT(broken, 0);
  Scene scene = load("lite");
  Diagnostics diags;
  // Baking does not parse GLSL, so it succeeds; the driver finds the error.
  auto baked = bake(scene, diags, copy.dir());
  ASSERT_TRUE(baked) << format_diagnostics(diags);
  auto result = render_osmesa(
      sb_test::render_request(scene, baked->vertex, baked->fragment, 8, 8, scene.camera), diags);
  EXPECT_FALSE(result);
  ASSERT_TRUE(diags.has_errors());
  SCOPED_TRACE(format_diagnostics(diags));
  const Diagnostic* d = nullptr;
  for (const auto& item : diags.all()) {
    if (item.severity == Severity::Error && item.loc.line > 0 && !d) d = &item;
  }
  ASSERT_NE(d, nullptr) << "no error with a line";
  EXPECT_EQ(d->loc.file, copy.reported("intersect.glsl"));
  EXPECT_EQ(d->loc.line, broken);
  EXPECT_GT(d->loc.column, 0);
  EXPECT_TRUE(contains(format_diagnostic(*d), "intersect.glsl:" + std::to_string(broken) + ":"));
}

TEST(BakeTest, MissingIncludeIsReportedAtTheInclude) {
  ShaderCopy copy;
  const int line =
      copy.edit("tracer.frag", "#include \"camera.glsl\"", "#include \"missing.glsl\"");
  ASSERT_GT(line, 0);
  Scene scene = load("lite");
  Diagnostics diags;
  EXPECT_FALSE(bake(scene, diags, copy.dir()));
  const Diagnostic* d = find_error(diags, "missing.glsl");
  ASSERT_NE(d, nullptr) << format_diagnostics(diags);
  EXPECT_TRUE(contains(d->message, "cannot open include file")) << d->message;
  EXPECT_EQ(d->loc.file, copy.reported("tracer.frag"));
  EXPECT_EQ(d->loc.line, line);
  EXPECT_EQ(d->loc.column, 1);
}

TEST(BakeTest, IncludeCycleIsReportedAtTheInclude) {
  ShaderCopy copy;
  // common.glsl -> loop.glsl -> common.glsl
  write_text(copy.file("loop.glsl"), "// Includes its includer.\n#include \"common.glsl\"\n");
  const int line =
      copy.edit("common.glsl", "const float SB_PI", "#include \"loop.glsl\"\nconst float SB_PI");
  ASSERT_GT(line, 0);
  Scene scene = load("lite");
  Diagnostics diags;
  EXPECT_FALSE(bake(scene, diags, copy.dir()));
  const Diagnostic* d = find_error(diags, "include cycle");
  ASSERT_NE(d, nullptr) << format_diagnostics(diags);
  EXPECT_TRUE(contains(d->message, "common.glsl")) << d->message;
  EXPECT_EQ(d->loc.file, copy.reported("loop.glsl"));
  EXPECT_EQ(d->loc.line, 2);
  EXPECT_EQ(d->loc.column, 1);
}

TEST(BakeTest, UnknownFeatureFlagIsAnError) {
  ShaderCopy copy;
  const int line =
      copy.edit("shading.glsl", "vec3 sb_background(vec3 dir) {",
                "#if SB_HAS_FOG\nvec3 sb_fog;\n#endif\nvec3 sb_background(vec3 dir) {");
  ASSERT_GT(line, 0);
  Scene scene = load("lite");
  Diagnostics diags;
  EXPECT_FALSE(bake(scene, diags, copy.dir()));
  const Diagnostic* d = find_error(diags, "unknown feature flag 'SB_HAS_FOG'");
  ASSERT_NE(d, nullptr) << format_diagnostics(diags);
  EXPECT_EQ(d->loc.file, copy.reported("shading.glsl"));
  EXPECT_EQ(d->loc.line, line);
}

// The primitive table (pipeline/primitives.h) is the one place of the BVH leaf kinds and the
// material kinds: the master spells no number of either, the baked shader defines every kind
// once with the table's number, and each kind fits the leaf code's three bits.
TEST(BakeTest, KindNumbersComeFromTheTablesOnly) {
  const std::regex spelt(R"(const\s+(int|float)\s+SB_(BVH_[A-Z_]*|KIND_[A-Z_]+)\s*=\s*[0-9])");
  for (const auto& entry : fs::directory_iterator(kShaderDir)) {
    const std::string text = read_text(entry.path());
    std::smatch m;
    EXPECT_FALSE(std::regex_search(text, m, spelt))
        << entry.path().filename() << " spells a kind number: " << m.str();
  }
  Scene scene = load("pro");
  scene.acceleration.value = Acceleration::Bvh;
  const std::string text = bake_text(scene);
  ASSERT_TRUE(contains(text, "SB_BVH_NODES")) << "pro did not bake with the BVH";
  std::set<int> numbers;
  for (const PrimitiveInfo& p : primitive_table()) {
    for (const bool emissive : {false, true}) {
      const char* name = emissive ? p.bvh_emissive_kind : p.bvh_kind;
      if (name == nullptr) continue;
      const int kind = bvh_kind(p.primitive, emissive);
      EXPECT_GT(kind, 0) << name;
      EXPECT_LT(kind, 8) << name << ": the leaf code keeps a kind in 3 bits (bvh.glsl)";
      EXPECT_EQ(bvh_kind_primitive(kind), p.primitive) << name;
      EXPECT_TRUE(numbers.insert(kind).second) << name << " shares its number";
      const std::string line =
          "const int " + std::string(name) + " = " + std::to_string(kind) + ";";
      EXPECT_TRUE(contains(text, line)) << line;
      EXPECT_EQ(text.find("const int " + std::string(name) + " "),
                text.rfind("const int " + std::string(name) + " "))
          << name << " is defined twice";
    }
  }
  EXPECT_EQ(static_cast<int>(numbers.size()), bvh_kind_count());
  for (int k = 0; k < kMaterialKindCount; ++k) {
    std::string name(material_kind_name(static_cast<MaterialKind>(k)));
    for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const std::string line = "const float SB_KIND_" + name + " = " + std::to_string(k) + ".0;";
    EXPECT_TRUE(contains(text, line)) << line;
  }
}

// Every object type the scene file knows (scene.h's object_types(), which parses them) becomes
// rows of some primitive of the baker's table, and every primitive names known object types;
// the primitives are in enum order, and each has its own count and feature.
TEST(BakeTest, EveryObjectTypeHasAPrimitive) {
  std::set<ObjectType> parsed, baked;
  for (const ObjectTypeInfo& t : object_types()) {
    EXPECT_TRUE(parsed.insert(t.type).second) << t.json << " is listed twice";
    EXPECT_NE(t.parse, nullptr) << t.json;
  }
  std::set<std::string> counts;
  std::set<Feature> features;
  for (std::size_t i = 0; i < primitive_table().size(); ++i) {
    const PrimitiveInfo& p = primitive_table()[i];
    EXPECT_EQ(static_cast<std::size_t>(p.primitive), i) << p.name;
    EXPECT_TRUE(counts.insert(p.count).second) << p.name;
    EXPECT_TRUE(features.insert(p.feature).second) << p.name;
    EXPECT_FALSE(p.objects.empty()) << p.name;
    for (ObjectType o : p.objects) {
      EXPECT_TRUE(parsed.count(o)) << p.name << " comes from an object type the parser lacks";
      baked.insert(o);
    }
    if (p.bvh_kind) {
      EXPECT_TRUE(p.bounded) << p.name << ": a BVH primitive needs a box";
    }
  }
  EXPECT_EQ(parsed, baked) << "an object type becomes no primitive";
}

}  // namespace
}  // namespace sb
