// Tests for the GL runtime below the hosts: version parsing, the entry-point loader (on a fake
// driver) and host_library, which opens Mesa when a host is made.
#include "runtime/gl_api.h"
#include "runtime/gl_version.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "runtime/hosts/host_library.h"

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

}  // namespace
}  // namespace sbrt
