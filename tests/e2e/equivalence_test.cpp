// Render equivalence: optimisation changes nothing you can see. For lite and pro, every target
// at every --opt level, every named view at eight combinations of the live settings and the time
// (kCombinations: every value of each setting, the pairs that interact), the optimised variant
// renders exactly like the master it was compiled from (#version 450 compiled by Mesa) under
// the same driver: a maximum difference of 0 in every channel of every pixel. That master is
// the raw baked master, except for GLSL ES 1.00, whose bake writes the tables as functions;
// that bake is held to one 8-bit step of the raw master (kDriverShapeBound). Across
// implementations: EGL GLES against OSMesa for the ES targets at every view, identical too (the
// same llvmpipe, both drawing into an FBO); softpipe against llvmpipe (proven in use by
// GL_RENDERER), with the bound measured and stated in docs/fidelity.md. Every
// image is also measured against the float64 reference (tool/reference/reference.h) and the figures
// printed. On failure the images and a diff image are written to a fresh temporary folder and named
// in the message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/fsutil.h"
#include "core/image.h"
#include "pipeline/bake.h"
#include "pipeline/pipeline.h"
#include "pipeline/target.h"
#include "reference/reference.h"
#include "render/render.h"
#include "scene/scene.h"
#include "support/cli_render.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// Small frames: the sweep below is every view at eight setting combinations, for every target
// at every level (bench/results/ci.md has its time).
constexpr int kWidth = 48;
constexpr int kHeight = 36;
const fs::path kSourceDir = SB_SOURCE_DIR;

struct SceneSweep {
  std::string name;
  std::vector<std::string> views;
};

// Every view of each scene (the test fails when a scene's views and this list differ).
const SceneSweep kSweeps[] = {
    {"lite", {"front", "mirror", "gold", "top", "sky"}},
    {"pro", {"front", "mirror", "gold", "top", "sky", "cube", "field"}},
};

// The live settings (both scenes have all five live) and the time, eight combinations rendered
// at every view: each value of each setting at least once (depth 1..8, or up to the scene's
// max, colour modes 0..4, shadows, glow and normal maps on and off, every pair of those three
// in all four ways), and times 0, 0.6, 1.7 and 3.1, at which the scenes' moving spheres are in
// different places.
struct Combination {
  int shadows, glow, normal_maps, color_mode, depth;
  double time;
};
constexpr Combination kCombinations[] = {
    {1, 1, 1, 0, 8, 0.0}, {0, 0, 0, 1, 1, 1.7}, {0, 1, 1, 2, 2, 0.6}, {1, 0, 1, 3, 3, 1.7},
    {1, 1, 0, 4, 4, 0.0}, {1, 0, 0, 0, 5, 3.1}, {0, 1, 0, 1, 6, 0.6}, {0, 0, 1, 2, 7, 0.0},
};
constexpr std::size_t kPerView = std::size(kCombinations);

struct Frame {
  std::string label;  // "front shadows=1 depth=8"
  FrameSpec spec;
};

const Scene& scene(const std::string& name) {
  static std::map<std::string, Scene> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Diagnostics diags;
  auto s = load_scene(kSourceDir / "variants" / (name + ".json"), diags);
  EXPECT_TRUE(s) << format_diagnostics(diags);
  return cache[name] = s ? *s : Scene{};
}

std::vector<Frame> frames(const SceneSweep& sweep) {
  std::vector<Frame> out;
  const Scene& s = scene(sweep.name);
  for (const auto& view : sweep.views) {
    const CameraView* v = s.find_view(view);
    EXPECT_NE(v, nullptr) << sweep.name << " has no view " << view;
    if (!v) continue;
    for (const Combination& c : kCombinations) {
      // A depth above the scene's max is refused by render (the runtimes clamp it): the
      // combinations' 1..8 become 1..max_depth_limit (lite and pro: 5).
      const int depth = std::min(c.depth, s.settings.max_depth_limit);
      Frame f;
      char label[160];
      std::snprintf(label, sizeof label,
                    "%s t=%.1f shadows=%d glow=%d normal_maps=%d color_mode=%d depth=%d",
                    view.c_str(), c.time, c.shadows, c.glow, c.normal_maps, c.color_mode, depth);
      f.label = label;
      f.spec.view = *v;
      f.spec.time = c.time;
      f.spec.settings = {{"cfg_shadows", c.shadows},
                         {"cfg_glow", c.glow},
                         {"cfg_normal_maps", c.normal_maps},
                         {"cfg_color_mode", c.color_mode},
                         {"cfg_depth", depth}};
      out.push_back(f);
    }
  }
  return out;
}

