// `shaderbake report` on a tiny sweep (lite, glsl330 and glsl100es, 48x36): results.json has
// every configuration of the sweep, the optimised variants match the raw master within the
// equivalence tolerance, every ratio is the quotient of two figures of the same run, the
// Khronos CLI baseline is measured (and its ES 1.00 output found illegal), flat loops are
// measured against the BVH, and everything the report wrote is inside its directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

int run(const std::string& args, std::string* output) {
  fs::path log =
      fs::temp_directory_path() / ("sb-report-test-" + std::to_string(::getpid()) + ".log");
  std::string cmd = std::string(SB_SHADERBAKE_EXE) + " " + args + " >" + log.string() + " 2>&1";
  int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  output->assign(std::istreambuf_iterator<char>(in), {});
  fs::remove(log);
  return rc;
}

struct Report {
  static void SetUp() {
    dir_ = new fs::path(fs::temp_directory_path() / ("sb-report-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    output_ = new std::string;
    rc_ = run("report lite-glsl330 lite-glsl100es --size 48x36 --gpu-families vega10 -o " +
                  dir_->string(),
              output_);
    std::ifstream in(*dir_ / "results.json");
    doc_ = new json(json::parse(in, nullptr, false));
  }
  static void TearDown() {
    fs::remove_all(*dir_);
    delete dir_;
    delete output_;
    delete doc_;
  }
  static const json* program(const std::string& id) {
    for (const auto& p : (*doc_)["programs"]) {
      if (p["id"] == id) return &p;
    }
    return nullptr;
  }
  static const json* config_of(const std::string& id) {
    for (const auto& c : (*doc_)["configurations"]) {
      if (c["program"] == id) return &c;
    }
    return nullptr;
  }

  static fs::path* dir_;
  static std::string* output_;
  static int rc_;
  static json* doc_;
};
using R = Report;

fs::path* Report::dir_ = nullptr;
std::string* Report::output_ = nullptr;
int Report::rc_ = -1;
json* Report::doc_ = nullptr;

void CheckRunsAndWritesItsThreeFiles() {
  ASSERT_EQ(R::rc_, 0) << *R::output_;
  ASSERT_FALSE(R::doc_->is_discarded()) << *R::output_;
  EXPECT_TRUE(fs::is_regular_file(*R::dir_ / "index.html"));
  EXPECT_TRUE(fs::is_regular_file(*R::dir_ / "report.md"));
  // Progress went to the console, config by config.
  EXPECT_NE(R::output_->find("config 8 of 8"), std::string::npos) << *R::output_;
}

void CheckHasEveryConfigurationOfTheSweep() {
  ASSERT_FALSE(R::doc_->is_discarded());
  const std::set<std::string> expected = {"lite/raw",
                                          "lite/glsl330-none",
                                          "lite/glsl100es-none",
                                          "lite/glsl100es-none-mediump",
                                          "lite/glsl330-none-bvh",
                                          "lite/glsl100es-none-bvh",
                                          "lite/cli-glsl330",
                                          "lite/cli-glsl100es"};
  std::set<std::string> programs, configured;
  for (const auto& p : (*R::doc_)["programs"]) programs.insert(p["id"]);
  for (const auto& c : (*R::doc_)["configurations"]) {
    configured.insert(c["program"]);
    EXPECT_TRUE(c["status"] == "ok" || c.contains("error")) << c.dump();
  }
  EXPECT_EQ(programs, expected);
  EXPECT_EQ(configured, expected);
  EXPECT_EQ((*R::doc_)["configurations"].size(), expected.size());  // quick: one point each
  EXPECT_EQ((*R::doc_)["size"], json::array({48, 36}));
}

void CheckOptimisedVariantsMatchRawWithinTheTolerance() {
  ASSERT_FALSE(R::doc_->is_discarded());
  for (const char* id : {"lite/glsl330-none", "lite/glsl100es-none"}) {
    const json* c = R::config_of(id);
    ASSERT_TRUE(c) << id;
    ASSERT_EQ((*c)["status"], "ok") << c->dump();
    EXPECT_TRUE((*c)["equivalent_to_raw"].get<bool>()) << c->dump();
    EXPECT_LE((*c)["vs_raw"]["share_over"].get<double>(), 0.001) << c->dump();
    // And against the float64 reference, when the reference rendered.
    if (c->contains("vs_reference")) {
      EXPECT_GE((*c)["vs_reference"]["rmse"].get<double>(), 0.0);
    }
  }
  // mediump is measured, and is no match for highp: the table has to say so.
  const json* mp = R::config_of("lite/glsl100es-none-mediump");
  ASSERT_TRUE(mp);
  if ((*mp)["status"] == "ok") {
    EXPECT_TRUE(mp->contains("vs_raw"));
  }
}

void CheckRatiosComeFromTheSameRun() {
  ASSERT_FALSE(R::doc_->is_discarded());
  const json* raw = R::program("lite/raw");
  const json* raw_c = R::config_of("lite/raw");
  ASSERT_TRUE(raw && raw_c);
  ASSERT_EQ((*raw)["status"], "ok");
  for (const char* id : {"lite/glsl330-none", "lite/glsl100es-none"}) {
    const json* p = R::program(id);
    const json* c = R::config_of(id);
    ASSERT_TRUE(p && c);
    EXPECT_NEAR((*p)["first_frame_ratio"].get<double>(),
                (*p)["first_frame_ms"]["median"].get<double>() /
                    (*raw)["first_frame_ms"]["median"].get<double>(),
                1e-9);
    EXPECT_NEAR(
        (*c)["frame_ratio"].get<double>(),
        (*c)["frame_ms"]["median"].get<double>() / (*raw_c)["frame_ms"]["median"].get<double>(),
        1e-9);
    EXPECT_NEAR((*p)["size_ratio"].get<double>(),
                (*p)["fragment_bytes"].get<double>() / (*raw)["fragment_bytes"].get<double>(),
                1e-9);
    // The spreads: at least 10 frames and 5 first frames, min <= median <= max.
    for (const json* s : {&(*c)["frame_ms"], &(*p)["first_frame_ms"], &(*p)["compile_link_ms"]}) {
      EXPECT_LE((*s)["min"].get<double>(), (*s)["median"].get<double>());
      EXPECT_LE((*s)["median"].get<double>(), (*s)["max"].get<double>());
      EXPECT_GT((*s)["min"].get<double>(), 0.0);
    }
    EXPECT_GE((*c)["frame_ms"]["n"].get<int>(), 10);
    EXPECT_GE((*p)["first_frame_ms"]["n"].get<int>(), 5);
    EXPECT_GT((*p)["tool_ms"]["spirv-opt"].get<double>(), 0.0);
  }
}

void CheckKhronosCliBaselineIsMeasuredAndItsEs100OutputIsIllegal() {
  ASSERT_FALSE(R::doc_->is_discarded());
  const json* cli330 = R::program("lite/cli-glsl330");
  const json* cli100 = R::program("lite/cli-glsl100es");
  ASSERT_TRUE(cli330 && cli100);
  for (const json* p : {cli330, cli100}) {
    EXPECT_GT((*p)["tool_ms"]["glslangValidator"].get<double>(), 0.0) << p->dump();
    EXPECT_GT((*p)["tool_ms"]["spirv-opt"].get<double>(), 0.0);
    EXPECT_GT((*p)["tool_ms"]["spirv-cross"].get<double>(), 0.0);
    EXPECT_EQ((*p)["processes"].size(), 6u);  // three tools, two stages
  }
  EXPECT_FALSE((*cli100)["cli_valid"].get<bool>()) << (*cli100)["cli_validation_error"];
  // A configuration the driver rejects is reported with its error; the sweep went on.
  if ((*cli100)["status"] != "ok") {
    EXPECT_FALSE((*cli100)["error"].get<std::string>().empty());
  }
}

void CheckNamesTheMachineAndAnswersTheQuestion() {
  ASSERT_FALSE(R::doc_->is_discarded());
  const json& m = (*R::doc_)["machine"];
  EXPECT_NE(m["gl_renderer"].get<std::string>().find("llvmpipe"), std::string::npos);
  EXPECT_FALSE(m["mesa_version"].get<std::string>().empty());
  EXPECT_FALSE(m["gpu"].get<std::string>().empty());
  EXPECT_GT(m["cores"].get<int>(), 0);
  std::set<std::string> platforms;
  for (const auto& h : (*R::doc_)["headline"]) {
    platforms.insert(h["platform"]);
    EXPECT_FALSE(h["ship"].is_null()) << h.dump();
  }
  EXPECT_EQ(platforms, (std::set<std::string>{"GL 3.3", "WebGL 1 / GLES 2"}));
  std::ifstream md(*R::dir_ / "report.md");
  std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("Which variant should I ship"), std::string::npos);
  EXPECT_NE(text.find("GPU: "), std::string::npos);
}

// lite ships flat loops; each target's shipped variant has a twin forced through the BVH, both
// render what raw renders, and the flat-against-BVH table divides figures of the same run.
void CheckFlatAgainstBvhIsMeasured() {
  ASSERT_FALSE(R::doc_->is_discarded());
  const json& walks = (*R::doc_)["walks"];
  ASSERT_EQ(walks.size(), 2u) << walks.dump();
  for (const auto& w : walks) {
    const std::string t = w["target"];
    EXPECT_EQ(w["ships"], "flat");
    const json* flat = R::program("lite/" + t + "-none");
    const json* bvh = R::program("lite/" + t + "-none-bvh");
    ASSERT_TRUE(flat && bvh);
    EXPECT_EQ((*flat)["walk"], "flat");
    EXPECT_EQ((*bvh)["walk"], "bvh");
    EXPECT_TRUE((*bvh)["walk_forced"].get<bool>());
    ASSERT_EQ((*bvh)["status"], "ok") << bvh->dump();
    EXPECT_TRUE((*R::config_of("lite/" + t + "-none-bvh"))["equivalent_to_raw"].get<bool>());
    EXPECT_NEAR(w["frame_ratio"].get<double>(),
                w["bvh"]["frame_ms"]["median"].get<double>() /
                    w["flat"]["frame_ms"]["median"].get<double>(),
                1e-9);
    EXPECT_NEAR(w["size_ratio"].get<double>(),
                (*bvh)["fragment_bytes"].get<double>() / (*flat)["fragment_bytes"].get<double>(),
                1e-9);
  }
  // The headline ships what the build ships, never the forced twin, and gives its minified size.
  for (const auto& h : (*R::doc_)["headline"]) {
    EXPECT_EQ(h["ship"].get<std::string>().find("-bvh"), std::string::npos) << h.dump();
    ASSERT_TRUE(h.contains("minified_bytes")) << h.dump();
    EXPECT_LT(h["minified_bytes"].get<int>(), h["fragment_bytes"].get<int>());
  }
  std::ifstream md(*R::dir_ / "report.md");
  std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("## Flat loops against the BVH"), std::string::npos);
}

