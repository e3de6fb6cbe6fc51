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

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, &args)) {
    std::cerr << "usage: pipeline_bench [--out DIR] [--reps N] [--size WxH] [--jobs N]\n";
    return 2;
  }
  sb::Diagnostics diags;
  auto fail = [&] {
    std::cerr << sb::format_diagnostics(diags);
    return 1;
  };
  auto matrix = sb::load_variant_matrix(fs::path(SB_SOURCE_DIR) / "variants/variants.json", diags);
  if (!matrix) return fail();
  std::map<std::string, std::unique_ptr<sb::Scene>> scenes;
  std::vector<Variant> variants;
  for (const auto& r : *matrix) {
    if (!scenes.count(r.scene_file)) {
      auto s = sb::load_scene(r.scene_file, diags);
      if (!s) return fail();
      scenes[r.scene_file] = std::make_unique<sb::Scene>(std::move(*s));
    }
    Variant v;
    v.request = r;
    v.scene = scenes[r.scene_file].get();
    v.name = v.scene->name + "-" + sb::target_info(r.target).name;
    variants.push_back(std::move(v));
  }
  sb::initialize_glslang();
  const fs::path tmp = fs::temp_directory_path() / ("sb-bench-" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  std::cerr << "[bench] stage times: " << variants.size() << " variants x " << args.reps << "\n";

  // 1. Time per stage per variant, in this process, one variant at a time.
  for (auto& v : variants) {
    for (int rep = 0; rep < args.reps; ++rep) {
      sb::CompileOptions co;
      co.target = v.request.target;
      co.opt = v.request.opt;
      co.shader_dir = sb::default_shader_dir();
      sb::forget_optimizer_results();  // time spirv-opt itself, not the build's shared result
      auto start = Clock::now();
      auto c = sb::compile_variant(*v.scene, co, diags);
      v.total_samples.push_back(ms_since(start));
      if (!c) return fail();
      for (const auto& [stage, ms] : c->stage_ms) v.stage_samples[stage].push_back(ms);
      if (!v.compiled) v.compiled = std::move(c);
    }
  }

  // 2. The whole matrix as the user runs it: `shaderbake build -o DIR -j N` as a process.
  json builds = json::object();
  for (bool driver : {true, false}) {
    std::vector<std::string> argv_build = {
        SB_SHADERBAKE_EXE,        "build", "-o",
        (tmp / "build").string(), "-j",    std::to_string(args.jobs)};
    if (!driver) argv_build.push_back("--no-driver-check");
    std::cerr << "[bench] matrix build" << (driver ? "" : " --no-driver-check") << " x "
              << args.reps << " (+1 warm-up)\n";
    std::vector<double> wall, cpu;
    long rss = 0;
    for (int rep = 0; rep <= args.reps; ++rep) {
      sb::ProcessRun run = sb::run_process(argv_build, tmp / "build.log");
      if (run.exit_code != 0) {
        diags.error({}, "shaderbake build failed:\n" + run.output);
        return fail();
      }
      if (rep == 0) continue;  // warm-up: page cache, dynamic loading
      wall.push_back(run.wall_ms);
      cpu.push_back(run.cpu_ms);
      rss = std::max(rss, run.max_rss_kb);
    }
    builds[driver ? "with_driver_check" : "no_driver_check"] = {
        {"command", "shaderbake build -o DIR -j " + std::to_string(args.jobs) +
                        (driver ? "" : " --no-driver-check")},
        {"wall_ms", samples_json(sb::make_samples(wall))},
        {"cpu_ms", samples_json(sb::make_samples(cpu))},
        {"peak_rss_mb", rss / 1024.0}};
  }

  // 2b. What the build spends on textures, which the CLI pipeline does not make: each texture
  // file the build wrote, generated and encoded again in this process, one at a time.
  json texture_rows = json::array();
  double texture_ms = 0;
  {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(tmp / "build" / "textures")) {
      files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      const std::string stem = file.stem().string();  // "earth-1024x512"
      const auto dash = stem.rfind('-'), x = stem.rfind('x');
      auto kind = sb::texture_kind_from_name(stem.substr(0, dash));
      if (!kind || dash == std::string::npos || x == std::string::npos || x < dash) continue;
      const int w = std::stoi(stem.substr(dash + 1, x - dash - 1)),
                h = std::stoi(stem.substr(x + 1));
      auto start = Clock::now();
      const sb::Image image = sb::generate_texture(*kind, w, h);
      const double generate_ms = ms_since(start);
      start = Clock::now();
      auto png = sbrt::encode_png(image.width, image.height, image.rgba.data());
      const double encode_ms = ms_since(start);
      texture_ms += generate_ms + encode_ms;
      texture_rows.push_back({{"file", file.filename().string()},
                              {"generate_ms", generate_ms},
                              {"encode_ms", encode_ms},
                              {"bytes", png ? png->size() : 0}});
    }
  }

  // 3. The same work through the Khronos CLI tools, from the same baked sources.
  std::cerr << "[bench] Khronos CLI pipeline x " << args.reps << " (sequential and " << args.jobs
            << " at a time)\n";
  std::vector<double> cli_seq, cli_par;
  std::map<std::string, sb::CliBaselineResult> cli_out;
  long cli_rss = 0;
  for (int rep = 0; rep < args.reps; ++rep) {
    double total = 0;
    for (auto& v : variants) {
      sb::CliBaselineRequest req{v.compiled->baked.vertex.str(), v.compiled->baked.fragment.str(),
                                 v.request.target, tmp / "cli"};
      auto r = sb::run_cli_baseline(req, diags);
      if (!r) return fail();
      total += r->total_ms;
      for (const auto& p : r->processes) cli_rss = std::max(cli_rss, p.max_rss_kb);
      if (rep == 0) cli_out[v.name] = std::move(*r);
    }
    cli_seq.push_back(total);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> ok{true};
    auto start = Clock::now();
    auto work = [&](int worker) {
      for (std::size_t i = next++; i < variants.size(); i = next++) {
        sb::Diagnostics d;
        sb::CliBaselineRequest req{
            variants[i].compiled->baked.vertex.str(), variants[i].compiled->baked.fragment.str(),
            variants[i].request.target, tmp / ("cli" + std::to_string(worker))};
        if (!sb::run_cli_baseline(req, d)) ok = false;
      }
    };
    std::vector<std::thread> threads;
    for (int w = 0; w < args.jobs; ++w) threads.emplace_back(work, w);
    for (auto& t : threads) t.join();
    cli_par.push_back(ms_since(start));
    if (!ok) {
      diags.error({}, "the Khronos CLI pipeline failed in parallel");
      return fail();
    }
  }

  // The baseline: the raw baked master, as `shaderbake bake` writes it (#version 450, without
  // the variants' NaN guard or ES 1.00's table functions), one per scene.
  std::map<const sb::Scene*, sb::BakedShader> raw_masters;
  auto raw_master = [&](const sb::Scene& scene) -> const sb::BakedShader& {
    auto it = raw_masters.find(&scene);
    if (it != raw_masters.end()) return it->second;
    auto baked = sb::bake_scene(scene, sb::BakeOptions{sb::default_shader_dir()}, diags);
    if (!baked) {
      std::cerr << sb::format_diagnostics(diags);
      std::exit(1);
    }
    return raw_masters.emplace(&scene, std::move(*baked)).first->second;
  };

  // 4. Time to first frame and frame time under the driver: raw against each variant.
  std::cerr << "[bench] time to first frame, " << args.width << "x" << args.height << "\n";
  json frames = json::array();
  std::map<const sb::Scene*, std::pair<double, double>> raw_times;  // first frame, frame
  std::map<const sb::Scene*, std::vector<sb::Image>> textures;
  auto measure = [&](const sb::Scene& scene, const std::string& vert, const std::string& frag,
                     const std::string& name) -> std::optional<sb::MeasureResult> {
    if (!textures.count(&scene)) textures[&scene] = sb::generate_scene_textures(scene);
    sb::MeasureRequest mr;
    mr.scene = &scene;
    mr.vertex = vert;
    mr.fragment = frag;
    mr.textures = &textures[&scene];
    mr.width = args.width;
    mr.height = args.height;
    const sb::CameraView* front = scene.find_view("front");
    mr.points.push_back({front ? *front : scene.camera, {}});
    mr.first_frame_reps = std::max(5, args.reps);
    auto m = sb::measure_program(mr, diags);
    std::cerr << "[bench]   " << name << ": "
              << (m ? fmt(m->first_frame_ms.median, 0) + " ms" : std::string("failed")) << "\n";
    return m;
  };
  for (auto& v : variants) {
    const sb::Scene& scene = *v.scene;
    if (!raw_times.count(&scene)) {
      const sb::BakedShader& raw = raw_master(scene);
      auto m = measure(scene, raw.vertex.str(), raw.fragment.str(), scene.name + " raw");
      if (!m) return fail();
      raw_times[&scene] = {m->first_frame_ms.median, m->points[0].frame_ms.median};
      frames.push_back({{"variant", scene.name + "-raw"},
                        {"first_frame_ms", samples_json(m->first_frame_ms)},
                        {"compile_link_ms", samples_json(m->compile_link_ms)},
                        {"frame_ms", samples_json(m->points[0].frame_ms)}});
    }
    auto m = measure(scene, v.compiled->vertex, v.compiled->fragment, v.name);
    if (!m) return fail();
    frames.push_back({{"variant", v.name},
                      {"first_frame_ms", samples_json(m->first_frame_ms)},
                      {"compile_link_ms", samples_json(m->compile_link_ms)},
                      {"frame_ms", samples_json(m->points[0].frame_ms)},
                      {"first_frame_ratio", m->first_frame_ms.median / raw_times[&scene].first},
                      {"frame_ratio", m->points[0].frame_ms.median / raw_times[&scene].second}});
  }
  fs::remove_all(tmp);

  // The document.
  sb::MachineInfo machine = sb::describe_machine();
  json doc;
  doc["machine"] = {{"cpu", machine.cpu},
                    {"cores", machine.cores},
                    {"gl_renderer", machine.gl_renderer},
                    {"gl_version", machine.gl_version},
                    {"gpu", machine.gpu}};
  {
    // /proc files report size 0, so read_file (which reads the size it is told) sees nothing.
    std::ifstream loadavg("/proc/loadavg");
    std::string la;
    if (std::getline(loadavg, la)) doc["machine"]["loadavg_at_end"] = la;
  }
  doc["reps"] = args.reps;
  doc["size"] = {args.width, args.height};
  json per_variant = json::array();
  for (auto& v : variants) {
    json stages = json::object();
    for (const auto& [stage, samples] : v.stage_samples) {
      stages[stage] = samples_json(sb::make_samples(samples));
    }
    const auto& c = *v.compiled;
    const std::string raw = raw_master(*v.scene).fragment.str();
    const auto& cli = cli_out[v.name];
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
  doc["variants"] = per_variant;
  doc["build"] = builds;
  doc["cli"] = {{"sequential_ms", samples_json(sb::make_samples(cli_seq))},
                {"parallel_ms", samples_json(sb::make_samples(cli_par))},
                {"parallel_jobs", args.jobs},
                {"peak_rss_mb", cli_rss / 1024.0},
                {"note",
                 "glslangValidator -G --auto-map-locations, spirv-opt -O, spirv-cross "
                 "--version N [--es], per stage, from the same baked sources (baking "
                 "not included); no validation"}};
  doc["first_frame"] = frames;
  doc["textures"] = {{"files", texture_rows}, {"total_ms", texture_ms}};

  // Targets.
  double build_ms = builds["with_driver_check"]["wall_ms"]["median"];
  double build_nd_ms = builds["no_driver_check"]["wall_ms"]["median"];
  double cli_par_ms = doc["cli"]["parallel_ms"]["median"];
  double cli_seq_ms = doc["cli"]["sequential_ms"]["median"];
  double rss_mb = std::max(builds["with_driver_check"]["peak_rss_mb"].get<double>(),
                           builds["no_driver_check"]["peak_rss_mb"].get<double>());
  json targets = json::array();
  auto target = [&](const std::string& what, bool met, const std::string& detail) {
    targets.push_back({{"target", what}, {"met", met}, {"detail", detail}});
  };
  const double build_cpu = builds["with_driver_check"]["cpu_ms"]["median"];
  const double build_nd_cpu = builds["no_driver_check"]["cpu_ms"]["median"];
  const std::string textures_note =
      "; of its CPU time (" + fmt(build_cpu, 0) + " ms, " + fmt(build_nd_cpu, 0) +
      " ms unchecked) the textures, which the CLI pipeline does not make, take about " +
      fmt(texture_ms, 0) + " ms (generated and encoded one at a time in process)";
  const std::string cli_at = "CLI " + std::to_string(args.jobs) + " at a time ";
  target("8 variants <= 1 s wall on " + std::to_string(args.jobs) + " cores", build_ms <= 1000,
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
  {
    bool met = true;
    std::string d;
    for (const auto& f : frames) {
      std::string n = f["variant"];
      if (n.rfind("pro-", 0) != 0 || n == "pro-raw") continue;
      double r = f["first_frame_ratio"];
      met = met && r <= 0.5;
      d += (d.empty() ? "" : ", ") + n + " x" + fmt(r, 2);
    }
    target("pro: time to first frame <= 0.5 x raw", met, d);
  }
  {
    // Issue 15's size targets, against the raw baked master: 1x, and 1.5x for GLSL ES 1.00.
    bool met = true;
    std::string d;
    for (const auto& v : per_variant) {
      const bool es100 = v["variant"].get<std::string>().find("glsl100es") != std::string::npos;
      const double r = v["size_ratio"];
      met = met && r <= (es100 ? 1.5 : 1.0);
      d += (d.empty() ? "" : ", ") + v["variant"].get<std::string>() + " x" + fmt(r, 2);
    }
    target("fragment shader <= 1x the raw master's bytes (glsl100es <= 1.5x)", met, d);
  }
  doc["targets"] = targets;

  std::ostringstream md;
  md << "# Compile pipeline benchmark\n\n";
  md << "Produced by `bash bench/pipeline.sh` (`pipeline_bench --reps " << args.reps << " --size "
     << args.width << "x" << args.height << " --jobs " << args.jobs
     << "`). Machine: " << machine.cpu << ", " << machine.cores << " cores; " << machine.gl_renderer
     << ", OpenGL " << machine.gl_version << ". GPU: " << machine.gpu
     << ". Load average at the end: " << doc["machine"].value("loadavg_at_end", std::string("?"))
     << " (a figure well over 1 means other work shared the cores: wall times carry that noise, "
        "CPU times are given beside them).\n\n";
  md << "Figures are median [min–max] of " << args.reps << " runs, in ms.\n\n## Targets\n\n";
  for (const auto& t : targets) {
    md << "- " << (t["met"].get<bool>() ? "**met**" : "**missed**") << ": "
       << t["target"].get<std::string>() << " — " << t["detail"].get<std::string>() << "\n";
  }
  md << "\n## The whole matrix (8 variants)\n\n| Run | Wall ms | CPU ms | Peak RSS MB "
        "|\n|---|---|---|---|\n";
  for (const char* k : {"with_driver_check", "no_driver_check"}) {
    const json& b = builds[k];
    auto s = [](const json& j) {
      return fmt(j["median"], 0) + " [" + fmt(j["min"], 0) + "–" + fmt(j["max"], 0) + "]";
    };
    md << "| `" << b["command"].get<std::string>() << "` | " << s(b["wall_ms"]) << " | "
       << s(b["cpu_ms"]) << " | " << fmt(b["peak_rss_mb"], 0) << " |\n";
  }
  md << "| Khronos CLI, one process after another | " << spread(sb::make_samples(cli_seq), 0)
     << " | | " << fmt(cli_rss / 1024.0, 0) << " (largest process) |\n";
  md << "| Khronos CLI, " << args.jobs << " at a time | " << spread(sb::make_samples(cli_par), 0)
     << " | | |\n\n";
  md << "## Textures (generated and encoded in process, one at a time)\n\nThe build makes "
        "these beside the variants (on the same threads); the CLI pipeline makes none.\n\n"
        "| File | Generate ms | Encode ms | Bytes |\n|---|---|---|---|\n";
  for (const auto& t : texture_rows) {
    md << "| " << t["file"].get<std::string>() << " | " << fmt(t["generate_ms"], 1) << " | "
       << fmt(t["encode_ms"], 1) << " | " << t["bytes"] << " |\n";
  }
  md << "| all, generate + encode | " << fmt(texture_ms, 0) << " | | |\n\n";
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
  for (auto& v : variants) {
    md << "| " << v.name << " |";
    for (const auto& s : stage_names) {
      md << " " << (v.stage_samples.count(s) ? spread(sb::make_samples(v.stage_samples[s])) : "–")
         << " |";
    }
    const auto& cs = cli_out[v.name].stage_ms;
    auto get = [&](const char* k) { return cs.count(k) ? fmt(cs.at(k), 0) : std::string("–"); };
    md << " " << spread(sb::make_samples(v.total_samples)) << " | " << get("glslangValidator")
       << " / " << get("spirv-opt") << " / " << get("spirv-cross") << " |\n";
  }
  md << "\n## Sizes (fragment shader)\n\n| Variant | Baked raw bytes (lines) | Output bytes "
        "(lines) | "
        "× raw | Khronos CLI bytes | CLI output legal |\n|---|---|---|---|---|---|\n";
  for (const auto& v : per_variant) {
    md << "| " << v["variant"].get<std::string>() << " | " << v["raw_fragment_bytes"] << " ("
       << v["raw_fragment_lines"] << ") | " << v["fragment_bytes"] << " (" << v["fragment_lines"]
       << ") | ×" << fmt(v["size_ratio"], 2) << " | " << v["cli_fragment_bytes"] << " | "
       << (v["cli_valid"].get<bool>() ? "yes" : "**no**") << " |\n";
  }
  md << "\n## Driver: time to first frame (compile + link + first draw) at " << args.width << "x"
     << args.height
     << "\n\nMESA_SHADER_CACHE_DISABLE=true; each a fresh program in one OSMesa "
        "context; textures generated beforehand, uploaded within the timing.\n\n"
        "| Variant | Compile+link ms | First frame ms | × raw | Frame ms | × raw |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& f : frames) {
    auto s = [](const json& j) {
      return fmt(j["median"], 1) + " [" + fmt(j["min"], 1) + "–" + fmt(j["max"], 1) + "]";
    };
    md << "| " << f["variant"].get<std::string>() << " | " << s(f["compile_link_ms"]) << " | "
       << s(f["first_frame_ms"]) << " | "
       << (f.contains("first_frame_ratio") ? "×" + fmt(f["first_frame_ratio"], 2) : "–") << " | "
       << s(f["frame_ms"]) << " | "
       << (f.contains("frame_ratio") ? "×" + fmt(f["frame_ratio"], 2) : "–") << " |\n";
  }
  std::error_code ec;
  fs::create_directories(args.out, ec);
  std::string error;
  if (!sb::write_file_atomic(args.out / "pipeline.json", doc.dump(2) + "\n", &error) ||
      !sb::write_file_atomic(args.out / "pipeline.md", md.str(), &error)) {
    diags.error(sb::SourceLoc{args.out.string()}, error);
    return fail();
  }
  std::cout << md.str();
  return 0;
}
