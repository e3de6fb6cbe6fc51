// Render equivalence: optimisation changes nothing you can see. For lite and pro, every target,
// four named views and the settings sweep (shadows on/off x depth 1/8), the optimised variant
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

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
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

constexpr int kWidth = 64;
constexpr int kHeight = 48;
const fs::path kSourceDir = SB_SOURCE_DIR;

struct SceneSweep {
  std::string name;
  std::vector<std::string> views;
};

const SceneSweep kSweeps[] = {
    {"lite", {"front", "mirror", "gold", "top"}},
    {"pro", {"front", "mirror", "cube", "field"}},
};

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
    for (int shadows : {1, 0}) {
      for (int depth : {1, s.settings.max_depth_limit}) {
        Frame f;
        f.label = view + " shadows=" + std::to_string(shadows) + " depth=" + std::to_string(depth);
        f.spec.view = *v;
        f.spec.settings = {{"cfg_shadows", shadows}, {"cfg_depth", depth}};
        out.push_back(f);
      }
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

// One fresh folder per test process (mkdtemp), so that clones and parallel runs never share it.
fs::path failure_dir() {
  static const fs::path dir = sb::test::fresh_temp_dir("shaderbake_equivalence");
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
      for (std::size_t k = 0; k < 4; ++k) lo = std::min(lo, values[v * 4 + k]);
      std::printf("REFERENCE | %s | %s | view %s | worst PSNR vs float64 over 4 settings %.1f dB\n",
                  sweep.name.c_str(), who.c_str(), sweep.views[v].c_str(), lo);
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

// softpipe against llvmpipe: GALLIUM_DRIVER must be set before Mesa loads, so the CLI renders in
// a child process; small images, since softpipe interprets the shader.
TEST(EquivalenceAcross, SoftpipeMatchesLlvmpipe) {
  fs::path dir = failure_dir();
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
