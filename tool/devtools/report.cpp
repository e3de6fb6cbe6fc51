#include "devtools/report.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/fsutil.h"
#include "devtools/cli_baseline.h"
#include "devtools/field_report.h"
#include "devtools/report_gpu.h"
#include "devtools/report_plan.h"
#include "devtools/report_writers.h"
#include "glsl/minify.h"
#include "pipeline/bake.h"
#include "pipeline/optimize.h"
#include "pipeline/pipeline.h"
#include "pipeline/spirv_compile.h"
#include "reference/reference.h"
#include "runtime/clock.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sbrt::Clock;
using sbrt::ms_since;

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n')) +
         (!s.empty() && s.back() != '\n' ? 1 : 0);
}

json samples_json(const Samples& s) {
  return {{"median", s.median},
          {"min", s.min},
          {"max", s.max},
          {"n", s.values.size()},
          {"samples", s.values}};
}

json diff_json(const ImageDiff& d) {
  json j = {{"rmse", d.rmse},
            {"max", d.max_diff},
            {"share_over", d.share_over},
            {"pixels_over", d.pixels_over},
            {"threshold", d.threshold}};
  j["psnr"] = std::isfinite(d.psnr) ? json(d.psnr) : json(nullptr);
  j["identical"] = !std::isfinite(d.psnr);
  return j;
}

// The equivalence tolerance of the compile tests: at most 0.1% of pixels over 1/255 and
// PSNR >= 50 dB against the raw master.
constexpr int kThreshold = 1;
constexpr double kMaxShareOver = 0.001;
constexpr double kMinPsnr = 50.0;

bool equivalent(const ImageDiff& d) {
  return d.share_over <= kMaxShareOver && (!std::isfinite(d.psnr) || d.psnr >= kMinPsnr);
}

class Progress {
 public:
  Progress(int total, bool on) : total_(total), on_(on), start_(Clock::now()) {}
  void step(int configs, const std::string& what) {
    done_ += configs;
    if (!on_) return;
    double elapsed = ms_since(start_) / 1000.0;
    double eta = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
    char line[256];
    std::snprintf(line, sizeof line, "[report] config %d of %d (%s), elapsed %.1f s, eta %.0f s\n",
                  done_, total_, what.c_str(), elapsed, eta);
    std::cerr << line << std::flush;
  }

 private:
  int total_ = 0, done_ = 0;
  bool on_ = true;
  Clock::time_point start_;
};

std::string file_stem(const std::string& id) {
  std::string s = id;
  std::replace(s.begin(), s.end(), '/', '-');
  return s;
}

bool write_png(const fs::path& path, const Image& image, Diagnostics& diags) {
  std::string error;
  if (write_png_atomic(path, image, &error)) return true;
  diags.error(SourceLoc{path.string()}, error);
  return false;
}

fs::path shader_dir(const ReportOptions& o) {
  return o.shader_dir.empty() ? default_shader_dir() : o.shader_dir;
}

// What a program gives the driver, and what producing it cost.
struct Built {
  std::string vertex, fragment;
  std::map<std::string, double> tool_ms;
  json extra = json::object();
  std::string walk;  // "flat" or "bvh": how the program finds hits (the raw master's for the CLI)
};

std::optional<Built> build_by_cli(const ProgramSpec& p, const BakedShader& baked,
                                  const fs::path& work, Diagnostics& diags) {
  CliBaselineRequest req{baked.vertex.str(), baked.fragment.str(), p.target, work};
  auto cli = run_cli_baseline(req, diags);
  if (!cli) return std::nullopt;
  Built b{cli->vertex, cli->fragment, cli->stage_ms, json::object(), baked.acceleration};
  b.extra["cli_valid"] = cli->valid;
  b.extra["cli_validation_error"] = cli->validation_error;
  json procs = json::array();
  for (const auto& run : cli->processes) {
    std::string cmd;
    for (const auto& a : run.argv)
      cmd += (cmd.empty() ? "" : " ") + fs::path(a).filename().string();
    procs.push_back({{"command", cmd}, {"wall_ms", run.wall_ms}, {"max_rss_kb", run.max_rss_kb}});
  }
  b.extra["processes"] = procs;
  return b;
}

