// The compile pipeline: every target's output is legal under its own rules, renders like the
// raw baked master, is deterministic, and bad input is reported where the user wrote it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "build/build.h"
#include "build/manifest.h"
#include "core/fsutil.h"
#include "core/image.h"
#include "core/source_map.h"
#include "pipeline/bake.h"
#include "pipeline/pipeline.h"
#include "pipeline/validate.h"
#include "render/render.h"
#include "support/render_request.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  return SB_SOURCE_DIR;
}

Scene load(const std::string& name) {
  Diagnostics diags;
  auto scene = load_scene(source_dir() / "variants" / (name + ".json"), diags);
  EXPECT_TRUE(scene) << format_diagnostics(diags);
  return *scene;
}

CompiledVariant compile(const Scene& scene, Target target, bool driver = true) {
  CompileOptions options;
  options.target = target;
  options.shader_dir = source_dir() / "shaders_src";
  options.validation.driver = driver;
  Diagnostics diags;
  auto v = compile_variant(scene, options, diags);
  EXPECT_TRUE(v) << format_diagnostics(diags);
  return v ? *v : CompiledVariant{};
}

fs::path temp_dir(const std::string& name) {
  return sb::test::fresh_temp_dir("sb_compile_test_" + name);
}

class EveryTarget : public ::testing::TestWithParam<Target> {};

TEST_P(EveryTarget, LiteOutputIsValidatedAndRendersLikeTheRawMaster) {
  Scene scene = load("lite");
  CompiledVariant v = compile(scene, GetParam());
  ASSERT_FALSE(v.fragment.empty());
  EXPECT_EQ(v.validation.driver_logs.find("used uninitialized"), std::string::npos);

  RenderRequest raw = sb_test::render_request(scene, v.baked.vertex, v.baked.fragment, 96, 72,
                                              *scene.find_view("front"));
  RenderRequest opt = raw;
  opt.vertex = load_mapped_source("v.vert", v.vertex, std::nullopt);
  opt.fragment = load_mapped_source("v.frag", v.fragment, std::nullopt);
  Diagnostics diags;
  auto a = render_osmesa(raw, diags);
  auto b = render_osmesa(opt, diags);
  ASSERT_TRUE(a && b) << format_diagnostics(diags);
  std::string error;
  auto d = compare_images(a->image, b->image, 1, &error);
  ASSERT_TRUE(d) << error;
  EXPECT_LE(d->share_over, 0.001) << format_diff(*d);
  EXPECT_GE(d->psnr, 50.0) << format_diff(*d);
}

INSTANTIATE_TEST_SUITE_P(Targets, EveryTarget, ::testing::ValuesIn(all_targets()),
                         [](const auto& info) {
                           return std::string(target_info(info.param).name);
                         });

