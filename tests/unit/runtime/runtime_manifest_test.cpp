// The runtime's manifest checks: every manifest `shaderbake build` writes passes them, and a
// tampered one (wrong hash or size, a path leaving the directory, a missing file, wrong types,
// broken JSON) is a clear error naming the manifest and the JSON path, never a crash.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include "runtime/variant_manifest.h"
#include "support/runtime_test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sbrt_test::TempDir;

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST(RuntimeManifest, TheBuiltLiteManifestPasses) {
  std::vector<std::string> errors;
  auto m = sbrt::load_variant_manifest(sbrt_test::lite_variants(), &errors);
  ASSERT_TRUE(m) << joined(errors);
  ASSERT_EQ(m->variants.size(), 4u);
  EXPECT_EQ(m->scenes(), std::vector<std::string>{"lite"});
  const sbrt::ManifestVariant* v = m->find_variant("lite-glsl120");
  ASSERT_NE(v, nullptr);
  EXPECT_FALSE(v->host.es);
  EXPECT_EQ(v->host.glsl, 120);
  EXPECT_EQ(v->host.major * 10 + v->host.minor, 21);
  EXPECT_NE(v->find_setting("cfg_depth"), nullptr);
  EXPECT_NE(v->find_view("mirror"), nullptr);
  EXPECT_FALSE(v->samplers.empty());
  EXPECT_EQ(v->attributes.front(), (std::pair<std::string, int>{"a_pos", 0}));
  EXPECT_TRUE(m->find_variant("lite-glsl300es")->host.es);
}

