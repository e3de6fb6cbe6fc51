// The compile pipeline's benchmark, reported and never asserted:
//  - time per stage per variant (compile_variant's stage_ms, median of --reps),
//  - the whole eight-variant matrix as `shaderbake build -j 2`, with and without the driver
//    check, as a separate process (wall, CPU and peak memory from wait4's rusage),
//  - the same work through the Khronos command-line tools as separate processes
//    (glslangValidator, spirv-opt -O, spirv-cross), one after another and two at a time,
//  - each output's size against the raw baked master (`shaderbake bake`: #version 450, no guard),
//  - the driver's time to first frame (compile + link + first draw, MESA_SHADER_CACHE_DISABLE)
//    and frame time of each variant against the raw source.
// Writes OUT/pipeline.md and OUT/pipeline.json. Usage:
//   pipeline_bench [--out bench/results] [--reps 5] [--size 200x150] [--jobs 2]
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "build/build.h"
#include "core/fsutil.h"
#include "devtools/cli_baseline.h"
#include "devtools/report.h"
#include "pipeline/bake.h"
#include "pipeline/optimize.h"
#include "pipeline/pipeline.h"
#include "pipeline/spirv_compile.h"
#include "runtime/clock.h"
#include "runtime/file_output.h"
#include "scene/textures.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sbrt::Clock;
using sbrt::ms_since;
struct Args {
  fs::path out = fs::path(SB_SOURCE_DIR) / "bench/results";
  int reps = 5;
  int width = 200, height = 150;
  int jobs = 2;
};

std::string fmt(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string spread(const sb::Samples& s, int digits = 1) {
  return fmt(s.median, digits) + " [" + fmt(s.min, digits) + "–" + fmt(s.max, digits) + "]";
}

json samples_json(const sb::Samples& s) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"samples", s.values}};
}

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

bool parse_args(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    if (i + 1 >= argc) return false;
    std::string v = argv[++i];
    if (k == "--out")
      a->out = v;
    else if (k == "--reps")
      a->reps = std::max(1, std::atoi(v.c_str()));
    else if (k == "--jobs")
      a->jobs = std::max(1, std::atoi(v.c_str()));
    else if (k == "--size") {
      char x = 0;
      std::istringstream in(v);
      if (!(in >> a->width >> x >> a->height) || x != 'x') return false;
    } else {
      return false;
    }
  }
  return true;
}

struct Variant {
  sb::VariantRequest request;
  const sb::Scene* scene = nullptr;
  std::string name;
  std::map<std::string, std::vector<double>> stage_samples;
  std::vector<double> total_samples;
  std::optional<sb::CompiledVariant> compiled;
};

struct CliTimes {
  std::vector<double> sequential, parallel;
  std::map<std::string, sb::CliBaselineResult> outputs;  // of the first repetition, by variant
  long peak_rss_kb = 0;
};

struct TextureTimes {
  json rows = json::array();
  double total_ms = 0;
};

// One run of the benchmark: the variants, the measurements, and the document written from them.
class Bench {
 public:
  explicit Bench(const Args& args)
      : args_(args), tmp_(fs::temp_directory_path() / ("sb-bench-" + std::to_string(::getpid()))) {}

  int run();

 private:
  int fail() {
    std::cerr << sb::format_diagnostics(diags_);
    return 1;
  }
  bool load_variants();
  bool time_stages();
  bool time_builds();
  void time_textures();
  bool run_cli_parallel();
  bool time_cli();
  const sb::BakedShader& raw_master(const sb::Scene& scene);
  std::optional<sb::MeasureResult> measure(const sb::Scene& scene, const std::string& vert,
                                           const std::string& frag, const std::string& name);
  bool measure_frames();
  json machine_json();
  json variants_json();
  json targets_json(const json& doc, const json& per_variant);
  void markdown_intro(std::ostringstream& md, const json& doc, const json& targets);
  void markdown_matrix(std::ostringstream& md);
  void markdown_stages(std::ostringstream& md);
  void markdown_sizes_and_frames(std::ostringstream& md, const json& per_variant);