// Every variant ends with the master's NaN guard (SB_DISCARD_NAN): a colour that is not a
// number leaves its pixel unwritten. The raw bake keeps the master as written. The guard must
// survive spirv-opt, SPIRV-Cross, the fix-ups and the minifier on every target; the test's
// master copy turns one channel of the colour into NaN at a positive time (sqrt of -u_time;
// x, y and z in turn, so a guard that tests one channel fails), so the variant's pixels stay
// as the framebuffer was (all zero) while the raw master's are written.
TEST(CompileTest, AColourThatIsNotANumberLeavesThePixelUnwritten) {
  const fs::path dir = temp_dir("nan_guard");
  fs::copy(source_dir() / "shaders_src", dir, fs::copy_options::recursive);
  std::string error;
  std::string master = read_file(dir / "tracer.frag", &error).value_or("");
  const std::string call = "  vec3 color = sb_trace(sb_camera_ray(v_ray));\n";
  ASSERT_NE(master.find(call), std::string::npos);
  master.replace(master.find(call), call.size(),
                 call +
                     "  if (u_time > 0.6) color.z = sqrt(-u_time);\n"
                     "  else if (u_time > 0.4) color.y = sqrt(-u_time);\n"
                     "  else if (u_time > 0.1) color.x = sqrt(-u_time);\n");
  ASSERT_TRUE(write_file_atomic(dir / "tracer.frag", master, &error)) << error;

  Scene scene = load("lite");
  Diagnostics bake_diags;
  auto raw_bake = bake_scene(scene, BakeOptions{dir}, bake_diags);
  ASSERT_TRUE(raw_bake) << format_diagnostics(bake_diags);
  EXPECT_EQ(raw_bake->fragment.str().find("discard"), std::string::npos);
  for (Target target : all_targets()) {
    for (bool minify : {false, true}) {
      SCOPED_TRACE(std::string(target_info(target).name) + (minify ? " minified" : ""));
      CompileOptions options;
      options.target = target;
      options.shader_dir = dir;
      options.minify = minify;
      options.validation.driver = false;
      Diagnostics diags;
      auto v = compile_variant(scene, options, diags);
      ASSERT_TRUE(v) << format_diagnostics(diags);
      EXPECT_NE(v->fragment.find("discard"), std::string::npos);
      if (target != Target::Glsl330) continue;  // one desktop target drawn is enough

      RenderRequest raw = sb_test::render_request(scene, raw_bake->vertex, raw_bake->fragment, 32,
                                                  24, *scene.find_view("front"));
      RenderRequest opt = raw;
      opt.vertex = load_mapped_source("v.vert", v->vertex, std::nullopt);
      opt.fragment = load_mapped_source("v.frag", v->fragment, std::nullopt);
      // NaN in x, y and z, then in no channel: one program each, drawn at four times the hosts
      // pass on unchanged (under lite's period; sbrt::phase_time) into one framebuffer, cleared
      // once, so the NaN frames come first.
      std::vector<FrameSpec> times(4);
      for (std::size_t k = 0; k < times.size(); ++k) {
        times[k].view = raw.view;
        times[k].time = k < 3 ? 0.25 * static_cast<double>(k + 1) : 0.0;
      }
      auto a = render_frames(raw, times, ContextKind::Osmesa, diags);
      auto b = render_frames(opt, times, ContextKind::Osmesa, diags);
      ASSERT_TRUE(a && b && a->size() == 4 && b->size() == 4) << format_diagnostics(diags);
      EXPECT_EQ((*a)[3].rgba, (*b)[3].rgba) << "the guard changed a finite pixel";
      for (std::size_t k = 0; k < 3; ++k) {
        const Image &ra = (*a)[k], &rb = (*b)[k];
        std::size_t raw_written = 0, opt_written = 0;
        for (std::size_t i = 3; i < ra.rgba.size(); i += 4) {
          raw_written += ra.rgba[i] != 0;
          opt_written +=
              rb.rgba[i] != 0 || rb.rgba[i - 1] != 0 || rb.rgba[i - 2] != 0 || rb.rgba[i - 3] != 0;
        }
        EXPECT_EQ(raw_written, ra.rgba.size() / 4) << "time " << times[k].time;
        EXPECT_EQ(opt_written, 0u) << "NaN in channel " << k << " was drawn";
      }
    }
  }
}

TEST(CompileTest, Glsl120UsesLegacyKeywordsOnly) {
  CompiledVariant v = compile(load("lite"), Target::Glsl120, false);
  EXPECT_EQ(v.fragment.rfind("#version 120", 0), 0u);
  EXPECT_NE(v.fragment.find("gl_FragColor"), std::string::npos);
  EXPECT_NE(v.fragment.find("varying"), std::string::npos);
  EXPECT_NE(v.fragment.find("texture2D"), std::string::npos);
  EXPECT_NE(v.vertex.find("attribute"), std::string::npos);
  for (const std::string* s : {&v.vertex, &v.fragment}) {
    EXPECT_EQ(s->find("layout("), std::string::npos);
    EXPECT_EQ(s->find("420pack"), std::string::npos);
  }
}

TEST(CompileTest, Glsl100esMeetsAppendixA) {
  for (const char* name : {"lite", "pro"}) {
    CompiledVariant v = compile(load(name), Target::Glsl100es, false);
    EXPECT_EQ(v.fragment.rfind("#version 100", 0), 0u);
    EXPECT_EQ(v.fragment.find("for (;;)"), std::string::npos);
    EXPECT_EQ(v.fragment.find("while"), std::string::npos);
    EXPECT_EQ(v.fragment.find("[]("), std::string::npos) << "array constructor";
    EXPECT_NE(v.fragment.find("#ifdef GL_FRAGMENT_PRECISION_HIGH"), std::string::npos);
    Diagnostics diags;
    EXPECT_TRUE(validate_with_glslang(v.vertex, v.fragment, Target::Glsl100es, diags))
        << format_diagnostics(diags);
    // Every loop left is canonical with a constant bound.
    std::regex loop(R"(for \(([^)]*)\))");
    for (std::sregex_iterator it(v.fragment.begin(), v.fragment.end(), loop), end; it != end;
         ++it) {
      EXPECT_TRUE(
          std::regex_match((*it)[1].str(), std::regex(R"(int (\w+) = -?\d+; \1 < \d+; \1\+\+)")))
          << (*it)[0];
    }
  }
}

