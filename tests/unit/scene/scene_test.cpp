// The scene parser: the shipped scenes load, and every class of bad input is reported at the
// line and column of the offending value, naming its JSON pointer, with no scene returned.
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "core/diagnostics.h"
#include "support/test_scenes.h"

namespace sb {
namespace {

const std::string kSourceDir = SB_SOURCE_DIR;

int count_type(const Scene& s, ObjectType type) {
  int n = 0;
  for (const auto& o : s.objects) n += o.type == type;
  return n;
}

TEST(SceneTest, LiteParses) {
  Diagnostics diags;
  auto scene = load_scene(kSourceDir + "/variants/lite.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  EXPECT_FALSE(diags.has_errors()) << format_diagnostics(diags);
  EXPECT_EQ(scene->name, "lite");
  EXPECT_EQ(count_type(*scene, ObjectType::Sphere), 10);
  EXPECT_EQ(count_type(*scene, ObjectType::Triangle), 2);
  EXPECT_EQ(count_type(*scene, ObjectType::Disc), 1);
  EXPECT_EQ(count_type(*scene, ObjectType::Box), 0);
  EXPECT_EQ(count_type(*scene, ObjectType::Torus), 0);
  EXPECT_EQ(scene->lights.size(), 3u);
  EXPECT_EQ(scene->textures.size(), 5u);
  ASSERT_NE(scene->find_view("sky"), nullptr);
  ASSERT_NE(scene->find_view("mirror"), nullptr);
  EXPECT_EQ(scene->find_view("default"), &scene->camera);
  EXPECT_EQ(scene->find_view("nope"), nullptr);
  // Settings as written: all live.
  EXPECT_EQ(scene->settings.max_depth.value, 4);
  EXPECT_TRUE(scene->settings.max_depth.live);
  EXPECT_TRUE(scene->settings.shadows.live);
  EXPECT_TRUE(scene->settings.color_mode.live);
  EXPECT_EQ(scene->settings.color_mode.value, ColorMode::RGB);
  // The default fov is the thesis's canvas, 2 * atan(1/3).
  EXPECT_NEAR(scene->camera.fov_y_deg, 36.8698976458, 1e-9);
}

TEST(SceneTest, ProParses) {
  Diagnostics diags;
  auto scene = load_scene(kSourceDir + "/variants/pro.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  EXPECT_FALSE(diags.has_errors()) << format_diagnostics(diags);
  EXPECT_EQ(scene->name, "pro");
  EXPECT_EQ(count_type(*scene, ObjectType::Sphere), 110);
  EXPECT_EQ(count_type(*scene, ObjectType::Box), 1);
  EXPECT_EQ(count_type(*scene, ObjectType::Torus), 1);
  EXPECT_EQ(count_type(*scene, ObjectType::Plane), 1);
  EXPECT_EQ(scene->settings.max_depth.value, 5);
}

// Positions are measured from the scene's origin: by default its camera, so that the baked
// float32 coordinates are camera-relative; "world" keeps them as written; a position is exact.
TEST(SceneTest, OriginMovesEveryPositionInDouble) {
  auto with_origin = [](const std::string& origin) {
    return R"({
  "name": "t",)" +
           origin + R"(
  "camera": {"position": [100000.5, 3, 12], "target": [100000.5, 1, 0]},
  "views": {"side": {"position": [100010.5, 3, 0]}},
  "materials": {"m": {"type": "diffuse"}},
  "lights": [{"position": [100000.5, 50, 0]}],
  "objects": [
    {"type": "sphere", "centre": [100001.75, 1.5, -0.25], "radius": 1, "material": "m"},
    {"type": "plane", "point": [0, -1, 0], "normal": [0, 1, 0], "material": "m"},
    {"type": "triangle", "vertices": [[100000, 0, 0], [100001, 0, 0], [100000, 1, 0]], "material": "m"}
  ]
})";
  };
  Diagnostics diags;
  auto cam = parse_scene(with_origin(""), "origin.json", diags);
  ASSERT_TRUE(cam) << format_diagnostics(diags);
  EXPECT_EQ(cam->origin, glm::dvec3(100000.5, 3, 12));
  EXPECT_EQ(cam->camera.position, glm::dvec3(0.0));
  EXPECT_EQ(cam->camera.target, glm::dvec3(0, -2, -12));
  EXPECT_EQ(cam->views.at(0).position, glm::dvec3(10, 0, -12));
  EXPECT_EQ(cam->lights.at(0).position, glm::dvec3(0, 47, -12));
  EXPECT_EQ(cam->objects.at(0).centre, glm::dvec3(1.25, -1.5, -12.25));
  EXPECT_EQ(cam->objects.at(1).point, glm::dvec3(-100000.5, -4, -12));
  EXPECT_EQ(cam->objects.at(2).vertices[1], glm::dvec3(0.5, -3, -12));