// Every manifest the build writes, for the whole default matrix, passes the C++ checks and (when
// node and ajv are installed) schema/manifest.schema.json.
TEST(RuntimeManifest, EveryBuiltManifestPassesTheChecksAndTheSchema) {
  TempDir dir("matrix");
  auto r = sbrt_test::run(sbrt_test::cli() + " build -o " + (dir / "v").string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  std::vector<std::string> errors;
  auto m = sbrt::load_variant_manifest(dir / "v", &errors);
  ASSERT_TRUE(m) << joined(errors);
  EXPECT_EQ(m->variants.size(), 8u);
  EXPECT_EQ(m->scenes(), (std::vector<std::string>{"lite", "pro"}));
  const std::string schema = std::string(SB_SOURCE_DIR) + "/schema/manifest.schema.json";
  ASSERT_TRUE(fs::exists(schema));
  json parsed = sbrt_test::read_json(schema);
  EXPECT_EQ(parsed["$schema"], "https://json-schema.org/draft/2020-12/schema");
  const std::string checker = std::string(SB_TEST_DATA_DIR) + "/runtime/validate_manifest.js";
  auto ajv = sbrt_test::run("node " + checker + " --probe");
  if (ajv.status != 0) {
    std::cout << "(no node/ajv: the JSON Schema check is skipped) " << ajv.err << "\n";
    return;
  }
  auto valid =
      sbrt_test::run("node " + checker + " " + schema + " " + (dir / "v/manifest.json").string());
  EXPECT_EQ(valid.status, 0) << valid.out << valid.err;
  // The schema is not a rubber stamp: a path leaving the directory and a mistyped field fail it.
  json bad = sbrt_test::read_json(dir / "v/manifest.json");
  bad["variants"][0]["files"]["vertex"]["path"] = "../outside.vert";
  bad["variants"][1]["host"]["glsl"] = "330";
  sbrt_test::write_json(dir / "bad.json", bad);
  auto invalid =
      sbrt_test::run("node " + checker + " " + schema + " " + (dir / "bad.json").string());
  EXPECT_EQ(invalid.status, 1) << invalid.out << invalid.err;
  EXPECT_NE(invalid.err.find("/variants/0/files/vertex/path"), std::string::npos) << invalid.err;
  EXPECT_NE(invalid.err.find("/variants/1/host/glsl"), std::string::npos) << invalid.err;
}

class Tampered : public ::testing::Test {
 protected:
  void SetUp() override {
    sbrt_test::copy_variants(sbrt_test::lite_variants(), dir_.path());
    manifest_ = sbrt_test::read_json(dir_ / "manifest.json");
  }
  // Writes the edited manifest, loads it and returns the errors (failing if it loaded).
  std::string errors_after(const std::function<void(json&)>& edit) {
    edit(manifest_);
    sbrt_test::write_json(dir_ / "manifest.json", manifest_);
    std::vector<std::string> errors;
    auto m = sbrt::load_variant_manifest(dir_.path(), &errors);
    EXPECT_FALSE(m) << "the tampered manifest was accepted";
    EXPECT_FALSE(errors.empty());
    const std::string text = joined(errors);
    // Every error is at a line and column of the manifest.
    EXPECT_TRUE(std::regex_search(text, std::regex("manifest\\.json:[0-9]+:[0-9]+: error: ")))
        << text;
    return text;
  }
  TempDir dir_{"tampered"};
  json manifest_;
};

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

TEST_F(Tampered, WrongHash) {
  std::string e = errors_after(
      [](json& m) { m["variants"][1]["files"]["fragment"]["sha256"] = std::string(64, 'a'); });
  EXPECT_HAS(e, "/variants/1/files/fragment/sha256");
  EXPECT_HAS(e, "the manifest says aaaa");
}

TEST_F(Tampered, ChangedFileOfTheSameSize) {
  const fs::path frag =
      dir_ / manifest_["variants"][0]["files"]["fragment"]["path"].get<std::string>();
  std::string text = sbrt_test::read_all(frag);
  text[text.size() / 2] = text[text.size() / 2] == 'x' ? 'y' : 'x';
  std::ofstream(frag, std::ios::binary) << text;
  std::string e = errors_after([](json&) {});
  EXPECT_HAS(e, "/variants/0/files/fragment/sha256");
  EXPECT_HAS(e, "changed or corrupted");
}

TEST_F(Tampered, WrongSize) {
  std::string e = errors_after([](json& m) { m["textures"][0]["bytes"] = 12; });
  EXPECT_HAS(e, "/textures/0/bytes");
  EXPECT_HAS(e, "the manifest says 12");
}

TEST_F(Tampered, DotDotPath) {
  std::string e = errors_after(
      [](json& m) { m["variants"][2]["files"]["vertex"]["path"] = "../outside.vert"; });
  EXPECT_HAS(e, "/variants/2/files/vertex/path");
  EXPECT_HAS(e, "leaves the variant directory");
}

TEST_F(Tampered, DotDotInsideAPath) {
  std::string e = errors_after(
      [](json& m) { m["variants"][0]["samplers"][0]["file"] = "textures/../../x.png"; });
  EXPECT_HAS(e, "/variants/0/samplers/0/file");
}

TEST_F(Tampered, AbsolutePath) {
  std::string e = errors_after([](json& m) { m["textures"][1]["path"] = "/etc/passwd"; });
  EXPECT_HAS(e, "/textures/1/path");
  EXPECT_HAS(e, "is absolute");
}

TEST_F(Tampered, SymlinkEscapingTheDirectory) {
  TempDir outside("outside");
  const std::string frag = manifest_["variants"][0]["files"]["fragment"]["path"];
  fs::copy_file(dir_ / frag, outside / "real.frag");
  fs::remove(dir_ / frag);
  fs::create_symlink(outside / "real.frag", dir_ / frag);
  std::string e = errors_after([](json&) {});
  EXPECT_HAS(e, "/variants/0/files/fragment/path");
  EXPECT_HAS(e, "outside the variant directory");
}

TEST_F(Tampered, MissingFile) {
  fs::remove(dir_ / manifest_["variants"][3]["files"]["vertex"]["path"].get<std::string>());
  std::string e = errors_after([](json&) {});
  EXPECT_HAS(e, "/variants/3/files/vertex/path");
  EXPECT_HAS(e, "does not exist");
}

TEST_F(Tampered, WrongTypes) {
  std::string e = errors_after([](json& m) {
    m["variants"][0]["host"]["glsl"] = "120";
    m["variants"][1]["files"]["vertex"]["bytes"] = -5;
    m["variants"][2]["live_settings"][0]["default"] = "yes";
    m["variants"][3]["views"]["front"]["position"] = json::array({1, 2});
    m["variants"][3]["views"]["mirror"]["fov_y"] = 1e300;
    m["textures"][0]["sha256"] = 42;
  });
  EXPECT_HAS(e, "/variants/0/host/glsl: expected an integer, got a string");
  EXPECT_HAS(e, "/variants/1/files/vertex/bytes: must be in 0..");
  EXPECT_HAS(e, "/variants/2/live_settings/0/default: expected a boolean, got a string");
  EXPECT_HAS(e, "/variants/3/views/front/position: expected an array of 3 numbers");
  EXPECT_HAS(e, "/variants/3/views/mirror/fov_y: is out of range for a float");
  EXPECT_HAS(e, "/textures/0/sha256: expected a string, got an integer");
}

TEST_F(Tampered, WrongShape) {
  EXPECT_HAS(errors_after([](json& m) { m["variants"] = json::object(); }),
             "/variants: expected an array, got an object");
}

TEST_F(Tampered, MissingMemberAndUnknownApi) {
  std::string e = errors_after([](json& m) {
    m["variants"][0].erase("files");
    m["variants"][1]["host"]["api"] = "vulkan";
  });
  EXPECT_HAS(e, "/variants/0: missing required member \"files\"");
  EXPECT_HAS(e, "/variants/1/host/api: expected \"opengl\" or \"gles\"");
}

TEST_F(Tampered, DuplicateNameAndNewerFormat) {
  std::string e = errors_after([](json& m) {
    m["variants"][1]["name"] = m["variants"][0]["name"];
    m["format_version"] = 2;
  });
  EXPECT_HAS(e, "/variants/1/name: variant \"lite-glsl120\" is listed twice");
  EXPECT_HAS(e, "/format_version: this runtime reads format_version 1");
}

// An error is at the line and column of the value its pointer names, or of the object that
// lacks a member; positions come from the parser, so an equal text elsewhere does not mislead.
TEST_F(Tampered, ErrorsAreAtTheirLineAndColumn) {
  const fs::path file = dir_ / "manifest.json";
  std::ofstream(file, std::ios::binary) << "{\n"
                                           "  \"format\": \"shaderbake-manifest\",\n"
                                           "  \"tool\": {\"name\": \"7\", \"version\": 7},\n"
                                           "  \"format_\\u0076ersion\": 7\n"
                                           "}\n";
  std::vector<std::string> errors;
  EXPECT_FALSE(sbrt::load_variant_manifest(dir_.path(), &errors));
  const std::string f = file.string();
  EXPECT_EQ(joined(errors),
            f + ":4:26: error: /format_version: this runtime reads format_version 1, the " +
                "manifest has 7\n" + f +
                ":3:36: error: /tool/version: expected a string, got an integer\n" + f +
                ":1:1: error: (root): missing required member \"textures\"\n" + f +
                ":1:1: error: (root): missing required member \"variants\"\n");
}

TEST_F(Tampered, DuplicateMemberIsNotJson) {
  std::ofstream(dir_ / "manifest.json") << "{\"format\": 1,\n \"format\": 2}\n";
  std::vector<std::string> errors;
  EXPECT_FALSE(sbrt::load_variant_manifest(dir_.path(), &errors));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], (dir_ / "manifest.json").string() +
                           ":2:2: error: not valid JSON: duplicate member \"format\"");
}