TEST(CompileTest, Glsl300esAndGlsl330HaveExplicitOutputs) {
  CompiledVariant es3 = compile(load("lite"), Target::Glsl300es, false);
  EXPECT_EQ(es3.fragment.rfind("#version 300 es", 0), 0u);
  EXPECT_TRUE(std::regex_search(es3.fragment, std::regex(R"(\bout (highp )?vec4 frag_color;)")));
  EXPECT_NE(es3.fragment.find("precision highp float;"), std::string::npos);
  CompiledVariant gl3 = compile(load("lite"), Target::Glsl330, false);
  EXPECT_TRUE(std::regex_search(gl3.fragment, std::regex(R"(\bout vec4 frag_color;)")));
}

TEST(CompileTest, UniformAndSamplerNamesStayReadable) {
  CompiledVariant v = compile(load("lite"), Target::Glsl100es, false);
  for (const char* name : {"u_eye", "u_time", "cfg_depth", "cfg_shadows", "t_earth", "t_sky"}) {
    EXPECT_NE(v.fragment.find(name), std::string::npos) << name;
  }
  for (const char* name : {"u_forward", "u_focal", "a_pos"}) {
    EXPECT_NE(v.vertex.find(name), std::string::npos) << name;
  }
}

TEST(CompileTest, LeavesOutWhatTheSceneDoesNotUse) {
  Scene lite = load("lite");
  CompiledVariant v = compile(lite, Target::Glsl330, false);
  auto features = kept_features(v.baked);
  EXPECT_EQ(std::count(features.begin(), features.end(), "torus"), 0);
  EXPECT_EQ(v.baked.fragment.str().find("torus"), std::string::npos);
  Scene plain = lite;
  plain.textures.clear();
  plain.sky.texture = -1;
  for (auto& m : plain.materials) m.texture = m.normal_map = -1;
  plain.settings.shadows = {false, false, {}};
  CompiledVariant p = compile(plain, Target::Glsl330, false);
  EXPECT_EQ(p.fragment.find("sampler2D"), std::string::npos);
  EXPECT_EQ(p.fragment.find("cfg_shadows"), std::string::npos);
  features = kept_features(p.baked);
  EXPECT_EQ(std::count(features.begin(), features.end(), "shadows"), 0);
  // Shadows off means one light loop without shadow rays: the output shrinks.
  EXPECT_LT(p.fragment.size(), v.fragment.size());
}

TEST(CompileTest, BuildIsByteIdenticalWhateverTheJobCount) {
  std::vector<VariantRequest> requests;
  for (const char* scene : {"lite", "pro"}) {
    for (Target t : all_targets()) {
      requests.push_back({(source_dir() / "variants" / (std::string(scene) + ".json")).string(), t,
                          OptLevel::Speed});
    }
  }
  auto build = [&](int jobs, bool driver, const std::string& dir) {
    BuildOptions options;
    options.output_dir = temp_dir(dir);
    options.jobs = jobs;
    options.validation.driver = driver;
    Diagnostics diags;
    EXPECT_TRUE(build_variants(requests, options, diags)) << format_diagnostics(diags);
    return options.output_dir;
  };
  // The last build checks every variant with Mesa on four threads at once (validate.cpp), and
  // shares spirv-opt's results between the targets that bake alike (optimize.cpp).
  fs::path a = build(1, false, "j1");
  for (const fs::path& b : {build(2, false, "j2"), build(4, true, "j4-driver")}) {
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(a)) {
      if (!entry.is_regular_file()) continue;
      std::string error;
      auto rel = fs::relative(entry.path(), a);
      EXPECT_EQ(read_file(entry.path(), &error), read_file(b / rel, &error)) << rel;
      ++files;
    }
    EXPECT_GE(files, 17);  // 8 x 2 shaders + manifest (+ textures)
  }
}

