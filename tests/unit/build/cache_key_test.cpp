// What docs/cache.md says a key holds, each part on its own: the tool's identity (the
// GNU build-id of the executable, read here with readelf, not through the tool), the target and
// every option (--opt, --precision, --minify, --no-driver-check). (That `--dump` leaves the
// cache alone is CacheTest.DumpLeavesTheCacheAlone.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "build/cache.h"
#include "pipeline/bake.h"
#include "pipeline/pipeline.h"
#include "scene/scene.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;

std::string key_of(const Scene& scene, const CompileOptions& options) {
  Diagnostics diags;
  auto baked = bake_scene(scene, bake_options(options), diags);
  EXPECT_TRUE(baked) << format_diagnostics(diags);
  return baked ? variant_cache_key(scene, *baked, options) : std::string();
}

TEST(CacheKey, EveryOptionIsPartOfTheKey) {
  Diagnostics diags;
  auto scene = load_scene(kSourceDir / "variants/lite.json", diags);
  ASSERT_TRUE(scene) << format_diagnostics(diags);
  CompileOptions base;
  base.target = Target::Glsl300es;
  base.opt = OptLevel::None;
  base.shader_dir = kSourceDir / "shaders_src";
  std::map<std::string, CompileOptions> changed;
  changed["--target glsl100es"] = base;
  changed["--target glsl100es"].target = Target::Glsl100es;
  changed["--opt speed"] = base;
  changed["--opt speed"].opt = OptLevel::Speed;
  changed["--precision mediump"] = base;
  changed["--precision mediump"].force_mediump = true;
  changed["--minify"] = base;
  changed["--minify"].minify = true;
  changed["--no-driver-check"] = base;
  changed["--no-driver-check"].validation.driver = !base.validation.driver;
  const std::string key = key_of(*scene, base);
  EXPECT_EQ(key_of(*scene, base), key) << "the key is not a function of its inputs";
  std::set<std::string> keys{key};
  for (const auto& [what, options] : changed) {
    const std::string other = key_of(*scene, options);
    EXPECT_NE(other, key) << what << " is not part of the cache key";
    keys.insert(other);
  }
  EXPECT_EQ(keys.size(), changed.size() + 1);
}

// The GNU build-id of this process's executable as readelf prints it ("Build ID: 0123..."), or "".
std::string own_build_id() {
  // /proc/PID, not /proc/self: that would be readelf's own executable.
  const std::string command = "readelf -n /proc/" + std::to_string(::getpid()) + "/exe 2>/dev/null";
  std::FILE* p = ::popen(command.c_str(), "r");
  if (!p) return "";
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  ::pclose(p);
  const std::string tag = "Build ID: ";
  const auto at = out.find(tag);
  if (at == std::string::npos) return "";
  const auto begin = at + tag.size();
  return out.substr(begin, out.find_first_of(" \n", begin) - begin);
}

TEST(CacheKey, ToolIdentityHoldsTheExecutablesBuildId) {
  const std::string id = own_build_id();
  ASSERT_GE(id.size(), 16u) << "readelf found no build-id on this test executable";
  EXPECT_NE(tool_identity().find(id), std::string::npos) << tool_identity();
}

}  // namespace
}  // namespace sb