std::optional<Built> build_program(const ProgramSpec& p, const BakedShader& baked, double bake_ms,
                                   const ReportOptions& o, const fs::path& work,
                                   Diagnostics& diags) {
  if (p.kind == ProgramKind::Raw) {
    Built b{baked.vertex.str(), baked.fragment.str(), {}, json::object(), baked.acceleration};
    b.tool_ms["bake"] = bake_ms;
    return b;
  }
  if (p.kind == ProgramKind::Cli) return build_by_cli(p, baked, work, diags);
  CompileOptions co;
  co.target = p.target;
  co.opt = p.opt;
  co.force_mediump = p.mediump;
  co.shader_dir = shader_dir(o);
  // Each program's tool time is its own: not a twin's spirv-opt result shared (optimize.h).
  forget_optimizer_results();
  std::optional<CompiledVariant> v;
  if (p.walk) {
    Scene forced = *p.scene;
    forced.acceleration.value = *p.walk;
    v = compile_variant(forced, co, diags);
  } else {
    v = compile_variant(*p.scene, co, diags);
  }
  if (!v) return std::nullopt;
  Built b{v->vertex, v->fragment, v->stage_ms, json::object(), v->baked.acceleration};
  // What the web's --minify makes of the shipped variant: its size only (MinifyRenderTest proves it
  // renders bit-identically).
  if (p.opt == kDefaultOptLevel && !p.mediump && !p.walk) {
    Diagnostics md;
    if (auto m = minify_glsl(b.fragment, p.id, md)) b.extra["minified_bytes"] = m->text.size();
  }
  return b;
}

int count_configurations(const Sweep& sweep) {
  int total = 0;
  for (const auto& p : sweep.programs) total += static_cast<int>(p.points.size());
  return total;
}

// The sweep's state: what it records, and where. `diags` takes only the fatal errors (an output
// that cannot be written); a configuration that fails is recorded with its error.
struct ReportRun {
  ReportRun(const ReportOptions& options, const Sweep& planned, fs::path scratch,
            Diagnostics& fatal)
      : o(options),
        sweep(planned),
        work(std::move(scratch)),
        machine(describe_machine()),
        progress(count_configurations(planned), options.progress),
        diags(fatal) {}

  const ReportOptions& o;
  const Sweep& sweep;
  fs::path work;  // the Khronos CLI's scratch files
  MachineInfo machine;
  Progress progress;
  Diagnostics& diags;
  json programs = json::array(), configs = json::array(), references = json::array();
  std::vector<GpuProgram> gpu_programs;  // what each program gave the driver, for ACO at the end
  ReportSummary summary;
};

// A scene's inputs to every program, and the raw master's results that the others are
// compared with.
struct SceneRun {
  const Scene& scene;
  const ScenePoints& sp;
  std::vector<Image> textures;
  std::vector<std::optional<Image>> reference;  // per frame point
  std::optional<BakedShader> baked;
  Diagnostics bake_diags;
  double bake_ms = 0;
  std::vector<std::optional<Image>> raw_images;  // per frame point
  std::vector<double> raw_frame;                 // median frame ms per frame point
  json raw_program;
};

// The float64 reference, once per frame point; the first one's image is written.
bool render_references(ReportRun& run, SceneRun& s) {
  for (std::size_t i = 0; i < s.sp.points.size(); ++i) {
    ReferenceRequest rr;
    rr.scene = &s.scene;
    rr.view = s.sp.points[i].view;
    rr.width = run.sweep.width;
    rr.height = run.sweep.height;
    rr.settings = s.sp.points[i].settings;
    rr.threads = std::max(1, run.machine.cores);
    Diagnostics rd;
    auto r = render_reference(rr, rd);
    json entry = {{"scene", s.scene.name}, {"point", s.sp.keys[i]}};
    if (r) {
      s.reference[i] = r->image;
      entry["ms"] = r->ms;
      entry["status"] = "ok";
    } else {
      entry["status"] = "failed";
      entry["error"] = format_diagnostics(rd);
    }
    run.references.push_back(entry);
    const fs::path png = run.o.output_dir / "img" / (s.scene.name + "-reference.png");
    if (i == 0 && s.reference[0] && !write_png(png, *s.reference[0], run.diags)) return false;
  }
  return true;
}