TEST(CompileTest, ManifestDescribesEveryVariant) {
  BuildOptions options;
  options.output_dir = temp_dir("manifest");
  options.validation.driver = false;
  Diagnostics diags;
  auto built = build_variants(
      {{(source_dir() / "variants/lite.json").string(), Target::Glsl120, OptLevel::Speed}}, options,
      diags);
  ASSERT_TRUE(built) << format_diagnostics(diags);
  std::string error;
  auto text = read_file(options.output_dir / "manifest.json", &error);
  ASSERT_TRUE(text) << error;
  auto m = nlohmann::json::parse(*text);
  ASSERT_EQ(m["variants"].size(), 1u);
  const auto& v = m["variants"][0];
  EXPECT_EQ(v["name"], "lite-glsl120");
  EXPECT_EQ(v["host"]["api"], "opengl");
  EXPECT_EQ(v["host"]["version"], "2.1");
  auto frag =
      read_file(options.output_dir / v["files"]["fragment"]["path"].get<std::string>(), &error);
  ASSERT_TRUE(frag);
  EXPECT_EQ(v["files"]["fragment"]["sha256"], sha256_hex(*frag));
  EXPECT_FALSE(v["samplers"].empty());
  for (const auto& s : v["samplers"]) {
    EXPECT_TRUE(fs::exists(options.output_dir / s["file"].get<std::string>())) << s;
  }
}

// A copy of the master shader with one file changed, for the error tests.
fs::path broken_shader_dir(const std::string& name, const std::string& file,
                           const std::string& from, const std::string& to) {
  fs::path dir = temp_dir(name);
  fs::copy(source_dir() / "shaders_src", dir, fs::copy_options::recursive);
  std::string error;
  std::string text = *read_file(dir / file, &error);
  auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos);
  text.replace(pos, from.size(), to);
  std::ofstream(dir / file, std::ios::binary | std::ios::trunc) << text;
  return dir;
}

int line_of(const fs::path& file, const std::string& needle) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(needle) != std::string::npos) return n;
  }
  return 0;
}

TEST(CompileErrorTest, SyntaxErrorInAnIncludeIsReportedAtTheInclude) {
  fs::path dir =
      broken_shader_dir("syntax", "intersect.glsl", "float denom = dot(plane.xyz, ray.dir);",
                        "float denom = dot(plane.xyz, ray.dir) +;");
  CompileOptions options;
  options.shader_dir = dir;
  Diagnostics diags;
  EXPECT_FALSE(compile_variant(load("lite"), options, diags));
  ASSERT_TRUE(diags.has_errors());
  const Diagnostic& d = diags.all().front();
  EXPECT_EQ(fs::path(d.loc.file).filename(), "intersect.glsl") << format_diagnostics(diags);
  EXPECT_EQ(d.loc.line, line_of(dir / "intersect.glsl", "ray.dir) +;"));
}

// glslang names a line only; the column is where its quoted token is in what the user wrote.
TEST(CompileErrorTest, GlslangErrorCarriesTheTokensColumn) {
  const std::string broken = "float denom = dot(plane.xyz, ray.dirr);";
  fs::path dir = broken_shader_dir("column", "intersect.glsl",
                                   "float denom = dot(plane.xyz, ray.dir);", broken);
  CompileOptions options;
  options.shader_dir = dir;
  Diagnostics diags;
  EXPECT_FALSE(compile_variant(load("lite"), options, diags));
  ASSERT_TRUE(diags.has_errors());
  const int line = line_of(dir / "intersect.glsl", broken);
  std::ifstream in(dir / "intersect.glsl");
  std::string text;
  for (int n = 0; n < line; ++n) std::getline(in, text);
  const int column = static_cast<int>(text.find("dirr")) + 1;
  const std::string expected = (dir / "intersect.glsl").string() + ":" + std::to_string(line) +
                               ":" + std::to_string(column) + ": error: glslang: 'dirr' :";
  EXPECT_EQ(format_diagnostic(diags.all().front()).rfind(expected, 0), 0u)
      << format_diagnostics(diags) << "expected to start with " << expected;
}

