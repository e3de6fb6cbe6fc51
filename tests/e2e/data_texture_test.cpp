// Geometry in a data texture (docs/scene-format.md "Geometry"): the bake moves the scene's
// tables into an RGBA32F texture, the build ships it beside the shaders, and the runtime
// uploads it where the host has float textures. The pictures are those of the same hierarchy
// baked into the code, bit for bit, on every target.
#include <gtest/gtest.h>

#include <random>

#include "pipeline/bake.h"
#include "support/runtime_test_support.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sbrt_test::cli;
using sbrt_test::run;
using sbrt_test::TempDir;

json shipped_scene(const std::string& name) {
  return sbrt_test::read_json(fs::path(SB_SOURCE_DIR) / "variants" / (name + ".json"));
}

std::optional<BakedShader> bake_json(const json& scene, const fs::path& dir, Diagnostics& diags) {
  const fs::path file = dir / (scene["name"].get<std::string>() + ".json");
  sbrt_test::write_json(file, scene);
  auto s = load_scene(file, diags);
  if (!s) return std::nullopt;
  return bake_scene(*s, BakeOptions{default_shader_dir()}, diags);
}

// A seeded heap of small spheres and triangles: more bounded objects than the code keeps.
json random_heap(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), size(0.05, 0.4);
  json objects = json::array();
  const char* materials[] = {"red", "mirror", "glass"};
  for (int i = 0; i < count; ++i) {
    const double x = pos(rng), y = pos(rng) * 0.5 + 3.0, z = pos(rng), r = size(rng);
    const char* m = materials[rng() % 3];
    if (i % 2 == 0) {
      objects.push_back(
          {{"type", "sphere"}, {"centre", {x, y, z}}, {"radius", r}, {"material", m}});
    } else {
      objects.push_back({{"type", "triangle"},
                         {"vertices", {{x, y, z}, {x + r, y, z}, {x, y + r, z + r}}},
                         {"material", m}});
    }
  }
  objects.push_back(
      {{"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 1, 0}}, {"material", "red"}});
  return {{"name", "heap" + std::to_string(seed)},
          {"camera", {{"position", {0, 4, 14}}, {"target", {0, 3, 0}}}},
          {"materials",
           {{"red", {{"type", "diffuse"}, {"color", {0.8, 0.2, 0.15}}}},
            {"mirror", {{"type", "mirror"}, {"color", {0.9, 0.9, 0.9}}}},
            {"glass", {{"type", "glass"}, {"ior", 1.5}, {"color", {0.95, 0.97, 1.0}}}}}},
          {"lights", {{{"position", {5, 12, 8}}, {"color", {0.9, 0.9, 0.9}}}}},
          {"objects", objects}};
}

TEST(DataTextureTest, AutoMovesALargeSceneIntoTheTextureWithTheHierarchy) {
  TempDir dir("data-auto");
  Diagnostics diags;
  auto small = bake_json(random_heap(1, 200), dir.path(), diags);
  ASSERT_TRUE(small) << format_diagnostics(diags);
  EXPECT_TRUE(small->data.empty());
  auto large = bake_json(random_heap(2, 1500), dir.path(), diags);
  ASSERT_TRUE(large) << format_diagnostics(diags);
  ASSERT_FALSE(large->data.empty());
  EXPECT_EQ(large->acceleration, "bvh");
  EXPECT_EQ(large->data.width, 1024);
  EXPECT_EQ(large->data.rgba.size(),
            static_cast<std::size_t>(large->data.width) * large->data.height * 4);
  // The shader reads the tables from the texture: no row of them is a constant any more.
  EXPECT_NE(large->fragment.str().find("uniform sampler2D sb_data;"), std::string::npos);
  EXPECT_EQ(large->fragment.str().find("const vec4 sb_sphere["), std::string::npos);
  // "code" keeps them in the code, whatever the size.
  json coded = random_heap(2, 1500);
  coded["geometry"] = "code";
  auto in_code = bake_json(coded, dir.path(), diags);
  ASSERT_TRUE(in_code) << format_diagnostics(diags);
  EXPECT_TRUE(in_code->data.empty());
}

TEST(DataTextureTest, ImpossibleCombinationsAreRefusedWhereTheSceneSaysSo) {
  TempDir dir("data-refused");
  json scene = random_heap(3, 40);
  scene["geometry"] = "texture";
  scene["acceleration"] = "none";
  Diagnostics diags;
  EXPECT_FALSE(bake_json(scene, dir.path(), diags));
  const std::string text = format_diagnostics(diags);
  EXPECT_NE(text.find("heap3.json:2:"), std::string::npos) << text;  // "acceleration"
  EXPECT_NE(text.find("geometry in a texture needs the BVH"), std::string::npos) << text;

  scene.erase("acceleration");
  sbrt_test::write_json(dir / "heap3.json", scene);
  auto r = run(cli() + " compile --scene " + (dir / "heap3.json").string() +
               " --target glsl100es --precision mediump -o " + (dir / "out").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("needs highp to address it"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// pro (every kind of object, textures, motion, glow) with its hierarchy in the code and in a
// texture, on every target and its own host: the same pixels.
TEST(DataTextureTest, TextureAndCodeRenderTheSamePixelsOnEveryTarget) {
  TempDir dir("data-pro");
  json code = shipped_scene("pro"), tex = code;
  code["name"] = "procode";
  code["acceleration"] = "bvh";
  tex["name"] = "protex";
  tex["geometry"] = "texture";
  sbrt_test::write_json(dir / "procode.json", code);
  sbrt_test::write_json(dir / "protex.json", tex);
  const json targets = {"glsl120", "glsl330", "glsl100es", "glsl300es"};
  sbrt_test::write_json(dir / "variants.json",
                        {{"variants",
                          {{{"scene", "procode.json"}, {"targets", targets}},
                           {{"scene", "protex.json"}, {"targets", targets}}}}});
  const fs::path out = dir / "out";
  auto built = run(cli() + " build --matrix " + (dir / "variants.json").string() + " -o " +
                   out.string() + " --no-driver-check");
  ASSERT_EQ(built.status, 0) << built.out << built.err;

  // One data file serves the four targets; the targets without float textures in their
  // version name the extension, and the ES 1.00 variant needs highp.
  const json manifest = sbrt_test::read_json(out / "manifest.json");
  int data_files = 0;
  for (const auto& t : manifest["textures"]) {
    if (t.value("format", "png") != "rgba32f") continue;
    ++data_files;
    EXPECT_EQ(t["bytes"].get<std::uint64_t>(),
              t["width"].get<std::uint64_t>() * t["height"].get<std::uint64_t>() * 16);
  }
  EXPECT_EQ(data_files, 1);
  for (const auto& v : manifest["variants"]) {
    const std::string name = v["name"];
    const bool in_texture = name.rfind("protex", 0) == 0;
    json expected = json::array();
    if (in_texture && name == "protex-glsl120") expected = {"GL_ARB_texture_float"};
    if (in_texture && name == "protex-glsl100es") expected = {"GL_OES_texture_float"};
    EXPECT_EQ(v["host"]["extensions"], expected) << name;
    EXPECT_EQ(v["acceleration"]["mode"], "bvh") << name;
    if (name == "protex-glsl100es") {
      EXPECT_EQ(v["host"]["fragment_precision"], "highp");
    }
  }

  for (const std::string target : {"glsl120", "glsl330", "glsl100es", "glsl300es"}) {
    for (const std::string scene : {"procode", "protex"}) {
      const std::string name = scene + "-" + target;
      auto r = run(cli() + " render " + out.string() + " --variant " + name + " --size 96x72 -o " +
                   (dir / (name + ".png")).string());
      ASSERT_EQ(r.status, 0) << name << "\n" << r.out << r.err;
    }
    sbrt_test::expect_identical(dir / ("procode-" + target + ".png"),
                                dir / ("protex-" + target + ".png"));
  }

  // A host without float textures runs none of them, and says why.
  auto lacking =
      run(cli() + " render " + out.string() + " --scene protex -o " + (dir / "none.png").string(),
          "MESA_GL_VERSION_OVERRIDE=2.1 MESA_GLSL_VERSION_OVERRIDE=120 "
          "MESA_EXTENSION_OVERRIDE=-GL_ARB_texture_float");
  EXPECT_NE(lacking.status, 0);
  EXPECT_NE(lacking.err.find("protex-glsl120 needs GL_ARB_texture_float"), std::string::npos)
      << lacking.err;
  EXPECT_FALSE(fs::exists(dir / "none.png"));
}

TEST(DataTextureTest, TheRuntimeRefusesADataFileOfTheWrongSize) {
  TempDir dir("data-size");
  json tex = random_heap(4, 30);
  tex["geometry"] = "texture";
  sbrt_test::write_json(dir / "heap4.json", tex);
  const fs::path out = dir / "out";
  auto built = run(cli() + " compile --scene " + (dir / "heap4.json").string() +
                   " --target glsl330 --no-driver-check -o " + out.string());
  ASSERT_EQ(built.status, 0) << built.out << built.err;
  json manifest = sbrt_test::read_json(out / "manifest.json");
  for (auto& t : manifest["textures"]) {
    if (t.value("format", "") == "rgba32f") t["height"] = t["height"].get<int>() * 2;
  }
  sbrt_test::write_json(out / "manifest.json", manifest);
  auto r = run(cli() + " render " + out.string() + " -o " + (dir / "x.png").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("rgba32f texture is"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sb
