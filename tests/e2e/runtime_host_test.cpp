// The runtime on real (emulated) hosts, through `shaderbake render DIR`: Mesa's version
// overrides make OSMesa a GL 2.1 or 3.3 host and EGL a GLES 2.0 or 3.0 host; each picks the
// variant the rules say and all four draw the same image. A variant the driver rejects is
// logged and the next one drawn.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/gl_program.h"
#include "runtime/hosts/egl_host.h"
#include "runtime/hosts/osmesa_host.h"
#include "runtime/tracer_program.h"
#include "runtime/variant_manifest.h"
#include "runtime/variant_select.h"
#include "support/runtime_test_support.h"

namespace {

namespace fs = std::filesystem;
using sbrt_test::TempDir;

constexpr const char* kSize = "96x72";

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

sbrt_test::CommandResult render(const fs::path& dir, const std::string& args, const fs::path& out,
                                const std::string& env) {
  return sbrt_test::run(sbrt_test::cli() + " render " + dir.string() + " --size " + kSize +
                            " --view mirror " + args + " -o " + out.string(),
                        "MESA_SHADER_CACHE_DISABLE=true " + env);
}

struct Host {
  const char* name;
  const char* args;
  const char* env;
  const char* chosen;  // the line's start
  const char* reason;
};

const Host kHosts[] = {
    {"gl21", "--host auto", "MESA_GL_VERSION_OVERRIDE=2.1 MESA_GLSL_VERSION_OVERRIDE=120",
     "chose lite-glsl120: host OpenGL 2.1, GLSL 1.20",
     "lite-glsl330 needs OpenGL 3.3 and GLSL 3.30"},
    {"gl33", "--host auto", "MESA_GL_VERSION_OVERRIDE=3.3 MESA_GLSL_VERSION_OVERRIDE=330",
     "chose lite-glsl330: host OpenGL 3.3", ""},
    {"es2", "--host egl", "MESA_GLES_VERSION_OVERRIDE=2.0",
     "chose lite-glsl100es: host OpenGL ES 2.0, GLSL ES 1.00",
     "lite-glsl300es needs OpenGL ES 3.0 and GLSL ES 3.00"},
    {"es3", "--api gles", "MESA_GLES_VERSION_OVERRIDE=3.0",
     "chose lite-glsl300es: host OpenGL ES 3.0, GLSL ES 3.00", ""},
};

TEST(RuntimeHost, EachEmulatedHostPicksItsVariantAndAllDrawTheSameImage) {
  TempDir out("hosts");
  for (const Host& h : kHosts) {
    auto r =
        render(sbrt_test::lite_variants(), h.args, out / (std::string(h.name) + ".png"), h.env);
    ASSERT_EQ(r.status, 0) << h.name << "\n" << r.out << r.err;
    EXPECT_HAS(r.out, h.chosen);
    EXPECT_HAS(r.out, h.reason);
    // The choice is one line.
    EXPECT_EQ(r.out.find('\n'), r.out.find("\nrendered ")) << r.out;
  }
  for (const Host& h : kHosts) {
    sbrt_test::expect_identical(out / "gl21.png", out / (std::string(h.name) + ".png"));
  }
}

TEST(RuntimeHost, ForcedVariantAndSettings) {
  TempDir out("forced");
  auto base = render(sbrt_test::lite_variants(), "--variant lite-glsl120", out / "a.png", "");
  ASSERT_EQ(base.status, 0) << base.out << base.err;
  EXPECT_HAS(base.out, "chose lite-glsl120: requested with --variant");
  // An ES variant asked for by name gets the EGL host.
  auto es = render(sbrt_test::lite_variants(), "--variant lite-glsl300es", out / "b.png", "");
  ASSERT_EQ(es.status, 0) << es.out << es.err;
  EXPECT_HAS(es.out, "OpenGL ES");
  sbrt_test::expect_identical(out / "a.png", out / "b.png");
  // A live setting changes the picture; an unknown one is refused.
  auto shallow =
      render(sbrt_test::lite_variants(), "--variant lite-glsl120 --set depth=1", out / "c.png", "");
  ASSERT_EQ(shallow.status, 0) << shallow.out << shallow.err;
  EXPECT_GT(sbrt_test::share_different(out / "a.png", out / "c.png"), 0.01);
  auto bad = render(sbrt_test::lite_variants(), "--set sparkle=1", out / "d.png", "");
  EXPECT_NE(bad.status, 0);
  EXPECT_HAS(bad.err, "unknown setting \"sparkle\"");
  EXPECT_FALSE(fs::exists(out / "d.png"));
  auto none = render(sbrt_test::lite_variants(), "--variant lite-glsl999", out / "e.png", "");
  EXPECT_NE(none.status, 0);
  EXPECT_HAS(none.err, "no variant \"lite-glsl999\"");
}

// Breaks a variant's fragment shader so that the driver (not the manifest check) rejects it:
// the file is edited and its manifest entry updated to match.
void break_variant(const fs::path& dir, const std::string& name) {
  nlohmann::json m = sbrt_test::read_json(dir / "manifest.json");
  for (auto& v : m["variants"]) {
    if (v["name"] != name) continue;
    const fs::path frag = dir / v["files"]["fragment"]["path"].get<std::string>();
    std::string text = sbrt_test::read_all(frag);
    text += "\nvoid sb_broken() { this_function_does_not_exist(1.0); }\n";
    std::ofstream(frag, std::ios::binary) << text;
    v["files"]["fragment"]["bytes"] = text.size();
    v["files"]["fragment"]["sha256"] = sbrt::sha256_hex(text.data(), text.size());
  }
  sbrt_test::write_json(dir / "manifest.json", m);
}

TEST(RuntimeHost, ADriverRejectionFallsBackToTheNextVariant) {
  TempDir dir("fallback");
  sbrt_test::copy_variants(sbrt_test::lite_variants(), dir / "v");
  break_variant(dir / "v", "lite-glsl330");
  break_variant(dir / "v", "lite-glsl300es");
  auto gl = render(dir / "v", "", dir / "gl.png", "");
  ASSERT_EQ(gl.status, 0) << gl.out << gl.err;
  EXPECT_HAS(gl.err, "the driver rejected lite-glsl330");
  EXPECT_HAS(gl.err, "this_function_does_not_exist");  // the driver's own message
  EXPECT_HAS(gl.out, "chose lite-glsl120: host OpenGL");
  EXPECT_HAS(gl.out, "lite-glsl330 was rejected by the driver");
  auto es = render(dir / "v", "--api gles", dir / "es.png", "");
  ASSERT_EQ(es.status, 0) << es.out << es.err;
  EXPECT_HAS(es.err, "the driver rejected lite-glsl300es");
  EXPECT_HAS(es.out, "chose lite-glsl100es");
  auto good = render(sbrt_test::lite_variants(), "", dir / "good.png", "");
  ASSERT_EQ(good.status, 0) << good.out << good.err;
  sbrt_test::expect_identical(dir / "good.png", dir / "gl.png");
  sbrt_test::expect_identical(dir / "good.png", dir / "es.png");
  // With every candidate broken there is nothing to fall back to: an error, no image.
  break_variant(dir / "v", "lite-glsl120");
  auto none = render(dir / "v", "", dir / "none.png", "");
  EXPECT_NE(none.status, 0);
  EXPECT_HAS(none.err, "every candidate failed");
  EXPECT_FALSE(fs::exists(dir / "none.png"));
}

// What query_context reads from real contexts: the driver's list of #version lines (GL 4.3+)
// and, on ES, the fragment shader's float precision.
TEST(RuntimeContext, InspectsRealContexts) {
  std::string error;
  auto gl = sbrt::OsmesaHost::create({}, &error);
  ASSERT_TRUE(gl) << error;
  const sbrt::ContextInfo desktop = sbrt::query_context(gl->gl());
  EXPECT_FALSE(desktop.es);
  EXPECT_GE(desktop.major, 3);
  EXPECT_FALSE(desktop.extensions.empty());
  auto listed = [&](const char* v) {
    return std::find(desktop.glsl_versions.begin(), desktop.glsl_versions.end(), v) !=
           desktop.glsl_versions.end();
  };
  EXPECT_TRUE(listed("330") && listed("120")) << desktop.glsl_versions.size();
  gl.reset();
  auto es = sbrt::EglHost::create({}, &error);
  ASSERT_TRUE(es) << error;
  const sbrt::ContextInfo info = sbrt::query_context(es->gl());
  EXPECT_TRUE(info.es);
  EXPECT_TRUE(info.fragment_highp);
  EXPECT_GE(info.fragment_highp_bits, 23);  // llvmpipe's highp is IEEE single precision
  EXPECT_GE(info.fragment_mediump_bits, 10);
  EXPECT_HAS(sbrt::describe_host(info), "fragment highp");
}

// An application linking the runtime alone: load the manifest, let TracerProgram pick and
// compile, draw into the current framebuffer, change a live setting.
TEST(RuntimeContext, TracerProgramDrawsInTheCurrentContext) {
  std::vector<std::string> errors;
  auto manifest = sbrt::load_variant_manifest(sbrt_test::lite_variants(), &errors);
  ASSERT_TRUE(manifest) << errors.front();
  std::string error;
  sbrt::OsmesaOptions options;
  options.width = 64;
  options.height = 48;
  auto host = sbrt::OsmesaHost::create(options, &error);
  ASSERT_TRUE(host) << error;
  const sbrt::ContextInfo info = sbrt::query_context(host->gl());
  std::vector<std::string> log;
  auto tracer = sbrt::TracerProgram::load(host->gl(), *manifest, info, {}, &log, &error);
  ASSERT_TRUE(tracer) << error;
  EXPECT_EQ(tracer->variant().name, "lite-glsl330");
  EXPECT_EQ(tracer->choice().rfind("chose lite-glsl330: host OpenGL ", 0), 0u) << tracer->choice();
  EXPECT_TRUE(log.empty()) << log.front();  // every active uniform is in the manifest
  const sbrt::ManifestView* view = tracer->variant().find_view("mirror");
  ASSERT_NE(view, nullptr);
  tracer->draw(sbrt::camera_from_view(*view), 0.0, 64, 48);
  const std::vector<uint8_t> with_shadows = host->read_rgba();
  tracer->settings().toggle(sbrt::Setting::kShadows);
  tracer->draw(sbrt::camera_from_view(*view), 0.0, 64, 48);
  const std::vector<uint8_t> without = host->read_rgba();
  ASSERT_EQ(with_shadows.size(), 64u * 48u * 4u);
  EXPECT_NE(with_shadows, without);
  // The same frame as the CLI draws (a separate process, PNG textures from the same directory).
  TempDir dir("inprocess");
  sb::Image image{64, 48, with_shadows};
  ASSERT_TRUE(sb::write_png_atomic(dir / "a.png", image, &error)) << error;
  auto r = sbrt_test::run(sbrt_test::cli() + " render " + sbrt_test::lite_variants().string() +
                          " --size 64x48 --view mirror -o " + (dir / "b.png").string());
  ASSERT_EQ(r.status, 0) << r.err;
  sbrt_test::expect_identical(dir / "a.png", dir / "b.png");
}

}  // namespace