json program_json(const ProgramSpec& p) {
  json pj = {{"id", p.id}, {"label", p.label}, {"scene", p.scene->name}};
  pj["kind"] = program_kind_name(p.kind);
  pj["target"] = p.kind == ProgramKind::Raw ? "glsl450" : target_info(p.target).name;
  pj["opt"] = p.kind == ProgramKind::Raw ? "none" : std::string(opt_level_name(p.opt));
  if (p.kind == ProgramKind::Cli) pj["opt"] = "spirv-opt -O";
  pj["precision"] = p.mediump ? "mediump" : "highp";
  pj["walk_forced"] = p.walk.has_value();
  return pj;
}

// What building cost and gave; the fragment shader itself is written beside the report, for
// whoever wants to read what was measured.
bool record_build(ReportRun& run, const ProgramSpec& p, const Built& built, json& pj) {
  pj["tool_ms"] = built.tool_ms;
  double tool_total = 0;
  for (const auto& [stage, ms] : built.tool_ms) tool_total += ms;
  pj["tool_total_ms"] = tool_total;
  pj["fragment_bytes"] = built.fragment.size();
  pj["fragment_lines"] = count_lines(built.fragment);
  pj["vertex_bytes"] = built.vertex.size();
  pj["walk"] = built.walk;
  pj.update(built.extra);
  if (p.kind == ProgramKind::Raw) return true;
  const fs::path dir = run.o.output_dir / "shaders";
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::string error;
  if (!write_file_atomic(dir / (file_stem(p.id) + ".frag"), built.fragment, &error)) {
    run.diags.error(SourceLoc{dir.string()}, error);
    return false;
  }
  return true;
}

// The program's timings, and against the raw master of the same run where it rendered.
void record_measurement(SceneRun& s, const ProgramSpec& p, const Built& built,
                        const MeasureResult& m, json& pj) {
  pj["compile_link_ms"] = samples_json(m.compile_link_ms);
  pj["first_frame_ms"] = samples_json(m.first_frame_ms);
  pj["uninitialized_warnings"] = m.driver_log.find("used uninitialized") != std::string::npos;
  if (p.kind == ProgramKind::Raw) s.raw_program = pj;
  if (!s.raw_program.contains("first_frame_ms") || p.kind == ProgramKind::Raw) return;
  const json& raw = s.raw_program;
  pj["first_frame_ratio"] = m.first_frame_ms.median / raw["first_frame_ms"]["median"].get<double>();
  pj["compile_link_ratio"] =
      m.compile_link_ms.median / raw["compile_link_ms"]["median"].get<double>();
  pj["size_ratio"] =
      static_cast<double>(built.fragment.size()) / raw["fragment_bytes"].get<double>();
}

// A frame point's image against the float64 reference and, but for the raw master itself,
// against the raw master's image at the same point.
void compare_point(SceneRun& s, const ProgramSpec& p, std::size_t i, const PointMeasurement& pm,
                   json& cj) {
  std::string error;
  if (s.reference[i]) {
    auto d = compare_images(*s.reference[i], pm.image, kThreshold, &error);
    if (d) cj["vs_reference"] = diff_json(*d);
  }
  if (p.kind == ProgramKind::Raw) {
    s.raw_images[i] = pm.image;
    s.raw_frame[i] = pm.frame_ms.median;
  } else if (s.raw_images[i]) {
    auto d = compare_images(*s.raw_images[i], pm.image, kThreshold, &error);
    if (d) {
      cj["vs_raw"] = diff_json(*d);
      cj["equivalent_to_raw"] = equivalent(*d);
    }
    cj["frame_ratio"] = pm.frame_ms.median / s.raw_frame[i];
  }
}

