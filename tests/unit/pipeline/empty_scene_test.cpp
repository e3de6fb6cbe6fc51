// A scene with nothing in it but its sky: the default level leaves out what such a scene
// fixes (issue 27: at 9209d10 it compiled to 5.9 KB of glsl330 with the trace loop, the hit
// record and the material tables), and the variant still draws what the raw master draws.
#include <gtest/gtest.h>

#include <string>

#include "core/image.h"
#include "core/source_map.h"
#include "pipeline/pipeline.h"
#include "render/render.h"
#include "scene/scene.h"

namespace sb {
namespace {

// A sky texture, a sky colour: the two backgrounds a scene can have.
const char* kSkyTexture = R"({
  "name": "sky_only",
  "camera": {"position": [0, 1, 5], "target": [0, 1, 0]},
  "views": {"up": {"position": [0, 0, 0], "target": [0.2, 1, 0.1]}},
  "textures": {"sky": {"generator": "sky", "width": 64, "height": 32}},
  "sky": {"texture": "sky"},
  "lights": [{"position": [0, 5, 0], "color": [1, 1, 1]}],
  "materials": {"red": {"type": "diffuse", "color": [1, 0, 0]}},
  "objects": []
})";
const char* kSkyColour = R"({
  "name": "sky_colour",
  "camera": {"position": [0, 1, 5], "target": [0, 1, 0]},
  "sky": {"color": [0.2, 0.4, 0.8]},
  "lights": [{"position": [0, 5, 0], "color": [1, 1, 1]}],
  "materials": {"glass": {"type": "glass", "ior": 1.5}},
  "objects": []
})";

class EmptyScene : public ::testing::TestWithParam<Target> {};

TEST_P(EmptyScene, CompilesToItsSkyAndDrawsWhatTheMasterDraws) {
  for (const char* text : {kSkyTexture, kSkyColour}) {
    Diagnostics diags;
    auto scene = parse_scene(text, "empty.json", diags);
    ASSERT_TRUE(scene) << format_diagnostics(diags);
    CompileOptions options;
    options.target = GetParam();
    options.shader_dir = std::string(SB_SOURCE_DIR) + "/shaders_src";
    auto v = compile_variant(*scene, options, diags);
    ASSERT_TRUE(v) << format_diagnostics(diags);
    for (const char* gone : {"sb_find_closest", "sb_material", "struct Hit", "for ("}) {
      EXPECT_EQ(v->fragment.find(gone), std::string::npos) << scene->name << ": " << gone;
    }

    RenderRequest raw;
    raw.scene = &*scene;
    raw.vertex = v->baked.vertex;
    raw.fragment = v->baked.fragment;
    raw.width = 64;
    raw.height = 48;
    raw.view = scene->camera;
    RenderRequest opt = raw;
    opt.vertex = load_mapped_source("v.vert", v->vertex, std::nullopt);
    opt.fragment = load_mapped_source("v.frag", v->fragment, std::nullopt);
    auto a = render_osmesa(raw, diags);
    auto b = render_osmesa(opt, diags);
    ASSERT_TRUE(a && b) << format_diagnostics(diags);
    std::string error;
    auto d = compare_images(a->image, b->image, 0, &error);
    ASSERT_TRUE(d) << error;
    EXPECT_EQ(d->max_diff, 0) << scene->name << ": " << format_diff(*d);
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, EmptyScene, ::testing::ValuesIn(all_targets()),
                         [](const auto& info) {
                           return std::string(target_info(info.param).name);
                         });

}  // namespace
}  // namespace sb
