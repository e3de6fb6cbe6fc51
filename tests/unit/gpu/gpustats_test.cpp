// The GPU-compiler stage (tool/gpu): lite's shipped variants and its raw master through ACO on
// RADV's null device (vega10), with the statistics present and plausible. Needs
// mesa-vulkan-drivers and libvulkan1 (scripts/deps.sh installs them): without them the test
// fails with the host's reason, it does not skip.
#include "gpu/gpustats.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gpu/vulkan_spirv.h"
#include "pipeline/bake.h"
#include "scene/scene.h"
#include "support/test_scenes.h"

namespace sb {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

GpuProgram shipped(const std::string& stem) {
  auto dir = std::filesystem::path(SB_SOURCE_DIR) / "tests/golden/variants";
  return {stem, slurp(dir / (stem + ".vert")), slurp(dir / (stem + ".frag"))};
}

GpuProgram raw_master(const std::string& scene_text, const std::string& name) {
  Diagnostics diags;
  auto scene = parse_scene(scene_text, name + ".json", diags);
  EXPECT_TRUE(scene) << format_diagnostics(diags);
  auto baked = bake_scene(*scene, BakeOptions{default_shader_dir()}, diags);
  EXPECT_TRUE(baked) << format_diagnostics(diags);
  return {name + "/raw", baked->vertex.str(), baked->fragment.str()};
}

void expect_plausible(const GpuProgramResult& r, const GpuFamily& family) {
  ASSERT_TRUE(r.error.empty()) << r.name << ": " << r.error;
  const GpuFamilyResult* f = r.family(family.name);
  ASSERT_NE(f, nullptr);
  ASSERT_TRUE(f->stats) << r.name << " on " << family.name << ": " << f->error;
  EXPECT_NE(f->device.find("Null hardware"), std::string::npos) << f->device;
  const GpuExecutable* frag = f->stats->stage("fragment");
  ASSERT_NE(frag, nullptr) << r.name;
  ASSERT_NE(f->stats->stage("vertex"), nullptr) << r.name;
  for (const char* s :
       {"VGPRs", "SGPRs", "Subgroups per SIMD", "Spilled VGPRs", "Spilled SGPRs", "Scratch size",
        "Instructions", "Latency", "Inverse Throughput", "Code size"}) {
    EXPECT_TRUE(frag->get(s)) << r.name << ": no statistic " << s;
  }
  EXPECT_GE(frag->get("VGPRs").value_or(0), 1) << r.name;
  EXPECT_LE(frag->get("VGPRs").value_or(0), 256) << r.name;
  EXPECT_GT(frag->get("Instructions").value_or(0), 100) << r.name;
  EXPECT_GE(frag->get("Subgroups per SIMD").value_or(0), 1) << r.name;
  EXPECT_LE(frag->get("Subgroups per SIMD").value_or(99), family.max_waves) << r.name;
  EXPECT_GT(frag->get("Code size").value_or(0), 4 * frag->get("Instructions").value_or(0) - 1);
  ASSERT_EQ(f->stats->create_ms.size(), 1u);
  EXPECT_GT(f->stats->create_ms[0], 0);
}

TEST(GpuStats, LiteOnVega10HasPlausibleStatistics) {
  const GpuFamily* vega10 = find_gpu_family("vega10");
  ASSERT_NE(vega10, nullptr);
  std::vector<GpuProgram> programs = {
      shipped("lite-glsl330"), shipped("lite-glsl100es"),
      raw_master(slurp(std::filesystem::path(SB_SOURCE_DIR) / "variants/lite.json"), "lite")};
  auto results = measure_gpu_stats(programs, {"vega10"}, 1);
  ASSERT_EQ(results.size(), programs.size());
  for (const auto& r : results) expect_plausible(r, *vega10);
  EXPECT_TRUE(results[0].mapping.empty()) << "glsl330 is measured as emitted";
  EXPECT_EQ(results[1].mapping.rfind("#version 100 -> 310 es", 0), 0u) << results[1].mapping;
  // The JSON carries every statistic the table shows.
  EXPECT_NE(gpu_stats_json(results).find("\"Inverse Throughput\""), std::string::npos);
  EXPECT_NE(gpu_stats_table(results).find("| `lite/raw` | vega10 |"), std::string::npos);
}

TEST(GpuStats, SmallSceneCompilesSmallerThanLite) {
  // A one-sphere scene bakes to less code than lite's raw master on the same family.
  auto results = measure_gpu_stats(
      {raw_master(sb_test::kMinimalScene, "minimal"),
       raw_master(slurp(std::filesystem::path(SB_SOURCE_DIR) / "variants/lite.json"), "lite")},
      {"vega10"}, 1);
  ASSERT_EQ(results.size(), 2u);
  for (const auto& r : results) expect_plausible(r, *find_gpu_family("vega10"));
  auto instructions = [](const GpuProgramResult& r) {
    return r.families[0].stats->stage("fragment")->get("Instructions").value_or(0);
  };
  EXPECT_LT(instructions(results[0]), instructions(results[1]));
}

// Issue 27's target: every shipped variant of lite and pro at 2 waves or more per SIMD on GCN
// (gfx6-gfx9: at most 128 VGPRs), and no spilled register or scratch memory on any family.
// At 8 trace-stack entries pro held 172 VGPRs and spilled 47 on gfx1100; pro-glsl100es, its
// sphere groups read through a chain of early returns, held 144 and spilled 20 VGPRs and 7 SGPRs.
TEST(GpuStats, ShippedVariantsRunTwoWavesOnGcnWithoutSpills) {
  std::vector<GpuProgram> programs;
  for (const char* scene : {"lite", "pro"}) {
    for (const char* target : {"glsl120", "glsl330", "glsl100es", "glsl300es"}) {
      programs.push_back(shipped(std::string(scene) + "-" + target));
    }
  }
  std::vector<std::string> families;
  for (const GpuFamily& f : gpu_families()) families.push_back(f.name);
  ASSERT_EQ(families.size(), 6u);
  auto results = measure_gpu_stats(programs, families, 1);
  ASSERT_EQ(results.size(), programs.size());
  for (const auto& r : results) {
    ASSERT_TRUE(r.error.empty()) << r.name << ": " << r.error;
    for (const GpuFamily& family : gpu_families()) {
      const GpuFamilyResult* f = r.family(family.name);
      ASSERT_TRUE(f && f->stats) << r.name << " on " << family.name;
      const GpuExecutable* frag = f->stats->stage("fragment");
      ASSERT_TRUE(frag) << r.name;
      const std::string where = r.name + " on " + family.name;
      if (std::string(family.gfx).size() == 4) {  // GCN: gfx6, gfx8, gfx9 (RDNA: gfx10 on)
        EXPECT_GE(frag->get("Subgroups per SIMD").value_or(0), 2) << where;
        EXPECT_LE(frag->get("VGPRs").value_or(999), 128) << where;
      }
      EXPECT_EQ(frag->get("Spilled VGPRs").value_or(-1), 0) << where;
      EXPECT_EQ(frag->get("Spilled SGPRs").value_or(-1), 0) << where;
      EXPECT_EQ(frag->get("Scratch size").value_or(-1), 0) << where;
    }
  }
}

TEST(GpuStats, UnknownVersionIsNotMeasurableWithReason) {
  Diagnostics diags;
  EXPECT_FALSE(
      map_for_vulkan("#version 200\nvoid main(){}\n", "#version 200\nvoid main(){}\n", diags));
  ASSERT_TRUE(diags.has_errors());
  EXPECT_NE(diags.all()[0].message.find("#version 200"), std::string::npos);
  auto results = measure_gpu_stats(
      {{"bad", "#version 330\nvoid main(){}\n", "#version 330\nvoid f(\n"}}, {"vega10"}, 1);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_NE(results[0].error.find("glslang"), std::string::npos) << results[0].error;
  EXPECT_TRUE(results[0].families.empty());
}

TEST(GpuStats, UnknownFamilyIsReportedNotThrown) {
  auto results = measure_gpu_stats({shipped("lite-glsl330")}, {"nosuchfamily"}, 1);
  ASSERT_EQ(results.size(), 1u);
  ASSERT_EQ(results[0].families.size(), 1u);
  EXPECT_FALSE(results[0].families[0].stats);
  EXPECT_NE(results[0].families[0].error.find("nosuchfamily"), std::string::npos)
      << results[0].families[0].error;
}

}  // namespace
}  // namespace sb