  Args args_;
  fs::path tmp_;
  sb::Diagnostics diags_;
  std::map<std::string, std::unique_ptr<sb::Scene>> scenes_;
  std::vector<Variant> variants_;
  json builds_ = json::object();
  TextureTimes textures_;
  CliTimes cli_;
  std::map<const sb::Scene*, sb::BakedShader> raw_masters_;
  json frames_ = json::array();
  std::map<const sb::Scene*, std::vector<sb::Image>> scene_textures_;
  sb::MachineInfo machine_;
};

bool Bench::load_variants() {
  auto matrix = sb::load_variant_matrix(fs::path(SB_SOURCE_DIR) / "variants/variants.json", diags_);
  if (!matrix) return false;
  for (const auto& r : *matrix) {
    if (!scenes_.count(r.scene_file)) {
      auto s = sb::load_scene(r.scene_file, diags_);
      if (!s) return false;
      scenes_[r.scene_file] = std::make_unique<sb::Scene>(std::move(*s));
    }
    Variant v;
    v.request = r;
    v.scene = scenes_[r.scene_file].get();
    v.name = sb::variant_name(v.scene->name, r.target);
    variants_.push_back(std::move(v));
  }
  return true;
}

// 1. Time per stage per variant, in this process, one variant at a time.
bool Bench::time_stages() {
  for (auto& v : variants_) {
    for (int rep = 0; rep < args_.reps; ++rep) {
      sb::CompileOptions co;
      co.target = v.request.target;
      co.opt = v.request.opt;
      co.shader_dir = sb::default_shader_dir();
      sb::forget_optimizer_results();  // time spirv-opt itself, not the build's shared result
      auto start = Clock::now();
      auto c = sb::compile_variant(*v.scene, co, diags_);
      v.total_samples.push_back(ms_since(start));
      if (!c) return false;
      for (const auto& [stage, ms] : c->stage_ms) v.stage_samples[stage].push_back(ms);
      if (!v.compiled) v.compiled = std::move(c);
    }
  }
  return true;
}

// 2. The whole matrix as the user runs it: `shaderbake build -o DIR -j N` as a process.
bool Bench::time_builds() {
  for (bool driver : {true, false}) {
    std::vector<std::string> argv_build = {
        SB_SHADERBAKE_EXE,         "build", "-o",
        (tmp_ / "build").string(), "-j",    std::to_string(args_.jobs)};
    if (!driver) argv_build.push_back("--no-driver-check");
    std::cerr << "[bench] matrix build" << (driver ? "" : " --no-driver-check") << " x "
              << args_.reps << " (+1 warm-up)\n";
    std::vector<double> wall, cpu;
    long rss = 0;
    for (int rep = 0; rep <= args_.reps; ++rep) {
      sb::ProcessRun run = sb::run_process(argv_build, tmp_ / "build.log");
      if (run.exit_code != 0) {
        diags_.error({}, "shaderbake build failed:\n" + run.output);
        return false;
      }
      if (rep == 0) continue;  // warm-up: page cache, dynamic loading
      wall.push_back(run.wall_ms);
      cpu.push_back(run.cpu_ms);
      rss = std::max(rss, run.max_rss_kb);
    }
    builds_[driver ? "with_driver_check" : "no_driver_check"] = {
        {"command", "shaderbake build -o DIR -j " + std::to_string(args_.jobs) +
                        (driver ? "" : " --no-driver-check")},
        {"wall_ms", samples_json(sb::make_samples(wall))},
        {"cpu_ms", samples_json(sb::make_samples(cpu))},
        {"peak_rss_mb", rss / 1024.0}};
  }
  return true;
}