// The program's thumbnail (its first point) and its difference from what it is compared with.
bool write_point_images(ReportRun& run, const SceneRun& s, const ProgramSpec& p, std::size_t i,
                        const PointMeasurement& pm, json& cj) {
  const fs::path img = run.o.output_dir / "img";
  std::string thumb = file_stem(p.id) + ".png";
  cj["image"] = "img/" + thumb;
  if (!write_png(img / thumb, pm.image, run.diags)) return false;
  const bool raw = p.kind == ProgramKind::Raw;
  const std::optional<Image>& base = raw ? s.reference[i] : s.raw_images[i];
  if (!base) return true;
  std::string diff = file_stem(p.id) + (raw ? "-diff-ref.png" : "-diff-raw.png");
  cj["diff_image"] = "img/" + diff;
  return write_png(img / diff, diff_image(*base, pm.image), run.diags);
}

// One configuration per frame point the program draws.
bool record_configs(ReportRun& run, SceneRun& s, const ProgramSpec& p,
                    const std::optional<MeasureResult>& m, const json& pj) {
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    std::size_t i = p.points[k];
    ++run.summary.configurations;
    json cj = {{"id", p.id + " " + s.sp.keys[i]},
               {"program", p.id},
               {"scene", s.scene.name},
               {"view", s.sp.points[i].view.name},
               {"settings", s.sp.points[i].settings},
               {"point", s.sp.keys[i]},
               {"named_view", static_cast<bool>(s.sp.is_view[i])}};
    if (!m) {
      cj["status"] = "failed";
      cj["error"] = pj["error"];
      run.configs.push_back(cj);
      continue;
    }
    const PointMeasurement& pm = m->points[k];
    cj["status"] = "ok";
    cj["frame_ms"] = samples_json(pm.frame_ms);
    compare_point(s, p, i, pm, cj);
    if (k == 0 && !write_point_images(run, s, p, i, pm, cj)) return false;
    run.configs.push_back(cj);
  }
  return true;
}

std::optional<MeasureResult> measure_built(const ReportRun& run, const SceneRun& s,
                                           const ProgramSpec& p, const Built& built,
                                           Diagnostics& diags) {
  MeasureRequest mr;
  mr.scene = &s.scene;
  mr.vertex = built.vertex;
  mr.fragment = built.fragment;
  mr.textures = &s.textures;
  mr.width = run.sweep.width;
  mr.height = run.sweep.height;
  for (std::size_t i : p.points) mr.points.push_back(s.sp.points[i]);
  mr.first_frame_reps = run.o.first_frame_reps;
  mr.frames = run.o.frames;
  return measure_program(mr, diags);
}

// Builds, measures and records one program; false only when an output cannot be written.
bool run_program(ReportRun& run, SceneRun& s, const ProgramSpec& p) {
  ++run.summary.programs;
  json pj = program_json(p);
  Diagnostics pd;
  std::optional<Built> built;
  if (s.baked)
    built = build_program(p, *s.baked, s.bake_ms, run.o, run.work, pd);
  else
    pd.append(s.bake_diags);
  std::optional<MeasureResult> m;
  if (built) {
    m = measure_built(run, s, p, *built, pd);
    if (!record_build(run, p, *built, pj)) return false;
    run.gpu_programs.push_back({p.id, built->vertex, built->fragment});
  }
  pj["status"] = m ? "ok" : "failed";
  if (m) {
    record_measurement(s, p, *built, *m, pj);
  } else {
    pj["error"] = format_diagnostics(pd);
    ++run.summary.failed;
  }
  if (!record_configs(run, s, p, m, pj)) return false;
  run.programs.push_back(pj);
  run.progress.step(static_cast<int>(p.points.size()),
                    std::string(pj["status"] == "ok" ? "" : "FAILED ") + p.id);
  return true;
}

bool run_scene(ReportRun& run, const Scene& scene) {
  const ScenePoints& sp = run.sweep.points.at(&scene);
  SceneRun s{scene, sp, generate_scene_textures(scene), {}, {}, {}, 0, {}, {}, {}};
  s.reference.resize(sp.points.size());
  s.raw_images.resize(sp.points.size());
  s.raw_frame.assign(sp.points.size(), 0.0);
  if (!render_references(run, s)) return false;
  auto bake_start = Clock::now();
  s.baked = bake_scene(scene, BakeOptions{shader_dir(run.o)}, s.bake_diags);
  s.bake_ms = ms_since(bake_start);
  for (const ProgramSpec& p : run.sweep.programs) {
    if (p.scene == &scene && !run_program(run, s, p)) return false;
  }
  return true;
}

