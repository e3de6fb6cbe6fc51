// Hostile and careless use of the tool's files (issue 28): one test per class. A depfile names
// every path so that Make and Ninja read it back; no command writes over one of its inputs or
// writes one file twice; a variants file cannot name one variant twice; limits bound the code
// geometry and the images decoded; a file system error is an error message, never an abort;
// a killed write's temporary is reclaimed and never installed.
#include <fnmatch.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "core/depfile.h"
#include "core/fsutil.h"
#include "core/image.h"
#include "core/limits.h"
#include "pipeline/bake.h"
#include "runtime/file_output.h"
#include "scene/scene.h"
#include "support/runtime_test_support.h"
#include "support/test_scenes.h"

namespace {

using namespace sbrt_test;  // cli, run, read_all, write_all, TempDir, fs

const std::string& kScene = sb_test::kMinimalScene;

// A path as one shell word.
std::string q(const fs::path& p) {
  std::string out = "'";
  for (char c : p.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::size_t entries(const fs::path& dir) {
  std::error_code ec;
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir, ec), fs::directory_iterator()));
}

// ---- class 3: depfiles ----------------------------------------------------------------------

TEST(HostileDepfile, EscapesAsGccDoes) {
  EXPECT_EQ(sb::depfile_escape("/a b/c"), "/a\\ b/c");
  EXPECT_EQ(sb::depfile_escape("/sh#arp/x"), "/sh\\#arp/x");
  EXPECT_EQ(sb::depfile_escape("/co$t/x"), "/co$$t/x");
  EXPECT_EQ(sb::depfile_escape("/tab\there"), "/tab\\\there");
  // Backslashes before a space are doubled (GNU make: 2N+1 backslashes and a space are N
  // backslashes and a space); elsewhere they stay as they are.
  EXPECT_EQ(sb::depfile_escape("/a\\ b"), "/a\\\\\\ b");
  EXPECT_EQ(sb::depfile_escape("/a\\b"), "/a\\b");
  EXPECT_EQ(sb::depfile_escape("/new\nline"), std::nullopt);
  std::string error;
  EXPECT_FALSE(sb::depfile_text("out", {"/ok", "/bad\rname"}, &error));
  EXPECT_NE(error.find("newline"), std::string::npos) << error;
  EXPECT_EQ(sb::depfile_text("o u", {"/a#", "/b$"}, &error), "o\\ u: \\\n  /a\\# \\\n  /b$$\n");
}

