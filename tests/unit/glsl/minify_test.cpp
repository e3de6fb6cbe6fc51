// The minified form (--minify, pipeline/minify.h): on hand-written GLSL, what is renamed and
// what never is, and that new names never collide; on the shipped variants, that the minified
// variant renders bit for bit like the unminified one under the host the target is for.
#include "glsl/minify.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "build/build.h"
#include "core/fsutil.h"
#include "core/image.h"
#include "core/source_map.h"
#include "glsl/glsl_lexer.h"
#include "glsl/glsl_literal.h"
#include "pipeline/pipeline.h"
#include "pipeline/validate.h"
#include "render/render.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

// GLSL ES 1.00, the strictest target: interface names, a macro, a struct whose field is spelt
// like a swizzle, a local named like a swizzle, a function, shadowing, loops.
const char* kVertex100 = R"(#version 100
uniform vec3 u_eye;
attribute vec2 a_pos;
varying vec3 v_ray;
void main()
{
    v_ray = vec3(a_pos, 1.0) + u_eye;
    gl_Position = vec4(a_pos, 0.0, 1.0);
}
)";

const char* kFragment100 = R"(#version 100
#define SB_SCALE 2.0
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif
/* a comment */
uniform vec3 u_eye;       // the camera
uniform sampler2D t_sky;
uniform int cfg_depth;
varying vec3 v_ray;

struct Hit
{
    vec2 xy;
    float distance_along;
};

float shade_term(float _12, vec3 normal_dir)
{
    float x = _12 * 0.5;
    {
        float x = 1.0e-06 + x;  // shadows the outer x
        normal_dir.x += x;
    }
    return x + normal_dir.y;
}

void main()
{
    Hit h = Hit(v_ray.xy, 0.0);
    vec3 _123 = normalize(v_ray);
    float sum = 0.0, total = 1.0;
    for (int i = 0; i < 4; i++)
    {
        if (i >= cfg_depth) break;
        sum += shade_term(float(i), _123) * SB_SCALE;
        total = total - -sum;
    }
    h.distance_along = sum;
    gl_FragColor = vec4(h.xy, h.distance_along, total) + texture2D(t_sky, u_eye.xy);
}
)";

// The identifiers of `text`, but for those after a '.' (components and fields).
std::set<std::string> identifiers(const std::string& text) {
  std::vector<GlslToken> tokens;
  Diagnostics diags;
  EXPECT_TRUE(lex_glsl(text, "t", &tokens, diags)) << format_diagnostics(diags);
  std::set<std::string> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].kind == GlslTokenKind::Identifier && (i == 0 || tokens[i - 1].text != ".")) {
      out.insert(tokens[i].text);
    }
  }
  return out;
}

MinifiedGlsl minified(const std::string& text) {
  Diagnostics diags;
  auto m = minify_glsl(text, "test.frag", diags);
  EXPECT_TRUE(m) << format_diagnostics(diags);
  return m ? *m : MinifiedGlsl{};
}

TEST(MinifyTest, RenamesWhatTheShaderDeclaresAndNothingElse) {
  const MinifiedGlsl m = minified(kFragment100);
  const std::set<std::string> ids = identifiers(m.text);
  // Interface names, macros, built-ins and main stay, as whole tokens.
  for (const char* kept : {"u_eye", "t_sky", "cfg_depth", "v_ray", "SB_SCALE", "main",
                           "gl_FragColor", "texture2D", "normalize", "xy", "precision", "highp"}) {
    EXPECT_TRUE(ids.count(kept)) << kept << " in\n" << m.text;
    EXPECT_FALSE(m.renamed.count(kept)) << kept;
  }
  for (const char* local : {"_12", "_123", "sum", "total", "x", "i", "normal_dir", "shade_term",
                            "Hit", "h", "distance_along"}) {
    ASSERT_TRUE(m.renamed.count(local)) << local;
  }
  // New names: distinct, never a name GLSL owns, never one the shader still uses (an old name
  // may come back as the new name of another: all of its own uses were renamed).
  std::set<std::string> fresh;
  const std::set<std::string> before = identifiers(kFragment100);
  for (const auto& [old_name, name] : m.renamed) {
    EXPECT_TRUE(fresh.insert(name).second) << name << " given twice";
    EXPECT_FALSE(is_glsl_owned_name(name)) << name;
    EXPECT_TRUE(!before.count(name) || m.renamed.count(name)) << name << " was in use";
  }
  for (const auto& [old_name, name] : m.renamed) {
    EXPECT_TRUE(!ids.count(old_name) || fresh.count(old_name)) << old_name << " is still in\n"
                                                               << m.text;
  }
  // Preprocessor lines and precision statements keep lines of their own, as written.
  for (const char* line :
       {"#version 100\n", "\n#define SB_SCALE 2.0\n", "\n#ifdef GL_FRAGMENT_PRECISION_HIGH\n",
        "\nprecision highp float;\n", "\n#else\n", "\nprecision mediump float;\n", "\n#endif\n"}) {
    EXPECT_NE(m.text.find(line), std::string::npos) << line;
  }
  EXPECT_EQ(m.text.find("/*"), std::string::npos);
  EXPECT_EQ(m.text.find("//"), std::string::npos);
  EXPECT_NE(m.text.find("- -"), std::string::npos) << "`- -sum` must not become `--sum`";
  EXPECT_LT(m.text.size(), std::string(kFragment100).size() * 3 / 4);
  // Both the original and the minified pair pass glslang under ES 1.00's rules.
  Diagnostics diags;
  EXPECT_TRUE(validate_with_glslang(kVertex100, kFragment100, Target::Glsl100es, diags))
      << format_diagnostics(diags);
  EXPECT_TRUE(validate_with_glslang(minified(kVertex100).text, m.text, Target::Glsl100es, diags))
      << format_diagnostics(diags) << m.text;
}