json report_document(const ReportRun& run) {
  const ReportOptions& o = run.o;
  const char* cache = std::getenv("MESA_SHADER_CACHE_DISABLE");
  json doc;
  doc["schema"] = "shaderbake-report/1";
  doc["sweep"] = o.sweep == SweepSize::Full ? "full" : "quick";
  doc["size"] = {run.sweep.width, run.sweep.height};
  doc["method"] = {
      {"frames", o.frames},
      {"warmup_frames", 2},
      {"first_frame_reps", o.first_frame_reps},
      {"shader_cache_disabled", std::string(cache ? cache : "")},
      {"first_frame", "compile + link + texture upload + first draw + glFinish, fresh program"},
      {"frame", "one draw + glFinish after warm-up, same program"},
      {"gpu",
       "ACO (RADV null device) statistics of the fragment stage per family: static "
       "estimates of the Vulkan SPIR-V of the same GLSL (glslang, relaxed Vulkan rules), "
       "not measured frames; create_ms with the shader cache off"},
      {"gpu_families", o.gpu_families}};
  doc["tolerance"] = {
      {"threshold", kThreshold}, {"max_share_over", kMaxShareOver}, {"min_psnr", kMinPsnr}};
  const MachineInfo& m = run.machine;
  doc["machine"] = {{"cpu", m.cpu},
                    {"cores", m.cores},
                    {"gl_vendor", m.gl_vendor},
                    {"gl_renderer", m.gl_renderer},
                    {"gl_version", m.gl_version},
                    {"mesa_version", m.mesa_version},
                    {"gpu", m.gpu}};
  doc["references"] = run.references;
  doc["programs"] = run.programs;
  doc["configurations"] = run.configs;
  doc["wall_s"] = run.summary.wall_s;
  add_report_conclusions(doc);
  return doc;
}

bool write_report_files(const fs::path& dir, const json& doc, Diagnostics& diags) {
  std::string error;
  const std::pair<const char*, std::string> files[] = {{"results.json", doc.dump(2) + "\n"},
                                                       {"report.md", report_markdown(doc)},
                                                       {"index.html", report_html(doc)}};
  for (const auto& [name, text] : files) {
    if (!write_file_atomic(dir / name, text, &error)) {
      diags.error(SourceLoc{(dir / name).string()}, error);
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<ReportSummary> run_report(const ReportOptions& o, Diagnostics& diags) {
  auto start = Clock::now();
  std::optional<json> field;
  if (!o.field.empty() && !(field = merge_field_records(o.field, diags))) return std::nullopt;
  if (o.field_only) {
    std::error_code ec;
    fs::create_directories(o.output_dir, ec);
    if (!write_report_files(o.output_dir, json{{"field", *field}}, diags)) return std::nullopt;
    return ReportSummary{0, 0, 0, ms_since(start) / 1000.0};
  }
  auto sweep = plan_sweep(o, diags);
  if (!sweep) return std::nullopt;
  std::error_code ec;
  fs::create_directories(o.output_dir / "img", ec);
  if (ec || !fs::is_directory(o.output_dir / "img")) {
    diags.error(SourceLoc{o.output_dir.string()},
                "cannot create output directory: " + ec.message());
    return std::nullopt;
  }
  const fs::path work = o.output_dir / (".work-" + std::to_string(::getpid()));
  initialize_glslang();
  ReportRun run(o, *sweep, work, diags);
  for (const auto& scene : sweep->scenes) {
    if (!run_scene(run, *scene)) return std::nullopt;
  }
  fs::remove_all(work, ec);
  // One device per family for every program (tool/gpu), after the llvmpipe timings.
  add_gpu_statistics(run.gpu_programs, o.gpu_families, run.programs);
  run.summary.wall_s = ms_since(start) / 1000.0;
  json doc = report_document(run);
  if (field) doc["field"] = *field;
  if (!write_report_files(o.output_dir, doc, diags)) return std::nullopt;
  return run.summary;
}

}  // namespace sb
