// The content-addressed cache (--cache): a hit gives exactly a miss's outputs, anything in the
// key that changes (an include, an option) is a miss, and processes filling one cache at once
// agree and leave it valid.
#include "build/cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <set>

#include "build/build.h"
#include "core/fsutil.h"
#include "runtime/file_output.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;

fs::path temp_dir(const std::string& name) {
  return sb::test::fresh_temp_dir("sb_cache_test_" + name);
}

std::string slurp(const fs::path& file) {
  std::string error;
  return read_file(file, &error).value_or("<" + error + ">");
}

struct Cached {
  fs::path cache, shaders;
  mutable int bakes = 0;  // how many variants the last build() baked
  // Builds lite for `target` into `out` (with a depfile, out/deps.d); returns how many variants
  // came from the cache.
  int build(const fs::path& out, Target target, OptLevel opt = OptLevel::Speed,
            bool minify = false) const {
    BuildOptions options;
    options.output_dir = out;
    options.depfile = out / "deps.d";
    options.shader_dir = shaders;
    options.cache_dir = cache;
    options.validation.driver = false;
    Diagnostics diags;
    VariantRequest request{(kSourceDir / "variants/lite.json").string(), target, opt, false,
                           minify};
    auto built = build_variants({request}, options, diags);
    EXPECT_TRUE(built) << format_diagnostics(diags);
    int hits = 0;
    bakes = 0;
    for (const auto& v : built ? built->variants : std::vector<BuiltVariant>{}) {
      hits += v.from_cache;
      bakes += v.stage_ms.count("bake") > 0;
    }
    return hits;
  }
};

TEST(CacheTest, HitGivesTheMissOutputsByteForByte) {
  fs::path dir = temp_dir("hit");
  Cached c{dir / "cache", kSourceDir / "shaders_src"};
  EXPECT_EQ(c.build(dir / "miss", Target::Glsl330), 0);
  EXPECT_EQ(c.bakes, 1);
  EXPECT_EQ(c.build(dir / "hit", Target::Glsl330), 1);
  EXPECT_EQ(c.bakes, 0) << "a hit through the direct key (scene and options) needs no bake";
  int files = 0;  // the variant, its manifest and the textures it samples (copied from the cache)
  for (const auto& e : fs::recursive_directory_iterator(dir / "miss")) {
    if (!e.is_regular_file() || e.path().filename() == "deps.d") continue;
    fs::path rel = e.path().lexically_relative(dir / "miss");
    EXPECT_EQ(slurp(dir / "hit" / rel), slurp(e.path())) << rel;
    ++files;
  }
  EXPECT_GE(files, 4);
  // The depfile names the same inputs (its first line is the target, in the output directory).
  auto inputs = [](const std::string& depfile) { return depfile.substr(depfile.find('\n')); };
  EXPECT_EQ(inputs(slurp(dir / "hit/deps.d")), inputs(slurp(dir / "miss/deps.d")));
  EXPECT_NE(slurp(dir / "hit/deps.d").find("intersect.glsl"), std::string::npos);
}

// `--dump` runs every stage and leaves the cache alone: into an empty cache it writes no
// variant entry and no texture, and a filled cache it neither reads (the variant is built, not
// copied) nor changes.
TEST(CacheTest, DumpLeavesTheCacheAlone) {
  fs::path dir = temp_dir("dump");
  auto listing = [&] {
    std::map<std::string, std::uintmax_t> out;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir / "cache", ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_regular_file()) out[it->path().string()] = it->file_size();
    }
    return out;
  };
  auto build = [&](const std::string& out, bool dump) {
    BuildOptions options;
    options.output_dir = dir / out;
    if (dump) options.dump_dir = dir / (out + "-dump");
    options.shader_dir = kSourceDir / "shaders_src";
    options.cache_dir = dir / "cache";
    options.validation.driver = false;
    Diagnostics diags;
    VariantRequest request{(kSourceDir / "variants/lite.json").string(), Target::Glsl330,
                           OptLevel::None, false, false};
    auto built = build_variants({request}, options, diags);
    EXPECT_TRUE(built && built->variants.size() == 1) << format_diagnostics(diags);
    EXPECT_TRUE(fs::exists(dir / out / "lite-glsl330.frag"));
    return built && !built->variants.empty() && built->variants[0].from_cache;
  };
  EXPECT_FALSE(build("dump-first", true));
  EXPECT_TRUE(listing().empty()) << "--dump wrote into the cache";
  EXPECT_FALSE(build("fill", false));
  const auto filled = listing();
  EXPECT_FALSE(filled.empty());
  EXPECT_FALSE(build("dump-again", true)) << "--dump read the cache";
  EXPECT_EQ(listing(), filled) << "--dump changed the cache";
  EXPECT_FALSE(fs::is_empty(dir / "dump-again-dump"));
}

