// The emitted GLSL's size rewrites: shortest exact float literals (glsl_literal.h) and the
// exact rewrites of compact.h. Each must leave the shader computing the same values: the
// rewritten output renders bit for bit like SPIRV-Cross's own text.
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "core/source_map.h"
#include "glsl/compact.h"
#include "glsl/glsl_literal.h"
#include "pipeline/pipeline.h"
#include "render/render.h"
#include "support/render_request.h"

namespace sb {
namespace {

std::vector<std::string> compacted(std::vector<std::string> lines) {
  compact_glsl(lines);
  return lines;
}

TEST(GlslLiteralTest, GlslFloatRoundTrips) {
  EXPECT_EQ(glsl_float(0.0), "0.0");
  EXPECT_EQ(glsl_float(1.0), "1.0");
  EXPECT_EQ(glsl_float(-0.25), "-0.25");
  EXPECT_EQ(glsl_float(1e-6), "1e-06");
  for (double v : {0.1, 1.0 / 3.0, 3.14159265358979, 1e30, -7.25e-5}) {
    EXPECT_EQ(std::strtof(glsl_float(v).c_str(), nullptr), static_cast<float>(v)) << v;
  }
}

TEST(GlslLiteralTest, ShortensFloatsOnly) {
  EXPECT_EQ(shorten_float_literals("vec3(0.300000011920928955078125, -2.0, "
                                   "1000000015047466219876688855040.0)"),
            "vec3(0.3, -2.0, 1e+30)");
  EXPECT_EQ(shorten_float_literals("x = 9.9999997473787516355514526367188e-05 * .5;"),
            "x = 0.0001 * 0.5;");
  // Integers, unsigned and hex literals, and digits inside names stay as written.
  const std::string untouched = "#version 300 es\nvec4 _291[8]; uint u = 7u; int h = 0x1F; v2.x;";
  EXPECT_EQ(shorten_float_literals(untouched), untouched);
}

TEST(CompactTest, ZeroInitialisedTemporaryTakesItsFirstValue) {
  EXPECT_EQ(compacted({"    vec3 _1 = vec3(0.0);", "    float _2 = 0.0;", "    _2 = 1.5;",
                       "    _1 = normalize(v_ray);"}),
            (std::vector<std::string>{"    float _2 = 1.5;", "    vec3 _1 = normalize(v_ray);"}));
  // Read before it is written, written in a branch, or reading itself: the zero is needed.
  const std::vector<std::string> kept[] = {
      {"    float _1 = 0.0;", "    _2 = _1;", "    _1 = 2.0;"},
      {"    float _1 = 0.0;", "    if (c)", "    {", "        _1 = 2.0;", "    }"},
      {"    float _1 = 0.0;", "    _1 = _1 + 2.0;"}};
  for (const auto& lines : kept) EXPECT_EQ(compacted(lines), lines);
}

TEST(CompactTest, SplatSelectBecomesAPlainSelect) {
  EXPECT_EQ(compacted({"    bvec2 _5 = bvec2(_4);",
                       "    _6 = vec2(_5.x ? vec2(-1.0).x : _7.x, _5.y ? vec2(-1.0).y : _7.y);"}),
            (std::vector<std::string>{"    _6 = _4 ? vec2(-1.0) : _7;"}));
  EXPECT_EQ(compacted({"    bvec3 _5 = bvec3(_4 == 0);",
                       "    _6 = vec3(_5.x ? a[i].xyz.x : b.x, _5.y ? a[i].xyz.y : b.y, "
                       "_5.z ? a[i].xyz.z : b.z);"}),
            (std::vector<std::string>{"    _6 = (_4 == 0) ? a[i].xyz : b;"}));
  // The condition would move past a write of what it reads: left as it is.
  const std::vector<std::string> moved = {"    bvec2 _5 = bvec2(_4);", "    _4 = false;",
                                          "    _6 = vec2(_5.x ? a.x : b.x, _5.y ? a.y : b.y);"};
  EXPECT_EQ(compacted(moved), moved);
}

// glslang's argument temporaries, as SPIRV-Cross writes them, become the arguments.
TEST(CompactTest, ArgumentCopiesBecomeTheArguments) {
  const std::vector<std::string> functions = {"vec4 at(int i)",
                                              "{",
                                              "    return t[i];",
                                              "}",
                                              "float hit(Ray r, vec4 s, float t_min)",
                                              "{",
                                              "    return s.w;",
                                              "}",
                                              "void record(inout Hit h, float t)",
                                              "{",
                                              "    h.t = t;",
                                              "}",
                                              "void later(out float x)",
                                              "{",
                                              "    x = 1.0;",
                                              "}"};
  auto with_body = [&](std::vector<std::string> body) {
    std::vector<std::string> lines = functions;
    lines.push_back("void main()");
    lines.push_back("{");
    lines.insert(lines.end(), body.begin(), body.end());
    lines.push_back("}");
    return lines;
  };
  // In order, nested, and an inout argument with its write-back.
  EXPECT_EQ(compacted(with_body({"    int param = i;", "    Ray param_1 = ray;",
                                 "    vec4 param_2 = at(param);", "    float param_3 = 0.0;",
                                 "    float t = hit(param_1, param_2, param_3);",
                                 "    Hit param_4 = h;", "    float param_5 = t;",
                                 "    record(param_4, param_5);", "    h = param_4;"})),
            with_body({"    float t = hit(ray, at(i), 0.0);", "    record(h, t);"}));
  // Left as they are: a copy read again; an out argument; the wrong type; a copy that calls a
  // function, with another argument evaluated before it; a call of a function evaluated before
  // the copy's argument; an expression that writes; a copy inside a loop header.
  const std::vector<std::string> kept[] = {
      {"    float param = x;", "    float t = hit(r, s, param);", "    y = param;"},
      {"    float param = x;", "    later(param);"},
      {"    highp float param = x;", "    float t = hit(r, s, param);"},
      {"    vec4 param = at(i);", "    float t = hit(r, param, 0.0);"},
      {"    float param = x;", "    float t = at(j).x + hit(r, s, param);"},
      {"    float param = x = 2.0;", "    float t = hit(r, s, param);"},
      {"    float param = x;", "    for (int k = 0; hit(r, s, param) < 1.0; k++)", "    {",
       "    }"},
  };
  for (const auto& body : kept) EXPECT_EQ(compacted(with_body(body)), with_body(body));
}

// Every float literal of the output is the shortest exact one, and the output renders bit for
// bit like SPIRV-Cross's own text, before the literals and temporaries were rewritten.
TEST(GlslOutputTest, RewrittenOutputRendersLikeSpirvCrossText) {
  Diagnostics diags;
  auto scene = load_scene(std::string(SB_SOURCE_DIR) + "/variants/lite.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  CompileOptions options;
  options.target = Target::Glsl330;
  options.shader_dir = std::string(SB_SOURCE_DIR) + "/shaders_src";
  options.validation.driver = false;
  options.keep_intermediates = true;
  auto v = compile_variant(*scene, options, diags);
  ASSERT_TRUE(v) << format_diagnostics(diags);
  const std::string& raw = v->intermediates.at("4-spirv-cross.glsl").fragment;
  ASSERT_LT(v->fragment.size(), raw.size());

  static const std::regex kFloat(R"((?:^|[^\w.])(\d+\.\d*(?:e[+-]?\d+)?|\d+e[+-]?\d+))");
  int literals = 0;
  for (std::sregex_iterator it(v->fragment.begin(), v->fragment.end(), kFloat), end; it != end;
       ++it, ++literals) {
    std::string text = (*it)[1].str();
    EXPECT_EQ(text, glsl_float(std::strtof(text.c_str(), nullptr)));
  }
  EXPECT_GT(literals, 100);

  RenderRequest before =
      sb_test::render_request(*scene, load_mapped_source("v.vert", v->vertex, std::nullopt),
                              load_mapped_source("spirv-cross.frag", raw, std::nullopt), 96, 72,
                              *scene->find_view("front"));
  RenderRequest after = before;
  after.fragment = load_mapped_source("v.frag", v->fragment, std::nullopt);
  auto a = render_osmesa(before, diags);
  auto b = render_osmesa(after, diags);
  ASSERT_TRUE(a && b) << format_diagnostics(diags);
  EXPECT_EQ(a->image.rgba, b->image.rgba);
}

}  // namespace
}  // namespace sb