std::vector<FrameSpec> specs(const std::vector<Frame>& fs) {
  std::vector<FrameSpec> out;
  for (const auto& f : fs) out.push_back(f.spec);
  return out;
}

SourceText text(const std::string& s) {
  SourceText t;
  t.lines.push_back({s, {}});
  return t;
}

std::vector<Image> render_all(const Scene& s, const SourceText& vertex, const SourceText& fragment,
                              const std::vector<Frame>& fs, ContextKind context, int w = kWidth,
                              int h = kHeight) {
  RenderRequest r;
  r.scene = &s;
  r.vertex = vertex;
  r.fragment = fragment;
  r.width = w;
  r.height = h;
  Diagnostics diags;
  auto images = render_frames(r, specs(fs), context, diags);
  EXPECT_TRUE(images) << format_diagnostics(diags);
  if (!images) {
    return std::vector<Image>(
        fs.size(), Image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)});
  }
  return *images;
}

const BakedShader& baked(const std::string& name) {
  static std::map<std::string, BakedShader> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Diagnostics diags;
  auto b = bake_scene(scene(name), BakeOptions{kSourceDir / "shaders_src"}, diags);
  EXPECT_TRUE(b) << format_diagnostics(diags);
  return cache[name] = b ? *b : BakedShader{};
}

// The raw master's frames under OSMesa, once per scene.
const std::vector<Image>& master_frames(const SceneSweep& sweep) {
  static std::map<std::string, std::vector<Image>> cache;
  auto it = cache.find(sweep.name);
  if (it != cache.end()) return it->second;
  const BakedShader& b = baked(sweep.name);
  return cache[sweep.name] = render_all(scene(sweep.name), b.vertex, b.fragment, frames(sweep),
                                        ContextKind::Osmesa);
}

// The float64 reference's frames, once per scene.
const std::vector<Image>& reference_frames(const SceneSweep& sweep) {
  static std::map<std::string, std::vector<Image>> cache;
  auto it = cache.find(sweep.name);
  if (it != cache.end()) return it->second;
  std::vector<Image> out;
  for (const auto& f : frames(sweep)) {
    ReferenceRequest r;
    r.scene = &scene(sweep.name);
    r.view = f.spec.view;
    r.width = kWidth;
    r.height = kHeight;
    r.settings = f.spec.settings;
    r.time = f.spec.time;
    Diagnostics diags;
    auto result = render_reference(r, diags);
    EXPECT_TRUE(result) << format_diagnostics(diags);
    out.push_back(result ? result->image : Image{});
  }
  return cache[sweep.name] = out;
}

CompiledVariant compile(const std::string& name, Target target, OptLevel level = kDefaultOptLevel) {
  CompileOptions options;
  options.target = target;
  options.opt = level;
  options.shader_dir = kSourceDir / "shaders_src";
  options.validation.driver = false;  // the renders below compile it with Mesa anyway
  Diagnostics diags;
  auto v = compile_variant(scene(name), options, diags);
  EXPECT_TRUE(v) << format_diagnostics(diags);
  return v ? *v : CompiledVariant{};
}

// One fresh folder per test process (mkdtemp), so that clones and parallel runs never share it;
// kept, since a failure names the images in it.
fs::path failure_dir() {
  static const fs::path dir = sb::test::kept_temp_dir("shaderbake_equivalence");
  return dir;
}

// What a comparison must meet: the same driver owes identity; another implementation of GL a
// bound measured on it (docs/fidelity.md gives the figures).
struct Bound {
  int max_diff;       // per channel, 0..255
  double share_over;  // share of pixels over 1/255
};
constexpr Bound kIdentical{0, 0.0};
// Another shape of the same master on the same driver (GLSL ES 1.00's table functions against
// the raw master's arrays): the driver fuses multiply-adds by the code's shape, one 8-bit step.
constexpr Bound kDriverShapeBound{1, 0.0};
// EGL GLES against OSMesa, the same ES variant on the same llvmpipe: identical, now that both
// hosts draw into an FBO (runtime/hosts/render_target.h says why that matters).
constexpr Bound kEglBound = kIdentical;
// softpipe against llvmpipe, glsl330 at 32x24 (softpipe interprets, so the image is small):
// another rasteriser and another shader compiler, one 8-bit step (measured: docs/fidelity.md).
constexpr Bound kSoftpipeBound{1, 0.0};

