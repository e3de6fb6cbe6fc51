#include "devtools/field_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/fsutil.h"
#include "devtools/field_record.h"
#include "devtools/report_format.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Markdown-safe: a renderer string may hold '|'.
std::string cell_text(std::string s) {
  std::replace(s.begin(), s.end(), '|', '/');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// The row a record belongs to: the (unmasked) renderer and the context's version.
std::string renderer_label(const json& host) {
  const std::string renderer = host.contains("unmasked_renderer")
                                   ? host["unmasked_renderer"].get<std::string>()
                                   : host["renderer"].get<std::string>();
  return cell_text(renderer + " · " + host["version"].get<std::string>());
}

// What one record says of one variant, reduced over its views.
struct Sample {
  std::string status, stage, why;
  double compile_link_ms = 0, first_frame_ms = 0, frame_ms = 0;
  bool checked = false;  // every view had a reference
  double worst_psnr = INFINITY, worst_share = 0;
  int max_diff = 0;
};

Sample sample_of(const json& v) {
  Sample s;
  s.status = v["status"];
  if (v.contains("why")) s.why = v["why"];
  if (v.contains("failure")) s.stage = v["failure"]["stage"];
  if (s.status != "ran") return s;
  s.compile_link_ms = v.value("compile_ms", 0.0) + v.value("link_ms", 0.0);
  s.first_frame_ms = v.value("first_frame_ms", 0.0);
  std::vector<double> frames;
  s.checked = v.contains("views") && !v["views"].empty();
  for (const auto& view : v.value("views", json::array())) {
    frames.push_back(view["median_frame_ms"]);
    if (!view.contains("psnr_db")) {
      s.checked = false;
      continue;
    }
    if (!view["psnr_db"].is_null())
      s.worst_psnr = std::min(s.worst_psnr, view["psnr_db"].get<double>());
    s.worst_share = std::max(s.worst_share, view["over_2_255"].get<double>());
    s.max_diff = std::max(s.max_diff, view["max_diff"].get<int>());
  }
  s.frame_ms = median(frames);
  return s;
}

// Several records of one renderer: medians of the times, the worst error, any failure.
json merge_cell(const std::vector<Sample>& samples) {
  json c = {{"records", samples.size()}};
  std::vector<double> cl, ff, fr;
  bool failed = false, ran = false, checked = true;
  double psnr = INFINITY, share = 0;
  int max_diff = 0;
  for (const Sample& s : samples) {
    if (s.status == "failed") {
      failed = true;
      c["stage"] = s.stage;
    } else if (s.status == "skipped") {
      c["why"] = s.why;
    } else {
      ran = true;
      cl.push_back(s.compile_link_ms);
      ff.push_back(s.first_frame_ms);
      fr.push_back(s.frame_ms);
      checked = checked && s.checked;
      psnr = std::min(psnr, s.worst_psnr);
      share = std::max(share, s.worst_share);
      max_diff = std::max(max_diff, s.max_diff);
    }
  }
  c["status"] = failed ? "failed" : ran ? "ran" : "skipped";
  if (!ran || failed) return c;
  c["compile_link_ms"] = median(cl);
  c["first_frame_ms"] = median(ff);
  c["frame_ms"] = median(fr);
  if (checked) {
    c["psnr_db"] = std::isinf(psnr) ? json(nullptr) : json(psnr);
    c["over_2_255"] = share;
    c["max_diff"] = max_diff;
  }
  return c;
}

bool read_record(const fs::path& file, std::vector<json>* out, Diagnostics& diags) {
  std::string error;
  auto text = read_file(file, &error, kMaxFieldRecordBytes);
  if (!text) {
    diags.error(SourceLoc{file.string(), 0, 0}, error);
    return false;
  }
  auto record = parse_field_record(*text, &error);
  if (!record) {
    diags.error(SourceLoc{file.string(), 0, 0}, "not a field record: " + error);
    return false;
  }
  out->push_back(std::move(*record));
  return true;
}

// The fastest variant of the scene that ran and matched its references on this renderer.
json ship_choice(const json& scene_cells) {
  const json* best = nullptr;
  std::string best_name;
  for (const auto& [name, c] : scene_cells.items()) {
    if (c["status"] != "ran" || !c.contains("over_2_255") ||
        c["over_2_255"].get<double>() > kFieldMatchShare) {
      continue;
    }
    if (best == nullptr || c["frame_ms"].get<double>() < (*best)["frame_ms"].get<double>()) {
      best = &c;
      best_name = name;
    }
  }
  if (best == nullptr) return nullptr;
  return {{"variant", best_name}, {"frame_ms", (*best)["frame_ms"]}};
}

}  // namespace