TEST(MinifyTest, InterfaceBlocksAndTheirStructsKeepTheirNames) {
  const char* glsl = R"(#version 330
struct Light { vec3 pos; float power; };
uniform Light u_light;
layout(location = 0) out vec4 frag_color;
in vec3 v_ray;
struct Local { vec3 pos; };
void main() { Local l = Local(v_ray); frag_color = vec4(l.pos * u_light.power, 1.0); }
)";
  const MinifiedGlsl m = minified(glsl);
  for (const char* kept : {"Light", "pos", "power", "u_light", "frag_color", "v_ray", "location"}) {
    EXPECT_FALSE(m.renamed.count(kept)) << kept;
  }
  EXPECT_TRUE(m.renamed.count("Local") && m.renamed.count("l"));
  EXPECT_NE(m.text.find("layout(location=0)out vec4 frag_color;"), std::string::npos) << m.text;
}

// More names than one letter covers: the two-letter names pass over do, if, in and the others
// GLSL owns, and every name stays distinct.
TEST(MinifyTest, ManyNamesNeverHitAReservedWord) {
  std::string glsl = "#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() {\n";
  for (int i = 0; i < 600; ++i) {
    glsl += "float _" + std::to_string(i) + " = " + std::to_string(i) + ".0;\n";
  }
  glsl += "o = vec4(_0 + _599);\n}\n";
  const MinifiedGlsl m = minified(glsl);
  ASSERT_EQ(m.renamed.size(), 600u);
  std::set<std::string> fresh;
  for (const auto& [old_name, name] : m.renamed) {
    EXPECT_TRUE(fresh.insert(name).second) << name;
    EXPECT_FALSE(is_glsl_owned_name(name)) << name;
    EXPECT_NE(name, "o");
  }
  for (const char* owned : {"do", "if", "in", "for", "int", "out", "abs", "dot", "mix"}) {
    EXPECT_FALSE(fresh.count(owned)) << owned;
  }
}

TEST(MinifyTest, FloatLiteralsLoseOnlyRedundantCharacters) {
  EXPECT_EQ(tightest_float_literal("1.0"), "1.");
  EXPECT_EQ(tightest_float_literal("0.0"), "0.");
  EXPECT_EQ(tightest_float_literal("0.25"), ".25");
  EXPECT_EQ(tightest_float_literal("10.50"), "10.5");
  EXPECT_EQ(tightest_float_literal("1e-06"), "1e-6");
  EXPECT_EQ(tightest_float_literal("1e+30"), "1e30");
  EXPECT_EQ(tightest_float_literal("2.5e+00"), "2.5");
  EXPECT_EQ(tightest_float_literal("1.0e-06"), "1e-6");
  EXPECT_EQ(tightest_float_literal("3e0"), "3.");
  for (const char* same : {"10", "0", "0x1F", "7u", "1.5f", "2.0lf"}) {
    EXPECT_EQ(tightest_float_literal(same), same);
  }
}

TEST(MinifyTest, AnUnknownCharacterIsAnErrorAtItsLineAndColumn) {
  Diagnostics diags;
  EXPECT_FALSE(
      minify_glsl("#version 100\nvoid main() {\n  float a = 1.0 @ 2.0;\n}\n", "x.frag", diags));
  EXPECT_NE(format_diagnostics(diags).find("x.frag:3:17: error:"), std::string::npos)
      << format_diagnostics(diags);
}