std::string safe(std::string s) {
  for (char& c : s) {
    if (c == ' ' || c == '=') c = '_';
  }
  return s;
}

// Compares; on failure writes both images and the diff and names them.
void expect_equivalent(const Image& expected, const Image& actual, const std::string& what,
                       const std::string& file_stem, ImageDiff* worst, Bound bound) {
  std::string error;
  auto d = compare_images(expected, actual, 1, &error);
  ASSERT_TRUE(d) << what << ": " << error;
  if (d->psnr < worst->psnr) worst->psnr = d->psnr;
  if (d->share_over > worst->share_over) worst->share_over = d->share_over;
  worst->max_diff = std::max(worst->max_diff, d->max_diff);
  if (d->max_diff <= bound.max_diff && d->share_over <= bound.share_over) return;
  fs::path dir = failure_dir();
  fs::path a = dir / (safe(file_stem) + "-expected.png"),
           b = dir / (safe(file_stem) + "-actual.png"), c = dir / (safe(file_stem) + "-diff.png");
  write_png_atomic(a, expected, nullptr);
  write_png_atomic(b, actual, nullptr);
  write_png_atomic(c, diff_image(expected, actual), nullptr);
  ADD_FAILURE() << what << ": " << format_diff(*d) << "\n  expected " << a.string()
                << "\n  actual   " << b.string() << "\n  diff     " << c.string();
}

std::string db(double psnr) {
  if (psnr >= 1e9) return "inf (identical)";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f dB", psnr);
  return buf;
}

double psnr(const Image& a, const Image& b) {
  std::string error;
  auto d = compare_images(a, b, 1, &error);
  EXPECT_TRUE(d) << error;
  return d ? d->psnr : 0.0;
}

// ---- optimised variant against the raw master -------------------------------------------------

// Every target at every --opt level, the default first.
std::vector<std::pair<Target, OptLevel>> target_levels() {
  std::vector<std::pair<Target, OptLevel>> out;
  for (Target t : all_targets()) out.push_back({t, kDefaultOptLevel});
  for (OptLevel level : all_opt_levels()) {
    if (level == kDefaultOptLevel) continue;
    for (Target t : all_targets()) out.push_back({t, level});
  }
  return out;
}

class Equivalence : public ::testing::TestWithParam<int> {};