TEST(CacheTest, ChangedIncludeOrOptionIsAMiss) {
  fs::path dir = temp_dir("invalidate");
  fs::copy(kSourceDir / "shaders_src", dir / "shaders", fs::copy_options::recursive);
  Cached c{dir / "cache", dir / "shaders"};
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120), 0);
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120), 1);
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120, OptLevel::Size), 0);
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120, OptLevel::Speed, true), 0);  // --minify
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120, OptLevel::Speed, true), 1);
  EXPECT_EQ(c.build(dir / "a", Target::Glsl330), 0);
  // An include the master pulls in: even a comment is a different input.
  std::string error;
  fs::path include = dir / "shaders" / "intersect.glsl";
  const std::string original = slurp(include);
  ASSERT_TRUE(write_file_atomic(include, original + "// edited\n", &error)) << error;
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120), 0);
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120), 1);
  EXPECT_EQ(c.bakes, 0);
  // Back to the original: the direct entry now names the edited text, so the tool bakes, and
  // the full key finds the first build's entry, which is still there.
  ASSERT_TRUE(write_file_atomic(include, original, &error)) << error;
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120), 1);
  EXPECT_EQ(c.bakes, 1);
  EXPECT_EQ(c.build(dir / "a", Target::Glsl120), 1);
  EXPECT_EQ(c.bakes, 0);
}

// One glsl330 variant of `scene_file` through the cache, Mesa's check on or off, with
// `before_store` in the window between the compile and the store; *warnings gets the
// diagnostics' text.
CompiledVariant compile_cached(const fs::path& scene_file, const fs::path& shaders,
                               const fs::path& cache, OptLevel opt, bool driver, bool* hit,
                               std::function<void()> before_store = {},
                               std::string* warnings = nullptr) {
  Diagnostics diags;
  auto scene = load_scene(scene_file, diags);
  EXPECT_TRUE(scene) << format_diagnostics(diags);
  CompileOptions options;
  options.target = Target::Glsl330;
  options.opt = opt;
  options.shader_dir = shaders;
  options.validation.driver = driver;
  auto v = scene ? compile_variant_cached(*scene, options,
                                          {cache, nullptr, std::move(before_store)}, hit, diags)
                 : std::nullopt;
  EXPECT_TRUE(v) << format_diagnostics(diags);
  if (warnings) *warnings = format_diagnostics(diags);
  return v.value_or(CompiledVariant{});
}

// The same without Mesa's check, at the default level.
CompiledVariant compile_lite(const fs::path& scene_file, const fs::path& shaders,
                             const fs::path& cache, bool* hit,
                             std::function<void()> before_store = {},
                             std::string* warnings = nullptr) {
  return compile_cached(scene_file, shaders, cache, kDefaultOptLevel, false, hit,
                        std::move(before_store), warnings);
}

