// The GL host checks that need a fresh process (Mesa's version overrides, its shader cache).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "runtime/gl_api.h"
#include "runtime/gl_program.h"
#include "runtime/hosts/egl_host.h"
#include "runtime/hosts/osmesa_host.h"
#include "support/gl_draw.h"

namespace sbrt {
namespace {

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
