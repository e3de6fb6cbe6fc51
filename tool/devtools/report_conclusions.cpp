// The report's conclusions (declared in report_writers.h): which variant to ship per platform
// and scene, and the targets, met or missed, each computed from results.json alone.
#include <functional>
#include <string>
#include <utility>

#include "devtools/report_format.h"
#include "devtools/report_writers.h"
#include "pipeline/target.h"

namespace sb {

using nlohmann::json;

namespace {

// The fastest of shaderbake's highp variants of this target that rendered and match raw, with
// its configuration at the headline point; null when there is none.
std::pair<const json*, const json*> fastest_equivalent(const json& doc, const std::string& scene,
                                                       const std::string& target) {
  const json* best = nullptr;
  const json* best_config = nullptr;
  for (const auto& p : doc["programs"]) {
    if (p["scene"] != scene || p["kind"] != "shaderbake" || p["target"] != target ||
        p["precision"] != "highp" || p["status"] != "ok" || p.value("walk_forced", false)) {
      continue;
    }
    const json* c = headline_config(doc, p["id"]);
    if (!c || c->value("equivalent_to_raw", false) == false) continue;
    double f = (*c)["frame_ms"]["median"].get<double>();
    if (!best || f < (*best_config)["frame_ms"]["median"].get<double>()) {
      best = &p;
      best_config = c;
    }
  }
  return {best, best_config};
}

// What the Khronos CLI pipeline gives for the same target, beside the shipped variant.
json cli_alternative(const json& doc, const json& cli) {
  json cj = {{"status", cli["status"]}, {"valid", cli.value("cli_valid", false)}};
  if (cli["status"] != "ok") return cj;
  if (cli.contains("first_frame_ratio")) cj["first_frame_ratio"] = cli["first_frame_ratio"];
  if (const json* cc = headline_config(doc, cli["id"])) {
    if (cc->contains("frame_ratio")) cj["frame_ratio"] = (*cc)["frame_ratio"];
    cj["vs_reference"] = cc->value("vs_reference", json());
  }
  return cj;
}

// The mediump twin of the shipped variant, for hosts without highp in fragment shaders.
json mediump_alternative(const json& doc, const std::string& mp, const json& m) {
  json mj = {{"program", mp}, {"status", m["status"]}};
  if (const json* mc = headline_config(doc, mp); mc && (*mc)["status"] == "ok") {
    if (mc->contains("frame_ratio")) mj["frame_ratio"] = (*mc)["frame_ratio"];
    mj["vs_reference"] = mc->value("vs_reference", json());
    mj["vs_raw"] = mc->value("vs_raw", json());
  }
  return mj;
}

// The variant to ship, its cost against the raw master of the same run, and its alternatives.
void describe_shipped(const json& doc, const json& p, const json& c, json& h) {
  h["ship"] = p["id"];
  h["opt"] = p["opt"];
  h["frame_ms"] = c["frame_ms"];
  h["first_frame_ms"] = p["first_frame_ms"];
  h["compile_link_ms"] = p["compile_link_ms"];
  h["fragment_bytes"] = p["fragment_bytes"];
  h["walk"] = p["walk"];
  if (p.contains("minified_bytes")) h["minified_bytes"] = p["minified_bytes"];
  if (p.contains("gpu")) h["gpu"] = p["gpu"];
  // Ratios only where the raw master of the same run rendered.
  if (c.contains("frame_ratio")) h["frame_ratio"] = c["frame_ratio"];
  for (const char* k : {"first_frame_ratio", "size_ratio"}) {
    if (p.contains(k)) h[k] = p[k];
  }
  h["tool_total_ms"] = p["tool_total_ms"];
  h["vs_reference"] = c.value("vs_reference", json());
  h["vs_raw"] = c.value("vs_raw", json());
  const std::string scene = h["scene"], target = h["target"];
  if (const json* cli = find_program(doc, scene + "/cli-" + target)) {
    h["cli"] = cli_alternative(doc, *cli);
  }
  std::string mp = std::string(p["id"]) + "-mediump";
  if (const json* m = find_program(doc, mp)) h["mediump"] = mediump_alternative(doc, mp, *m);
}

json headline(const json& doc) {
  json headline = json::array();
  for (const std::string& scene : scene_names(doc)) {
    for (Target t : all_targets()) {
      const char* platform = target_info(t).platform;
      const char* target = target_info(t).name;
      bool in_sweep = false;
      for (const auto& p : doc["programs"]) {
        in_sweep = in_sweep || (p["scene"] == scene && p["target"] == target);
      }
      if (!in_sweep) continue;
      json h = {{"platform", platform}, {"target", target}, {"scene", scene}};
      auto [best, best_config] = fastest_equivalent(doc, scene, target);
      if (!best) {
        // Still say that something was tried.
        h["ship"] = nullptr;
        h["note"] = "no variant of this target rendered and matched the raw master";
      } else {
        describe_shipped(doc, *best, *best_config, h);
      }
      headline.push_back(h);
    }
  }
  return headline;
}

// One walk's costs at the scene's headline point; null where the program did not run.
json walk_costs(const json& doc, const json& p) {
  json w = {{"program", p["id"]}, {"status", p["status"]}};
  if (p["status"] != "ok") return w;
  for (const char* k : {"first_frame_ms", "compile_link_ms", "fragment_bytes", "tool_total_ms"}) {
    w[k] = p[k];
  }
  if (const json* c = headline_config(doc, p["id"]); c && (*c)["status"] == "ok") {
    w["frame_ms"] = (*c)["frame_ms"];
    w["vs_raw"] = c->value("vs_raw", json());
  }
  return w;
}

// Flat loops against the BVH: per scene and target, the shipped variant beside its twin that
// walks the other way, and the BVH's cost as a multiple of the flat loops'.
json walks(const json& doc) {
  json out = json::array();
  for (const auto& twin : doc["programs"]) {
    if (!twin.value("walk_forced", false)) continue;
    std::string id = twin["id"];
    const json* shipped = find_program(doc, id.substr(0, id.rfind('-')));
    if (!shipped || (*shipped)["status"] != "ok") continue;
    json w = {{"scene", twin["scene"]}, {"target", twin["target"]}, {"ships", (*shipped)["walk"]}};
    bool ships_bvh = (*shipped)["walk"] == "bvh";
    w["flat"] = walk_costs(doc, ships_bvh ? twin : *shipped);
    w["bvh"] = walk_costs(doc, ships_bvh ? *shipped : twin);
    const json &f = w["flat"], &b = w["bvh"];
    const std::pair<const char*, const char*> ratios[] = {
        {"frame_ms", "frame_ratio"},
        {"first_frame_ms", "first_frame_ratio"},
        {"compile_link_ms", "compile_link_ratio"}};
    for (const auto& [k, ratio] : ratios) {
      if (f.contains(k) && b.contains(k)) {
        w[ratio] = b[k]["median"].get<double>() / f[k]["median"].get<double>();
      }
    }
    if (f.contains("fragment_bytes") && b.contains("fragment_bytes")) {
      w["size_ratio"] = b["fragment_bytes"].get<double>() / f["fragment_bytes"].get<double>();
    }
    out.push_back(w);
  }
  return out;
}

using AddTarget = std::function<void(const std::string&, bool, const std::string&)>;

// pro's variants as they ship (the default level): time to first frame and frame time
// against raw.
void add_speed_targets(const json& doc, const AddTarget& add) {
  bool met = true, any = false;
  std::string detail, frame_detail;
  bool frame_met = true;
  const std::string shipped(opt_level_name(kDefaultOptLevel));
  for (const auto& p : doc["programs"]) {
    if (p["scene"] != "pro" || p["kind"] != "shaderbake" || p["opt"] != shipped ||
        p["precision"] != "highp" || p["status"] != "ok" || !p.contains("first_frame_ratio") ||
        p.value("walk_forced", false)) {
      continue;
    }
    any = true;
    double r = p["first_frame_ratio"].get<double>();
    met = met && r <= 0.5;
    detail += std::string(detail.empty() ? "" : ", ") + std::string(p["id"]) + " ×" + fmt(r, 2);
    if (const json* c = headline_config(doc, p["id"]); c && c->contains("frame_ratio")) {
      double fr = (*c)["frame_ratio"].get<double>();
      frame_met = frame_met && fr <= 0.85;
      frame_detail +=
          std::string(frame_detail.empty() ? "" : ", ") + std::string(p["id"]) + " ×" + fmt(fr, 2);
    }
  }
  if (any) {
    add("pro as shipped: time to first frame <= 0.5 x raw", met, detail);
    add("pro as shipped: frame time <= 0.85 x raw", frame_met, frame_detail);
  } else {
    add("pro as shipped: time to first frame <= 0.5 x raw", false, "pro not in this sweep");
  }
}

void add_equivalence_target(const json& doc, const AddTarget& add) {
  int n = 0, bad = 0;
  std::string worst;
  double worst_share = -1;
  for (const auto& c : doc["configurations"]) {
    const json* p = find_program(doc, c["program"]);
    if (!p || (*p)["kind"] != "shaderbake" || (*p)["precision"] != "highp" ||
        !c.contains("equivalent_to_raw")) {
      continue;
    }
    ++n;
    if (!c["equivalent_to_raw"].get<bool>()) ++bad;
    double share = c["vs_raw"]["share_over"].get<double>();
    if (share > worst_share) {
      worst_share = share;
      worst = std::string(c["id"]) + ": " + fmt_diff(c["vs_raw"]);
    }
  }
  add("every optimised (highp) configuration within the equivalence tolerance of raw", bad == 0,
      std::to_string(n - bad) + " of " + std::to_string(n) + " within; worst " + worst);
}

// The BVH's targets for pro: frame <= 0.5x flat, first frame <= 1.2x flat.
void add_walk_targets(const json& doc, const AddTarget& add) {
  std::string frame, first;
  bool frame_met = true, first_met = true, any = false;
  for (const auto& w : doc["walks"]) {
    if (w["scene"] != "pro" || !w.contains("frame_ratio") || !w.contains("first_frame_ratio")) {
      continue;
    }
    any = true;
    double fr = w["frame_ratio"].get<double>(), ff = w["first_frame_ratio"].get<double>();
    frame_met = frame_met && fr <= 0.5;
    first_met = first_met && ff <= 1.2;
    std::string t = w["target"];
    frame += (frame.empty() ? "" : ", ") + t + " ×" + fmt(fr, 2);
    first += (first.empty() ? "" : ", ") + t + " ×" + fmt(ff, 2);
  }
  if (!any) return;
  add("pro through the BVH: frame time <= 0.5 x flat", frame_met, frame);
  add("pro through the BVH: time to first frame <= 1.2 x flat", first_met, first);
}

// The shipped variants (the default level, highp) against float64, at their headline point and
// named views.
void add_accuracy_target(const json& doc, const AddTarget& add) {
  int n = 0, bad = 0;
  double worst = 1e9;
  std::string worst_id;
  for (const auto& c : doc["configurations"]) {
    const json* p = find_program(doc, c["program"]);
    if (!p || (*p)["kind"] != "shaderbake" ||
        (*p)["opt"] != std::string(opt_level_name(kDefaultOptLevel)) ||
        (*p)["precision"] != "highp" || !c.contains("vs_reference")) {
      continue;
    }
    bool view = c["named_view"].get<bool>() || c["id"] == (*headline_config(doc, (*p)["id"]))["id"];
    if (!view) continue;
    ++n;
    double psnr =
        c["vs_reference"]["identical"].get<bool>() ? 1e9 : c["vs_reference"]["psnr"].get<double>();
    if (psnr < 45.0) ++bad;
    if (psnr < worst) {
      worst = psnr;
      worst_id = c["id"];
    }
  }
  const char* name = "PSNR >= 45 dB against float64 on every named view";
  if (n == 0) return add(name, false, "no float64 reference in this run");
  std::string scope =
      doc["sweep"] == "full" ? "every named view" : "the main view only (quick sweep)";
  add(name, bad == 0,
      std::to_string(n - bad) + " of " + std::to_string(n) + " shipped-variant views (" + scope +
          ") at >= 45 dB; lowest " + fmt(worst, 1) + " dB (" + worst_id + ")");
}

}  // namespace

void add_report_conclusions(json& doc) {
  doc["headline"] = headline(doc);
  doc["walks"] = walks(doc);
  // The targets, each with the numbers that decide it.
  json targets = json::array();
  AddTarget add = [&](const std::string& name, bool met, const std::string& detail) {
    targets.push_back({{"target", name}, {"met", met}, {"detail", detail}});
  };
  add_speed_targets(doc, add);
  add_walk_targets(doc, add);
  add_equivalence_target(doc, add);
  add_accuracy_target(doc, add);
  doc["targets"] = targets;
}

}  // namespace sb