std::optional<json> merge_field_records(const std::vector<fs::path>& dirs, Diagnostics& diags) {
  std::vector<json> records;
  for (const fs::path& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) {
      if (!read_record(d, &records, diags)) return std::nullopt;
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.path().extension() == ".json" && e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      if (!read_record(f, &records, diags)) return std::nullopt;
    }
  }
  // label -> scene -> variant -> samples, labels in order of first appearance.
  std::vector<std::string> labels;
  std::map<std::string, std::map<std::string, std::map<std::string, std::vector<Sample>>>> rows;
  std::map<std::string, int> counts;
  for (const json& r : records) {
    const std::string label = renderer_label(r["host"]);
    if (!counts.count(label)) labels.push_back(label);
    ++counts[label];
    for (const auto& v : r["variants"]) rows[label][v["scene"]][v["name"]].push_back(sample_of(v));
  }
  json renderers = json::array();
  for (const std::string& label : labels) {
    json scenes = json::object(), ship = json::object();
    for (const auto& [scene, variants] : rows[label]) {
      for (const auto& [name, samples] : variants) scenes[scene][name] = merge_cell(samples);
      ship[scene] = ship_choice(scenes[scene]);
    }
    renderers.push_back(
        {{"label", label}, {"records", counts[label]}, {"scenes", scenes}, {"ship", ship}});
  }
  return json{{"records", records.size()}, {"renderers", renderers}};
}

std::vector<std::string> field_scenes(const json& field) {
  std::vector<std::string> out;
  for (const auto& r : field["renderers"]) {
    for (const auto& [scene, cells] : r["scenes"].items()) {
      if (std::find(out.begin(), out.end(), scene) == out.end()) out.push_back(scene);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

std::vector<std::string> scene_variants(const json& field, const std::string& scene) {
  std::vector<std::string> out;
  for (const auto& r : field["renderers"]) {
    if (!r["scenes"].contains(scene)) continue;
    for (const auto& [name, c] : r["scenes"][scene].items()) {
      if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string error_text(const json& c) {
  if (!c.contains("over_2_255")) return "no reference";
  const double share = c["over_2_255"].get<double>() * 100;
  const std::string psnr =
      c["psnr_db"].is_null() ? "identical" : fmt(c["psnr_db"].get<double>(), 1) + " dB";
  return psnr + ", max " + std::to_string(c["max_diff"].get<int>()) + ", >2/255 " + fmt(share, 2) +
         "%";
}

std::string cell_markdown(const json* c) {
  if (c == nullptr) return "not run";
  if ((*c)["status"] == "failed") return "**failed: " + (*c)["stage"].get<std::string>() + "**";
  if ((*c)["status"] == "skipped") return "–";
  return "c+l " + fmt((*c)["compile_link_ms"]) + " · first " + fmt((*c)["first_frame_ms"]) +
         " · frame " + fmt((*c)["frame_ms"], 2) + " ms · " + error_text(*c);
}

}  // namespace

std::string field_markdown(const json& field) {
  std::ostringstream md;
  md << "## Field records\n\n"
     << field["records"].get<std::size_t>() << " records, " << field["renderers"].size()
     << " renderers. Each cell: compile + link, first frame and median frame time (ms, at the "
        "reference size), then the worst view's error against the build's references (the raw "
        "master on llvmpipe), computed on that host from its own pixels; a failure names its "
        "stage; – : the host cannot run the variant.\n\n";
  const std::vector<std::string> scenes = field_scenes(field);
  md << "### Which variant to ship, by the field records\n\nThe fastest variant that ran with "
        "at most "
     << fmt(kFieldMatchShare * 100, 0) << "% of pixels over 2/255 at every view.\n\n| renderer |";
  for (const auto& s : scenes) md << " " << s << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < scenes.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& r : field["renderers"]) {
    md << "| " << r["label"].get<std::string>() << " |";
    for (const auto& s : scenes) {
      const json& choice = r["ship"].value(s, json(nullptr));
      md << " "
         << (!r["scenes"].contains(s) ? "not run"
             : choice.is_null()       ? "none matches"
                                      : choice["variant"].get<std::string>())
         << " |";
    }
    md << "\n";
  }
  for (const auto& scene : scenes) {
    const std::vector<std::string> variants = scene_variants(field, scene);
    md << "\n### " << scene << " on each renderer\n\n| renderer |";
    for (const auto& v : variants) md << " " << v << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < variants.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& r : field["renderers"]) {
      if (!r["scenes"].contains(scene)) continue;
      md << "| " << r["label"].get<std::string>() << " (" << r["records"] << ") |";
      for (const auto& v : variants) {
        const json& cells = r["scenes"][scene];
        md << " " << cell_markdown(cells.contains(v) ? &cells[v] : nullptr) << " |";
      }
      md << "\n";
    }
  }
  md << "\n";
  return md.str();
}

std::vector<FieldPoint> field_points(const json& field, const std::string& scene) {
  std::vector<FieldPoint> out;
  for (const auto& r : field["renderers"]) {
    if (!r["scenes"].contains(scene)) continue;
    for (const auto& [name, c] : r["scenes"][scene].items()) {
      if (c["status"] != "ran" || !c.contains("psnr_db")) continue;
      const double rmse =
          c["psnr_db"].is_null() ? 0.0 : 255.0 * std::pow(10.0, -c["psnr_db"].get<double>() / 20);
      out.push_back(
          {c["frame_ms"], rmse, name + " @ " + r["label"].get<std::string>().substr(0, 24)});
    }
  }
  return out;
}

}  // namespace sb