  auto world = parse_scene(with_origin(R"( "origin": "world",)"), "origin.json", diags);
  ASSERT_TRUE(world) << format_diagnostics(diags);
  EXPECT_EQ(world->origin, glm::dvec3(0.0));
  EXPECT_EQ(world->objects.at(0).centre, glm::dvec3(100001.75, 1.5, -0.25));

  auto at = parse_scene(with_origin(R"( "origin": [100000, 0, 0],)"), "origin.json", diags);
  ASSERT_TRUE(at) << format_diagnostics(diags);
  EXPECT_EQ(at->objects.at(0).centre, glm::dvec3(1.75, 1.5, -0.25));
  // set_origin re-measures without moving anything in the world.
  set_origin(*at, cam->origin);
  EXPECT_EQ(at->objects.at(0).centre, cam->objects.at(0).centre);
  EXPECT_EQ(at->views.at(0).target, cam->views.at(0).target);

  Diagnostics bad;
  EXPECT_FALSE(parse_scene(with_origin(R"( "origin": "camra",)"), "origin.json", bad));
  EXPECT_NE(format_diagnostics(bad).find("origin.json:2:"), std::string::npos)
      << format_diagnostics(bad);
  EXPECT_NE(format_diagnostics(bad).find("origin must be \"camera\", \"world\""), std::string::npos)
      << format_diagnostics(bad);
}

TEST(SceneTest, MotionFollowsTheDocumentedFormula) {
  // orbit: p(0) = centre, a quarter period later rotated right-handed about the axis.
  const std::string text = R"({
  "name": "t",
  "origin": "world",
  "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
  "materials": {"m": {"type": "diffuse"}},
  "lights": [{"position": [0, 5, 0]}],
  "objects": [
    {"type": "sphere", "centre": [3, 1, 0], "radius": 1, "material": "m",
     "motion": {"type": "orbit", "around": [1, 0, 0], "axis": [0, 2, 0], "period": 8}},
    {"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m",
     "motion": {"type": "bob", "amplitude": 0.5, "period": 4, "phase": 0}}
  ]
})";
  Diagnostics diags;
  auto scene = parse_scene(text, "motion.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  const Motion& orbit = scene->objects[0].motion;
  EXPECT_EQ(orbit.type, MotionType::Orbit);
  glm::dvec3 p0 = orbit.at(0.0), p2 = orbit.at(2.0);
  EXPECT_NEAR(p0.x, 3.0, 1e-12);
  EXPECT_NEAR(p0.y, 1.0, 1e-12);
  EXPECT_NEAR(p0.z, 0.0, 1e-12);
  EXPECT_NEAR(p2.x, 1.0, 1e-12);  // (2, 0, 0) from the axis turned a quarter about +Y
  EXPECT_NEAR(p2.y, 1.0, 1e-12);
  EXPECT_NEAR(p2.z, -2.0, 1e-12);
  const Motion& bob = scene->objects[1].motion;
  EXPECT_EQ(bob.type, MotionType::Bob);
  EXPECT_NEAR(bob.at(1.0).y, 0.5, 1e-12);  // a quarter period: sin = 1
  EXPECT_NEAR(bob.at(3.0).y, -0.5, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Bad input. Every case starts from this scene and changes one thing on one line, so the
// expected positions are easy to check by eye: line 7 is the sphere, column 55 its radius.

const std::string& kBase = sb_test::kMinimalScene;

std::string replace_once(std::string text, std::string_view from, std::string_view to) {
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' is not in the scene";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Inserts a line after line 2 (the name), so it becomes line 3.
std::string with_line3(std::string_view line) {
  return replace_once(kBase, "\"name\": \"t\",\n", "\"name\": \"t\",\n" + std::string(line) + "\n");
}

struct Expected {
  int line;
  int column;
  std::string pointer;  // the message starts with "POINTER: "; empty for JSON syntax errors
  std::string text;     // a fragment of the message
};

// Parses `text`, expects no scene and an error with the expected position and message.
void expect_error(const std::string& text, const Expected& e) {
  Diagnostics diags;
  std::optional<Scene> scene;
  try {
    scene = parse_scene(text, "bad.json", diags);
  } catch (const std::exception& ex) {
    FAIL() << "parse_scene threw instead of reporting a diagnostic: " << ex.what();
  }
  SCOPED_TRACE("diagnostics:\n" + format_diagnostics(diags));
  EXPECT_FALSE(scene.has_value()) << "a bad scene was accepted";
  ASSERT_TRUE(diags.has_errors());
  const Diagnostic* found = nullptr;
  for (const auto& d : diags.all()) {
    if (d.severity == Severity::Error && d.message.find(e.text) != std::string::npos) found = &d;
  }
  ASSERT_NE(found, nullptr) << "no error mentions \"" << e.text << "\"";
  EXPECT_EQ(found->loc.file, "bad.json");
  EXPECT_EQ(found->loc.line, e.line);
  EXPECT_EQ(found->loc.column, e.column);
  if (!e.pointer.empty()) {
    EXPECT_EQ(found->message.rfind(e.pointer + ": ", 0), 0u)
        << "the message should start with the JSON pointer " << e.pointer;
  }
}

TEST(SceneErrorTest, BaseSceneIsValid) {
  Diagnostics diags;
  auto scene = parse_scene(kBase, "bad.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  EXPECT_TRUE(diags.all().empty());
}

TEST(SceneErrorTest, JsonSyntaxError) {
  // A trailing comma: the error is at the ']' that the parser did not expect.
  expect_error(replace_once(kBase, "\"centre\": [0, 0, 0]", "\"centre\": [0, 0, 0,]"),
               {7, 43, "", "invalid JSON: syntax error"});
}

TEST(SceneErrorTest, JsonSyntaxErrorPointsIntoTheUnexpectedToken) {
  // A missing comma before "material" (columns 57..66): the line is exact and the column
  // lies within the token.
  Diagnostics diags;
  auto scene =
      parse_scene(replace_once(kBase, "\"radius\": 1,", "\"radius\": 1"), "bad.json", diags);
  EXPECT_FALSE(scene);
  ASSERT_EQ(diags.all().size(), 1u) << format_diagnostics(diags);
  const Diagnostic& d = diags.all()[0];
  EXPECT_EQ(d.loc.file, "bad.json");
  EXPECT_EQ(d.loc.line, 7);
  EXPECT_GE(d.loc.column, 56);
  EXPECT_LE(d.loc.column, 66);
  EXPECT_NE(d.message.find("syntax error"), std::string::npos) << d.message;
}

TEST(SceneErrorTest, MissingRequiredField) {
  // Reported at the object that lacks the field.
  expect_error(replace_once(kBase, "\"radius\": 1, ", ""),
               {7, 5, "/objects/0", "missing required field 'radius'"});
}

TEST(SceneErrorTest, MissingTopLevelField) {
  expect_error(replace_once(kBase, "  \"name\": \"t\",\n", ""),
               {1, 1, "/", "missing required field 'name'"});
}

TEST(SceneErrorTest, WrongType) {
  expect_error(replace_once(kBase, "\"radius\": 1", "\"radius\": \"big\""),
               {7, 55, "/objects/0/radius", "expected a number, got a string"});
}

TEST(SceneErrorTest, UnknownFieldTypo) {
  // Reported at the value of the unknown field; the missing radius is reported as well.
  const std::string text = replace_once(kBase, "\"radius\": 1", "\"raduis\": 1");
  expect_error(text, {7, 55, "/objects/0/raduis", "unknown field 'raduis'"});
  expect_error(text, {7, 5, "/objects/0", "missing required field 'radius'"});
}

TEST(SceneErrorTest, UnknownMaterialReference) {
  expect_error(replace_once(kBase, "\"material\": \"m\"", "\"material\": \"nope\""),
               {7, 70, "/objects/0/material", "unknown material \"nope\""});
}

TEST(SceneErrorTest, UnknownTextureReference) {
  expect_error(replace_once(kBase, "{\"type\": \"diffuse\"}",
                            "{\"type\": \"diffuse\", \"texture\": \"nope\"}"),
               {4, 53, "/materials/m/texture", "unknown texture \"nope\""});
}

TEST(SceneErrorTest, NaNIsAJsonSyntaxError) {
  expect_error(replace_once(kBase, "\"radius\": 1", "\"radius\": NaN"),
               {7, 55, "", "invalid JSON: syntax error"});
}

TEST(SceneErrorTest, InfinityIsAnError) {
  // 1e999 is valid JSON syntax but no double: it must be reported at the number, not crash.
  Diagnostics diags;
  std::optional<Scene> scene;
  try {
    scene =
        parse_scene(replace_once(kBase, "\"radius\": 1", "\"radius\": 1e999"), "bad.json", diags);
  } catch (const std::exception& ex) {
    FAIL() << "parse_scene threw instead of reporting a diagnostic: " << ex.what();
  }
  EXPECT_FALSE(scene);
  ASSERT_FALSE(diags.all().empty());
  const Diagnostic& d = diags.all()[0];
  EXPECT_EQ(d.loc.file, "bad.json");
  EXPECT_EQ(d.loc.line, 7);
  EXPECT_EQ(d.loc.column, 55);
  EXPECT_TRUE(d.message.find("finite") != std::string::npos ||
              d.message.find("1e999") != std::string::npos)
      << d.message;
}

TEST(SceneErrorTest, NegativeRadius) {
  expect_error(replace_once(kBase, "\"radius\": 1", "\"radius\": -1"),
               {7, 55, "/objects/0/radius", "radius must be positive, got -1"});
}

TEST(SceneErrorTest, ZeroRadius) {
  expect_error(replace_once(kBase, "\"radius\": 1", "\"radius\": 0"),
               {7, 55, "/objects/0/radius", "radius must be positive, got 0"});
}

TEST(SceneErrorTest, ZeroNormal) {
  const std::string plane =
      R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0], "material": "m"})";
  expect_error(
      replace_once(
          kBase, R"({"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"})", plane),
      {7, 53, "/objects/0/normal", "normal must not be a zero vector"});
}

TEST(SceneErrorTest, DegenerateTriangle) {
  const std::string tri =
      R"({"type": "triangle", "vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]], "material": "m"})";
  expect_error(
      replace_once(kBase,
                   R"({"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"})", tri),
      {7, 38, "/objects/0/vertices", "degenerate triangle"});
}

