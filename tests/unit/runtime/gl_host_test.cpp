// Tests for the GL runtime: version parsing, the entry-point loader, and both offscreen hosts
// (OSMesa desktop GL, EGL surfaceless GLES) rendering through FullscreenQuad on llvmpipe.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/gl_program.h"
#include "runtime/hosts/egl_host.h"
#include "runtime/hosts/host_library.h"
#include "runtime/hosts/osmesa_host.h"

// libOSMesa never frees some of what OSMesaMakeCurrent allocates (a bare create, make current,
// release, destroy program leaks the same 480 bytes), so LeakSanitizer builds of this test
// ignore leaks allocated inside it. Unused in builds without sanitizers.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace sbrt {
namespace {

// ---------------------------------------------------------------------------------------------
// parse_gl_version

struct VersionCase {
  const char* gl;
  const char* glsl;
  bool es;
  int major, minor, glsl_major, glsl_minor;
  bool core;
};

TEST(ParseGlVersionTest, UnderstandsRealDriverStrings) {
  const VersionCase cases[] = {
      {"4.6.0 NVIDIA 580.95", "4.60 NVIDIA", false, 4, 6, 4, 60, false},
      {"2.1 Mesa 22.3.6", "1.20", false, 2, 1, 1, 20, false},
      {"3.3 (Core Profile) Mesa 22.3.6", "3.30", false, 3, 3, 3, 30, true},
      {"4.5 (Compatibility Profile) Mesa 22.3.6", "4.50", false, 4, 5, 4, 50, false},
      {"OpenGL ES 3.2 Mesa 22.3.6", "OpenGL ES GLSL ES 3.20", true, 3, 2, 3, 20, false},
      {"OpenGL ES 2.0 Mesa 22.3.6", "OpenGL ES GLSL ES 1.0.16", true, 2, 0, 1, 0, false},
      {"OpenGL ES 2.0 (ANGLE 2.1.0 git hash: 0123abcd)",
       "OpenGL ES GLSL ES 1.0 (ANGLE 2.1.0 git hash: 0123abcd)", true, 2, 0, 1, 0, false},
      {"OpenGL ES 3.0 (ANGLE 2.1.0)", "OpenGL ES GLSL ES 3.00 (ANGLE 2.1.0)", true, 3, 0, 3, 0,
       false},
      {"WebGL 1.0 (OpenGL ES 2.0 Chromium)", "WebGL GLSL ES 1.0 (OpenGL ES GLSL ES 1.0 Chromium)",
       true, 2, 0, 1, 0, false},
      {"WebGL 2.0 (OpenGL ES 3.0 Chromium)", "WebGL GLSL ES 3.00 (OpenGL ES GLSL ES 3.0 Chromium)",
       true, 3, 0, 3, 0, false},
      {"4.1 Metal - 83.1", "4.10", false, 4, 1, 4, 10, false},
  };
  for (const VersionCase& c : cases) {
    SCOPED_TRACE(std::string(c.gl) + " / " + c.glsl);
    ContextInfo info;
    ASSERT_TRUE(parse_gl_version(c.gl, c.glsl, &info));
    EXPECT_EQ(info.es, c.es);
    EXPECT_EQ(info.major, c.major);
    EXPECT_EQ(info.minor, c.minor);
    EXPECT_EQ(info.glsl_major, c.glsl_major);
    EXPECT_EQ(info.glsl_minor, c.glsl_minor);
    EXPECT_EQ(info.core_profile, c.core);
  }
}

TEST(ParseGlVersionTest, RejectsOddStringsAndLeavesOutputAlone) {
  const std::pair<const char*, const char*> cases[] = {
      {"OpenGL ES-CM 1.1", ""},  // Fixed-function GLES: no shaders.
      {"OpenGL ES-CL 1.1 Mesa", "1.10"},
      {"garbage", "1.20"},
      {"", ""},
      {"2.1 Mesa", ""},  // No GLSL at all.
      {"2.1 Mesa", "garbage"},
      {"OpenGL ES", "OpenGL ES GLSL ES 1.0"},
      {"OpenGL ES 3.x", "OpenGL ES GLSL ES 3.00"},
      {"4.", "4.50"},
      {"-4.5", "4.50"},
      {"4.5", "4.-5"},
      {"99999999999999999999.0", "1.20"},  // Overflows int.
      {"4.5", "4.500"},
  };
  for (const auto& [gl, glsl] : cases) {
    SCOPED_TRACE(std::string(gl) + " / " + glsl);
    ContextInfo info;
    info.major = 7;
    info.glsl_minor = 77;
    EXPECT_FALSE(parse_gl_version(gl, glsl, &info));
    EXPECT_EQ(info.major, 7);
    EXPECT_EQ(info.glsl_minor, 77);
  }
}

// ---------------------------------------------------------------------------------------------
// load_gl_api with a fake driver

void APIENTRY fake_noop() {}

const GLubyte* fake_version = nullptr;
const GLubyte* fake_glsl = nullptr;
const GLubyte* fake_extensions = nullptr;

const GLubyte* APIENTRY fake_get_string(GLenum name) {
  switch (name) {
    case GL_VERSION:
      return fake_version;
    case GL_SHADING_LANGUAGE_VERSION:
      return fake_glsl;
    case GL_EXTENSIONS:
      return fake_extensions;
    default:
      return nullptr;
  }
}

const char* fake_missing = "";

// Like glvnd, resolves every name except the one marked missing; only glGetString is callable.
void* fake_get_proc(const char* name) {
  if (std::strcmp(name, fake_missing) == 0) return nullptr;
  if (std::strcmp(name, "glGetString") == 0) return reinterpret_cast<void*>(&fake_get_string);
  return reinterpret_cast<void*>(&fake_noop);
}

const GLubyte* gl_str(const char* s) {
  return reinterpret_cast<const GLubyte*>(s);
}

class LoadGlApiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fake_missing = "";
    fake_version = gl_str("2.1 Mesa 22.3.6");
    fake_glsl = gl_str("1.20");
    fake_extensions = gl_str("GL_ARB_multitexture GL_EXT_framebuffer_object");
  }
};