// Mesa's check is kept by output text: a miss whose outputs are the same texts as a checked
// variant's (here a scene edit the shader does not see: one more camera view) is not checked
// again, and gives the same logs; different texts are checked.
TEST(CacheTest, UnchangedOutputTextsReuseMesasCheck) {
  fs::path dir = temp_dir("check");
  std::string error;
  const std::string scene_text = slurp(kSourceDir / "variants/lite.json");
  const std::string view = "\"views\": {";
  ASSERT_NE(scene_text.find(view), std::string::npos);
  auto compile = [&](const std::string& text, OptLevel opt, bool* hit) {
    const fs::path file = dir / "lite.json";
    EXPECT_TRUE(write_file_atomic(file, text, &error)) << error;
    return compile_cached(file, kSourceDir / "shaders_src", dir / "cache", opt, true, hit);
  };
  bool hit = true;
  const CompiledVariant first = compile(scene_text, OptLevel::Speed, &hit);
  EXPECT_FALSE(hit);
  EXPECT_FALSE(first.validation.reused);
  EXPECT_TRUE(first.validation.ms.count("mesa"));
  // A hit restores Mesa's result as the miss recorded it (README: "byte for byte").
  const CompiledVariant again = compile(scene_text, OptLevel::Speed, &hit);
  EXPECT_TRUE(hit);
  EXPECT_EQ(again.fragment, first.fragment);
  EXPECT_FALSE(again.validation.ms.count("mesa")) << "a hit ran Mesa";
  EXPECT_EQ(again.validation.driver_logs, first.validation.driver_logs);
  std::string more_views = scene_text;
  more_views.replace(more_views.find(view), view.size(),
                     view + "\"extra\": {\"position\": [1, 2, 3], \"target\": [0, 0, 0]}, ");
  const CompiledVariant second = compile(more_views, OptLevel::Speed, &hit);
  EXPECT_FALSE(hit) << "the scene's bytes are in the key";
  EXPECT_EQ(second.fragment, first.fragment);
  EXPECT_TRUE(second.validation.reused);
  EXPECT_FALSE(second.validation.ms.count("mesa"));
  EXPECT_EQ(second.validation.driver_logs, first.validation.driver_logs);
  const CompiledVariant sized = compile(more_views, OptLevel::Size, &hit);
  EXPECT_NE(sized.fragment, first.fragment);
  EXPECT_FALSE(sized.validation.reused);
  EXPECT_TRUE(sized.validation.ms.count("mesa"));
}

// An edit that changes the shader: the camera's ray starts elsewhere.
std::string moved_eye(const std::string& camera_glsl) {
  std::string out = camera_glsl;
  const std::string from = "Ray(u_eye,";
  EXPECT_NE(out.find(from), std::string::npos);
  if (out.find(from) != std::string::npos) {
    out.replace(out.find(from), from.size(), "Ray(u_eye + vec3(0.25),");
  }
  return out;
}

int count_files(const fs::path& dir, const std::string& extension) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    n += e.path().extension() == extension;
  }
  return n;
}

// Issue 28, class 1: an include saved between the bake and the store. The keys come from the
// bytes the bake read, the result is not stored (ccache's rule), and the next compile bakes
// the new text: never "(cached)" with the old shader.
TEST(CacheTest, IncludeSavedDuringTheCompileIsNeverAStaleHit) {
  fs::path dir = temp_dir("include_race");
  fs::copy(kSourceDir / "shaders_src", dir / "shaders", fs::copy_options::recursive);
  const fs::path scene = kSourceDir / "variants/lite.json", camera = dir / "shaders/camera.glsl";
  const std::string original = slurp(camera);
  std::string error, warnings;
  bool hit = true;
  const CompiledVariant old_shader = compile_lite(
      scene, dir / "shaders", dir / "cache", &hit,
      [&] { ASSERT_TRUE(write_file_atomic(camera, moved_eye(original), &error)) << error; },
      &warnings);
  EXPECT_FALSE(hit);
  EXPECT_NE(warnings.find("camera.glsl: warning: changed during the compile"), std::string::npos)
      << warnings;
  EXPECT_EQ(count_files(dir / "cache", ".entry"), 0) << "a changed input's result was stored";
  const CompiledVariant next = compile_lite(scene, dir / "shaders", dir / "cache", &hit);
  EXPECT_FALSE(hit) << "a stale hit: the old shader under the new include";
  EXPECT_NE(next.fragment, old_shader.fragment);
  EXPECT_EQ(compile_lite(scene, dir / "shaders", dir / "cache", &hit).fragment, next.fragment);
  EXPECT_TRUE(hit);
  // Back to the original text: a miss (nothing was stored for it), then the old shader.
  ASSERT_TRUE(write_file_atomic(camera, original, &error)) << error;
  EXPECT_EQ(compile_lite(scene, dir / "shaders", dir / "cache", &hit).fragment,
            old_shader.fragment);
  EXPECT_FALSE(hit);
}

