#include "devtools/report.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/fsutil.h"
#include "devtools/cli_baseline.h"
#include "devtools/report_writers.h"
#include "pipeline/build.h"
#include "pipeline/pipeline.h"
#include "pipeline/spirv_compile.h"
#include "reference/reference.h"
#include "render/render.h"
#include "runtime/clock.h"
#include "runtime/frame.h"
#include "runtime/gl_program.h"
#include "runtime/hosts/osmesa_host.h"
#include "scene/textures.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sbrt::Clock;
using sbrt::ms_since;

sbrt::FrameState frame_state(const Scene& scene, const FramePoint& p, int w, int h, double time) {
  sbrt::FrameState s;
  s.camera = sbrt::camera_look_at(glm::vec3(p.view.position), glm::vec3(p.view.target),
                                  static_cast<float>(p.view.fov_y_deg));
  s.aspect = static_cast<float>(w) / static_cast<float>(h);
  s.time = static_cast<float>(time);
  s.settings = scene_setting_values(scene);
  for (const auto& [name, value] : p.settings) s.settings[name] = value;
  return s;
}

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n')) +
         (!s.empty() && s.back() != '\n' ? 1 : 0);
}

}  // namespace

Samples make_samples(std::vector<double> values) {
  Samples s;
  s.values = values;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.min = values.front();
  s.max = values.back();
  return s;
}

std::vector<Image> generate_scene_textures(const Scene& scene) {
  std::vector<Image> images;
  for (const auto& t : scene.textures) {
    auto kind = texture_kind_from_name(t.generator);
    images.push_back(kind ? generate_texture(*kind, t.width, t.height) : Image{});
  }
  return images;
}

std::optional<MeasureResult> measure_program(const MeasureRequest& r, Diagnostics& diags) {
  if (r.points.empty() || !r.scene || !r.textures) {
    diags.error({}, "measure_program: no scene, textures or frame points");
    return std::nullopt;
  }
  std::string error;
  sbrt::OsmesaOptions options;
  options.width = r.width;
  options.height = r.height;
  auto host = sbrt::OsmesaHost::create(options, &error);
  if (!host) {
    diags.error({}, "OSMesa: " + error);
    return std::nullopt;
  }
  const sbrt::GlApi& gl = host->gl();
  MeasureResult out;
  out.gl_version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  out.gl_renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  std::vector<sbrt::TextureUpload> uploads;
  for (std::size_t i = 0; i < r.scene->textures.size() && i < r.textures->size(); ++i) {
    const Image& im = (*r.textures)[i];
    uploads.push_back({"t_" + r.scene->textures[i].name, im.width, im.height, im.rgba.data()});
  }
  sbrt::FullscreenQuad quad;
  if (!quad.create(gl, &error)) {
    diags.error({}, error);
    return std::nullopt;
  }
  unsigned program = 0;
  std::vector<unsigned> textures;
  auto release = [&] {
    if (program) gl.DeleteProgram(program);
    sbrt::delete_textures(gl, textures);
    program = 0;
    textures.clear();
  };
  std::vector<double> compile_link, first_frame;
  gl.Viewport(0, 0, r.width, r.height);
  for (int rep = 0; rep < std::max(1, r.first_frame_reps); ++rep) {
    release();
    auto start = Clock::now();
    auto compiled = sbrt::compile_program(gl, r.vertex, r.fragment,
                                          {{"a_pos", sbrt::FullscreenQuad::kPositionLocation}});
    compile_link.push_back(ms_since(start));
    out.driver_log = compiled.log;
    if (!compiled.ok) {
      diags.error({}, "the driver rejected the shader:\n" + compiled.log);
      quad.destroy(gl);
      return std::nullopt;
    }
    program = compiled.program;
    textures = sbrt::upload_textures(gl, program, uploads);
    gl.UseProgram(program);
    sbrt::apply_frame(gl, program, frame_state(*r.scene, r.points[0], r.width, r.height, r.time));
    quad.draw(gl);
    gl.Finish();
    first_frame.push_back(ms_since(start));
  }
  out.compile_link_ms = make_samples(compile_link);
  out.first_frame_ms = make_samples(first_frame);
  for (const FramePoint& p : r.points) {
    sbrt::apply_frame(gl, program, frame_state(*r.scene, p, r.width, r.height, r.time));
    for (int i = 0; i < r.warmup_frames; ++i) {
      quad.draw(gl);
      gl.Finish();
    }
    std::vector<double> times;
    for (int i = 0; i < std::max(1, r.frames); ++i) {
      auto t = Clock::now();
      quad.draw(gl);
      gl.Finish();
      times.push_back(ms_since(t));
    }
    PointMeasurement m;
    m.frame_ms = make_samples(times);
    m.image.width = r.width;
    m.image.height = r.height;
    m.image.rgba = host->read_rgba();
    out.points.push_back(std::move(m));
  }
  release();
  quad.destroy(gl);
  return out;
}