TEST_F(Tampered, NotJson) {
  std::ofstream(dir_ / "manifest.json") << "{\n  \"format\": \"shaderbake-manifest\",\n  oops\n}\n";
  std::vector<std::string> errors;
  EXPECT_FALSE(sbrt::load_variant_manifest(dir_.path(), &errors));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_HAS(errors[0], (dir_ / "manifest.json").string() + ":3:");
  EXPECT_HAS(errors[0], "not valid JSON");
}

TEST_F(Tampered, NoManifest) {
  fs::remove(dir_ / "manifest.json");
  std::vector<std::string> errors;
  EXPECT_FALSE(sbrt::load_variant_manifest(dir_.path(), &errors));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_HAS(errors[0], "cannot open the manifest");
}

// The CLI refuses a tampered directory with the same message, exits non-zero and writes nothing.
TEST_F(Tampered, RenderRefusesIt) {
  manifest_["variants"][1]["files"]["fragment"]["sha256"] = std::string(64, '0');
  sbrt_test::write_json(dir_ / "manifest.json", manifest_);
  const fs::path out = dir_ / "out.png";
  auto r = sbrt_test::run(sbrt_test::cli() + " render " + dir_.path().string() +
                          " --size 32x24 -o " + out.string());
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex("manifest\\.json:[0-9]+:[0-9]+: error: /variants/1/files/fragment/sha256")))
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
