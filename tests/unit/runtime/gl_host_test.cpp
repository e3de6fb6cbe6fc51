// Tests for both offscreen hosts (OSMesa desktop GL, EGL surfaceless GLES) rendering through
// FullscreenQuad on llvmpipe; tests/support/gl_draw.h holds the draws and checks they share.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/hosts/egl_host.h"
#include "runtime/hosts/offscreen_host.h"
#include "runtime/hosts/osmesa_host.h"
#include "support/gl_draw.h"

// libOSMesa never frees some of what OSMesaMakeCurrent allocates (a bare create, make current,
// release, destroy program leaks the same 480 bytes), so LeakSanitizer builds of this test
// binary ignore leaks allocated inside it. Unused in builds without sanitizers.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace sbrt {
namespace {

// Checks through the hosts' one interface, so both run exactly the same assertions.
void expect_renders_red(OffscreenHost& host, const Dialect& dialect) {
  ASSERT_TRUE(draw_fullscreen(host.gl(), dialect.vertex, dialect.fragment_red, host.height()));
  EXPECT_TRUE(rows_are(host.read_rgba(), host.width(), host.height(), 0, host.height(), kRed));
}

void expect_top_half_red(OffscreenHost& host, const Dialect& dialect) {
  ASSERT_TRUE(draw_fullscreen(host.gl(), dialect.vertex, dialect.fragment_top_red, host.height()));
  const std::vector<uint8_t> rgba = host.read_rgba();
  const int h = host.height();
  EXPECT_TRUE(rows_are(rgba, host.width(), h, 0, h / 2, kRed));
  EXPECT_TRUE(rows_are(rgba, host.width(), h, h / 2, h, kBlue));
}

// Resizes to w x h and draws there; a size the host refuses leaves it as it was.
void expect_resizes(OffscreenHost& host, const Dialect& dialect, int w, int h, int bad_w,
                    int bad_h) {
  ASSERT_TRUE(host.resize(w, h));
  EXPECT_EQ(host.width(), w);
  EXPECT_EQ(host.height(), h);
  expect_top_half_red(host, dialect);
  EXPECT_FALSE(host.resize(bad_w, bad_h));
  EXPECT_EQ(host.width(), w);
  EXPECT_EQ(host.height(), h);
}

std::unique_ptr<OsmesaHost> make_osmesa(OsmesaOptions options = {}) {
  std::string error;
  std::unique_ptr<OsmesaHost> host = OsmesaHost::create(options, &error);
  EXPECT_NE(host, nullptr) << error;
  return host;
}

// Defaults to ES 2 so that tests not about ES 3 also run under MESA_GLES_VERSION_OVERRIDE=2.0.
constexpr EglOptions kEs2Options = {.width = 64, .height = 64, .es_major = 2};

std::unique_ptr<EglHost> make_egl(EglOptions options = kEs2Options) {
  std::string error;
  std::unique_ptr<EglHost> host = EglHost::create(options, &error);
  EXPECT_NE(host, nullptr) << error;
  return host;
}

// ---------------------------------------------------------------------------------------------
// OSMesa

TEST(OsmesaHostTest, DefaultContextIsCompatibility) {
  auto host = make_osmesa();
  ASSERT_NE(host, nullptr);
  const ContextInfo info = query_context(host->gl());
  EXPECT_FALSE(info.es);
  EXPECT_FALSE(info.core_profile);
  EXPECT_GE(info.major, 2) << info.version;  // 2 only under MESA_GL_VERSION_OVERRIDE=2.1.
  EXPECT_FALSE(info.extensions.empty());
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_EQ(host->width(), 64);
  EXPECT_EQ(host->height(), 64);
}

TEST(OsmesaHostTest, RendersGlsl120) {
  auto host = make_osmesa();
  ASSERT_NE(host, nullptr);
  expect_renders_red(*host, kGlsl120);
}

TEST(OsmesaHostTest, RendersGlsl330CoreInCoreProfile) {
  OsmesaOptions options;
  options.core_profile = true;
  options.major = 3;
  options.minor = 3;
  std::string error;
  auto host = OsmesaHost::create(options, &error);
  const bool overridden = std::getenv("MESA_GL_VERSION_OVERRIDE") != nullptr;
  if (host == nullptr && overridden) GTEST_SKIP() << "capped by the override: " << error;
  ASSERT_NE(host, nullptr) << error;
  const ContextInfo info = query_context(host->gl());
  if (!info.core_profile && overridden) GTEST_SKIP() << "override forces " << info.version;
  EXPECT_TRUE(info.core_profile) << info.version;
  EXPECT_NE(host->gl().GenVertexArrays, nullptr);
  expect_renders_red(*host, kGlsl330);
}

TEST(OsmesaHostTest, RendersInEveryRequestableVersion) {
  struct Request {
    bool core;
    int major, minor;
  };
  const Request requests[] = {{false, 2, 1}, {false, 3, 0}, {false, 3, 3}, {false, 4, 5},
                              {true, 3, 2},  {true, 3, 3},  {true, 4, 1},  {true, 4, 5}};
  const bool overridden = std::getenv("MESA_GL_VERSION_OVERRIDE") != nullptr;
  for (const Request& r : requests) {
    SCOPED_TRACE((r.core ? "core " : "compat ") + std::to_string(r.major) + "." +
                 std::to_string(r.minor));
    std::string error;
    auto host =
        OsmesaHost::create({.core_profile = r.core, .major = r.major, .minor = r.minor}, &error);
    if (host == nullptr && overridden) continue;  // Above the override's cap.
    ASSERT_NE(host, nullptr) << error;
    const ContextInfo info = query_context(host->gl());
    // Mesa may hand out a newer version than requested, never an older one.
    EXPECT_GE(info.major * 10 + info.minor, r.major * 10 + r.minor) << info.version;
    expect_renders_red(*host, r.core ? kGlsl330 : kGlsl120);
  }
}

TEST(OsmesaHostTest, ReadRgbaReturnsTopRowFirst) {
  OsmesaOptions options;
  options.width = 17;  // Odd sizes catch row-stride and half-height rounding mistakes.
  options.height = 10;
  auto host = make_osmesa(options);
  ASSERT_NE(host, nullptr);
  expect_top_half_red(*host, kGlsl120);
}

TEST(OsmesaHostTest, ResizeChangesTheTarget) {
  auto host = make_osmesa();
  ASSERT_NE(host, nullptr);
  expect_resizes(*host, kGlsl120, 33, 12, 0, 12);
}

TEST(OsmesaHostTest, SyntaxErrorFailsWithLog) {
  auto host = make_osmesa();
  ASSERT_NE(host, nullptr);
  const CompileResult r =
      compile_program(host->gl(), kGlsl120.vertex,
                      "#version 120\nvoid main() { gl_FragColor = ; }\n", {{"a_pos", 0}});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.program, 0u);
  EXPECT_NE(r.log.find("fragment shader info log:"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("error"), std::string::npos) << r.log;
}

TEST(OsmesaHostTest, LinkErrorFailsWithLog) {
  auto host = make_osmesa();
  ASSERT_NE(host, nullptr);
  // Compiles, but a fragment shader needs a main() to link.
  const CompileResult r = compile_program(host->gl(), kGlsl120.vertex,
                                          "#version 120\nvoid helper() {}\n", {{"a_pos", 0}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.log.find("program link info log:"), std::string::npos) << r.log;
}

TEST(OsmesaHostTest, RejectsBadOptions) {
  std::string error;
  OsmesaOptions options;
  options.width = 0;
  EXPECT_EQ(OsmesaHost::create(options, &error), nullptr);
  EXPECT_NE(error.find("outside"), std::string::npos) << error;
  options = {};
  options.minor = 3;
  EXPECT_EQ(OsmesaHost::create(options, &error), nullptr);
  options = {};
  options.major = 9;
  EXPECT_EQ(OsmesaHost::create(options, &error), nullptr);
  EXPECT_NE(error.find("9.0"), std::string::npos) << error;
}

// ---------------------------------------------------------------------------------------------
// EGL

TEST(EglHostTest, Es3ContextRendersEssl300) {
  std::string error;
  auto host = EglHost::create({}, &error);
  if (host == nullptr && std::getenv("MESA_GLES_VERSION_OVERRIDE") != nullptr) {
    GTEST_SKIP() << "capped by the override: " << error;
  }
  ASSERT_NE(host, nullptr) << error;
  const ContextInfo info = query_context(host->gl());
  EXPECT_TRUE(info.es) << info.version;
  EXPECT_GE(info.major, 3);
  EXPECT_TRUE(info.fragment_highp);
  EXPECT_FALSE(info.extensions.empty());
  EXPECT_FALSE(host->egl_vendor().empty());
  EXPECT_FALSE(host->egl_version().empty());
  EXPECT_EQ(host->egl_driver(), "swrast");  // Mesa's name for llvmpipe/softpipe.
  expect_renders_red(*host, kEssl300);
}

TEST(EglHostTest, Es2ContextRendersEssl100) {
  EglOptions options;
  options.es_major = 2;
  auto host = make_egl(options);
  ASSERT_NE(host, nullptr);
  EXPECT_TRUE(query_context(host->gl()).es);
  expect_renders_red(*host, kEssl100);
}

TEST(EglHostTest, ReadRgbaReturnsTopRowFirst) {
  EglOptions options;
  options.width = 17;
  options.height = 10;
  options.es_major = 2;
  auto host = make_egl(options);
  ASSERT_NE(host, nullptr);
  expect_top_half_red(*host, kEssl100);
}

TEST(EglHostTest, ResizeChangesTheTarget) {
  auto host = make_egl();
  ASSERT_NE(host, nullptr);
  expect_resizes(*host, kEssl100, 31, 14, -1, 4);
}

TEST(EglHostTest, SyntaxErrorFailsWithLog) {
  auto host = make_egl();
  ASSERT_NE(host, nullptr);
  const CompileResult r = compile_program(host->gl(), kEssl100.vertex,
                                          "#version 100\nvoid main() { oops }\n", {{"a_pos", 0}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.log.find("fragment shader info log:"), std::string::npos) << r.log;
}

TEST(EglHostTest, TwoHostsShareTheDisplay) {
  auto first = make_egl();
  ASSERT_NE(first, nullptr);
  {
    auto second = make_egl();
    ASSERT_NE(second, nullptr);
  }
  // The second host's destruction must not have terminated the display under the first.
  ASSERT_TRUE(first->make_current());
  expect_renders_red(*first, kEssl100);
}

TEST(EglHostTest, RejectsBadOptions) {
  std::string error;
  EglOptions options;
  options.es_major = 1;
  EXPECT_EQ(EglHost::create(options, &error), nullptr);
  EXPECT_NE(error.find("es_major"), std::string::npos) << error;
}

TEST(MixedHostsTest, OsmesaAndEglTakeTurns) {
  auto desktop = make_osmesa();
  ASSERT_NE(desktop, nullptr);
  auto es = make_egl();
  ASSERT_NE(es, nullptr);
  expect_renders_red(*es, kEssl100);
  ASSERT_TRUE(desktop->make_current());
  expect_top_half_red(*desktop, kGlsl120);
}

}  // namespace
}  // namespace sbrt