// The token's column when it occurs once in the line; column 1 when it is absent or repeated,
// rather than a guess; Mesa's own column is kept.
TEST(CompileErrorTest, CompilerLogColumns) {
  SourceText source;
  source.lines = {{"  vec3 p = q;", SourceLoc{"a.glsl", 7, 0}},
                  {"  p = p + p;", SourceLoc{"a.glsl", 8, 0}},
                  {"  x = 1;", SourceLoc{"scene.json", 3, 12}}};
  Diagnostics diags;
  EXPECT_TRUE(
      add_compiler_log("ERROR: 0:1: 'q' : undeclared identifier\n"
                       "ERROR: 0:2: 'p' : some error\n"
                       "ERROR: 0:2: '' : compilation terminated\n"
                       "ERROR: 0:3: 'x' : undeclared identifier\n"
                       "ERROR: 0:99999999999: 'x' : far away\n"
                       "0:1(8): error: from Mesa\n",
                       source, diags, "glslang: "));
  ASSERT_EQ(diags.all().size(), 6u);
  EXPECT_EQ(format_diagnostic(diags.all()[0]),
            "a.glsl:7:12: error: glslang: 'q' : undeclared identifier");
  EXPECT_EQ(format_diagnostic(diags.all()[1]), "a.glsl:8:1: error: glslang: 'p' : some error");
  EXPECT_EQ(diags.all()[2].loc.column, 1);
  // A line generated from a scene value keeps that value's position.
  EXPECT_EQ(format_diagnostic(diags.all()[3]),
            "scene.json:3:12: error: glslang: 'x' : undeclared identifier");
  EXPECT_TRUE(diags.all()[4].loc.file.empty());
  EXPECT_EQ(format_diagnostic(diags.all()[5]), "a.glsl:7:8: error: glslang: from Mesa");
}

TEST(CompileErrorTest, IncludeCycleAndMissingInclude) {
  fs::path cycle = broken_shader_dir("cycle", "camera.glsl", "Ray sb_camera_ray",
                                     "#include \"tracer.frag\"\nRay sb_camera_ray");
  CompileOptions options;
  options.shader_dir = cycle;
  Diagnostics diags;
  EXPECT_FALSE(compile_variant(load("lite"), options, diags));
  EXPECT_NE(format_diagnostics(diags).find("include cycle"), std::string::npos)
      << format_diagnostics(diags);
  EXPECT_EQ(diags.all().front().loc.line, line_of(cycle / "camera.glsl", "#include"));

  fs::path missing = broken_shader_dir("missing", "tracer.frag", "#include \"trace.glsl\"",
                                       "#include \"no_such_file.glsl\"");
  options.shader_dir = missing;
  Diagnostics d2;
  EXPECT_FALSE(compile_variant(load("lite"), options, d2));
  EXPECT_NE(format_diagnostics(d2).find("cannot open include file"), std::string::npos);
  EXPECT_EQ(d2.all().front().loc.line, line_of(missing / "tracer.frag", "no_such_file"));
}

TEST(CompileErrorTest, UnwritableOutputDirectoryWritesNothing) {
  fs::path file = temp_dir("unwritable") / "a_file";
  std::ofstream(file) << "x";
  BuildOptions options;
  options.output_dir = file / "sub";  // a directory under a regular file cannot exist
  options.validation.driver = false;
  Diagnostics diags;
  EXPECT_FALSE(build_variants(
      {{(source_dir() / "variants/lite.json").string(), Target::Glsl330, OptLevel::Speed}}, options,
      diags));
  EXPECT_TRUE(diags.has_errors());
}

// README: "Nothing is written when a stage fails": glslang refusing an include, through the CLI,
// leaves no output folder (and no file in it) behind.
TEST(CompileErrorTest, AFailingStageWritesNothingFromTheCli) {
  const fs::path dir =
      broken_shader_dir("cli_stage", "intersect.glsl", "float denom = dot(plane.xyz, ray.dir);",
                        "float denom = dot(plane.xyz, ray.dir) +;");
  const fs::path out = temp_dir("cli_stage_out") / "out";
  const std::string cmd = std::string(SB_SHADERBAKE_EXE) + " compile --no-driver-check --scene " +
                          (source_dir() / "variants/lite.json").string() +
                          " --target glsl330 --shader-dir " + dir.string() + " -o " + out.string() +
                          " --depfile " + (out.string() + ".d") + " 2>/dev/null";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".d"));
  EXPECT_TRUE(fs::is_empty(out.parent_path())) << "a temporary was left behind";
}

