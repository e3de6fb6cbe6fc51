#include "gensuite/check.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <regex>

#include "core/fsutil.h"
#include "pipeline/bake.h"
#include "pipeline/optimize.h"
#include "pipeline/pipeline.h"
#include "pipeline/target.h"
#include "reference/reference.h"
#include "support/cli_render.h"
#include "support/temp_dir.h"

namespace sb::gen {
namespace {

SourceText text(const std::string& s) {
  SourceText t;
  t.lines.push_back({s, {}});
  return t;
}

// The master with `precise` on every local variable declaration (GLSL 4.00+), which forbids
// the driver to fuse or reorder the arithmetic that computes them.
SourceText with_precise(const SourceText& master) {
  static const std::regex kDecl(
      R"(^(\s*)((?:float|vec2|vec3|vec4|mat3|mat4) [A-Za-z_0-9]+(?: *, *[A-Za-z_0-9]+)* *[=;]))");
  SourceText out = master;
  bool in_struct = false;  // members take no qualifiers
  for (SourceLine& line : out.lines) {
    if (line.text.rfind("struct ", 0) == 0) in_struct = true;
    if (!in_struct) line.text = std::regex_replace(line.text, kDecl, "$1precise $2");
    if (line.text.find("};") != std::string::npos) in_struct = false;
  }
  return out;
}

bool moves(const Scene& scene) {
  return std::any_of(scene.objects.begin(), scene.objects.end(),
                     [](const Object& o) { return o.motion.type != MotionType::None; });
}

struct Renderer {
  const Scene& scene;
  const CheckOptions& options;
  const std::vector<FrameSpec>& frames;
  std::string* error;

  // `data`: the bake's data texture, where its geometry is one.
  std::vector<Image> render(const SourceText& vertex, const SourceText& fragment,
                            ContextKind context, const std::string& what,
                            const DataTexture* data = nullptr) const {
    RenderRequest r;
    r.scene = &scene;
    r.data = data;
    r.vertex = vertex;
    r.fragment = fragment;
    r.width = options.width;
    r.height = options.height;
    Diagnostics diags;
    auto images = render_frames(r, frames, context, diags);
    if (!images) {
      if (error->empty()) *error = what + ": " + format_diagnostics(diags);
      return {};
    }
    return *images;
  }
};

// The frames (views and times; not the live-setting overrides) rendered by softpipe through the
// CLI, one child process per frame (unit/cli_render.h).
std::vector<Image> render_softpipe(const CheckOptions& options, const std::string& vertex,
                                   const std::string& fragment,
                                   const std::vector<FrameSpec>& frames, std::string* error) {
  namespace fs = std::filesystem;
  const fs::path dir = sb::test::fresh_temp_dir("shaderbake_softpipe");
  if (dir.empty()) {
    *error = "softpipe: no temporary folder";
    return {};
  }
  sb::test::CliFrame f;
  f.cli = options.softpipe_cli;
  f.driver = "softpipe";
  f.fragment = dir / "v.frag";
  f.vertex = dir / "v.vert";
  f.scene = dir / "scene.json";
  f.width = options.width;
  f.height = options.height;
  std::vector<Image> out;
  bool written = write_file_atomic(f.scene, options.scene_text, error) &&
                 write_file_atomic(f.vertex, vertex, error) &&
                 write_file_atomic(f.fragment, fragment, error);
  for (std::size_t i = 0; written && i < frames.size() && error->empty(); ++i) {
    f.view = frames[i].view.name;
    f.time = frames[i].time;
    auto image = sb::test::render_with_driver(f, dir / ("f" + std::to_string(i) + ".png"), error);
    if (image) out.push_back(*image);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (!error->empty()) out.clear();
  return out;
}

}  // namespace

std::vector<FrameSpec> scene_frames(const Scene& scene, std::vector<std::string>* labels) {
  std::vector<FrameSpec> out;
  std::vector<const CameraView*> views = {&scene.camera};
  for (const CameraView& v : scene.views) {
    if (views.size() < 3) views.push_back(&v);
  }
  std::vector<double> times = {0.0};
  if (moves(scene)) times.push_back(1.7);
  for (const CameraView* v : views) {
    for (double t : times) {
      FrameSpec f;
      f.view = *v;
      f.time = t;
      out.push_back(f);
      labels->push_back("view " + (v->name.empty() ? std::string("camera") : v->name) +
                        " t=" + (t == 0.0 ? "0" : "1.7"));
    }
  }
  // Each live setting at another value than the scene's, on the first view.
  const Settings& s = scene.settings;
  std::vector<std::pair<std::string, int>> other;
  const int deepest = s.max_depth_limit;
  if (s.max_depth.live) other.push_back({"cfg_depth", s.max_depth.value == deepest ? 1 : deepest});
  if (s.shadows.live) other.push_back({"cfg_shadows", s.shadows.value ? 0 : 1});
  if (s.glow.live) other.push_back({"cfg_glow", s.glow.value ? 0 : 1});
  if (s.normal_maps.live) other.push_back({"cfg_normal_maps", s.normal_maps.value ? 0 : 1});
  if (s.color_mode.live) {
    other.push_back({"cfg_color_mode", (static_cast<int>(s.color_mode.value) + 1) % 5});
  }
  for (const auto& [name, value] : other) {
    FrameSpec f;
    f.view = scene.camera;
    f.settings[name] = value;
    out.push_back(f);
    labels->push_back("view camera t=0 " + name + "=" + std::to_string(value));
  }
  return out;
}

namespace {

struct Job {
  Target target;
  OptLevel opt;
};

// One scene's checks: the raw master rendered once, then every other shape of the same code
// compared with it (or with its own bake), each comparison recorded in the report.
class SceneCheck {
 public:
  SceneCheck(const Scene& scene, const CheckOptions& options)
      : scene_(scene),
        options_(options),
        frames_(scene_frames(scene, &labels_)),
        renderer_{scene, options, frames_, &report_.error} {
    report_.frames = static_cast<int>(frames_.size());
  }