MachineInfo describe_machine() {
  MachineInfo m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0 && m.cpu.empty()) {
      auto colon = line.find(':');
      if (colon != std::string::npos) m.cpu = line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  m.cores = static_cast<int>(std::thread::hardware_concurrency());
  std::string error;
  sbrt::OsmesaOptions options;
  if (auto host = sbrt::OsmesaHost::create(options, &error)) {
    const sbrt::GlApi& gl = host->gl();
    m.gl_vendor = reinterpret_cast<const char*>(gl.GetString(GL_VENDOR));
    m.gl_renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    m.gl_version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    auto mesa = m.gl_version.find("Mesa ");
    if (mesa != std::string::npos) m.mesa_version = m.gl_version.substr(mesa + 5);
  }
  // A GPU is only named when the machine has one; every figure here is llvmpipe either way.
  bool nvidia = fs::exists("/dev/nvidia0");
  bool dri = false;
  std::error_code ec;
  if (fs::is_directory("/dev/dri", ec)) {
    for (const auto& e : fs::directory_iterator("/dev/dri", ec)) {
      dri = dri || e.path().filename().string().rfind("renderD", 0) == 0;
    }
  }
  if (nvidia || dri) {
    m.gpu = std::string("present (") + (nvidia ? "/dev/nvidia0" : "/dev/dri/renderD*") +
            ") but not measured: every figure is OSMesa llvmpipe";
  } else {
    m.gpu = "not available: no GPU device in this session; every figure is OSMesa llvmpipe (CPU)";
  }
  return m;
}