TEST_F(LoadGlApiTest, NamesTheFirstMissingRequiredFunction) {
  fake_missing = "glCompileShader";
  GlApi gl;
  std::string error;
  EXPECT_FALSE(load_gl_api(&gl, &fake_get_proc, &error));
  EXPECT_EQ(error, "missing required GL function glCompileShader");
  EXPECT_EQ(gl.GetString, nullptr);  // Nothing half-loaded is handed out.
}

TEST_F(LoadGlApiTest, MissingOptionalFunctionIsFine) {
  fake_missing = "glGenVertexArrays";
  GlApi gl;
  std::string error;
  EXPECT_TRUE(load_gl_api(&gl, &fake_get_proc, &error)) << error;
  EXPECT_EQ(gl.GenVertexArrays, nullptr);
}

TEST_F(LoadGlApiTest, FailsWithoutCurrentContext) {
  fake_version = nullptr;
  GlApi gl;
  std::string error;
  EXPECT_FALSE(load_gl_api(&gl, &fake_get_proc, &error));
  EXPECT_NE(error.find("no current GL context"), std::string::npos) << error;
}

TEST_F(LoadGlApiTest, NullsOptionalsAGl21ContextLacks) {
  GlApi gl;
  std::string error;
  ASSERT_TRUE(load_gl_api(&gl, &fake_get_proc, &error)) << error;
  EXPECT_NE(gl.CompileShader, nullptr);
  EXPECT_EQ(gl.GetStringi, nullptr);
  EXPECT_EQ(gl.GenVertexArrays, nullptr);
  EXPECT_EQ(gl.BindVertexArray, nullptr);
  EXPECT_EQ(gl.GetShaderPrecisionFormat, nullptr);
}

TEST_F(LoadGlApiTest, KeepsVaosAdvertisedByExtensionOnGl21) {
  fake_extensions = gl_str("GL_ARB_vertex_array_object GL_ARB_ES2_compatibility");
  GlApi gl;
  std::string error;
  ASSERT_TRUE(load_gl_api(&gl, &fake_get_proc, &error)) << error;
  EXPECT_NE(gl.GenVertexArrays, nullptr);
  EXPECT_NE(gl.GetShaderPrecisionFormat, nullptr);
  EXPECT_EQ(gl.GetStringi, nullptr);
}

TEST_F(LoadGlApiTest, Es2KeepsPrecisionQueryButNotVaos) {
  fake_version = gl_str("OpenGL ES 2.0 Mesa 22.3.6");
  fake_glsl = gl_str("OpenGL ES GLSL ES 1.0.16");
  GlApi gl;
  std::string error;
  ASSERT_TRUE(load_gl_api(&gl, &fake_get_proc, &error)) << error;
  EXPECT_NE(gl.GetShaderPrecisionFormat, nullptr);
  EXPECT_EQ(gl.GenVertexArrays, nullptr);
  EXPECT_EQ(gl.GetStringi, nullptr);
}

