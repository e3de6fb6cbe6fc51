#include "devtools/report_plan.h"

#include <filesystem>

#include "build/build.h"
#include "pipeline/bake.h"
#include "runtime/live_settings.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

std::string short_target(Target t) {
  std::string n = target_info(t).name;
  return n.substr(4);  // "glsl330" -> "330"
}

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
    FramePoint p{v,
                 {{sbrt::setting_uniform(sbrt::Setting::kDepth), depth},
                  {sbrt::setting_uniform(sbrt::Setting::kShadows), shadows}}};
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

bool wanted(const ReportOptions& o, const std::string& scene, Target t) {
  if (o.variants.empty()) return true;
  for (const auto& v : o.variants) {
    if (v == scene || v == variant_name(scene, t)) return true;
  }
  return false;
}

// The scenes of the matrix that the options name, each loaded once, with their targets.
bool load_scenes(const ReportOptions& o, Sweep* sw, Diagnostics& diags) {
  auto matrix = load_variant_matrix(o.matrix_file, diags);
  if (!matrix) return false;
  std::map<std::string, Scene*> by_file;
  for (const auto& req : *matrix) {
    std::string stem = fs::path(req.scene_file).stem().string();
    if (!wanted(o, stem, req.target)) continue;
    if (!by_file.count(req.scene_file)) {
      auto scene = load_scene(req.scene_file, diags);
      if (!scene) return false;
      sw->scenes.push_back(std::make_unique<Scene>(std::move(*scene)));
      by_file[req.scene_file] = sw->scenes.back().get();
    }
    sw->targets[by_file[req.scene_file]].insert(req.target);
  }
  if (sw->scenes.empty()) {
    diags.error({}, "no variant matches the names given");
    return false;
  }
  return true;
}

ProgramSpec make_program(const Scene* s, ProgramKind kind, Target t, OptLevel opt, bool mediump,
                         const ScenePoints& sp, std::optional<Acceleration> walk = {}) {
  ProgramSpec p{s, kind, t, opt, mediump, walk, "", "", {}};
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
    if (walk) {
      const char* w = *walk == Acceleration::Bvh ? "bvh" : "flat";
      p.id += std::string("-") + w;
      p.label += std::string(" ") + w;
    }
  }
  // The named views are drawn by what ships (the default level, highp) and by the raw master.
  bool views = kind == ProgramKind::Raw ||
               (kind == ProgramKind::Shaderbake && opt == kDefaultOptLevel && !mediump && !walk);
  for (std::size_t i = 0; i < sp.points.size(); ++i) {
    if (views || !sp.is_view[i]) p.points.push_back(i);
  }
  return p;
}

// How the scene's shipped variants walk it: the bake's resolved "acceleration", or nothing
// where the walk cannot change (the bake fails, or the geometry is in a texture).
std::optional<std::string> shipped_walk(const Scene& s, const ReportOptions& o) {
  Diagnostics ignored;  // the run bakes again and records any error with the programs
  BakeOptions bo{o.shader_dir.empty() ? default_shader_dir() : o.shader_dir};
  auto baked = bake_scene(s, bo, ignored);
  if (!baked || !baked->data.empty()) return std::nullopt;
  return baked->acceleration;
}

// A scene's programs: the raw master, shaderbake's variants per target and level (mediump too
// where the target's hosts may lack highp), the shipped variant walking the other way (flat
// against BVH), then the Khronos CLI baseline per target.
void add_programs(const Scene* s, const std::set<Target>& targets,
                  const std::vector<OptLevel>& opts, const ScenePoints& sp,
                  const std::optional<std::string>& walk, std::vector<ProgramSpec>* out) {
  auto add = [&](ProgramKind kind, Target t, OptLevel opt, bool mediump) {
    out->push_back(make_program(s, kind, t, opt, mediump, sp));
  };
  add(ProgramKind::Raw, Target::Glsl330, OptLevel::None, false);
  for (Target t : targets) {
    for (OptLevel opt : opts) add(ProgramKind::Shaderbake, t, opt, false);
    if (target_info(t).mediump_hosts) {
      for (OptLevel opt : opts) add(ProgramKind::Shaderbake, t, opt, true);
    }
    if (walk) {
      Acceleration other = *walk == "bvh" ? Acceleration::None : Acceleration::Bvh;
      out->push_back(
          make_program(s, ProgramKind::Shaderbake, t, kDefaultOptLevel, false, sp, other));
    }
  }
  // The CLI baseline runs `spirv-opt -O`, spirv-opt's own speed recipe.
  for (Target t : targets) add(ProgramKind::Cli, t, OptLevel::Speed, false);
}

}  // namespace

const char* program_kind_name(ProgramKind kind) {
  static const char* const kNames[] = {"raw", "shaderbake", "cli"};  // in ProgramKind's order
  return kNames[static_cast<int>(kind)];
}

std::optional<Sweep> plan_sweep(const ReportOptions& o, Diagnostics& diags) {
  Sweep sw;
  if (!load_scenes(o, &sw, diags)) return std::nullopt;
  const bool full = o.sweep == SweepSize::Full;
  sw.width = o.width > 0 ? o.width : (full ? 320 : 128);
  sw.height = o.height > 0 ? o.height : (full ? 240 : 96);
  std::vector<OptLevel> opts = {kDefaultOptLevel};
  if (full) opts = all_opt_levels();
  for (const auto& scene : sw.scenes) {
    const Scene* s = scene.get();
    sw.points[s] = scene_points(*s, o.sweep);
    add_programs(s, sw.targets[s], opts, sw.points[s], shipped_walk(*s, o), &sw.programs);
  }
  return sw;
}

}  // namespace sb