// 2b. What the build spends on textures, which the CLI pipeline does not make: each texture
// file the build wrote, generated and encoded again in this process, one at a time.
void Bench::time_textures() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(tmp_ / "build" / "textures")) {
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string stem = file.stem().string();  // "earth-1024x512"
    const auto dash = stem.rfind('-'), x = stem.rfind('x');
    auto kind = sb::texture_kind_from_name(stem.substr(0, dash));
    if (!kind || dash == std::string::npos || x == std::string::npos || x < dash) continue;
    const int w = std::stoi(stem.substr(dash + 1, x - dash - 1)), h = std::stoi(stem.substr(x + 1));
    auto start = Clock::now();
    const sb::Image image = sb::generate_texture(*kind, w, h);
    const double generate_ms = ms_since(start);
    start = Clock::now();
    auto png = sbrt::encode_png(image.width, image.height, image.rgba.data());
    const double encode_ms = ms_since(start);
    textures_.total_ms += generate_ms + encode_ms;
    textures_.rows.push_back({{"file", file.filename().string()},
                              {"generate_ms", generate_ms},
                              {"encode_ms", encode_ms},
                              {"bytes", png ? png->size() : 0}});
  }
}

// The CLI pipeline of every variant, args.jobs at a time.
bool Bench::run_cli_parallel() {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> ok{true};
  auto start = Clock::now();
  auto work = [&](int worker) {
    for (std::size_t i = next++; i < variants_.size(); i = next++) {
      sb::Diagnostics d;
      sb::CliBaselineRequest req{
          variants_[i].compiled->baked.vertex.str(), variants_[i].compiled->baked.fragment.str(),
          variants_[i].request.target, tmp_ / ("cli" + std::to_string(worker))};
      if (!sb::run_cli_baseline(req, d)) ok = false;
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < args_.jobs; ++w) threads.emplace_back(work, w);
  for (auto& t : threads) t.join();
  cli_.parallel.push_back(ms_since(start));
  if (!ok) diags_.error({}, "the Khronos CLI pipeline failed in parallel");
  return ok;
}

// 3. The same work through the Khronos CLI tools, from the same baked sources.
bool Bench::time_cli() {
  std::cerr << "[bench] Khronos CLI pipeline x " << args_.reps << " (sequential and " << args_.jobs
            << " at a time)\n";
  for (int rep = 0; rep < args_.reps; ++rep) {
    double total = 0;
    for (auto& v : variants_) {
      sb::CliBaselineRequest req{v.compiled->baked.vertex.str(), v.compiled->baked.fragment.str(),
                                 v.request.target, tmp_ / "cli"};
      auto r = sb::run_cli_baseline(req, diags_);
      if (!r) return false;
      total += r->total_ms;
      for (const auto& p : r->processes)
        cli_.peak_rss_kb = std::max(cli_.peak_rss_kb, p.max_rss_kb);
      if (rep == 0) cli_.outputs[v.name] = std::move(*r);
    }
    cli_.sequential.push_back(total);
    if (!run_cli_parallel()) return false;
  }
  return true;
}

// The baseline: the raw baked master, as `shaderbake bake` writes it (#version 450, without
// the variants' NaN guard or ES 1.00's table functions), one per scene.
const sb::BakedShader& Bench::raw_master(const sb::Scene& scene) {
  auto it = raw_masters_.find(&scene);
  if (it != raw_masters_.end()) return it->second;
  auto baked = sb::bake_scene(scene, sb::BakeOptions{sb::default_shader_dir()}, diags_);
  if (!baked) {
    std::cerr << sb::format_diagnostics(diags_);
    std::exit(1);
  }
  return raw_masters_.emplace(&scene, std::move(*baked)).first->second;
}

std::optional<sb::MeasureResult> Bench::measure(const sb::Scene& scene, const std::string& vert,
                                                const std::string& frag, const std::string& name) {
  if (!scene_textures_.count(&scene)) scene_textures_[&scene] = sb::generate_scene_textures(scene);
  sb::MeasureRequest mr;
  mr.scene = &scene;
  mr.vertex = vert;
  mr.fragment = frag;
  mr.textures = &scene_textures_[&scene];
  mr.width = args_.width;
  mr.height = args_.height;
  const sb::CameraView* front = scene.find_view("front");
  mr.points.push_back({front ? *front : scene.camera, {}});
  mr.first_frame_reps = std::max(5, args_.reps);
  auto m = sb::measure_program(mr, diags_);
  std::cerr << "[bench]   " << name << ": "
            << (m ? fmt(m->first_frame_ms.median, 0) + " ms" : std::string("failed")) << "\n";
  return m;
}

// 4. Time to first frame and frame time under the driver: raw against each variant.
bool Bench::measure_frames() {
  std::cerr << "[bench] time to first frame, " << args_.width << "x" << args_.height << "\n";
  std::map<const sb::Scene*, std::pair<double, double>> raw_times;  // first frame, frame
  for (auto& v : variants_) {
    const sb::Scene& scene = *v.scene;
    if (!raw_times.count(&scene)) {
      const sb::BakedShader& raw = raw_master(scene);
      auto m = measure(scene, raw.vertex.str(), raw.fragment.str(), scene.name + " raw");
      if (!m) return false;
      raw_times[&scene] = {m->first_frame_ms.median, m->points[0].frame_ms.median};
      frames_.push_back({{"variant", scene.name + "-raw"},
                         {"first_frame_ms", samples_json(m->first_frame_ms)},
                         {"compile_link_ms", samples_json(m->compile_link_ms)},
                         {"frame_ms", samples_json(m->points[0].frame_ms)}});
    }
    auto m = measure(scene, v.compiled->vertex, v.compiled->fragment, v.name);
    if (!m) return false;
    frames_.push_back({{"variant", v.name},
                       {"first_frame_ms", samples_json(m->first_frame_ms)},
                       {"compile_link_ms", samples_json(m->compile_link_ms)},
                       {"frame_ms", samples_json(m->points[0].frame_ms)},
                       {"first_frame_ratio", m->first_frame_ms.median / raw_times[&scene].first},
                       {"frame_ratio", m->points[0].frame_ms.median / raw_times[&scene].second}});
  }
  return true;
}

json Bench::machine_json() {
  machine_ = sb::describe_machine();
  json m = {{"cpu", machine_.cpu},
            {"cores", machine_.cores},
            {"gl_renderer", machine_.gl_renderer},
            {"gl_version", machine_.gl_version},
            {"gpu", machine_.gpu}};
  // /proc files report size 0, so read_file (which reads the size it is told) sees nothing.
  std::ifstream loadavg("/proc/loadavg");
  std::string la;
  if (std::getline(loadavg, la)) m["loadavg_at_end"] = la;
  return m;
}

json Bench::variants_json() {
  json per_variant = json::array();
  for (auto& v : variants_) {
    json stages = json::object();
    for (const auto& [stage, samples] : v.stage_samples) {
      stages[stage] = samples_json(sb::make_samples(samples));
    }
    const auto& c = *v.compiled;
    const std::string raw = raw_master(*v.scene).fragment.str();
    const auto& cli = cli_.outputs[v.name];
    per_variant.push_back({{"variant", v.name},
                           {"stage_ms", stages},
                           {"total_ms", samples_json(sb::make_samples(v.total_samples))},
                           {"raw_fragment_bytes", raw.size()},
                           {"raw_fragment_lines", lines(raw)},
                           {"fragment_bytes", c.fragment.size()},
                           {"fragment_lines", lines(c.fragment)},
                           {"size_ratio", static_cast<double>(c.fragment.size()) / raw.size()},
                           {"cli_fragment_bytes", cli.fragment.size()},
                           {"cli_valid", cli.valid},
                           {"cli_stage_ms", cli.stage_ms}});
  }
  return per_variant;
}

// "pro: time to first frame <= 0.5 x raw" and the size targets, as (met, detail).
std::pair<bool, std::string> first_frame_target(const json& frames) {
  bool met = true;
  std::string d;
  for (const auto& f : frames) {
    std::string n = f["variant"];
    if (n.rfind("pro-", 0) != 0 || n == "pro-raw") continue;
    double r = f["first_frame_ratio"];
    met = met && r <= 0.5;
    d += (d.empty() ? "" : ", ") + n + " x" + fmt(r, 2);
  }
  return {met, d};
}

// Issue 15's size targets, against the raw baked master: 1x, and 1.5x for GLSL ES 1.00.
std::pair<bool, std::string> size_target(const json& per_variant) {
  bool met = true;
  std::string d;
  for (const auto& v : per_variant) {
    const bool es100 = v["variant"].get<std::string>().find("glsl100es") != std::string::npos;
    const double r = v["size_ratio"];
    met = met && r <= (es100 ? 1.5 : 1.0);
    d += (d.empty() ? "" : ", ") + v["variant"].get<std::string>() + " x" + fmt(r, 2);
  }
  return {met, d};
}

json Bench::targets_json(const json& doc, const json& per_variant) {
  double build_ms = builds_["with_driver_check"]["wall_ms"]["median"];
  double build_nd_ms = builds_["no_driver_check"]["wall_ms"]["median"];
  double cli_par_ms = doc["cli"]["parallel_ms"]["median"];
  double cli_seq_ms = doc["cli"]["sequential_ms"]["median"];
  double rss_mb = std::max(builds_["with_driver_check"]["peak_rss_mb"].get<double>(),
                           builds_["no_driver_check"]["peak_rss_mb"].get<double>());
  json targets = json::array();
  auto target = [&](const std::string& what, bool met, const std::string& detail) {
    targets.push_back({{"target", what}, {"met", met}, {"detail", detail}});
  };
  const double build_cpu = builds_["with_driver_check"]["cpu_ms"]["median"];
  const double build_nd_cpu = builds_["no_driver_check"]["cpu_ms"]["median"];
  const std::string textures_note =
      "; of its CPU time (" + fmt(build_cpu, 0) + " ms, " + fmt(build_nd_cpu, 0) +
      " ms unchecked) the textures, which the CLI pipeline does not make, take about " +
      fmt(textures_.total_ms, 0) + " ms (generated and encoded one at a time in process)";
  const std::string cli_at = "CLI " + std::to_string(args_.jobs) + " at a time ";
  target("8 variants <= 1 s wall on " + std::to_string(args_.jobs) + " cores", build_ms <= 1000,
         "build " + fmt(build_ms, 0) + " ms median (" + fmt(build_nd_ms, 0) +
             " ms with --no-driver-check)" + textures_note);
  target("validated build <= 1x the CLI pipeline", build_ms <= cli_par_ms,
         "build " + fmt(build_ms, 0) + " ms vs " + cli_at + fmt(cli_par_ms, 0) + " ms = x" +
             fmt(build_ms / cli_par_ms, 2) + " (CLI one after another " + fmt(cli_seq_ms, 0) +
             " ms: x" + fmt(build_ms / cli_seq_ms, 2) + ")");
  target("unvalidated build (--no-driver-check) <= 1/3 of the CLI pipeline",
         build_nd_ms <= cli_par_ms / 3,
         "build " + fmt(build_nd_ms, 0) + " ms vs " + cli_at + fmt(cli_par_ms, 0) + " ms = x" +
             fmt(build_nd_ms / cli_par_ms, 2));
  target("peak memory < 300 MB", rss_mb < 300, fmt(rss_mb, 0) + " MB (ru_maxrss of the build)");
  auto [ff_met, ff_detail] = first_frame_target(frames_);
  target("pro: time to first frame <= 0.5 x raw", ff_met, ff_detail);
  auto [size_met, size_detail] = size_target(per_variant);
  target("fragment shader <= 1x the raw master's bytes (glsl100es <= 1.5x)", size_met, size_detail);
  return targets;
}

void Bench::markdown_intro(std::ostringstream& md, const json& doc, const json& targets) {
  md << "# Compile pipeline benchmark\n\n";
  md << "Produced by `bash bench/pipeline.sh` (`pipeline_bench --reps " << args_.reps << " --size "
     << args_.width << "x" << args_.height << " --jobs " << args_.jobs
     << "`). Machine: " << machine_.cpu << ", " << machine_.cores << " cores; "
     << machine_.gl_renderer << ", OpenGL " << machine_.gl_version << ". GPU: " << machine_.gpu
     << ". Load average at the end: " << doc["machine"].value("loadavg_at_end", std::string("?"))
     << " (a figure well over 1 means other work shared the cores: wall times carry that noise, "
        "CPU times are given beside them).\n\n";
  md << "Figures are median [min–max] of " << args_.reps << " runs, in ms.\n\n## Targets\n\n";
  for (const auto& t : targets) {
    md << "- " << (t["met"].get<bool>() ? "**met**" : "**missed**") << ": "
       << t["target"].get<std::string>() << " — " << t["detail"].get<std::string>() << "\n";
  }
}

void Bench::markdown_matrix(std::ostringstream& md) {
  md << "\n## The whole matrix (8 variants)\n\n| Run | Wall ms | CPU ms | Peak RSS MB "
        "|\n|---|---|---|---|\n";
  for (const char* k : {"with_driver_check", "no_driver_check"}) {
    const json& b = builds_[k];
    auto s = [](const json& j) {
      return fmt(j["median"], 0) + " [" + fmt(j["min"], 0) + "–" + fmt(j["max"], 0) + "]";
    };
    md << "| `" << b["command"].get<std::string>() << "` | " << s(b["wall_ms"]) << " | "
       << s(b["cpu_ms"]) << " | " << fmt(b["peak_rss_mb"], 0) << " |\n";
  }
  md << "| Khronos CLI, one process after another | "
     << spread(sb::make_samples(cli_.sequential), 0) << " | | " << fmt(cli_.peak_rss_kb / 1024.0, 0)
     << " (largest process) |\n";
  md << "| Khronos CLI, " << args_.jobs << " at a time | "
     << spread(sb::make_samples(cli_.parallel), 0) << " | | |\n\n";
  md << "## Textures (generated and encoded in process, one at a time)\n\nThe build makes "
        "these beside the variants (on the same threads); the CLI pipeline makes none.\n\n"
        "| File | Generate ms | Encode ms | Bytes |\n|---|---|---|---|\n";
  for (const auto& t : textures_.rows) {
    md << "| " << t["file"].get<std::string>() << " | " << fmt(t["generate_ms"], 1) << " | "
       << fmt(t["encode_ms"], 1) << " | " << t["bytes"] << " |\n";
  }
  md << "| all, generate + encode | " << fmt(textures_.total_ms, 0) << " | | |\n\n";
}

void Bench::markdown_stages(std::ostringstream& md) {
  md << "## Time per stage per variant (in process, one at a time, driver check on)\n\n"
        "spirv-opt is timed on its own here: the build runs it once for the targets that bake "
        "alike (glsl120, glsl330, glsl300es) and shares the result.\n\n";
  std::vector<std::string> stage_names = {"bake",   "glslang",  "spirv-opt",    "spirv-cross",
                                          "fixups", "validate", "validate:mesa"};
  md << "| Variant |";
  for (const auto& s : stage_names) md << " " << s << " |";
  md << " total | CLI: glslangValidator / spirv-opt / spirv-cross |\n|---|";
  for (std::size_t i = 0; i <= stage_names.size() + 1; ++i) md << "---|";
  md << "\n";
  for (auto& v : variants_) {
    md << "| " << v.name << " |";
    for (const auto& s : stage_names) {
      md << " " << (v.stage_samples.count(s) ? spread(sb::make_samples(v.stage_samples[s])) : "–")
         << " |";
    }
    const auto& cs = cli_.outputs[v.name].stage_ms;
    auto get = [&](const char* k) { return cs.count(k) ? fmt(cs.at(k), 0) : std::string("–"); };
    md << " " << spread(sb::make_samples(v.total_samples)) << " | " << get("glslangValidator")
       << " / " << get("spirv-opt") << " / " << get("spirv-cross") << " |\n";
  }
}

void Bench::markdown_sizes_and_frames(std::ostringstream& md, const json& per_variant) {
  md << "\n## Sizes (fragment shader)\n\n| Variant | Baked raw bytes (lines) | Output bytes "
        "(lines) | "
        "× raw | Khronos CLI bytes | CLI output legal |\n|---|---|---|---|---|---|\n";
  for (const auto& v : per_variant) {
    md << "| " << v["variant"].get<std::string>() << " | " << v["raw_fragment_bytes"] << " ("
       << v["raw_fragment_lines"] << ") | " << v["fragment_bytes"] << " (" << v["fragment_lines"]
       << ") | ×" << fmt(v["size_ratio"], 2) << " | " << v["cli_fragment_bytes"] << " | "
       << (v["cli_valid"].get<bool>() ? "yes" : "**no**") << " |\n";
  }
  md << "\n## Driver: time to first frame (compile + link + first draw) at " << args_.width << "x"
     << args_.height
     << "\n\nMESA_SHADER_CACHE_DISABLE=true; each a fresh program in one OSMesa "
        "context; textures generated beforehand, uploaded within the timing.\n\n"
        "| Variant | Compile+link ms | First frame ms | × raw | Frame ms | × raw |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& f : frames_) {
    auto s = [](const json& j) {
      return fmt(j["median"], 1) + " [" + fmt(j["min"], 1) + "–" + fmt(j["max"], 1) + "]";
    };
    md << "| " << f["variant"].get<std::string>() << " | " << s(f["compile_link_ms"]) << " | "
       << s(f["first_frame_ms"]) << " | "
       << (f.contains("first_frame_ratio") ? "×" + fmt(f["first_frame_ratio"], 2) : "–") << " | "
       << s(f["frame_ms"]) << " | "
       << (f.contains("frame_ratio") ? "×" + fmt(f["frame_ratio"], 2) : "–") << " |\n";
  }
}