namespace {

enum class ProgramKind { Raw, Shaderbake, Cli };

struct ProgramSpec {
  const Scene* scene = nullptr;
  ProgramKind kind = ProgramKind::Raw;
  Target target = Target::Glsl330;
  OptLevel opt = OptLevel::Speed;
  bool mediump = false;
  std::string id;                   // "pro/glsl330-speed"
  std::string label;                // "330 speed", for plots
  std::vector<std::size_t> points;  // indices into the scene's frame points
};

std::string short_target(Target t) {
  std::string n = target_info(t).name;
  return n.substr(4);  // "glsl330" -> "330"
}

// The frame points of a scene: the settings grid at the main view (the headline one first),
// then, in the full sweep, every other named view at the headline settings.
struct ScenePoints {
  std::vector<FramePoint> points;
  std::vector<std::string> keys;  // "front d4 sh1"
  std::vector<bool> is_view;      // the extra named-view points
};

ScenePoints scene_points(const Scene& scene, SweepSize sweep) {
  ScenePoints sp;
  const CameraView* front = scene.find_view("front");
  CameraView main = front ? *front : scene.camera;
  if (main.name.empty()) main.name = "camera";
  std::vector<std::pair<int, int>> grid = {{4, 1}};
  if (sweep == SweepSize::Full) {
    grid.clear();
    for (int shadows : {1, 0}) {
      for (int depth : {4, 1, 2, 8}) grid.push_back({depth, shadows});
    }
  }
  auto add = [&](const CameraView& v, int depth, int shadows, bool view) {
    FramePoint p{v, {{"cfg_depth", depth}, {"cfg_shadows", shadows}}};
    sp.points.push_back(p);
    sp.keys.push_back(v.name + " d" + std::to_string(depth) + " sh" + std::to_string(shadows));
    sp.is_view.push_back(view);
  };
  for (auto [depth, shadows] : grid) add(main, depth, shadows, false);
  if (sweep == SweepSize::Full) {
    for (const CameraView& v : scene.views) {
      if (v.name != main.name) add(v, 4, 1, true);
    }
  }
  return sp;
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
  double elapsed_s() const { return ms_since(start_) / 1000.0; }

 private:
  int total_ = 0, done_ = 0;
  bool on_ = true;
  Clock::time_point start_;
};

struct Sweep {
  std::vector<std::unique_ptr<Scene>> scenes;
  std::map<const Scene*, ScenePoints> points;
  std::map<const Scene*, std::set<Target>> targets;
  std::vector<ProgramSpec> programs;
};

bool wanted(const ReportOptions& o, const std::string& scene, Target t) {
  if (o.variants.empty()) return true;
  for (const auto& v : o.variants) {
    if (v == scene || v == scene + "-" + target_info(t).name) return true;
  }
  return false;
}

std::optional<Sweep> plan_sweep(const ReportOptions& o, Diagnostics& diags) {
  auto matrix = load_variant_matrix(o.matrix_file, diags);
  if (!matrix) return std::nullopt;
  Sweep sw;
  std::map<std::string, Scene*> by_file;
  for (const auto& req : *matrix) {
    std::string stem = fs::path(req.scene_file).stem().string();
    if (!wanted(o, stem, req.target)) continue;
    if (!by_file.count(req.scene_file)) {
      auto scene = load_scene(req.scene_file, diags);
      if (!scene) return std::nullopt;
      sw.scenes.push_back(std::make_unique<Scene>(std::move(*scene)));
      by_file[req.scene_file] = sw.scenes.back().get();
    }
    sw.targets[by_file[req.scene_file]].insert(req.target);
  }
  if (sw.scenes.empty()) {
    diags.error({}, "no variant matches the names given");
    return std::nullopt;
  }
  std::vector<OptLevel> opts = {OptLevel::Speed};
  if (o.sweep == SweepSize::Full) opts = {OptLevel::None, OptLevel::Size, OptLevel::Speed};
  for (const auto& scene : sw.scenes) {
    const Scene* s = scene.get();
    sw.points[s] = scene_points(*s, o.sweep);
    const ScenePoints& sp = sw.points[s];
    std::vector<std::size_t> grid, all;
    for (std::size_t i = 0; i < sp.points.size(); ++i) {
      all.push_back(i);
      if (!sp.is_view[i]) grid.push_back(i);
    }
    auto add = [&](ProgramKind kind, Target t, OptLevel opt, bool mediump) {
      ProgramSpec p{s, kind, t, opt, mediump, "", "", {}};
      std::string tn = target_info(t).name, on(opt_level_name(opt));
      if (kind == ProgramKind::Raw) {
        p.id = s->name + "/raw";
        p.label = "raw";
      } else if (kind == ProgramKind::Cli) {
        p.id = s->name + "/cli-" + tn;
        p.label = "cli " + short_target(t);
      } else {
        p.id = s->name + "/" + tn + "-" + on + (mediump ? "-mediump" : "");
        p.label = short_target(t) + " " + on + (mediump ? " mp" : "");
      }
      // The named views are drawn by what ships (speed, highp) and by the raw master.
      bool views = kind == ProgramKind::Raw ||
                   (kind == ProgramKind::Shaderbake && opt == OptLevel::Speed && !mediump);
      p.points = views ? all : grid;
      sw.programs.push_back(std::move(p));
    };
    add(ProgramKind::Raw, Target::Glsl330, OptLevel::None, false);
    for (Target t : sw.targets[s]) {
      for (OptLevel opt : opts) add(ProgramKind::Shaderbake, t, opt, false);
      if (target_info(t).mediump_hosts) {
        for (OptLevel opt : opts) add(ProgramKind::Shaderbake, t, opt, true);
      }
    }
    for (Target t : sw.targets[s]) add(ProgramKind::Cli, t, OptLevel::Speed, false);
  }
  return sw;
}

// What a program gives the driver, and what producing it cost.
struct Built {
  std::string vertex, fragment;
  std::map<std::string, double> tool_ms;
  json extra = json::object();
};

std::optional<Built> build_program(const ProgramSpec& p, const BakedShader& baked, double bake_ms,
                                   const ReportOptions& o, const fs::path& work,
                                   Diagnostics& diags) {
  Built b;
  if (p.kind == ProgramKind::Raw) {
    b.vertex = baked.vertex.str();
    b.fragment = baked.fragment.str();
    b.tool_ms["bake"] = bake_ms;
    return b;
  }
  if (p.kind == ProgramKind::Cli) {
    CliBaselineRequest req{baked.vertex.str(), baked.fragment.str(), p.target, work};
    auto cli = run_cli_baseline(req, diags);
    if (!cli) return std::nullopt;
    b.vertex = cli->vertex;
    b.fragment = cli->fragment;
    b.tool_ms = cli->stage_ms;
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
  CompileOptions co;
  co.target = p.target;
  co.opt = p.opt;
  co.force_mediump = p.mediump;
  co.shader_dir = o.shader_dir.empty() ? default_shader_dir() : o.shader_dir;
  auto v = compile_variant(*p.scene, co, diags);
  if (!v) return std::nullopt;
  b.vertex = v->vertex;
  b.fragment = v->fragment;
  b.tool_ms = v->stage_ms;
  return b;
}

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

}  // namespace

std::optional<ReportSummary> run_report(const ReportOptions& o, Diagnostics& diags) {
  auto start = Clock::now();
  auto sweep = plan_sweep(o, diags);
  if (!sweep) return std::nullopt;
  int width = o.width > 0 ? o.width : (o.sweep == SweepSize::Full ? 320 : 128);
  int height = o.height > 0 ? o.height : (o.sweep == SweepSize::Full ? 240 : 96);
  std::error_code ec;
  fs::create_directories(o.output_dir / "img", ec);
  if (ec || !fs::is_directory(o.output_dir / "img")) {
    diags.error(SourceLoc{o.output_dir.string()},
                "cannot create output directory: " + ec.message());
    return std::nullopt;
  }
  const fs::path work = o.output_dir / (".work-" + std::to_string(::getpid()));
  initialize_glslang();
  MachineInfo machine = describe_machine();

  int total = 0;
  for (const auto& p : sweep->programs) total += static_cast<int>(p.points.size());
  Progress progress(total, o.progress);

  json programs = json::array(), configs = json::array(), references = json::array();
  ReportSummary summary;
  for (const auto& scene_ptr : sweep->scenes) {
    const Scene& scene = *scene_ptr;
    const ScenePoints& sp = sweep->points[&scene];
    std::vector<Image> textures = generate_scene_textures(scene);
    // The float64 reference, once per frame point.
    std::vector<std::optional<Image>> ref(sp.points.size());
    for (std::size_t i = 0; i < sp.points.size(); ++i) {
      ReferenceRequest rr;
      rr.scene = &scene;
      rr.view = sp.points[i].view;
      rr.width = width;
      rr.height = height;
      rr.settings = sp.points[i].settings;
      rr.threads = std::max(1, machine.cores);
      Diagnostics rd;
      auto r = render_reference(rr, rd);
      json entry = {{"scene", scene.name}, {"point", sp.keys[i]}};
      if (r) {
        ref[i] = r->image;
        entry["ms"] = r->ms;
        entry["status"] = "ok";
      } else {
        entry["status"] = "failed";
        entry["error"] = format_diagnostics(rd);
      }
      references.push_back(entry);
      if (i == 0 && ref[0] &&
          !write_png(o.output_dir / "img" / (scene.name + "-reference.png"), *ref[0], diags)) {
        return std::nullopt;
      }
    }
    auto bake_start = Clock::now();
    Diagnostics bake_diags;
    auto baked = bake_scene(
        scene, BakeOptions{o.shader_dir.empty() ? default_shader_dir() : o.shader_dir}, bake_diags);
    double bake_ms = ms_since(bake_start);
    std::vector<std::optional<Image>> raw_images(sp.points.size());
    std::vector<double> raw_frame(sp.points.size(), 0.0);
    json raw_program;
    for (const ProgramSpec& p : sweep->programs) {
      if (p.scene != &scene) continue;
      ++summary.programs;
      json pj = {{"id", p.id}, {"label", p.label}, {"scene", scene.name}};
      pj["kind"] = p.kind == ProgramKind::Raw   ? "raw"
                   : p.kind == ProgramKind::Cli ? "cli"
                                                : "shaderbake";
      pj["target"] = p.kind == ProgramKind::Raw ? "glsl450" : target_info(p.target).name;
      pj["opt"] = p.kind == ProgramKind::Raw ? "none" : std::string(opt_level_name(p.opt));
      if (p.kind == ProgramKind::Cli) pj["opt"] = "spirv-opt -O";
      pj["precision"] = p.mediump ? "mediump" : "highp";
      Diagnostics pd;
      std::optional<Built> built;
      if (baked)
        built = build_program(p, *baked, bake_ms, o, work, pd);
      else
        pd.append(bake_diags);
      std::optional<MeasureResult> m;
      if (built) {
        MeasureRequest mr;
        mr.scene = &scene;
        mr.vertex = built->vertex;
        mr.fragment = built->fragment;
        mr.textures = &textures;
        mr.width = width;
        mr.height = height;
        for (std::size_t i : p.points) mr.points.push_back(sp.points[i]);
        mr.first_frame_reps = o.first_frame_reps;
        mr.frames = o.frames;
        m = measure_program(mr, pd);
        pj["tool_ms"] = built->tool_ms;
        double tool_total = 0;
        for (const auto& [stage, ms] : built->tool_ms) tool_total += ms;
        pj["tool_total_ms"] = tool_total;
        pj["fragment_bytes"] = built->fragment.size();
        pj["fragment_lines"] = count_lines(built->fragment);
        pj["vertex_bytes"] = built->vertex.size();
        pj.update(built->extra);
        if (p.kind == ProgramKind::Cli || p.kind == ProgramKind::Shaderbake) {
          std::string ext = p.kind == ProgramKind::Cli ? ".frag" : ".frag";
          std::string error;
          // The fragment shader itself, for whoever wants to read what was measured.
          fs::create_directories(o.output_dir / "shaders", ec);
          if (!write_file_atomic(o.output_dir / "shaders" / (file_stem(p.id) + ext),
                                 built->fragment, &error)) {
            diags.error(SourceLoc{(o.output_dir / "shaders").string()}, error);
            return std::nullopt;
          }
        }
      }
      pj["status"] = m ? "ok" : "failed";
      if (!m) {
        pj["error"] = format_diagnostics(pd);
        ++summary.failed;
      } else {
        pj["compile_link_ms"] = samples_json(m->compile_link_ms);
        pj["first_frame_ms"] = samples_json(m->first_frame_ms);
        pj["uninitialized_warnings"] =
            m->driver_log.find("used uninitialized") != std::string::npos;
        if (p.kind == ProgramKind::Raw) raw_program = pj;
        if (raw_program.contains("first_frame_ms") && p.kind != ProgramKind::Raw) {
          pj["first_frame_ratio"] =
              m->first_frame_ms.median / raw_program["first_frame_ms"]["median"].get<double>();
          pj["compile_link_ratio"] =
              m->compile_link_ms.median / raw_program["compile_link_ms"]["median"].get<double>();
          pj["size_ratio"] = static_cast<double>(built->fragment.size()) /
                             raw_program["fragment_bytes"].get<double>();
        }
      }
      std::string thumb = file_stem(p.id) + ".png";
      for (std::size_t k = 0; k < p.points.size(); ++k) {
        std::size_t i = p.points[k];
        ++summary.configurations;
        json cj = {{"id", p.id + " " + sp.keys[i]},
                   {"program", p.id},
                   {"scene", scene.name},
                   {"view", sp.points[i].view.name},
                   {"settings", sp.points[i].settings},
                   {"point", sp.keys[i]},
                   {"named_view", static_cast<bool>(sp.is_view[i])}};
        if (!m) {
          cj["status"] = "failed";
          cj["error"] = pj["error"];
          configs.push_back(cj);
          continue;
        }
        const PointMeasurement& pm = m->points[k];
        cj["status"] = "ok";
        cj["frame_ms"] = samples_json(pm.frame_ms);
        std::string error;
        if (ref[i]) {
          auto d = compare_images(*ref[i], pm.image, kThreshold, &error);
          if (d) cj["vs_reference"] = diff_json(*d);
        }
        if (p.kind == ProgramKind::Raw) {
          raw_images[i] = pm.image;
          raw_frame[i] = pm.frame_ms.median;
        } else if (raw_images[i]) {
          auto d = compare_images(*raw_images[i], pm.image, kThreshold, &error);
          if (d) {
            cj["vs_raw"] = diff_json(*d);
            cj["equivalent_to_raw"] = equivalent(*d);
          }
          cj["frame_ratio"] = pm.frame_ms.median / raw_frame[i];
        }
        if (k == 0) {
          cj["image"] = "img/" + thumb;
          if (!write_png(o.output_dir / "img" / thumb, pm.image, diags)) return std::nullopt;
          const std::optional<Image>& base = p.kind == ProgramKind::Raw ? ref[i] : raw_images[i];
          if (base) {
            std::string diff =
                file_stem(p.id) + (p.kind == ProgramKind::Raw ? "-diff-ref.png" : "-diff-raw.png");
            cj["diff_image"] = "img/" + diff;
            if (!write_png(o.output_dir / "img" / diff, diff_image(*base, pm.image), diags)) {
              return std::nullopt;
            }
          }
        }
        configs.push_back(cj);
      }
      programs.push_back(pj);
      progress.step(static_cast<int>(p.points.size()),
                    std::string(pj["status"] == "ok" ? "" : "FAILED ") + p.id);
    }
  }
  fs::remove_all(work, ec);

  json doc;
  doc["schema"] = "shaderbake-report/1";
  doc["sweep"] = o.sweep == SweepSize::Full ? "full" : "quick";
  doc["size"] = {width, height};
  doc["method"] = {
      {"frames", o.frames},
      {"warmup_frames", 2},
      {"first_frame_reps", o.first_frame_reps},
      {"shader_cache_disabled", std::string(std::getenv("MESA_SHADER_CACHE_DISABLE")
                                                ? std::getenv("MESA_SHADER_CACHE_DISABLE")
                                                : "")},
      {"first_frame", "compile + link + texture upload + first draw + glFinish, fresh program"},
      {"frame", "one draw + glFinish after warm-up, same program"}};
  doc["tolerance"] = {
      {"threshold", kThreshold}, {"max_share_over", kMaxShareOver}, {"min_psnr", kMinPsnr}};
  doc["machine"] = {{"cpu", machine.cpu},
                    {"cores", machine.cores},
                    {"gl_vendor", machine.gl_vendor},
                    {"gl_renderer", machine.gl_renderer},
                    {"gl_version", machine.gl_version},
                    {"mesa_version", machine.mesa_version},
                    {"gpu", machine.gpu}};
  doc["references"] = references;
  doc["programs"] = programs;
  doc["configurations"] = configs;
  summary.wall_s = ms_since(start) / 1000.0;
  doc["wall_s"] = summary.wall_s;
  add_report_conclusions(doc);

  std::string error;
  const std::pair<const char*, std::string> files[] = {{"results.json", doc.dump(2) + "\n"},
                                                       {"report.md", report_markdown(doc)},
                                                       {"index.html", report_html(doc)}};
  for (const auto& [name, text] : files) {
    if (!write_file_atomic(o.output_dir / name, text, &error)) {
      diags.error(SourceLoc{(o.output_dir / name).string()}, error);
      return std::nullopt;
    }
  }
  return summary;
}

}  // namespace sb