TEST_P(Equivalence, EveryTargetRendersLikeTheRawMaster) {
  const SceneSweep& sweep = kSweeps[GetParam()];
  std::vector<Frame> fs = frames(sweep);
  std::set<std::string> views;
  for (const CameraView& v : scene(sweep.name).views) views.insert(v.name);
  EXPECT_EQ(views, std::set<std::string>(sweep.views.begin(), sweep.views.end()))
      << "the sweep must cover every view of " << sweep.name;
  const std::vector<Image>& master = master_frames(sweep);
  const std::vector<Image>& ref = reference_frames(sweep);
  ASSERT_EQ(master.size(), fs.size());
  // The raw master against float64, per frame.
  std::map<std::string, std::vector<double>> ref_psnr;  // "raw" or target -> per frame
  for (std::size_t i = 0; i < fs.size(); ++i) ref_psnr["raw"].push_back(psnr(ref[i], master[i]));
  for (auto [target, level] : target_levels()) {
    CompiledVariant v = compile(sweep.name, target, level);
    ASSERT_FALSE(v.fragment.empty());
    std::vector<Image> images =
        render_all(scene(sweep.name), text(v.vertex), text(v.fragment), fs, ContextKind::Osmesa);
    std::string tname(target_info(target).name);
    if (level != kDefaultOptLevel) tname += "-" + std::string(opt_level_name(level));
    // The master the pipeline started from: the raw master, or for GLSL ES 1.00 its bake with
    // the tables as functions (another shape of the same arithmetic, which the driver may
    // round an ulp apart: held to kDriverShapeBound against the raw master).
    std::vector<Image> own = master;
    if (v.baked.fragment.str() != baked(sweep.name).fragment.str()) {
      own =
          render_all(scene(sweep.name), v.baked.vertex, v.baked.fragment, fs, ContextKind::Osmesa);
      ImageDiff shape;
      shape.psnr = 1e9;
      for (std::size_t i = 0; i < fs.size(); ++i) {
        expect_equivalent(master[i], own[i], sweep.name + "-" + tname + " bake " + fs[i].label,
                          sweep.name + "-" + tname + "-bake-" + fs[i].label, &shape,
                          kDriverShapeBound);
      }
      std::printf(
          "EQUIVALENCE | %s | %s's bake vs raw master (OSMesa) | %zu frames | worst PSNR %s | "
          "worst share > 1/255 %.4f%% | max diff %d\n",
          sweep.name.c_str(), tname.c_str(), fs.size(), db(shape.psnr).c_str(),
          100.0 * shape.share_over, shape.max_diff);
    }
    ImageDiff worst;
    worst.psnr = 1e9;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      expect_equivalent(own[i], images[i], sweep.name + "-" + tname + " " + fs[i].label,
                        sweep.name + "-" + tname + "-" + fs[i].label, &worst, kIdentical);
      ref_psnr[tname].push_back(psnr(ref[i], images[i]));
    }
    std::printf(
        "EQUIVALENCE | %s | %s vs the master it was compiled from (OSMesa) | %zu frames | "
        "worst PSNR %s | worst share > 1/255 %.4f%% | max diff %d\n",
        sweep.name.c_str(), tname.c_str(), fs.size(), db(worst.psnr).c_str(),
        100.0 * worst.share_over, worst.max_diff);
  }
  // Against the float64 reference: each view's worst frame, for the raw master and each target
  // (which, being identical to the raw master, measure the same). Asserted: 35 dB.
  for (const auto& [who, values] : ref_psnr) {
    for (std::size_t v = 0; v < sweep.views.size(); ++v) {
      double lo = 1e9;
      for (std::size_t k = 0; k < kPerView; ++k) lo = std::min(lo, values[v * kPerView + k]);
      std::printf(
          "REFERENCE | %s | %s | view %s | worst PSNR vs float64 over %zu settings %.1f dB\n",
          sweep.name.c_str(), who.c_str(), sweep.views[v].c_str(), kPerView, lo);
      EXPECT_GE(lo, 35.0) << sweep.name << " " << who << " view " << sweep.views[v]
                          << ": far from the float64 reference";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Equivalence, ::testing::Values(0, 1),
                         [](const auto& info) { return kSweeps[info.param].name; });

// ---- across implementations -------------------------------------------------------------------

// The ES targets under a real GLES context (surfaceless EGL, ES 3.x, which also runs #version
// 100 shaders) against the same variant under OSMesa's desktop context.
TEST(EquivalenceAcross, EglGlesMatchesOsmesaForTheEsTargets) {
  for (const SceneSweep& sweep : kSweeps) {
    std::vector<Frame> fs = frames(sweep);  // every view, every setting
    for (Target target : {Target::Glsl100es, Target::Glsl300es}) {
      CompiledVariant v = compile(sweep.name, target);
      ASSERT_FALSE(v.fragment.empty());
      auto osmesa =
          render_all(scene(sweep.name), text(v.vertex), text(v.fragment), fs, ContextKind::Osmesa);
      auto egl = render_all(scene(sweep.name), text(v.vertex), text(v.fragment), fs,
                            ContextKind::EglGles3);
      ImageDiff worst;
      worst.psnr = 1e9;
      std::string tname(target_info(target).name);
      for (std::size_t i = 0; i < fs.size(); ++i) {
        expect_equivalent(osmesa[i], egl[i],
                          sweep.name + "-" + tname + " EGL vs OSMesa " + fs[i].label,
                          sweep.name + "-" + tname + "-egl-" + fs[i].label, &worst, kEglBound);
      }
      std::printf(
          "EQUIVALENCE | %s | %s EGL GLES vs OSMesa | %zu frames | worst PSNR %s | "
          "worst share > 1/255 %.4f%% | max diff %d\n",
          sweep.name.c_str(), tname.c_str(), fs.size(), db(worst.psnr).c_str(),
          100.0 * worst.share_over, worst.max_diff);
    }
  }
}

// GLSL ES 1.00 under a real OpenGL ES 2.0 context, as WebGL 1 hosts run it: Mesa reads
// MESA_GLES_VERSION_OVERRIDE once, before its first EGL context, so the check runs in a fresh
// child process (a death test, "threadsafe": fork and exec), which proves the context it got is
// ES 2.0 and reports through its exit code and stderr. Every view of lite and pro at two
// combinations each, identical to OSMesa.
std::string check_glsl100es_under_gles2() {
  setenv("MESA_GLES_VERSION_OVERRIDE", "2.0", 1);
  std::string failures;
  for (const SceneSweep& sweep : kSweeps) {
    // Per view two combinations: the first, and one more, rotating with the view.
    const std::vector<Frame> all = frames(sweep);
    std::vector<Frame> fs;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const std::size_t view = i / kPerView, k = i % kPerView;
      if (k == 0 || k == 1 + view % (kPerView - 1)) fs.push_back(all[i]);
    }
    CompiledVariant v = compile(sweep.name, Target::Glsl100es);
    RenderRequest r;
    r.scene = &scene(sweep.name);
    r.vertex = text(v.vertex);
    r.fragment = text(v.fragment);
    r.width = kWidth;
    r.height = kHeight;
    r.view = fs.front().spec.view;
    Diagnostics diags;
    auto probe = render_egl(r, 2, diags);
    if (!probe) return "EGL ES 2: " + format_diagnostics(diags);
    if (probe->gl_version.find("OpenGL ES 2.0") == std::string::npos) {
      return "the context is \"" + probe->gl_version + "\", not OpenGL ES 2.0";
    }
    auto gles2 = render_frames(r, specs(fs), ContextKind::EglGles2, diags);
    auto osmesa = render_frames(r, specs(fs), ContextKind::Osmesa, diags);
    if (!gles2 || !osmesa || gles2->size() != fs.size() || osmesa->size() != fs.size()) {
      return sweep.name + ": " + format_diagnostics(diags);
    }
    for (std::size_t i = 0; i < fs.size(); ++i) {
      std::string error;
      auto d = compare_images((*osmesa)[i], (*gles2)[i], 1, &error);
      if (!d || d->max_diff != 0) {
        failures += sweep.name + "-glsl100es GLES 2.0 vs OSMesa " + fs[i].label + ": " +
                    (d ? format_diff(*d) : error) + "\n";
      }
    }
  }
  return failures;
}