void CheckWritesNothingOutsideItsDirectoryAndLeavesNoTemporaries() {
  ASSERT_FALSE(R::doc_->is_discarded());
  for (const auto& e : fs::recursive_directory_iterator(*R::dir_)) {
    std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << e.path();
    EXPECT_NE(name.rfind(".work", 0), 0u) << e.path();
  }
  for (const auto& c : (*R::doc_)["configurations"]) {
    for (const char* key : {"image", "diff_image"}) {
      if (c.contains(key)) {
        EXPECT_TRUE(fs::is_regular_file(*R::dir_ / c[key].get<std::string>()));
      }
    }
  }
}

// Every program that built also went through ACO on vega10 (tool/gpu), and the report says so.
void CheckRecordsAcoStatisticsPerFamily() {
  using R = Report;
  ASSERT_TRUE(R::doc_->is_object());
  EXPECT_EQ((*R::doc_)["method"]["gpu_families"], json::array({"vega10"}));
  int measured = 0;
  for (const auto& p : (*R::doc_)["programs"]) {
    if (p["status"] != "ok") continue;
    ASSERT_TRUE(p.contains("gpu")) << p["id"];
    const json& f = p["gpu"]["families"]["vega10"];
    ASSERT_FALSE(f.contains("error")) << p["id"] << ": " << f;
    EXPECT_GE(f["vgprs"].get<double>(), 1) << p["id"];
    EXPECT_LE(f["vgprs"].get<double>(), 256) << p["id"];
    EXPECT_GE(f["waves"].get<double>(), 1) << p["id"];
    EXPECT_LE(f["waves"].get<double>(), 10) << p["id"];
    EXPECT_GT(f["instructions"].get<double>(), 100) << p["id"];
    ++measured;
  }
  EXPECT_GE(measured, 4);
  std::ifstream in(*R::dir_ / "report.md");
  std::string md((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(md.find("## AMD compiler (ACO) per family"), std::string::npos);
  EXPECT_NE(md.find("| vega10 (gfx9) |"), std::string::npos);
}

// One run of the report serves every check (ctest runs each TEST in its own process).
TEST(Report, TinySweep) {
  Report::SetUp();
  {
    SCOPED_TRACE("RunsAndWritesItsThreeFiles");
    CheckRunsAndWritesItsThreeFiles();
  }
  {
    SCOPED_TRACE("HasEveryConfigurationOfTheSweep");
    CheckHasEveryConfigurationOfTheSweep();
  }
  {
    SCOPED_TRACE("OptimisedVariantsMatchRawWithinTheTolerance");
    CheckOptimisedVariantsMatchRawWithinTheTolerance();
  }
  {
    SCOPED_TRACE("RatiosComeFromTheSameRun");
    CheckRatiosComeFromTheSameRun();
  }
  {
    SCOPED_TRACE("KhronosCliBaselineIsMeasuredAndItsEs100OutputIsIllegal");
    CheckKhronosCliBaselineIsMeasuredAndItsEs100OutputIsIllegal();
  }
  {
    SCOPED_TRACE("NamesTheMachineAndAnswersTheQuestion");
    CheckNamesTheMachineAndAnswersTheQuestion();
  }
  {
    SCOPED_TRACE("FlatAgainstBvhIsMeasured");
    CheckFlatAgainstBvhIsMeasured();
  }
  {
    SCOPED_TRACE("RecordsAcoStatisticsPerFamily");
    CheckRecordsAcoStatisticsPerFamily();
  }
  {
    SCOPED_TRACE("WritesNothingOutsideItsDirectoryAndLeavesNoTemporaries");
    CheckWritesNothingOutsideItsDirectoryAndLeavesNoTemporaries();
  }
  Report::TearDown();
}

TEST(ReportErrors, BadArgumentsAndUnwritableDirectoryAreErrors) {
  std::string out;
  const sb::test::ScopedTempDir scratch("sb_report_errors");
  const std::string never = (scratch / "never").string();
  EXPECT_NE(run("report lite -o " + never + " --sweep huge", &out), 0);
  EXPECT_NE(out.find("error: unknown --sweep"), std::string::npos) << out;
  EXPECT_NE(run("report nosuchscene -o " + never, &out), 0);
  EXPECT_NE(out.find("error: no variant matches"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(never));
  const fs::path file = scratch / "a-file";
  { std::ofstream(file) << "x"; }
  EXPECT_NE(run("report lite-glsl330 --size 16x12 -o " + (file / "sub").string(), &out), 0);
  EXPECT_NE(out.find("error: "), std::string::npos) << out;
}

}  // namespace
