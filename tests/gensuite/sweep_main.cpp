// shaderbake_gensweep: the generated-scene checks over many seeds (bench/gensuite.sh runs it),
// with a summary of what was compared. A scene that fails an owed check is shrunk (objects,
// views and lights removed one at a time, live settings pinned, while the failure stays) and
// written to --shrink-dir, ready to be kept in tests/data/gensuite/ as a regression test.
//
//   shaderbake_gensweep --first 0 --count 1000 [--size 40x30] [--no-egl] [--no-reference]
//                       [--softpipe] [--softpipe-every N] [--shrink-dir DIR] [--scene-dir DIR]
//                       [--source-dir DIR]
// --softpipe adds glsl330 under softpipe against llvmpipe (a child process per frame) on every
// seed; --softpipe-every N only on seeds that are multiples of N, as the test suite does.
// --scene-dir writes every seed's scene there (genSEED.json), to render or inspect one.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/fsutil.h"
#include "gensuite/check.h"
#include "gensuite/scene_gen.h"
#include "scene/scene.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sb;
using namespace sb::gen;

namespace {

struct Args {
  int first = 0, count = 100, width = 40, height = 30;
  bool egl = true, reference = true;
  int softpipe_every = 0;  // 0: never; 1: every seed
  fs::path shrink_dir, scene_dir, source_dir = SB_SOURCE_DIR;
};

// The owed checks that fail, by name ("glsl330 vs raw (OSMesa)"), or the error.
std::vector<std::string> failures(const json& scene_json, const CheckOptions& options,
                                  SceneReport* report_out = nullptr) {
  Diagnostics diags;
  CheckOptions with_text = options;
  with_text.scene_text = scene_json.dump();
  auto scene = parse_scene(with_text.scene_text, "shrink.json", diags);
  if (!scene) return {"invalid: " + format_diagnostics(diags)};
  SceneReport report = check_scene(*scene, with_text);
  std::vector<std::string> out;
  if (!report.error.empty()) out.push_back("error: " + report.error);
  for (const Comparison& c : report.comparisons) {
    if (!within_bound(c) && std::find(out.begin(), out.end(), c.what) == out.end()) {
      out.push_back(c.what);
    }
  }
  if (report_out) *report_out = std::move(report);
  return out;
}

// The array without element i.
json without(const json& array, std::size_t i) {
  json out = json::array();
  for (std::size_t j = 0; j < array.size(); ++j) {
    if (j != i) out.push_back(array[j]);
  }
  return out;
}

// Greedy shrinking: drop one piece at a time while the first failure stays. Only the failing
// comparison is rerun (CheckOptions::only).
json shrink(json scene, const std::string& failure, CheckOptions options) {
  options.only = failure;
  auto still_fails = [&](const json& candidate) {
    auto f = failures(candidate, options);
    return std::find(f.begin(), f.end(), failure) != f.end();
  };
  auto try_change = [&](const json& candidate) {
    if (!still_fails(candidate)) return false;
    scene = candidate;
    return true;
  };
  bool progress = true;
  while (progress) {
    progress = false;
    for (std::size_t i = scene["objects"].size(); i-- > 0;) {
      json c = scene;
      c["objects"] = without(scene["objects"], i);
      progress |= try_change(c);
    }
    if (scene.contains("views")) {
      json c = scene;
      c.erase("views");
      progress |= try_change(c);
    }
    for (std::size_t i = scene["lights"].size(); i-- > 1;) {
      json c = scene;
      c["lights"] = without(scene["lights"], i);
      progress |= try_change(c);
    }
    std::vector<std::string> live;
    for (auto it = scene["settings"].begin(); it != scene["settings"].end(); ++it) {
      if (it.value().contains("mode") && it.value()["mode"] == "live") live.push_back(it.key());
    }
    for (const std::string& name : live) {
      json c = scene;
      c["settings"][name]["mode"] = "pinned";
      progress |= try_change(c);
    }
  }
  return scene;
}

bool parse_args(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (s == "--first") {
      a->first = std::atoi(value().c_str());
    } else if (s == "--count") {
      a->count = std::atoi(value().c_str());
    } else if (s == "--size") {
      std::string v = value();
      if (std::sscanf(v.c_str(), "%dx%d", &a->width, &a->height) != 2) return false;
    } else if (s == "--no-egl") {
      a->egl = false;
    } else if (s == "--no-reference") {
      a->reference = false;
    } else if (s == "--softpipe") {
      a->softpipe_every = 1;
    } else if (s == "--softpipe-every") {
      a->softpipe_every = std::atoi(value().c_str());
      if (a->softpipe_every <= 0) return false;
    } else if (s == "--shrink-dir") {
      a->shrink_dir = value();
    } else if (s == "--scene-dir") {
      a->scene_dir = value();
    } else if (s == "--source-dir") {
      a->source_dir = value();
    } else {
      return false;
    }
  }
  return a->count > 0 && a->width > 0 && a->height > 0;
}

struct Worst {
  double value = -1;
  std::string where;
};

// What the sweep adds up over its scenes.
struct Totals {
  long long frames = 0, pixels = 0, owed = 0, identical = 0, bvh_scenes = 0;
  int failed_scenes = 0;
  std::map<std::string, Worst> worst_share, worst_max;  // by comparison kind
  std::vector<double> ref_psnr;
  Worst lowest_ref{1e9, ""};  // the frame with the lowest raw-vs-float64 PSNR