TEST(EquivalenceAcrossDeathTest, Glsl100esUnderARealGles2Context) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const std::string failure = check_glsl100es_under_gles2();
        if (!failure.empty()) std::fputs(failure.c_str(), stderr);
        std::_Exit(failure.empty() ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

// softpipe against llvmpipe: GALLIUM_DRIVER must be set before Mesa loads, so the CLI renders in
// a child process; small images, since softpipe interprets the shader.
TEST(EquivalenceAcross, SoftpipeMatchesLlvmpipe) {
  const sb::test::ScopedTempDir work("shaderbake_softpipe");
  const fs::path& dir = work.path();
  const std::string exe = SB_SHADERBAKE_EXE;
  for (const char* name : {"lite", "pro"}) {
    std::string scene_file = (kSourceDir / "variants" / (std::string(name) + ".json")).string();
    CompiledVariant v = compile(name, Target::Glsl330);
    std::string error;
    fs::path frag = dir / (std::string(name) + "-glsl330.frag"),
             vert = dir / (std::string(name) + "-glsl330.vert");
    ASSERT_TRUE(write_file_atomic(frag, v.fragment, &error)) << error;
    ASSERT_TRUE(write_file_atomic(vert, v.vertex, &error)) << error;
    // The renderer each child reports (GL_RENDERER) proves which driver drew.
    sb::test::CliFrame f{exe, "llvmpipe", frag, vert, scene_file, 32, 24, "front", 0.0};
    auto a = sb::test::render_with_driver(f, dir / (std::string(name) + "-llvmpipe.png"), &error);
    ASSERT_TRUE(a) << error;
    f.driver = "softpipe";
    auto b = sb::test::render_with_driver(f, dir / (std::string(name) + "-softpipe.png"), &error);
    ASSERT_TRUE(b) << error;
    ImageDiff worst;
    worst.psnr = 1e9;
    expect_equivalent(*a, *b, std::string(name) + "-glsl330 softpipe vs llvmpipe",
                      std::string(name) + "-glsl330-softpipe", &worst, kSoftpipeBound);
    std::printf(
        "EQUIVALENCE | %s | glsl330 softpipe vs llvmpipe (32x24, front) | PSNR %s | "
        "share > 1/255 %.4f%%\n",
        name, db(worst.psnr).c_str(), 100.0 * worst.share_over);
  }
}

}  // namespace
}  // namespace sb