// Issue 28, class 1: the scene saved after it was loaded (in a build, while the textures are
// generated). The entry is keyed by the bytes parsed, so the new bytes never find the old
// scene's shader.
TEST(CacheTest, SceneSavedAfterItsLoadNeverKeysTheOldShader) {
  fs::path dir = temp_dir("scene_race");
  const fs::path file = dir / "lite.json", shaders = kSourceDir / "shaders_src";
  const std::string original = slurp(kSourceDir / "variants/lite.json");
  std::string edited = original;  // a brighter ambient term: another shader
  const std::string ambient = "\"ambient\": [0.12, 0.12, 0.14]";
  ASSERT_NE(edited.find(ambient), std::string::npos);
  edited.replace(edited.find(ambient), ambient.size(), "\"ambient\": [0.31, 0.2, 0.1]");
  std::string error;
  ASSERT_TRUE(write_file_atomic(file, original, &error)) << error;
  Diagnostics diags;
  auto loaded = load_scene(file, diags);
  ASSERT_TRUE(loaded) << format_diagnostics(diags);
  ASSERT_TRUE(write_file_atomic(file, edited, &error)) << error;  // saved after the load
  CompileOptions options;
  options.shader_dir = shaders;
  options.validation.driver = false;
  bool hit = true;
  auto old_shader =
      compile_variant_cached(*loaded, options, {dir / "cache", nullptr, {}}, &hit, diags);
  ASSERT_TRUE(old_shader) << format_diagnostics(diags);
  EXPECT_FALSE(hit);
  EXPECT_NE(format_diagnostics(diags).find("changed during the compile"), std::string::npos);
  const CompiledVariant next = compile_lite(file, shaders, dir / "cache", &hit);
  EXPECT_FALSE(hit) << "the new bytes found the old scene's shader";
  EXPECT_NE(next.fragment, old_shader->fragment);
  Diagnostics cold_diags;
  auto cold = compile_variant(*load_scene(file, cold_diags), options, cold_diags);
  ASSERT_TRUE(cold) << format_diagnostics(cold_diags);
  EXPECT_EQ(next.fragment, cold->fragment);
}

// Issue 28, class 2: `#include "../x.glsl"` from a symbolically linked folder reads the file
// beside the link's target, not the one beside the link. The depfile and the key name the file
// read, so an edit of it is a miss.
TEST(CacheTest, IncludeThroughALinkedFolderNamesTheFileRead) {
  fs::path dir = temp_dir("linked");
  const fs::path shaders = dir / "shaders";
  fs::copy(kSourceDir / "shaders_src", shaders, fs::copy_options::recursive);
  std::string error;
  const std::string camera = slurp(shaders / "camera.glsl");
  fs::create_directories(shaders / "real/deep");
  fs::create_directory_symlink("real/deep", shaders / "link");
  ASSERT_TRUE(
      write_file_atomic(shaders / "real/deep/hop.glsl", "#include \"../x.glsl\"\n", &error));
  ASSERT_TRUE(write_file_atomic(shaders / "real/x.glsl", camera, &error));
  ASSERT_TRUE(write_file_atomic(shaders / "x.glsl", camera, &error));  // beside the link: unread
  std::string tracer = slurp(shaders / "tracer.frag");
  const std::string line = "#include \"camera.glsl\"";
  ASSERT_NE(tracer.find(line), std::string::npos);
  tracer.replace(tracer.find(line), line.size(), "#include \"link/hop.glsl\"");
  ASSERT_TRUE(write_file_atomic(shaders / "tracer.frag", tracer, &error));
  Cached c{dir / "cache", shaders};
  EXPECT_EQ(c.build(dir / "a", Target::Glsl330), 0);
  const std::string deps = slurp(dir / "a/deps.d");
  const std::string real_x = fs::canonical(shaders / "real/x.glsl").string();
  EXPECT_TRUE(deps.find("  " + real_x + " \\\n") != std::string::npos ||
              deps.find("  " + real_x + "\n") != std::string::npos)
      << deps;
  EXPECT_EQ(deps.find(fs::canonical(shaders).string() + "/x.glsl"), std::string::npos) << deps;
  EXPECT_EQ(deps.find("/link/"), std::string::npos) << deps;
  EXPECT_EQ(c.build(dir / "a", Target::Glsl330), 1);
  const std::string before = slurp(dir / "a/lite-glsl330.frag");
  ASSERT_TRUE(write_file_atomic(shaders / "real/x.glsl", moved_eye(camera), &error)) << error;
  EXPECT_EQ(c.build(dir / "b", Target::Glsl330), 0) << "a stale hit after editing the real file";
  EXPECT_NE(slurp(dir / "b/lite-glsl330.frag"), before);
  EXPECT_EQ(slurp(dir / "b/deps.d").substr(slurp(dir / "b/deps.d").find('\n')),
            deps.substr(deps.find('\n')));
}