  // Adds one scene's comparisons; returns its lowest raw-vs-float64 PSNR (1e9: none).
  double add(int seed, const SceneReport& report) {
    frames += report.frames;
    bvh_scenes += report.acceleration == "bvh";
    double scene_ref = 1e9;
    for (const Comparison& c : report.comparisons) {
      pixels += c.diff.pixels;
      std::string kind = c.what;
      std::string where = "seed " + std::to_string(seed) + ", " + c.frame;
      if (c.owed == Owed::Identical) {
        ++owed;
        identical += c.diff.max_diff == 0;
        kind = "optimised/bvh vs raw (owed identical)";
      }
      if (c.owed == Owed::Measured) {
        scene_ref = std::min(scene_ref, c.diff.psnr);
        if (c.diff.psnr < lowest_ref.value) lowest_ref = {c.diff.psnr, where};
      }
      if (c.diff.share_over > worst_share[kind].value)
        worst_share[kind] = {c.diff.share_over, where};
      if (c.diff.max_diff > worst_max[kind].value)
        worst_max[kind] = {double(c.diff.max_diff), where};
    }
    if (scene_ref < 1e9) ref_psnr.push_back(scene_ref);
    return scene_ref;
  }

  void print_summary(const Args& args) {
    std::sort(ref_psnr.begin(), ref_psnr.end());
    std::printf(
        "\nSUMMARY: %d scenes (seeds %d..%d), %lld frames at %dx%d, %lld pixel comparisons\n",
        args.count, args.first, args.first + args.count - 1, frames, args.width, args.height,
        pixels);
    std::printf(
        "SUMMARY: %lld bvh scenes; owed-identical comparisons: %lld of %lld at max diff 0 "
        "(%.3f%%); scenes failing: %d\n",
        bvh_scenes, identical, owed, owed ? 100.0 * identical / owed : 100.0, failed_scenes);
    for (const auto& [kind, w] : worst_share) {
      std::printf("WORST | %s | share over 2/255 %.4f%% (%s) | max diff %d (%s)\n", kind.c_str(),
                  100.0 * w.value, w.where.c_str(), int(worst_max[kind].value),
                  worst_max[kind].where.c_str());
    }
    if (ref_psnr.empty()) return;
    auto at = [&](double q) {
      return ref_psnr[std::min(ref_psnr.size() - 1, std::size_t(q * ref_psnr.size()))];
    };
    std::printf(
        "FLOAT64 | raw vs float64, each scene's worst frame: min %.1f dB (%s), 10%% %.1f dB, "
        "median %.1f dB\n",
        ref_psnr.front(), lowest_ref.where.c_str(), at(0.1), at(0.5));
  }
};

bool write_scene(const fs::path& dir, int seed, const json& scene) {
  std::string error;
  fs::create_directories(dir);
  fs::path out = dir / ("gen" + std::to_string(seed) + ".json");
  if (write_file_atomic(out, scene.dump(2) + "\n", &error)) return true;
  std::fprintf(stderr, "%s\n", error.c_str());
  return false;
}

void write_shrunk(const Args& args, int seed, const json& scene, const std::string& failure,
                  const CheckOptions& options) {
  json small = shrink(scene, failure, options);
  std::string error;
  fs::create_directories(args.shrink_dir);
  fs::path out = args.shrink_dir / ("gen" + std::to_string(seed) + "-shrunk.json");
  if (write_file_atomic(out, small.dump(2) + "\n", &error)) {
    std::printf("  shrunk to %zu objects: %s\n", small["objects"].size(), out.c_str());
  } else {
    std::printf("  could not write the shrunk scene: %s\n", error.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, &args)) {
    std::fprintf(
        stderr,
        "usage: shaderbake_gensweep [--first N] [--count N] [--size WxH] [--no-egl] "
        "[--no-reference] [--softpipe] [--softpipe-every N] [--shrink-dir DIR] [--scene-dir DIR] "
        "[--source-dir DIR]\n");
    return 2;
  }
  CheckOptions options;
  options.width = args.width;
  options.height = args.height;
  options.egl = args.egl;
  options.reference = args.reference;
  options.shader_dir = args.source_dir / "shaders_src";

  Totals totals;
  for (int seed = args.first; seed < args.first + args.count; ++seed) {
    SceneTraits traits;
    json scene = generate_scene(static_cast<std::uint64_t>(seed), &traits);
    if (!args.scene_dir.empty() && !write_scene(args.scene_dir, seed, scene)) return 1;
    bool softpipe = args.softpipe_every > 0 && seed % args.softpipe_every == 0;
    options.softpipe_cli = softpipe ? SB_SHADERBAKE_EXE : "";
    SceneReport report;
    std::vector<std::string> fails = failures(scene, options, &report);
    const double scene_ref = totals.add(seed, report);
    std::string patterns;
    for (const auto& p : traits.patterns) patterns += " " + p;
    std::printf("seed %d: %s, %d frames, float64 %.1f dB, %s%s\n", seed,
                report.acceleration.c_str(), report.frames, scene_ref < 1e9 ? scene_ref : 0.0,
                fails.empty() ? "pass" : ("FAIL: " + fails.front()).c_str(), patterns.c_str());
    std::fflush(stdout);
    if (fails.empty()) continue;
    ++totals.failed_scenes;
    if (!args.shrink_dir.empty()) write_shrunk(args, seed, scene, fails.front(), options);
  }
  totals.print_summary(args);
  return totals.failed_scenes == 0 ? 0 : 1;
}
