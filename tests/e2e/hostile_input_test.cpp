// Hostile and broken input: one test per class of problem. No input may crash the
// tool, hang it, clobber a file that is not an output, or become shader code; every refusal
// names the limit or the reason and where it was hit.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>

#include "build/manifest.h"
#include "core/fsutil.h"
#include "core/json_source.h"
#include "core/limits.h"
#include "pipeline/preprocess.h"
#include "scene/scene.h"
#include "support/runtime_test_support.h"
#include "support/test_scenes.h"

namespace {

using namespace sbrt_test;  // cli, run, read_all, write_all, TempDir, fs

const std::string& kScene = sb_test::kMinimalScene;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: " << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The first error of parsing `text` as a scene; fails the test when it is accepted.
sb::Diagnostic scene_error(const std::string& text) {
  sb::Diagnostics diags;
  EXPECT_FALSE(sb::parse_scene(text, "s.json", diags)) << "accepted";
  EXPECT_TRUE(diags.has_errors());
  return diags.all().empty() ? sb::Diagnostic{} : diags.all()[0];
}

void expect_at(const sb::Diagnostic& d, int line, int column, const std::string& text) {
  EXPECT_EQ(d.loc.line, line) << d.message;
  EXPECT_EQ(d.loc.column, column) << d.message;
  EXPECT_NE(d.message.find(text), std::string::npos) << d.message;
}

// ---- one output writer --------------------------------------------------------------------

TEST(HostileOutput, NonRegularTargetsAreRefusedNeverReplaced) {
  TempDir dir("out");
  const fs::path fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(sb::write_file_atomic(fifo, "x", &error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the fifo was replaced";
  EXPECT_FALSE(sb::write_file_atomic(dir.path(), "x", &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  EXPECT_FALSE(sb::write_file_atomic(dir.path() / "no" / "x", "x", &error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
  EXPECT_TRUE(sb::write_file_atomic(dir.path() / "ok", "x", &error)) << error;
  // Nothing but the fifo and the one file written: no temporary left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

TEST(HostileOutput, BakeOntoADirectoryWritesNothing) {
  TempDir dir("bake");
  write_all(dir.path() / "s.json", kScene);
  fs::create_directory(dir.path() / "taken");
  auto r = run(cli() + " bake --scene " + (dir.path() / "s.json").string() + " -o " +
               (dir.path() / "taken").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "taken.map.json")) << "the sidecar was written";
}

TEST(HostileOutput, CompileChecksDepfileAndDumpBeforeWriting) {
  TempDir dir("compile");
  write_all(dir.path() / "s.json", kScene);
  write_all(dir.path() / "file", "a regular file");
  const std::string base = cli() + " compile --no-driver-check --target glsl330 --scene " +
                           (dir.path() / "s.json").string() + " -o " +
                           (dir.path() / "out").string();
  auto r = run(base + " --depfile " + (dir.path() / "missing" / "x.d").string());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "outputs left behind";
  r = run(base + " --dump " + (dir.path() / "file" / "dumps").string());
  EXPECT_EQ(r.status, 1) << "an uncaught filesystem_error exits 134: " << r.err;
  EXPECT_NE(r.err.find("is not a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "outputs left behind";
}

// ---- one input reader ---------------------------------------------------------------------

TEST(HostileInput, DevicesFifosAndHugeFilesAreRefused) {
  std::string error;
  EXPECT_FALSE(sb::read_file("/dev/zero", &error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  TempDir dir("in");
  const fs::path fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(sb::read_file(fifo, &error)) << "a fifo must not block the reader";
  write_all(dir.path() / "big", std::string(100, 'x'));
  EXPECT_FALSE(sb::read_file(dir.path() / "big", &error, 99));
  EXPECT_NE(error.find("over the input limit of 99 bytes"), std::string::npos) << error;
  EXPECT_FALSE(sb::read_file(dir.path() / "none", &error));
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
  auto r = run(cli() + " bake --scene /dev/zero -o " + (dir.path() / "x.frag").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/dev/zero: not a regular file"), std::string::npos) << r.err;
}

// ---- parser limits and positions ----------------------------------------------------------

// (No wall-clock bound: a parser without the limit recurses 100000 deep and overflows its stack.)
TEST(HostileParse, DeepNestingIsRefusedAtTheLimit) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  sb::Diagnostics diags;
  EXPECT_FALSE(sb::parse_json(deep, "d.json", diags));
  ASSERT_EQ(diags.all().size(), 1u);
  expect_at(diags.all()[0], 1, sb::kMaxJsonDepth + 1, "limit of 64");
}

// A file of small values cost about 150 bytes of memory per byte of input (a 8 MiB array of
// zeros took 1.25 GB and 10 s): the count of values is limited, at the value past the limit.
TEST(HostileParse, ValuesAreLimited) {
  std::string many = "{\"objects\": [0";
  for (std::size_t i = 1; i < sb::kMaxJsonValues + 10; ++i) many += ",0";
  many += "]}";
  sb::Diagnostics diags;
  EXPECT_FALSE(sb::parse_json(many, "m.json", diags));
  ASSERT_EQ(diags.all().size(), 1u);
  // Value number kMaxJsonValues + 1 is the array's element kMaxJsonValues - 2 (the object and
  // the array count too), at column 14 + 2 * (kMaxJsonValues - 2).
  expect_at(diags.all()[0], 1, 14 + 2 * static_cast<int>(sb::kMaxJsonValues - 2),
            "more values than the limit of 2097152");  // docs/scene-format.md's 2^21
}

// Each value's position is kept under its JSON pointer: a long member name above many values
// would multiply into gigabytes, so a pointer's length is limited, at the value.
TEST(HostileParse, LongPointersAreLimited) {
  const std::string key(300, 'k');
  sb::Diagnostics diags;
  EXPECT_FALSE(sb::parse_json("{\n  \"" + key + "\": [0, 0]}", "k.json", diags));
  ASSERT_EQ(diags.all().size(), 1u);
  expect_at(diags.all()[0], 2, 7 + static_cast<int>(key.size()), "over the limit of 256");
  sb::Diagnostics fine;
  EXPECT_TRUE(sb::parse_json("{\"" + std::string(200, 'k') + "\": [0, 0]}", "k.json", fine))
      << sb::format_diagnostics(fine);
}

TEST(HostileParse, PositionsComeFromTheParser) {
  // The overflowing literal is the number, not the same text inside a string before it.
  auto d = scene_error(replaced(replaced(kScene, "\"t\"", "\"t\", \"$schema\": \"1e999\""),
                                "\"radius\": 1", "\"radius\": 1e999"));
  expect_at(d, 7, 55, "1e999 overflows");
  // An escaped key is the key it spells: "\u0072adius" is radius, "\u0072aduis" is unknown.
  sb::Diagnostics diags;
  EXPECT_TRUE(sb::parse_scene(replaced(kScene, "\"radius\"", "\"\\u0072adius\""), "s", diags))
      << sb::format_diagnostics(diags);
  d = scene_error(replaced(kScene, "\"radius\": 1", "\"\\u0072aduis\": 1"));
  EXPECT_EQ(d.message.rfind("/objects/0/raduis: unknown field", 0), 0u) << d.message;
  expect_at(d, 7, 60, "raduis");
}

TEST(HostileParse, CountsAreLimited) {
  std::string objects;
  for (std::size_t i = 0; i <= sb::kMaxObjects; ++i) {
    objects += std::string(i ? "," : "") +
               R"({"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"})";
  }
  auto d = scene_error(replaced(
      kScene, R"({"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"})", objects));
  expect_at(d, 6, 14, "131073 objects is over the limit of 131072");  // docs: 2^17
  std::string textures;
  for (int i = 0; i < 9; ++i) {
    textures += std::string(i ? "," : "") + "\"t" + std::to_string(i) +
                R"(": {"generator": "checker", "width": 2048, "height": 2048})";
  }
  d = scene_error(
      replaced(kScene, "\"name\": \"t\",", "\"name\": \"t\", \"textures\": {" + textures + "},"));
  EXPECT_NE(d.message.find("over the limit of 128 MiB"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("/textures/t8"), std::string::npos) << d.message;
}

// A vec3 is an array of exactly 3 numbers (docs/scene-format.md, "Conventions"): fewer or more
// are refused at the array, and so is a vec3 that is not an array.
TEST(HostileParse, AVec3IsExactlyThreeNumbers) {
  for (const std::string wrong : {"[]", "[0, 0]", "[0, 0, 0, 0]", "0"}) {
    expect_at(scene_error(replaced(kScene, "\"centre\": [0, 0, 0]", "\"centre\": " + wrong)), 7, 34,
              "/objects/0/centre: expected an array of 3 numbers");
  }
}

TEST(HostileParse, DiagnosticsPrintedAreLimited) {
  sb::Diagnostics diags;
  for (int i = 0; i < 150; ++i) diags.error({}, "e" + std::to_string(i));
  const std::string text = sb::format_diagnostics(diags);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 101);
  EXPECT_NE(text.find("50 more diagnostics (50 errors) not shown: the limit is 100"),
            std::string::npos);
}

TEST(HostileParse, MergedManifestVariantsAreLimited) {
  TempDir dir("merge");
  nlohmann::json variants = nlohmann::json::array();
  for (std::size_t i = 0; i <= sb::kMaxVariants; ++i) {
    variants.push_back({{"name", "v" + std::to_string(i)}});
  }
  write_all(dir.path() / "m.json", nlohmann::json{{"format", "shaderbake-manifest"},
                                                  {"variants", variants},
                                                  {"textures", nlohmann::json::array()}}
                                       .dump());
  sb::Diagnostics diags;
  EXPECT_FALSE(sb::merge_manifests({dir.path() / "m.json"}, diags));
  EXPECT_NE(sb::format_diagnostics(diags).find("limit of 1024"), std::string::npos);
}

// ---- the preprocessor ---------------------------------------------------------------------

std::string preprocess_error(const fs::path& dir, const std::string& shader) {
  write_all(dir / "main.frag", shader);
  sb::Diagnostics diags;
  EXPECT_FALSE(sb::preprocess(dir / "main.frag", {{"SB_A", true}}, nullptr, diags));
  return sb::format_diagnostics(diags);
}

TEST(HostilePreprocess, DeepConditionsAndEscapingIncludesAreErrors) {
  TempDir dir("pp");
  fs::create_directory(dir.path() / "shader");
  const fs::path shader = dir.path() / "shader";
  const std::string deep = "#if " + std::string(30000, '(') + "SB_A" + std::string(30000, ')');
  EXPECT_NE(preprocess_error(shader, deep + "\n#endif\n").find("limit of 64"), std::string::npos);
  write_all(dir.path() / "outside.glsl", "secret");
  for (std::string name : {"/etc/passwd", "../outside.glsl", "../../../../etc/passwd"}) {
    const std::string e = preprocess_error(shader, "#include \"" + name + "\"\n");
    EXPECT_NE(e.find("main.frag:1:1: error: #include \"" + name + "\" is outside"),
              std::string::npos)
        << e;
  }
  fs::create_directory_symlink(dir.path(), shader / "up");
  EXPECT_NE(preprocess_error(shader, "#include \"up/outside.glsl\"\n").find("is outside"),
            std::string::npos);
  // An include folder given explicitly is allowed.
  write_all(shader / "main.frag", "#include \"../outside.glsl\"\n");
  sb::Diagnostics diags;
  auto text = sb::preprocess(shader / "main.frag", {}, nullptr, diags, {dir.path()});
  ASSERT_TRUE(text) << sb::format_diagnostics(diags);
  EXPECT_EQ(text->str(), "secret\n");
}

// ---- no injected code ---------------------------------------------------------------------

TEST(HostileNames, NamesThatReachGlslAreRestricted) {
  auto d = scene_error(replaced(kScene, "\"t\"", "\"t\\n#define SB_INF 0.0\""));
  expect_at(d, 2, 11, "/name: a scene name is 1..64 letters");
  d = scene_error(replaced(kScene, "\"name\": \"t\",",
                           "\"name\": \"t\", \"textures\": {\"a;b\": {\"generator\": \"sky\"}},"));
  EXPECT_NE(d.message.find("/textures/a;b: a texture name"), std::string::npos) << d.message;
  d = scene_error(replaced(kScene, "\"t\"", "\"" + std::string(65, 'n') + "\""));
  EXPECT_NE(d.message.find("1..64"), std::string::npos);
}

// ---- float32 range ------------------------------------------------------------------------

TEST(HostileNumbers, EveryBakedValueFitsFloat32AtItsField) {
  const std::string sphere =
      R"({"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"})";
  auto object = [&](const std::string& text) { return replaced(kScene, sphere, text); };
  expect_at(scene_error(replaced(kScene, "\"centre\": [0, 0, 0]", "\"centre\": [0, 1e39, 0]")), 7,
            38, "1e+39 overflows float32");
  expect_at(scene_error(replaced(kScene, "\"radius\": 1", "\"radius\": 1e308")), 7, 55,
            "overflows float32");
  expect_at(scene_error(replaced(kScene, "\"radius\": 1", "\"radius\": 1e19")), 7, 55,
            "coordinate limit of 1e18");
  expect_at(scene_error(object(R"({"type": "plane", "point": [0, 0, 0], )"
                               R"("normal": [1e200, 1e200, 0], "material": "m"})")),
            7, 54, "overflows float32");
  const std::string moving = R"({"type": "sphere", "centre": [0, 0, 0], "radius": 1, )"
                             R"("material": "m", "motion": {"type": "bob", "amplitude": 1, )";
  expect_at(scene_error(object(moving + R"("period": 1e-320}})")), 7, 127, "too small");
  expect_at(scene_error(object(moving + R"("period": 1.5e-38}})")), 7, 127,
            "angular speed 2*pi/period overflows float32");
}

}  // namespace
