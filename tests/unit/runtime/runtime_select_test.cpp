// Which variant the runtime picks for a context, from the version strings drivers really
// write, and the live settings' rules. No GL needed: the context is described by its strings.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "runtime/gl_program.h"
#include "runtime/live_settings.h"
#include "runtime/variant_manifest.h"
#include "runtime/variant_select.h"

namespace {

using sbrt::ContextInfo;

sbrt::ManifestVariant variant(const std::string& target, bool es, int major, int minor, int glsl) {
  sbrt::ManifestVariant v;
  v.name = "pro-" + target;
  v.scene = "pro";
  v.target = target;
  v.host.es = es;
  v.host.major = major;
  v.host.minor = minor;
  v.host.glsl = glsl;
  return v;
}

// The four targets, listed in the manifest in an order that the ranking must not rely on.
const std::vector<sbrt::ManifestVariant>& all_variants() {
  static const std::vector<sbrt::ManifestVariant> v = {
      variant("glsl120", false, 2, 1, 120), variant("glsl100es", true, 2, 0, 100),
      variant("glsl330", false, 3, 3, 330), variant("glsl300es", true, 3, 0, 300)};
  return v;
}

std::string chosen(const ContextInfo& info) {
  std::vector<const sbrt::ManifestVariant*> candidates;
  for (const auto& v : all_variants()) candidates.push_back(&v);
  const sbrt::VariantRanking r = sbrt::rank_variants(candidates, info);
  std::string order;
  for (const auto& c : r.runnable) order += (order.empty() ? "" : ",") + c.variant->target;
  return order;
}

struct Row {
  const char* gl_version;
  const char* glsl_version;
  bool core;             // what the profile query would say (GL >= 3.2)
  const char* expected;  // runnable targets, best first; "" = none
};

// Strings as drivers write them (Mesa, NVIDIA, AMD, Intel, Apple, ANGLE, Adreno, Mali,
// PowerVR, WebGL), and some odd ones.
const Row kTable[] = {
    {"4.6.0 NVIDIA 580.95", "4.60 NVIDIA", false, "glsl330,glsl120"},
    {"4.6.0 NVIDIA 580.95", "4.60 NVIDIA via Cg compiler", true, "glsl330"},
    {"2.1 Mesa 22.3.6", "1.20", false, "glsl120"},
    {"3.3 (Core Profile) Mesa 22.3.6", "3.30", true, "glsl330"},
    {"3.3 (Compatibility Profile) Mesa 22.3.6", "3.30", false, "glsl330,glsl120"},
    {"4.5 (Core Profile) Mesa 22.3.6", "4.50", true, "glsl330"},
    {"3.0 Mesa 10.1.3", "1.30", false, "glsl120"},
    {"3.1 Mesa 11.2.0", "1.40", false, "glsl120"},
    {"4.6.14761 Compatibility Profile Context 21.30.25.05", "4.60", false, "glsl330,glsl120"},
    {"4.6.0 - Build 31.0.101.2115", "4.60 - Build 31.0.101.2115", false, "glsl330,glsl120"},
    {"2.1 INTEL-10.4.14", "1.20", false, "glsl120"},
    {"4.1 Metal - 76.3", "4.10", true, "glsl330"},
    {"2.1 APPLE-20.4.2", "1.20", false, "glsl120"},
    {"3.2 (Core Profile) Mesa 20.0.8", "1.50", true, ""},  // 3.2 < 3.3, core cannot run 1.20
    {"3.3 Mesa 17.0.0", "1.30", false, "glsl120"},         // GLSL 3.30 missing
    {"2.0 Mesa 7.0.4", "1.10", false, ""},
    {"1.4 (2.1 Mesa 7.0.4)", "", false, ""},  // indirect GLX of old: no GLSL string
    {"1.1.0", "", false, ""},                 // Windows' GDI software renderer
    {"  4.5 (Compatibility Profile) Mesa 22.3.6", " 4.50", false, "glsl330,glsl120"},
    {"OpenGL ES 3.2 Mesa 22.3.6", "OpenGL ES GLSL ES 3.20", false, "glsl300es,glsl100es"},
    {"OpenGL ES 3.0 Mesa 22.3.6", "OpenGL ES GLSL ES 3.00", false, "glsl300es,glsl100es"},
    {"OpenGL ES 2.0 Mesa 22.3.6", "OpenGL ES GLSL ES 1.0.16", false, "glsl100es"},
    {"OpenGL ES 2.0 (ANGLE 2.1.22814 git hash: 7cfc1e3d1b5e)",
     "OpenGL ES GLSL ES 1.00 (ANGLE 2.1.22814 git hash: 7cfc1e3d1b5e)", false, "glsl100es"},
    {"OpenGL ES 3.0 (ANGLE 2.1.0.8613f4946861)",
     "OpenGL ES GLSL ES 3.00 (ANGLE 2.1.0.8613f4946861)", false, "glsl300es,glsl100es"},
    {"OpenGL ES 3.2 V@0502.0 (GIT@704ecd9, I4d5d6a5d8e, 1593636234)", "OpenGL ES GLSL ES 3.20",
     false, "glsl300es,glsl100es"},
    {"OpenGL ES 3.2 v1.r26p0-01rel0.217d2597f6bd19b169343737782e56e3", "OpenGL ES GLSL ES 3.20",
     false, "glsl300es,glsl100es"},
    {"OpenGL ES 3.2 build 1.13@5776728", "OpenGL ES GLSL ES 3.20 build 1.13@5776728", false,
     "glsl300es,glsl100es"},
    {"OpenGL ES GLSL ES 1.00", "OpenGL ES GLSL ES 1.00", false, ""},  // GLSL string as GL_VERSION
    {"WebGL 1.0 (OpenGL ES 2.0 Chromium)", "WebGL GLSL ES 1.0 (OpenGL ES GLSL ES 1.0 Chromium)",
     false, "glsl100es"},
    {"WebGL 2.0 (OpenGL ES 3.0 Chromium)", "WebGL GLSL ES 3.00 (OpenGL ES GLSL ES 3.0 Chromium)",
     false, "glsl300es,glsl100es"},
    {"OpenGL ES-CM 1.1 Mesa 22.3.6", "", false, ""},  // fixed-function ES: no shaders
    {"OpenGL ES 3.1", "OpenGL ES GLSL ES 1.00", false, "glsl100es"},  // GLSL ES 3.00 missing
    {"", "", false, ""},
    {"garbage", "4.50", false, ""},
    {"4.5", "4.6", false, "glsl330,glsl120"},  // a one-digit GLSL minor means tens: 4.60
};

TEST(RuntimeSelect, VersionStringTableGivesTheRankedVariants) {
  for (const Row& row : kTable) {
    ContextInfo info;
    info.version = row.gl_version;
    info.glsl_version = row.glsl_version;
    sbrt::parse_gl_version(row.gl_version, row.glsl_version, &info);
    if (row.core) info.core_profile = true;
    EXPECT_EQ(chosen(info), row.expected)
        << "GL_VERSION \"" << row.gl_version << "\", GL_SHADING_LANGUAGE_VERSION \""
        << row.glsl_version << "\" (" << sbrt::describe_host(info) << ")";
  }
}

TEST(RuntimeSelect, ParsesTheNumbersDriversWrite) {
  ContextInfo a;
  ASSERT_TRUE(sbrt::parse_gl_version("4.6.0 NVIDIA 580.95", "4.60 NVIDIA", &a));
  EXPECT_FALSE(a.es);
  EXPECT_EQ(a.major * 10 + a.minor, 46);
  EXPECT_EQ(a.glsl_major * 100 + a.glsl_minor, 460);
  ContextInfo b;
  ASSERT_TRUE(sbrt::parse_gl_version("OpenGL ES 2.0 Mesa 22.3.6", "OpenGL ES GLSL ES 1.0.16", &b));
  EXPECT_TRUE(b.es);
  EXPECT_EQ(b.glsl_major * 100 + b.glsl_minor, 100);
  ContextInfo c;
  ASSERT_TRUE(sbrt::parse_gl_version("3.3 (Core Profile) Mesa 22.3.6", "3.30", &c));
  EXPECT_TRUE(c.core_profile);
  EXPECT_EQ(sbrt::describe_host(c), "OpenGL 3.3 core profile, GLSL 3.30");
}

TEST(RuntimeSelect, ADriverListOfVersionsIsHonoured) {
  ContextInfo info;
  ASSERT_TRUE(sbrt::parse_gl_version("4.6 (Compatibility Profile) Mesa 22.3.6", "4.60", &info));
  info.glsl_versions = {"460", "450", "140", "130"};  // 120 and 330 not listed
  EXPECT_EQ(chosen(info), "");
  info.glsl_versions = {"460", "330", "120"};
  EXPECT_EQ(chosen(info), "glsl330,glsl120");
}

TEST(RuntimeSelect, RejectionsSayWhatTheHostLacks) {
  ContextInfo info;
  ASSERT_TRUE(sbrt::parse_gl_version("2.1 Mesa 22.3.6", "1.20", &info));
  EXPECT_EQ(sbrt::host_lacks(all_variants()[2], info), "needs OpenGL 3.3 and GLSL 3.30");
  EXPECT_EQ(sbrt::host_lacks(all_variants()[1], info),
            "needs OpenGL ES, the host is desktop OpenGL");
  ContextInfo core;
  ASSERT_TRUE(sbrt::parse_gl_version("4.5 (Core Profile) Mesa 22.3.6", "4.50", &core));
  EXPECT_NE(sbrt::host_lacks(all_variants()[0], core).find("core profile cannot run GLSL 1.20"),
            std::string::npos);
  sbrt::ManifestVariant with_ext = all_variants()[2];
  with_ext.host.extensions = {"GL_ARB_gpu_shader5"};
  ContextInfo gl45;
  ASSERT_TRUE(sbrt::parse_gl_version("4.5 Mesa", "4.50", &gl45));
  EXPECT_EQ(sbrt::host_lacks(with_ext, gl45), "needs GL_ARB_gpu_shader5");
  gl45.extensions = {"GL_ARB_gpu_shader5"};
  EXPECT_EQ(sbrt::host_lacks(with_ext, gl45), "");
}

sbrt::ManifestVariant with_settings() {
  sbrt::ManifestVariant v = variant("glsl330", false, 3, 3, 330);
  v.max_depth = 6;
  sbrt::ManifestSetting depth{"cfg_depth", false, 4, 1, 8, {}};
  sbrt::ManifestSetting shadows{"cfg_shadows", true, 1, 0, 1, {}};
  sbrt::ManifestSetting mode{"cfg_color_mode", false, 0, 0, 4, {"RGB", "BRB", "BRR", "RBB", "GGR"}};
  v.live_settings = {depth, shadows, mode};
  return v;
}

TEST(RuntimeSettings, TogglesStepsAndClamps) {
  sbrt::LiveSettings s(with_settings());
  EXPECT_EQ(s.uniforms(), (std::map<std::string, int>{
                              {"cfg_color_mode", 0}, {"cfg_depth", 4}, {"cfg_shadows", 1}}));
  EXPECT_EQ(s.toggle(sbrt::Setting::kShadows), "shadows off");
  EXPECT_EQ(s.value(sbrt::Setting::kShadows), 0);
  EXPECT_EQ(s.step(sbrt::Setting::kDepth, +1), "depth 5");
  EXPECT_EQ(s.step(sbrt::Setting::kDepth, +5), "depth 6");  // the variant's trace stack holds 6
  for (int i = 0; i < 10; ++i) s.step(sbrt::Setting::kDepth, -1);
  EXPECT_EQ(s.value(sbrt::Setting::kDepth), 1);
  EXPECT_EQ(s.step(sbrt::Setting::kColorMode, -1), "colour mode GGR");  // wraps
  EXPECT_EQ(s.step(sbrt::Setting::kColorMode, +2), "colour mode BRB");
  // Glow is not live in this variant: asking says so and changes nothing.
  EXPECT_EQ(s.toggle(sbrt::Setting::kGlow), "glow is baked into pro-glsl330 (not a live setting)");
  EXPECT_EQ(s.uniforms().count("cfg_glow"), 0u);
}

TEST(RuntimeSettings, OverridesFromTheCommandLine) {
  sbrt::LiveSettings s(with_settings());
  std::string error;
  EXPECT_TRUE(s.apply_override("color_mode=BRR", &error)) << error;
  EXPECT_EQ(s.value(sbrt::Setting::kColorMode), 2);
  EXPECT_TRUE(s.apply_override("shadows=off", &error)) << error;
  EXPECT_EQ(s.value(sbrt::Setting::kShadows), 0);
  EXPECT_TRUE(s.apply_override("depth=2", &error)) << error;
  EXPECT_EQ(s.value(sbrt::Setting::kDepth), 2);
  EXPECT_FALSE(s.apply_override("depth=7", &error));
  EXPECT_NE(error.find("1..6"), std::string::npos) << error;
  EXPECT_FALSE(s.apply_override("depth=two", &error));
  EXPECT_FALSE(s.apply_override("glow=on", &error));
  EXPECT_NE(error.find("baked"), std::string::npos) << error;
  EXPECT_FALSE(s.apply_override("sparkle=1", &error));
  EXPECT_FALSE(s.apply_override("depth", &error));
}

TEST(RuntimeSettings, SceneClockPauses) {
  sbrt::SceneClock clock;
  clock.advance(0.5);
  clock.paused = true;
  clock.advance(10.0);
  EXPECT_DOUBLE_EQ(clock.time, 0.5);
}

}  // namespace