// The depfile `compile` writes for a master shader in a folder named with '#', '$' and a
// space, read by Ninja: a second build does nothing, and touching an include rebuilds.
TEST(HostileDepfile, NinjaReadsItBack) {
  if (std::system("ninja --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ninja";
  TempDir dir("depfile");
  const fs::path shaders = dir.path() / "sh#a$rp dir";
  fs::copy(fs::path(SB_SOURCE_DIR) / "shaders_src", shaders, fs::copy_options::recursive);
  write_all(dir.path() / "s.json", kScene);
  auto ninja_word = [](const fs::path& p) {
    std::string out;
    for (char c : p.string())
      out += (c == '$' || c == ' ' || c == ':') ? std::string("$") + c : std::string(1, c);
    return out;
  };
  const std::string command = cli() + " compile --no-driver-check --target glsl330 --scene " +
                              q(dir.path() / "s.json") + " --shader-dir " + q(shaders) +
                              " -o out --depfile out.d";
  std::string dollars;  // a ninja command line: '$' doubled
  for (char c : command) dollars += c == '$' ? std::string("$$") : std::string(1, c);
  write_all(dir.path() / "build.ninja", "rule sb\n  command = " + dollars +
                                            "\n  depfile = out.d\n  deps = gcc\n"
                                            "build out/manifest.json: sb " +
                                            ninja_word(dir.path() / "s.json") + "\n");
  const std::string ninja = "cd " + q(dir.path()) + " && ninja";
  auto r = run(ninja);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  r = run(ninja);
  EXPECT_NE(r.out.find("no work to do"), std::string::npos) << "a no-op build rebuilt:\n" << r.out;
  // Ninja took the include under the odd folder from the depfile: touching it rebuilds.
  r = run(ninja + " -t deps");
  EXPECT_NE(r.out.find("sh#a$rp dir/"), std::string::npos) << r.out;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::last_write_time(shaders / "tracer.frag", fs::file_time_type::clock::now());
  r = run(ninja);
  EXPECT_NE(r.out.find("[1/1]"), std::string::npos) << "an include edit did not rebuild:\n"
                                                    << r.out;
}

// ---- class 4: outputs apart from inputs and from each other -------------------------------

struct Clobber {
  std::string args;   // the command after `shaderbake `
  fs::path kept;      // an input that must keep its bytes
  std::string error;  // expected in stderr
};

TEST(HostileClobber, NoCommandWritesOverItsInputsOrTwiceOneFile) {
  TempDir dir("clobber");
  const fs::path d = dir.path();
  write_all(d / "s.json", kScene);
  fs::create_directory(d / "sub");
  fs::create_hard_link(d / "s.json", d / "hard.json");
  fs::create_symlink(d / "s.json", d / "link.json");
  // A variant directory to render from, and two PNGs to compare.
  auto built = run(cli() + " compile --no-driver-check --target glsl330 --scene " +
                   q(d / "s.json") + " -o " + q(d / "v"));
  ASSERT_EQ(built.status, 0) << built.err;
  const std::string manifest_before = read_all(d / "v" / "manifest.json");
  sb::Image img;
  img.width = img.height = 2;
  img.rgba.assign(16, 200);
  std::string error;
  ASSERT_TRUE(sb::write_png_atomic(d / "a.png", img, &error)) << error;
  ASSERT_TRUE(sb::write_png_atomic(d / "b.png", img, &error)) << error;
  const std::string s = q(d / "s.json");
  const std::string compile = "compile --no-driver-check --target glsl330 --scene " + s;
  const std::vector<Clobber> cases = {
      {"bake --scene " + s + " -o " + s, d / "s.json", "is also input"},
      {"bake --scene " + s + " -o " + q(d / "sub" / ".." / "s.json"), d / "s.json",
       "is also input"},
      {"bake --scene " + s + " -o " + q(d / "hard.json"), d / "s.json", "is also input"},
      {"bake --scene " + s + " -o " + q(d / "link.json"), d / "s.json", "is also input"},
      {"bake --scene " + q(d / "x.frag.map.json") + " -o " + q(d / "x.frag"), {}, ""},
      {compile + " -o " + q(d / "w") + " --depfile " + q(d / "w" / "manifest.json"),
       {},
       "are the same file"},
      {compile + " -o " + q(d) + " --manifest " + s, d / "s.json", "is also input"},
      {"build --matrix " + q(d / "m.json") + " -o " + q(d) + " --depfile " + q(d / "m.json"),
       d / "m.json", "is also input"},
      {"render " + q(d / "v") + " -o " + q(d / "v" / "manifest.json"), d / "v" / "manifest.json",
       "is also input"},
      {"render " + q(d / "v") + " -o " + q(d / "v" / "t-glsl330.frag"), d / "v" / "t-glsl330.frag",
       "is also input"},
      {"compare " + q(d / "a.png") + " " + q(d / "b.png") + " --diff " + q(d / "b.png"),
       d / "b.png", "is also input"},
      {"manifest " + q(d / "v" / "manifest.json") + " -o " + q(d / "v" / "manifest.json"),
       d / "v" / "manifest.json", "is also input"},
      {"reference --scene " + s + " --size 2x2 -o " + q(d / "r.pfm") + " --raw " + q(d / "r.pfm"),
       {},
       "are the same file"},
  };
  write_all(d / "m.json", R"({"variants": [{"scene": "s.json", "targets": ["glsl330"]}]})");
  for (const auto& c : cases) {
    if (c.error.empty()) continue;  // the bake case below
    const std::string before = c.kept.empty() ? "" : read_all(c.kept);
    const auto files_before = entries(d);
    auto r = run(cli() + " " + c.args);
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("error: output"), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.error), std::string::npos) << c.args << "\n" << r.err;
    if (!c.kept.empty()) {
      EXPECT_EQ(read_all(c.kept), before) << "clobbered by: " << c.args;
    }
    EXPECT_EQ(entries(d), files_before) << "a file was written by: " << c.args;
  }
  EXPECT_EQ(read_all(d / "v" / "manifest.json"), manifest_before);
  EXPECT_FALSE(fs::exists(d / "w")) << "compile created its output folder before refusing";
  // The sidecar: `-o X` writes X.map.json, so a scene named X.map.json is an input it hits.
  write_all(d / "x.frag.map.json", kScene);
  auto r = run(cli() + " " + cases[4].args);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("is also input"), std::string::npos) << r.err;
  EXPECT_EQ(read_all(d / "x.frag.map.json"), kScene);
}

// ---- class 5: one name, one variant ---------------------------------------------------------