TEST(SceneErrorTest, DepthZero) {
  expect_error(with_line3(R"(  "settings": {"max_depth": {"value": 0}},)"),
               {3, 39, "/settings/max_depth/value", "max_depth must be an integer in 1..8, got 0"});
}

TEST(SceneErrorTest, DepthNine) {
  expect_error(with_line3(R"(  "settings": {"max_depth": {"value": 9}},)"),
               {3, 39, "/settings/max_depth/value", "max_depth must be an integer in 1..8, got 9"});
}

TEST(SceneErrorTest, DepthBoundsAreAccepted) {
  for (int depth : {1, 8}) {
    Diagnostics diags;
    auto scene = parse_scene(
        with_line3("  \"settings\": {\"max_depth\": {\"value\": " + std::to_string(depth) + "}},"),
        "ok.json", diags);
    ASSERT_TRUE(scene) << format_diagnostics(diags);
    EXPECT_EQ(scene->settings.max_depth.value, depth);
    EXPECT_FALSE(scene->settings.max_depth.live);
  }
}

TEST(SceneErrorTest, DepthMaxIsALiveDepthsLimit) {
  // 'max' is the deepest a live depth may be set to: it sizes the trace stack.
  Diagnostics diags;
  auto scene = parse_scene(
      with_line3(R"(  "settings": {"max_depth": {"value": 3, "mode": "live", "max": 6}},)"),
      "ok.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  EXPECT_EQ(scene->settings.max_depth_limit, 6);
  // Without it, a live depth may go to 8.
  scene = parse_scene(with_line3(R"(  "settings": {"max_depth": {"value": 3, "mode": "live"}},)"),
                      "ok.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  EXPECT_EQ(scene->settings.max_depth_limit, 8);
  expect_error(
      with_line3(R"(  "settings": {"max_depth": {"value": 3, "mode": "live", "max": 2}},)"),
      {3, 65, "/settings/max_depth/max", "max (2) is below the depth's value (3)"});
  expect_error(
      with_line3(R"(  "settings": {"max_depth": {"value": 3, "mode": "live", "max": 9}},)"),
      {3, 65, "/settings/max_depth/max", "max must be an integer in 1..8, got 9"});
  expect_error(with_line3(R"(  "settings": {"max_depth": {"value": 3, "max": 5}},)"),
               {3, 49, "/settings/max_depth/max", "max applies to a live max_depth only"});
  expect_error(with_line3(R"(  "settings": {"glow": {"value": true, "max": 5}},)"),
               {3, 47, "/settings/glow/max", "unknown field 'max'"});
}

TEST(SceneErrorTest, UnknownColourMode) {
  expect_error(with_line3(R"(  "settings": {"color_mode": {"value": "BGR"}},)"),
               {3, 40, "/settings/color_mode/value", "unknown colour mode \"BGR\""});
}

TEST(SceneErrorTest, UnknownSettingMode) {
  expect_error(with_line3(R"(  "settings": {"glow": {"value": true, "mode": "dynamic"}},)"),
               {3, 48, "/settings/glow/mode", "mode must be \"pinned\" or \"live\""});
}

TEST(SceneErrorTest, UnknownObjectType) {
  expect_error(replace_once(kBase, "\"type\": \"sphere\"", "\"type\": \"cone\""),
               {7, 14, "/objects/0/type", "unknown object type \"cone\""});
}

TEST(SceneErrorTest, UnknownMaterialType) {
  expect_error(replace_once(kBase, "\"type\": \"diffuse\"", "\"type\": \"plastic\""),
               {4, 31, "/materials/m/type", "unknown material type \"plastic\""});
}

TEST(SceneErrorTest, NonPowerOfTwoTexture) {
  // Reported at the texture (its width and height are checked together).
  expect_error(
      with_line3(R"(  "textures": {"c": {"generator": "checker", "width": 100, "height": 64}},)"),
      {3, 21, "/textures/c", "texture size must be a power of two"});
}

TEST(SceneErrorTest, FormatIsFileLineColumnPointerMessage) {
  Diagnostics diags;
  parse_scene(replace_once(kBase, "\"radius\": 1", "\"radius\": -1"), "bad.json", diags);
  ASSERT_EQ(diags.all().size(), 1u) << format_diagnostics(diags);
  EXPECT_EQ(format_diagnostic(diags.all()[0]),
            "bad.json:7:55: error: /objects/0/radius: radius must be positive, got -1");
}

}  // namespace
}  // namespace sb