TEST(CacheTest, DamagedEntryIsAMissAndIsRewritten) {
  fs::path dir = temp_dir("damaged");
  Cached c{dir / "cache", kSourceDir / "shaders_src"};
  EXPECT_EQ(c.build(dir / "a", Target::Glsl330), 0);
  int entries = 0;
  for (const auto& e : fs::recursive_directory_iterator(c.cache)) {
    if (!e.is_regular_file()) continue;
    std::string text = slurp(e.path());
    std::string error;
    ASSERT_TRUE(write_file_atomic(e.path(), text.substr(0, text.size() / 2), &error)) << error;
    entries += e.path().extension() == ".entry";  // the variant; its direct key and textures
  }
  EXPECT_EQ(entries, 1);
  EXPECT_EQ(c.build(dir / "b", Target::Glsl330), 0);
  EXPECT_EQ(slurp(dir / "b/lite-glsl330.frag"), slurp(dir / "a/lite-glsl330.frag"));
  EXPECT_EQ(slurp(dir / "b/manifest.json"), slurp(dir / "a/manifest.json"));  // texture hashes
  EXPECT_EQ(c.build(dir / "c", Target::Glsl330), 1);
}

// Two tool processes (each with two threads) fill one cache at once: their outputs agree, no
// temporary file is left, and a third build is served whole from what they left.
TEST(CacheTest, ConcurrentBuildsAgreeAndLeaveAValidCache) {
  fs::path dir = temp_dir("concurrent");
  fs::path cache = dir / "cache";
  auto build = [&](const std::string& out) {
    return std::string(SB_SHADERBAKE_EXE) + " build lite-glsl120 lite-glsl330 -j 2 --cache " +
           cache.string() + " --no-driver-check -o " + (dir / out).string() + " > " +
           (dir / (out + ".log")).string() + " 2>&1";
  };
  std::string both = "(" + build("a") + ") & (" + build("b") + ") & wait";
  ASSERT_EQ(std::system(both.c_str()), 0) << slurp(dir / "a.log") << slurp(dir / "b.log");
  ASSERT_EQ(std::system(build("c").c_str()), 0) << slurp(dir / "c.log");
  EXPECT_NE(slurp(dir / "c.log").find("lite-glsl120 ("), std::string::npos);
  EXPECT_EQ(slurp(dir / "c.log").find("bytes)"), std::string::npos) << "a variant was compiled";
  for (const char* file : {"lite-glsl120.frag", "lite-glsl330.frag", "manifest.json"}) {
    EXPECT_EQ(slurp(dir / "a" / file), slurp(dir / "b" / file)) << file;
    EXPECT_EQ(slurp(dir / "c" / file), slurp(dir / "a" / file)) << file;
  }
  for (const auto& e : fs::recursive_directory_iterator(cache)) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
}

// Machines sharing a cache folder (a network file system) repeat pids, so an entry's temporary
// name also holds the host and 64 random bits: no two writers pick the same name, and a long
// target name is cut so that the temporary name still fits a file name.
TEST(CacheTest, TemporaryNamesHoldHostPidAndRandomBits) {
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof host - 1), 0);
  const std::string host_part =
      std::regex_replace(std::string(host).substr(0, 32), std::regex("[^A-Za-z0-9-]"), "_");
  const std::regex shape("\\.entry\\.tmp\\." + host_part + "\\." + std::to_string(::getpid()) +
                         "\\.[0-9a-f]{16}");
  std::set<std::string> names;
  for (int i = 0; i < 1000; ++i) {
    const fs::path tmp = sbrt::temporary_path_for(fs::path("cache") / "entry");
    EXPECT_EQ(tmp.parent_path(), "cache");
    EXPECT_TRUE(std::regex_match(tmp.filename().string(), shape)) << tmp;
    names.insert(tmp.filename().string());
  }
  EXPECT_EQ(names.size(), 1000u);
  EXPECT_LE(sbrt::temporary_path_for(std::string(255, 'x')).filename().string().size(), 255u);
}

}  // namespace
}  // namespace sb