int Bench::run() {
  if (!load_variants()) return fail();
  sb::initialize_glslang();
  fs::create_directories(tmp_);
  std::cerr << "[bench] stage times: " << variants_.size() << " variants x " << args_.reps << "\n";
  if (!time_stages() || !time_builds()) return fail();
  time_textures();
  if (!time_cli() || !measure_frames()) return fail();
  fs::remove_all(tmp_);

  json doc;
  doc["machine"] = machine_json();
  doc["reps"] = args_.reps;
  doc["size"] = {args_.width, args_.height};
  const json per_variant = variants_json();
  doc["variants"] = per_variant;
  doc["build"] = builds_;
  doc["cli"] = {{"sequential_ms", samples_json(sb::make_samples(cli_.sequential))},
                {"parallel_ms", samples_json(sb::make_samples(cli_.parallel))},
                {"parallel_jobs", args_.jobs},
                {"peak_rss_mb", cli_.peak_rss_kb / 1024.0},
                {"note",
                 "glslangValidator -G --auto-map-locations, spirv-opt -O, spirv-cross "
                 "--version N [--es], per stage, from the same baked sources (baking "
                 "not included); no validation"}};
  doc["first_frame"] = frames_;
  doc["textures"] = {{"files", textures_.rows}, {"total_ms", textures_.total_ms}};
  const json targets = targets_json(doc, per_variant);
  doc["targets"] = targets;

  std::ostringstream md;
  markdown_intro(md, doc, targets);
  markdown_matrix(md);
  markdown_stages(md);
  markdown_sizes_and_frames(md, per_variant);
  std::error_code ec;
  fs::create_directories(args_.out, ec);
  std::string error;
  if (!sb::write_file_atomic(args_.out / "pipeline.json", doc.dump(2) + "\n", &error) ||
      !sb::write_file_atomic(args_.out / "pipeline.md", md.str(), &error)) {
    diags_.error(sb::SourceLoc{args_.out.string()}, error);
    return fail();
  }
  std::cout << md.str();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, &args)) {
    std::cerr << "usage: pipeline_bench [--out DIR] [--reps N] [--size WxH] [--jobs N]\n";
    return 2;
  }
  return Bench(args).run();
}