// The variants file's "minify" reaches the build, and the manifest says so.
TEST(MinifyTest, VariantsFileAndManifestCarryTheOption) {
  namespace fs = std::filesystem;
  const fs::path dir = sb::test::fresh_temp_dir("sb_minify_test");
  const std::string scene = std::string(SB_SOURCE_DIR) + "/variants/lite.json";
  std::string error;
  ASSERT_TRUE(write_file_atomic(dir / "variants.json",
                                "{\"variants\": [{\"scene\": \"" + scene +
                                    "\", \"targets\": [\"glsl330\"], \"minify\": true}]}",
                                &error));
  ASSERT_TRUE(write_file_atomic(
      dir / "bad.json",
      "{\"variants\": [\n  {\"scene\": \"a.json\", \"targets\": [], \"minify\": \"yes\"}]}",
      &error));
  Diagnostics diags;
  auto matrix = load_variant_matrix(dir / "variants.json", diags);
  ASSERT_TRUE(matrix) << format_diagnostics(diags);
  ASSERT_EQ(matrix->size(), 1u);
  EXPECT_TRUE(matrix->front().minify);
  EXPECT_FALSE(load_variant_matrix(dir / "bad.json", diags));
  EXPECT_NE(format_diagnostics(diags).find("bad.json:2:"), std::string::npos)
      << format_diagnostics(diags);
  EXPECT_NE(format_diagnostics(diags).find("/variants/0/minify: expected true or false"),
            std::string::npos);

  diags = Diagnostics{};
  BuildOptions options;
  options.output_dir = dir / "out";
  options.validation.driver = false;
  ASSERT_TRUE(build_variants(*matrix, options, diags)) << format_diagnostics(diags);
  auto manifest = read_file(options.output_dir / "manifest.json", &error);
  ASSERT_TRUE(manifest) << error;
  const auto v = nlohmann::json::parse(*manifest)["variants"][0];
  EXPECT_EQ(v["options"]["minified"], true);
  auto frag = read_file(options.output_dir / "lite-glsl330.frag", &error);
  ASSERT_TRUE(frag) << error;
  EXPECT_EQ(frag->find("    "), std::string::npos);
}

// ---- the shipped variants ----------------------------------------------------------------

struct Case {
  const char* scene = "";
  Target target = Target::Glsl330;
};
void PrintTo(const Case& c, std::ostream* out) {
  *out << c.scene << "-" << target_info(c.target).name;
}

class MinifyRenderTest : public ::testing::TestWithParam<Case> {};

ContextKind host_of(Target target) {
  const TargetInfo& info = target_info(target);
  if (!info.es) return ContextKind::Osmesa;
  return info.api_major == 2 ? ContextKind::EglGles2 : ContextKind::EglGles3;
}

// One compile gives both texts: the dump's 5-unminified stage is the output without --minify
// (checked against a compile without it for one variant). The minified one went through the
// same validation, Mesa included.
TEST_P(MinifyRenderTest, RendersBitIdenticallyToTheUnminifiedVariant) {
  const Case c = GetParam();
  Diagnostics diags;
  auto scene = load_scene(std::string(SB_SOURCE_DIR) + "/variants/" + c.scene + ".json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  CompileOptions options;
  options.target = c.target;
  options.shader_dir = std::string(SB_SOURCE_DIR) + "/shaders_src";
  options.minify = true;
  options.keep_intermediates = true;
  auto v = compile_variant(*scene, options, diags);
  ASSERT_TRUE(v) << format_diagnostics(diags);
  const StageOutput& plain = v->intermediates.at("5-unminified.glsl");
  if (std::string(c.scene) == "lite" && c.target == Target::Glsl330) {
    CompileOptions unminified = options;
    unminified.minify = false;
    unminified.keep_intermediates = false;
    unminified.validation.driver = false;
    auto u = compile_variant(*scene, unminified, diags);
    ASSERT_TRUE(u) << format_diagnostics(diags);
    EXPECT_EQ(u->fragment, plain.fragment);
    EXPECT_EQ(u->vertex, plain.vertex);
  }
  // Comments, indentation and long names go: at least two fifths of the readable bytes.
  EXPECT_LT(v->fragment.size(), plain.fragment.size() * 3 / 5);
  EXPECT_EQ(v->fragment.find("    "), std::string::npos);

  RenderRequest request;
  request.scene = &*scene;
  request.width = 64;
  request.height = 48;
  std::vector<FrameSpec> frames(2);
  frames[0].view = *scene->find_view("front");
  frames[1].view = *scene->find_view("mirror");
  frames[1].settings = {{"cfg_depth", 2}};
  auto render = [&](const StageOutput& text) {
    RenderRequest r = request;
    r.vertex = load_mapped_source("v.vert", text.vertex, std::nullopt);
    r.fragment = load_mapped_source("v.frag", text.fragment, std::nullopt);
    return render_frames(r, frames, host_of(c.target), diags);
  };
  auto before = render(plain);
  auto after = render({v->vertex, v->fragment});
  ASSERT_TRUE(before && after) << format_diagnostics(diags);
  ASSERT_EQ(before->size(), after->size());
  for (std::size_t i = 0; i < before->size(); ++i) {
    std::string error;
    auto d = compare_images((*before)[i], (*after)[i], 0, &error);
    ASSERT_TRUE(d) << error;
    EXPECT_EQ(d->max_diff, 0) << "frame " << i << ": " << format_diff(*d);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Variants, MinifyRenderTest,
    ::testing::Values(Case{"lite", Target::Glsl120}, Case{"lite", Target::Glsl330},
                      Case{"lite", Target::Glsl100es}, Case{"lite", Target::Glsl300es},
                      Case{"pro", Target::Glsl120}, Case{"pro", Target::Glsl330},
                      Case{"pro", Target::Glsl100es}, Case{"pro", Target::Glsl300es}),
    [](const auto& info) {
      return std::string(info.param.scene) + "_" + target_info(info.param.target).name;
    });

}  // namespace
}  // namespace sb