TEST_F(LoadGlApiTest, FallsBackToExtFramebufferNames) {
  fake_missing = "glGenFramebuffers";
  GlApi gl;
  std::string error;
  EXPECT_TRUE(load_gl_api(&gl, &fake_get_proc, &error)) << error;
  EXPECT_NE(gl.GenFramebuffers, nullptr);
}

// ---------------------------------------------------------------------------------------------
// host_library: Mesa is opened when a host is made, not linked

TEST(HostLibraryTest, NamesEveryFileItTriedAndTheMissingSymbol) {
  HostLibrary none({"libsb-absent-a.so.1", "libsb-absent-b.so"});
  EXPECT_FALSE(none.loaded());
  EXPECT_NE(none.error().find("libsb-absent-a.so.1"), std::string::npos) << none.error();
  EXPECT_NE(none.error().find("libsb-absent-b.so"), std::string::npos) << none.error();
  void (*fn)() = nullptr;
  EXPECT_FALSE(none.resolve("OSMesaMakeCurrent", &fn));

  HostLibrary osmesa({"libOSMesa.so.8", "libOSMesa.so"});
  ASSERT_TRUE(osmesa.loaded()) << osmesa.error();
  EXPECT_TRUE(osmesa.resolve("OSMesaMakeCurrent", &fn));
  EXPECT_FALSE(osmesa.resolve("OSMesaNoSuchEntryPoint", &fn));
  EXPECT_NE(osmesa.error().find("OSMesaNoSuchEntryPoint"), std::string::npos);
}

// What the lazy loading buys: the tool does not need libOSMesa, libEGL or (through them)
// libLLVM to start, so a bake or a cache hit never pays for loading them.
TEST(HostLibraryTest, TheToolDoesNotLinkMesa) {
  const std::string command = std::string("readelf -d ") + SB_SHADERBAKE_EXE + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  ASSERT_TRUE(pipe);
  std::string needed;
  char line[512];
  while (std::fgets(line, sizeof line, pipe.get()) != nullptr) {
    if (std::strstr(line, "(NEEDED)") != nullptr) needed += line;
  }
  ASSERT_NE(needed.find("libc.so"), std::string::npos) << needed;
  for (const char* lib : {"libOSMesa", "libEGL", "libLLVM", "libGL"}) {
    EXPECT_EQ(needed.find(lib), std::string::npos) << lib << " is linked:\n" << needed;
  }
}

TEST(GlErrorStringTest, NamesCodes) {
  EXPECT_EQ(gl_error_string(GL_INVALID_OPERATION), "GL_INVALID_OPERATION (0x0502)");
  EXPECT_EQ(gl_error_string(0x1234), "unknown GL error (0x1234)");
}

// ---------------------------------------------------------------------------------------------
// Rendering helpers

struct Dialect {
  const char* vertex;
  const char* fragment_red;
  // Red where gl_FragCoord.y > u_height / 2 (the top half in GL's bottom-up window space).
  const char* fragment_top_red;
};