  SceneReport run();

 private:
  bool wanted(const std::string& what) const {
    return options_.only.empty() || options_.only == what;
  }
  void compare(const std::vector<Image>& expected, const std::vector<Image>& actual,
               const std::string& what, Owed owed);
  void compare_shapes(const BakedShader& other, const std::string& what);
  bool compare_rebaked(const std::string& what, const std::function<void(Scene&)>& change);
  bool check_rebakes();
  std::vector<Job> jobs() const;
  bool check_job(const Job& job);
  bool check_softpipe();
  void check_reference();

  const Scene& scene_;
  const CheckOptions& options_;
  std::vector<std::string> labels_;
  std::vector<FrameSpec> frames_;
  SceneReport report_;
  Renderer renderer_;
  Diagnostics diags_;
  std::optional<BakedShader> raw_;
  std::vector<Image> master_, master_precise_;
  std::pair<std::string, std::string> glsl330_;  // the default level's vertex and fragment text
  std::vector<Image> glsl330_images_;
};

void SceneCheck::compare(const std::vector<Image>& expected, const std::vector<Image>& actual,
                         const std::string& what, Owed owed) {
  for (std::size_t i = 0; i < expected.size() && i < actual.size(); ++i) {
    std::string error;
    auto d = compare_images(expected[i], actual[i], 2, &error);
    Comparison c;
    c.what = what;
    c.frame = labels_[i];
    c.owed = owed;
    if (!d) {
      report_.error = what + ": " + error;
      return;
    }
    c.diff = *d;
    if (!within_bound(c)) {
      c.expected = expected[i];
      c.actual = actual[i];
    }
    report_.comparisons.push_back(std::move(c));
  }
}

// The same scene through different code: the driver's freedom to fuse a * b + c into one
// fma where the text allows it (every GLSL without `precise`; llvmpipe fuses a product that
// has one use) makes two shapes of the same arithmetic round an ulp apart. With `precise` on
// every local of the #version 450 masters that freedom is gone, and the two must agree bit
// for bit: that is owed. Without it, the difference is bounded (within_bound, DriverShape).
void SceneCheck::compare_shapes(const BakedShader& other, const std::string& what) {
  compare(master_,
          renderer_.render(other.vertex, other.fragment, ContextKind::Osmesa, what, &other.data),
          what, Owed::DriverShape);
  if (master_precise_.empty()) {
    master_precise_ = renderer_.render(raw_->vertex, with_precise(raw_->fragment),
                                       ContextKind::Osmesa, "raw master (precise)", &raw_->data);
  }
  compare(master_precise_,
          renderer_.render(other.vertex, with_precise(other.fragment), ContextKind::Osmesa,
                           what + " (precise)", &other.data),
          what + ", precise", Owed::Identical);
}

// The same scene baked another way: another shape of the same code (compare_shapes).
bool SceneCheck::compare_rebaked(const std::string& what,
                                 const std::function<void(Scene&)>& change) {
  Scene other = scene_;
  change(other);
  auto baked = bake_scene(other, BakeOptions{options_.shader_dir}, diags_);
  if (!baked) {
    report_.error = "bake (" + what + "): " + format_diagnostics(diags_);
    return false;
  }
  compare_shapes(*baked, what);
  return true;
}

bool SceneCheck::check_rebakes() {
  // The hierarchy against the flat loops: the same scene baked with "acceleration": "none".
  if (raw_->acceleration == "bvh" && wanted("bvh vs flat (raw)") &&
      !compare_rebaked("bvh vs flat (raw)",
                       [](Scene& s) { s.acceleration.value = Acceleration::None; })) {
    return false;
  }
  // The tables in a data texture against in the code (both walk the hierarchy): the same
  // float32 values, read through texture() instead of from constants. Another shape of the
  // same code: a driver may fold and fuse a flat loop's constants (the planes', the tori's)
  // where a texture read leaves values unknown, so it is held to the shape bound, and owes
  // the same pixels with `precise`.
  return !(raw_->acceleration == "bvh" && raw_->data.empty() && wanted("texture vs code (raw)") &&
           !compare_rebaked("texture vs code (raw)",
                            [](Scene& s) { s.geometry.value = Geometry::Texture; }));
}

std::vector<Job> SceneCheck::jobs() const {
  std::vector<Job> jobs;
  for (Target t : all_targets()) jobs.push_back({t, kDefaultOptLevel});
  if (options_.opt_levels) {
    for (OptLevel level : all_opt_levels()) {
      if (level != kDefaultOptLevel) jobs.push_back({Target::Glsl330, level});
    }
    // GLSL ES 1.00 where its loops are unrolled.
    jobs.push_back({Target::Glsl100es, OptLevel::Speed});
  }
  return jobs;
}

// One target at one level against its bake; false when the scene's checks stop here.
bool SceneCheck::check_job(const Job& job) {
  CompileOptions co;
  co.target = job.target;
  co.opt = job.opt;
  co.shader_dir = options_.shader_dir;
  co.validation.driver = false;  // the renders below compile it with Mesa
  std::string name = std::string(target_info(job.target).name);
  if (job.opt != kDefaultOptLevel) name += " --opt " + std::string(opt_level_name(job.opt));
  bool egl = options_.egl && target_info(job.target).es && job.opt == kDefaultOptLevel;
  // The target's own bake: GLSL ES 1.00 writes the tables as functions (bake.h), which is
  // another shape of the same master.
  BakeOptions bo = bake_options(co);
  bool own_bake = bo.table_functions || bo.mediump;
  std::string what = name + " vs its bake (OSMesa)";
  std::string bake_what = name + "'s bake vs raw";
  if (!wanted(what) && !(egl && wanted(name + " EGL GLES vs OSMesa")) &&
      !(own_bake && (wanted(bake_what) || wanted(bake_what + ", precise")))) {
    return true;
  }
  auto v = compile_variant(scene_, co, diags_);
  if (!v) {
    report_.error = "compile " + name + ": " + format_diagnostics(diags_);
    return false;
  }
  std::vector<Image> baked = master_;
  if (own_bake) {
    if (job.opt == kDefaultOptLevel) compare_shapes(v->baked, bake_what);
    baked = renderer_.render(v->baked.vertex, v->baked.fragment, ContextKind::Osmesa,
                             name + "'s bake", &v->baked.data);
  }
  std::vector<Image> images = renderer_.render(text(v->vertex), text(v->fragment),
                                               ContextKind::Osmesa, name, &v->baked.data);
  if (images.empty()) return false;
  // GLSL ES 1.00's pipeline unrolls loops (no dynamic indexing) at the levels whose passes
  // rewrite them: another shape of the code, which the driver may round differently (seed
  // 101: one pixel, 1/255). Everything else keeps the master's loops and owes identity.
  compare(baked, images, what,
          unrolls_loops(job.target, job.opt) ? Owed::DriverShape : Owed::Identical);
  if (job.target == Target::Glsl330 && job.opt == kDefaultOptLevel) {
    glsl330_ = {v->vertex, v->fragment};
    glsl330_images_ = images;
  }
  if (!egl) return true;
  std::vector<Image> on_egl = renderer_.render(
      text(v->vertex), text(v->fragment), ContextKind::EglGles3, name + " (EGL)", &v->baked.data);
  if (on_egl.empty()) return false;
  compare(images, on_egl, name + " EGL GLES vs OSMesa", Owed::Identical);
  return true;
}

bool SceneCheck::check_softpipe() {
  const std::string softpipe_what = "glsl330 softpipe vs llvmpipe";
  if (options_.softpipe_cli.empty() || glsl330_images_.empty() || !wanted(softpipe_what)) {
    return true;
  }
  std::vector<FrameSpec> plain;  // views and times: the CLI renders a shader file's defaults
  std::vector<Image> llvmpipe;
  std::vector<std::string> plain_labels;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (!frames_[i].settings.empty()) continue;
    plain.push_back(frames_[i]);
    llvmpipe.push_back(glsl330_images_[i]);
    plain_labels.push_back(labels_[i]);
  }
  std::vector<Image> softpipe =
      render_softpipe(options_, glsl330_.first, glsl330_.second, plain, &report_.error);
  if (softpipe.empty()) return false;
  std::swap(labels_, plain_labels);  // compare() labels frames by index
  compare(llvmpipe, softpipe, softpipe_what, Owed::OtherDriver);
  std::swap(labels_, plain_labels);
  return true;
}

void SceneCheck::check_reference() {
  if (!options_.reference || !wanted("raw vs float64")) return;
  std::vector<Image> ref;
  for (const FrameSpec& f : frames_) {
    ReferenceRequest r;
    r.scene = &scene_;
    r.view = f.view;
    r.width = options_.width;
    r.height = options_.height;
    r.time = f.time;
    r.settings = f.settings;
    auto result = render_reference(r, diags_);
    if (!result) {
      report_.error = "reference: " + format_diagnostics(diags_);
      return;
    }
    ref.push_back(result->image);
  }
  compare(ref, master_, "raw vs float64", Owed::Measured);
}

SceneReport SceneCheck::run() {
  raw_ = bake_scene(scene_, BakeOptions{options_.shader_dir}, diags_);
  if (!raw_) {
    report_.error = "bake: " + format_diagnostics(diags_);
    return report_;
  }
  report_.acceleration = raw_->acceleration;
  master_ = renderer_.render(raw_->vertex, raw_->fragment, ContextKind::Osmesa, "raw master",
                             &raw_->data);
  if (master_.empty() || !check_rebakes()) return report_;
  for (const Job& job : jobs()) {
    if (!check_job(job)) return report_;
  }
  if (check_softpipe()) check_reference();
  return report_;
}

}  // namespace

SceneReport check_scene(const Scene& scene, const CheckOptions& options) {
  return SceneCheck(scene, options).run();
}

// softpipe against llvmpipe: the share of a frame's pixels over 2/255 allowed, above the worst
// seen, nested glass where float64 disagrees with llvmpipe too (bench/results/gensuite.md).
constexpr double kSoftpipeShare = 0.15;

bool within_bound(const Comparison& c) {
  switch (c.owed) {
    case Owed::Identical:
      return c.diff.max_diff == 0;
    case Owed::DriverShape:
      // Another shape of the same arithmetic on the same driver: a last-bit difference that
      // a reflection or refraction can carry further: a few pixels far off where a ray changes
      // course, or many a step or three off where the ulp is large (bench/results/gensuite.md,
      // docs/fidelity.md). So at most 2% of pixels over 2/255, or none over 4/255.
      return c.diff.share_over <= 0.02 || c.diff.max_diff <= 4;
    case Owed::OtherDriver:
      // softpipe against llvmpipe, glsl330: another rasteriser and shader compiler. Measured
      // by bench/gensuite.sh with --softpipe, stated in docs/fidelity.md.
      return c.diff.share_over <= kSoftpipeShare;
    case Owed::Measured:
      return true;
  }
  return true;
}

std::string write_failure_images(const Comparison& c, const std::filesystem::path& dir,
                                 const std::string& stem) {
  std::string out;
  if (c.expected.width == 0) return out;
  std::string error;
  auto put = [&](const std::string& suffix, const Image& image) {
    std::filesystem::path p = dir / (stem + "-" + suffix + ".png");
    if (write_png_atomic(p, image, &error)) out += "  " + p.string() + "\n";
  };
  put("expected", c.expected);
  put("actual", c.actual);
  put("diff", diff_image(c.expected, c.actual));
  return out;
}

}  // namespace sb::gen