TEST(HostileMatrix, DuplicateVariantNamesAreRefusedBeforeCompiling) {
  TempDir dir("dupnames");
  write_all(dir / "a.json", kScene);
  write_all(dir / "b.json", kScene);  // the same "name": "t"
  write_all(dir / "m.json",
            "{\"variants\": [\n  {\"scene\": \"a.json\", \"targets\": [\"glsl330\"]},\n"
            "  {\"scene\": \"b.json\", \"targets\": [\"glsl120\", \"glsl330\"]}\n]}\n");
  auto r = run(cli() + " build --matrix " + q(dir / "m.json") + " -o " + q(dir / "out") +
               " --cache " + q(dir / "cache"));
  EXPECT_EQ(r.status, 1) << r.err;
  // At the second request: line 3, the second target's column.
  EXPECT_NE(r.err.find((dir / "m.json").string() + ":3:46: error: variant \"t-glsl330\""),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "the build wrote before refusing";
  // Before compiling: a variant compiled through --cache is stored there, so the cache holds
  // nothing (no clock: a refusal after compiling would leave entries, however fast it was).
  std::error_code ec;
  int entries = 0;
  for (auto it = fs::recursive_directory_iterator(dir / "cache", ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    entries += it->is_regular_file();
  }
  EXPECT_EQ(entries, 0) << "the build compiled before refusing";
}

// ---- class 6: limits that hold --------------------------------------------------------------

std::string spheres_scene(std::size_t count, const std::string& geometry) {
  std::string objects;
  for (std::size_t i = 0; i < count; ++i) {
    objects += std::string(i ? "," : "") + "{\"type\": \"sphere\", \"centre\": [" +
               std::to_string(i % 64) + ", " + std::to_string(i / 64) +
               ", 0], \"radius\": 0.4, \"material\": \"m\"}";
  }
  return "{\"name\": \"many\", \"geometry\": \"" + geometry +
         "\",\n \"camera\": {\"position\": [0, 0, 50], \"target\": [0, 0, 0]},\n"
         " \"materials\": {\"m\": {\"type\": \"diffuse\"}},\n \"lights\": [{\"position\": [0, 5, "
         "0]}],"
         "\n \"objects\": [" +
         objects + "]}";
}

TEST(HostileLimits, CodeGeometryIsBounded) {
  sb::BakeOptions options{fs::path(SB_SOURCE_DIR) / "shaders_src"};
  sb::Diagnostics diags;
  auto scene = sb::parse_scene(spheres_scene(sb::kMaxCodeObjects + 1, "code"), "s.json", diags);
  ASSERT_TRUE(scene) << sb::format_diagnostics(diags);
  EXPECT_FALSE(sb::bake_scene(*scene, options, diags));
  ASSERT_FALSE(diags.all().empty());
  const sb::Diagnostic& d = diags.all().back();
  EXPECT_EQ(d.loc.file, "s.json");
  EXPECT_EQ(d.loc.line, 1);
  EXPECT_EQ(d.loc.column, 30) << d.message;
  EXPECT_NE(d.message.find("over the limit of 4096"),  // docs/scene-format.md
            std::string::npos)
      << d.message;
  // At the limit it bakes, and "auto" takes the same scene into a data texture.
  sb::Diagnostics ok;
  scene = sb::parse_scene(spheres_scene(sb::kMaxCodeObjects, "code"), "s.json", ok);
  EXPECT_TRUE(scene && sb::bake_scene(*scene, options, ok)) << sb::format_diagnostics(ok);
  scene = sb::parse_scene(spheres_scene(sb::kMaxCodeObjects + 1, "auto"), "s.json", ok);
  auto baked = scene ? sb::bake_scene(*scene, options, ok) : std::nullopt;
  ASSERT_TRUE(baked) << sb::format_diagnostics(ok);
  EXPECT_FALSE(baked->data.empty());
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

// A PNG whose header states width x height, with a few bytes of (not decodable) data: what
// took gigabytes to refuse when the decoder trusted its header.
std::string png_header(std::uint32_t width, std::uint32_t height) {
  auto chunk = [](const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
  };
  const std::string ihdr = be32(width) + be32(height) + std::string("\x08\x06\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
         chunk("IDAT", std::string(16, '\0')) + chunk("IEND", "");
}

TEST(HostileLimits, ImageHeadersAreCheckedBeforeDecoding) {
  int w = 0, h = 0;
  std::string error;
  EXPECT_FALSE(sbrt::check_image_header(png_header(16384, 16384), &w, &h, &error));
  EXPECT_NE(error.find("over the limit of 67108864 pixels"), std::string::npos) << error;
  EXPECT_FALSE(sbrt::check_image_header(png_header(20000, 16), &w, &h, &error));
  EXPECT_FALSE(sbrt::check_image_header(png_header(8193, 8192), &w, &h, &error));
  EXPECT_TRUE(sbrt::check_image_header(png_header(8192, 8192), &w, &h, &error)) << error;
  EXPECT_EQ(w, 8192);
  EXPECT_FALSE(sbrt::check_image_header("not a png", &w, &h, &error));
  // `compare` of two such files: refused at the header. The files hold a header and 16 bytes
  // that are no zlib stream, so a decoder that went on (after allocating the 1 GiB the header
  // asks for) would fail with libpng's message, not the header check's asserted here.
  TempDir dir("bigpng");
  write_all(dir / "a.png", png_header(16384, 16384));
  write_all(dir / "b.png", png_header(16384, 16384));
  auto r = run(cli() + " compare " + q(dir / "a.png") + " " + q(dir / "b.png"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("16384x16384, over the limit"), std::string::npos) << r.err;
}

// ---- class 7: file system errors are messages, never aborts ---------------------------------

TEST(HostileFs, LongNamesAndSymlinkLoopsAreErrors) {
  TempDir dir("fserr");
  write_all(dir / "s.json", kScene);
  const fs::path loop = dir / "loop";
  fs::create_symlink(loop, loop);
  const std::string name250(250, 'n');
  const std::string s = q(dir / "s.json");
  const std::vector<std::string> commands = {
      // The output fits NAME_MAX, its sidecar (".map.json") does not.
      "bake --scene " + s + " -o " + q(dir / name250),
      "bake --scene " + s + " -o " + q(dir / (name250 + "xxxxxx")),
      "bake --scene " + q(loop) + " -o " + q(dir / "x.frag"),
      "bake --scene " + s + " -o " + q(loop),
      "bake --scene " + s + " -o " + q(loop / "x.frag"),
      "compile --no-driver-check --target glsl330 --scene " + s + " -o " + q(loop),
      // A depfile name past NAME_MAX (255 bytes).
      "compile --no-driver-check --target glsl330 --scene " + s + " -o " + q(dir / "o") +
          " --depfile " + q(dir / (name250 + "xxxxxx.d")),
      "compile --no-driver-check --target glsl330 --scene " + q(loop) + " -o " + q(dir / "o"),
      "render " + q(loop) + " -o " + q(dir / "x.png"),
      "compare " + q(loop) + " " + q(loop),
      "manifest " + q(loop) + " -o " + q(dir / "m.json"),
      "serve " + q(loop) + " --port 0",
  };
  for (const auto& c : commands) {
    auto r = run(cli() + " " + c);
    // 1: the command's error; 2: an option's check (CLI11); never 134 (an uncaught exception).
    EXPECT_TRUE(r.status == 1 || r.status == 2) << "exit " << r.status << ": " << c << "\n"
                                                << r.err;
    EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("rror"), std::string::npos) << c << "\n" << r.err;
  }
  EXPECT_TRUE(fs::is_symlink(loop)) << "the symlink loop was replaced";
  EXPECT_FALSE(fs::exists(dir / name250)) << "a shader written without its map";
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

// ---- class 9: temporaries of a killed write --------------------------------------------------

pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(HostileTemporaries, StaleOnesAreReclaimedAndNeverInstalled) {
  TempDir dir("stale");
  const fs::path target = dir / "t-glsl330.frag";
  const std::string prefix = sbrt::temporary_prefix_for(target);
  const fs::path stale = dir / (prefix + std::to_string(dead_pid()) + ".0123456789abcdef");
  const fs::path live = dir / (prefix + std::to_string(::getppid()) + ".0123456789abcdef");
  const fs::path other_host = dir / (".t-glsl330.frag.tmp.another-host." +
                                     std::to_string(dead_pid()) + ".0123456789abcdef");
  for (const auto& p : {stale, live, other_host}) write_all(p, "half a shader");
  std::string error;
  ASSERT_TRUE(sbrt::write_file_atomic(target, "whole", &error)) << error;
  EXPECT_FALSE(fs::exists(stale)) << "a dead writer's temporary survived the next write";
  EXPECT_TRUE(fs::exists(live)) << "a live writer's temporary was removed";
  EXPECT_TRUE(fs::exists(other_host)) << "another host's temporary was removed";
  // The writer's names match the pattern the CMake install() step excludes.
  const std::string cmake = read_all(fs::path(SB_SOURCE_DIR) / "cmake/ShaderbakeFunctions.cmake");
  EXPECT_NE(cmake.find("PATTERN \".*.tmp.*\" EXCLUDE"), std::string::npos);
  for (const auto& name : {sbrt::temporary_path_for(target), sbrt::temporary_path_for(dir / "x"),
                           sbrt::temporary_path_for(dir / std::string(250, 'n'))}) {
    EXPECT_EQ(::fnmatch(".*.tmp.*", name.filename().c_str(), 0), 0) << name;
  }
}

}  // namespace