// Every file under dir (relative path -> contents).
std::map<std::string, std::string> tree_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::string error;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = read_file(e.path(), &error).value_or("?");
  }
  return files;
}

// The same when the master is fine for glslang and a later stage fails, each a real failure
// of its own stage: SPIRV-Cross refusing an unsigned integer for GLSL 1.20; the emitted text's
// validation under GLSL 1.20's rules refusing a bit cast (GLSL 3.30) that came through SPIR-V
// and SPIRV-Cross; Mesa refusing to link a uniform array past its limit, after every other
// stage has passed. Through the CLI, onto a new output path (nothing is created) and onto the
// folder and depfile of an earlier good compile (nothing in them changes).
TEST(CompileErrorTest, ALateStageFailingWritesNothingFromTheCli) {
  struct Late {
    const char *stage, *file, *from, *to, *message;
  };
  const Late cases[] = {
      {"spirv_cross", "tracer.frag", "  vec3 color = sb_trace(sb_camera_ray(v_ray));",
       "  vec3 color = sb_trace(sb_camera_ray(v_ray)) + float(uint(gl_FragCoord.x) * 3u);",
       "error: SPIRV-Cross (glsl120): Unsigned integers are not supported on legacy targets"},
      {"validation", "intersect.glsl", "float denom = dot(plane.xyz, ray.dir);",
       "float denom = dot(plane.xyz, ray.dir) + float(floatBitsToUint(plane.x) & 0u);",
       "rejected the emitted fragment shader"},
      {"mesa", "tracer.frag", "void main() {\n  vec3 color = sb_trace(sb_camera_ray(v_ray));",
       "uniform vec4 sb_big[8192];\nvoid main() {\n"
       "  vec3 color = sb_trace(sb_camera_ray(v_ray)) + sb_big[int(gl_FragCoord.x)].xyz;",
       "error: Mesa (OSMesa) rejected the variant:\nprogram link info log:\nerror: Too many "
       "fragment shader default uniform block components"},
  };
  const fs::path root = temp_dir("cli_late_stage_out");
  auto compile = [&](const fs::path& shaders, const fs::path& out, const fs::path& log) {
    const std::string cmd = std::string(SB_SHADERBAKE_EXE) + " compile --scene " +
                            (source_dir() / "variants/lite.json").string() +
                            " --target glsl120 --shader-dir " + shaders.string() + " -o " +
                            out.string() + " --depfile " + (out.string() + ".d") + " 2>" +
                            log.string();
    return std::system(cmd.c_str());
  };
  const fs::path good = root / "good";
  ASSERT_EQ(compile(source_dir() / "shaders_src", good, root / "good.log"), 0);
  fs::remove(root / "good.log");
  const auto before = tree_of(root);
  ASSERT_TRUE(before.count("good.d") && before.count("good/lite-glsl120.frag"));
  for (const Late& c : cases) {
    const fs::path dir =
        broken_shader_dir(std::string("cli_late_") + c.stage, c.file, c.from, c.to);
    for (const fs::path& out : {root / "new", good}) {
      const fs::path log = temp_dir(std::string("cli_late_log_") + c.stage) / "log";
      EXPECT_NE(compile(dir, out, log), 0) << c.stage;
      std::string error;
      const auto text = read_file(log, &error);
      ASSERT_TRUE(text) << error;
      EXPECT_NE(text->find(c.message), std::string::npos) << c.stage << ": " << *text;
      EXPECT_EQ(tree_of(root), before) << c.stage << " onto " << out << ": a file was written";
      EXPECT_FALSE(fs::exists(root / "new")) << c.stage;
    }
  }
}

TEST(CompileErrorTest, UnknownTargetIsAnErrorFromTheCli) {
  const fs::path never = temp_dir("unknown_target") / "never_written";
  std::string cmd = std::string(SB_SHADERBAKE_EXE) + " compile --scene " +
                    (source_dir() / "variants/lite.json").string() + " --target glsl999 -o " +
                    never.string() + " 2>/dev/null";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(fs::exists(never));
}

}  // namespace
}  // namespace sb