const Dialect kGlsl120 = {
    "#version 120\nattribute vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 120\nvoid main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 120\nuniform float u_height;\n"
    "void main() {\n"
    "  gl_FragColor = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                                 : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

const Dialect kGlsl330 = {
    "#version 330 core\nlayout(location = 0) in vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 330 core\nout vec4 o_color;\nvoid main() { o_color = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 330 core\nuniform float u_height;\nout vec4 o_color;\n"
    "void main() {\n"
    "  o_color = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                            : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

const Dialect kEssl100 = {
    "#version 100\nattribute vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 100\nprecision mediump float;\n"
    "void main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 100\nprecision mediump float;\nuniform float u_height;\n"
    "void main() {\n"
    "  gl_FragColor = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                                 : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

const Dialect kEssl300 = {
    "#version 300 es\nin vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 300 es\nprecision mediump float;\nout vec4 o_color;\n"
    "void main() { o_color = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 300 es\nprecision mediump float;\nuniform float u_height;\nout vec4 o_color;\n"
    "void main() {\n"
    "  o_color = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                            : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

// Clears to transparent black, then draws `fragment` over the whole target.
::testing::AssertionResult draw_fullscreen(const GlApi& gl, const char* vertex,
                                           const char* fragment, int height) {
  const CompileResult program = compile_program(gl, vertex, fragment, {{"a_pos", 0}});
  if (!program.ok) return ::testing::AssertionFailure() << "compile failed:\n" << program.log;
  FullscreenQuad quad;
  std::string error;
  if (!quad.create(gl, &error)) return ::testing::AssertionFailure() << error;
  gl.UseProgram(program.program);
  const GLint u_height = gl.GetUniformLocation(program.program, "u_height");
  if (u_height >= 0) gl.Uniform1f(u_height, static_cast<float>(height));
  gl.ClearColor(0, 0, 0, 0);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  quad.draw(gl);
  const GLenum err = take_gl_errors(gl);
  quad.destroy(gl);
  gl.UseProgram(0);
  gl.DeleteProgram(program.program);
  if (err != GL_NO_ERROR) return ::testing::AssertionFailure() << gl_error_string(err);
  return ::testing::AssertionSuccess();
}

using Rgba = std::array<uint8_t, 4>;
constexpr Rgba kRed = {255, 0, 0, 255};
constexpr Rgba kBlue = {0, 0, 255, 255};

Rgba pixel(const std::vector<uint8_t>& rgba, int width, int x, int y) {
  const size_t i =
      (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

// Checks rows [y0, y1) of a top-row-first image against one colour.
::testing::AssertionResult rows_are(const std::vector<uint8_t>& rgba, int width, int height, int y0,
                                    int y1, Rgba want) {
  if (rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
    return ::testing::AssertionFailure() << "image has " << rgba.size() << " bytes";
  }
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < width; ++x) {
      const Rgba got = pixel(rgba, width, x, y);
      if (got != want) {
        return ::testing::AssertionFailure()
               << "pixel (" << x << ", " << y << ") is " << int{got[0]} << "," << int{got[1]} << ","
               << int{got[2]} << "," << int{got[3]};
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Host-agnostic checks, so both hosts run exactly the same assertions.
template <typename Host>
void expect_renders_red(Host& host, const Dialect& dialect) {
  ASSERT_TRUE(draw_fullscreen(host.gl(), dialect.vertex, dialect.fragment_red, host.height()));
  EXPECT_TRUE(rows_are(host.read_rgba(), host.width(), host.height(), 0, host.height(), kRed));
}

template <typename Host>
void expect_top_half_red(Host& host, const Dialect& dialect) {
  ASSERT_TRUE(draw_fullscreen(host.gl(), dialect.vertex, dialect.fragment_top_red, host.height()));
  const std::vector<uint8_t> rgba = host.read_rgba();
  const int h = host.height();
  EXPECT_TRUE(rows_are(rgba, host.width(), h, 0, h / 2, kRed));
  EXPECT_TRUE(rows_are(rgba, host.width(), h, h / 2, h, kBlue));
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
  ASSERT_TRUE(host->resize(33, 12));
  EXPECT_EQ(host->width(), 33);
  EXPECT_EQ(host->height(), 12);
  expect_top_half_red(*host, kGlsl120);
  EXPECT_FALSE(host->resize(0, 12));
  EXPECT_EQ(host->width(), 33);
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
  ASSERT_TRUE(host->resize(31, 14));
  EXPECT_EQ(host->width(), 31);
  EXPECT_EQ(host->height(), 14);
  expect_top_half_red(*host, kEssl100);
  EXPECT_FALSE(host->resize(-1, 4));
  EXPECT_EQ(host->height(), 14);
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

// ---------------------------------------------------------------------------------------------
// Checks that need a fresh process. Mesa reads MESA_*_VERSION_OVERRIDE once per process and API
// (and MESA_SHADER_CACHE_DISABLE once per screen), so each check runs in a death-test child
// that gtest re-executes from scratch ("threadsafe" style: fork + exec, so no GL state or
// llvmpipe threads are inherited) and sets the variables before its first context. The child
// reports through its exit code and stderr.

[[noreturn]] void exit_child(const std::string& failure) {
  if (failure.empty()) std::_Exit(0);
  std::fputs(failure.c_str(), stderr);
  std::_Exit(1);
}

std::string describe(const ContextInfo& info) {
  return "got \"" + info.version + "\" / \"" + info.glsl_version + "\"\n";
}

std::string check_osmesa_gl21() {
  setenv("MESA_GL_VERSION_OVERRIDE", "2.1", 1);
  setenv("MESA_GLSL_VERSION_OVERRIDE", "120", 1);
  std::string error;
  auto host = OsmesaHost::create({}, &error);
  if (host == nullptr) return "default attribs: " + error;
  const ContextInfo info = query_context(host->gl());
  if (info.es || info.major != 2 || info.minor != 1 || info.glsl_major != 1 ||
      info.glsl_minor != 20) {
    return describe(info);
  }
  if (host->gl().GetStringi != nullptr) return "GetStringi should be null on 2.1\n";
  if (!draw_fullscreen(host->gl(), kGlsl120.vertex, kGlsl120.fragment_red, 64)) {
    return "draw failed on 2.1\n";
  }
  if (!rows_are(host->read_rgba(), 64, 64, 0, 64, kRed)) return "not red on 2.1\n";
  host.reset();
  OsmesaOptions explicit_21;
  explicit_21.major = 2;
  explicit_21.minor = 1;
  if (OsmesaHost::create(explicit_21, &error) == nullptr) return "explicit 2.1: " + error;
  OsmesaOptions core_33;
  core_33.core_profile = true;
  core_33.major = 3;
  core_33.minor = 3;
  if (OsmesaHost::create(core_33, &error) != nullptr) return "3.3 core should be refused\n";
  if (error.find("MESA_GL_VERSION_OVERRIDE=2.1") == std::string::npos) return error;
  return {};
}

std::string check_osmesa_gl33() {
  setenv("MESA_GL_VERSION_OVERRIDE", "3.3", 1);
  setenv("MESA_GLSL_VERSION_OVERRIDE", "330", 1);
  std::string error;
  OsmesaOptions core;
  core.core_profile = true;
  auto host = OsmesaHost::create(core, &error);
  if (host == nullptr) return "core: " + error;
  ContextInfo info = query_context(host->gl());
  if (info.major != 3 || info.minor != 3 || !info.core_profile || info.glsl_minor != 30) {
    return describe(info);
  }
  if (!draw_fullscreen(host->gl(), kGlsl330.vertex, kGlsl330.fragment_red, 64)) {
    return "draw failed on 3.3 core\n";
  }
  host.reset();
  host = OsmesaHost::create({}, &error);
  if (host == nullptr) return "compat: " + error;
  info = query_context(host->gl());
  if (info.major != 3 || info.minor != 3 || info.core_profile) return describe(info);
  return {};
}

std::string check_egl_es20() {
  setenv("MESA_GLES_VERSION_OVERRIDE", "2.0", 1);
  std::string error;
  EglOptions options;
  options.es_major = 2;
  auto host = EglHost::create(options, &error);
  if (host == nullptr) return "ES 2: " + error;
  const ContextInfo info = query_context(host->gl());
  if (!info.es || info.major != 2 || info.minor != 0 || info.glsl_major != 1 ||
      info.glsl_minor != 0) {
    return describe(info);
  }
  if (host->gl().GenVertexArrays != nullptr || host->gl().GetStringi != nullptr) {
    return "ES 3 entry points should be null on ES 2.0\n";
  }
  if (!info.fragment_highp) return "llvmpipe has highp in fragment shaders\n";
  if (!draw_fullscreen(host->gl(), kEssl100.vertex, kEssl100.fragment_top_red, 64)) {
    return "draw failed on ES 2.0\n";
  }
  if (!rows_are(host->read_rgba(), 64, 64, 0, 32, kRed)) return "top not red on ES 2.0\n";
  host.reset();
  options.es_major = 3;
  if (EglHost::create(options, &error) != nullptr) return "ES 3 should be refused\n";
  if (error.find("EGL_BAD_MATCH") == std::string::npos ||
      error.find("MESA_GLES_VERSION_OVERRIDE=2.0") == std::string::npos) {
    return "unhelpful error: " + error + "\n";
  }
  return {};
}

// Mesa's on-disk shader cache would hide the warning on every run after the first.
std::string check_warnings_reach_the_log() {
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  std::string error;
  auto host = OsmesaHost::create({}, &error);
  if (host == nullptr) return error;
  const CompileResult r = compile_program(
      host->gl(), kGlsl120.vertex,
      "#version 120\nvoid main() { float x; gl_FragColor = vec4(x); }\n", {{"a_pos", 0}});
  if (!r.ok) return "compile failed:\n" + r.log;
  if (r.log.find("used uninitialized") == std::string::npos) return "no warning in:\n" + r.log;
  if (r.compile_link_ms <= 0.0) return "no compile time\n";
  return {};
}

class FreshProcessDeathTest : public ::testing::Test {
 protected:
  void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
};

TEST_F(FreshProcessDeathTest, OsmesaGl21) {
  EXPECT_EXIT(exit_child(check_osmesa_gl21()), ::testing::ExitedWithCode(0), "");
}

TEST_F(FreshProcessDeathTest, OsmesaGl33) {
  EXPECT_EXIT(exit_child(check_osmesa_gl33()), ::testing::ExitedWithCode(0), "");
}

TEST_F(FreshProcessDeathTest, WarningsSurviveSuccessfulCompile) {
  EXPECT_EXIT(exit_child(check_warnings_reach_the_log()), ::testing::ExitedWithCode(0), "");
}

TEST_F(FreshProcessDeathTest, EglEs20) {
  EXPECT_EXIT(exit_child(check_egl_es20()), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace sbrt
