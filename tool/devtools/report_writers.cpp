#include "devtools/report_writers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "devtools/field_report.h"
#include "devtools/report_format.h"
#include "devtools/report_gpu.h"

namespace sb {
namespace {

using nlohmann::json;

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void md_method(const json& doc, std::ostringstream& md) {
  const json& m = doc["machine"];
  md << "# shaderbake report\n\n";
  md << "- Machine: " << m["cpu"].get<std::string>() << ", " << m["cores"] << " cores\n";
  md << "- Driver: " << m["gl_renderer"].get<std::string>() << " — OpenGL "
     << m["gl_version"].get<std::string>() << " (Mesa " << m["mesa_version"].get<std::string>()
     << ", OSMesa)\n";
  md << "- GPU: " << m["gpu"].get<std::string>() << "\n";
  md << "- Sweep: " << doc["sweep"].get<std::string>() << ", " << doc["size"][0] << "x"
     << doc["size"][1] << ", " << doc["programs"].size() << " programs, "
     << doc["configurations"].size() << " configurations, wall " << fmt(doc["wall_s"], 1) << " s\n";
  const json& me = doc["method"];
  md << "- Method: frame time = median [min–max] of " << me["frames"] << " frames after "
     << me["warmup_frames"]
     << " warm-up; time to first frame and compile+link = median [min–max] of "
     << me["first_frame_reps"]
     << " fresh programs (compile + link + texture upload + first draw + glFinish), "
        "MESA_SHADER_CACHE_DISABLE="
     << me["shader_cache_disabled"].get<std::string>()
     << ". Ratios (×) are against the raw baked master measured in the same run. Error: "
        "against the float64 reference and the raw master, 8-bit RGB; tolerance for "
        "\"equivalent\": <= "
     << fmt(100.0 * doc["tolerance"]["max_share_over"].get<double>(), 1)
     << "% of pixels over 1/255 and PSNR >= " << doc["tolerance"]["min_psnr"] << " dB.\n\n";
}

void md_headline_row(const json& h, std::ostringstream& md) {
  md << "| " << h["platform"].get<std::string>() << " | " << h["scene"].get<std::string>() << " | ";
  if (h["ship"].is_null()) {
    md << "**none**: " << h["note"].get<std::string>() << " | | | | | | | | | |\n";
    return;
  }
  md << "`" << h["ship"].get<std::string>() << "` (" << h.value("walk", "?") << ") | "
     << fmt_ms(h["frame_ms"]) << " | " << fmt_ratio(h, "frame_ratio") << " | "
     << fmt_ms(h["first_frame_ms"]) << " | " << fmt_ratio(h, "first_frame_ratio") << " | "
     << h["fragment_bytes"] << " (" << fmt_ratio(h, "size_ratio") << ")";
  if (h.contains("minified_bytes")) md << ", minified " << h["minified_bytes"];
  md << " | " << fmt_psnr(h["vs_reference"]) << " | " << fmt_psnr(h["vs_raw"]) << " | ";
  if (h.contains("cli")) {
    const json& c = h["cli"];
    md << (c["valid"].get<bool>() ? "legal" : "**illegal** for the target");
    if (c["status"] == "ok") {
      md << ", frame " << fmt_ratio(c, "frame_ratio") << ", first frame "
         << fmt_ratio(c, "first_frame_ratio") << " raw";
    } else {
      md << ", does not run";
    }
  }
  md << " | " << (h.contains("gpu") ? gpu_headline_cell(h["gpu"]) : "–") << " |\n";
}

void md_headline(const json& doc, std::ostringstream& md) {
  md << "## Which variant should I ship, and what does it cost?\n\n";
  md << "| Platform | Scene | Ship | Frame ms | × raw | First frame ms | × raw | Fragment bytes "
        "(× raw) | vs float64 | vs raw | Khronos CLI instead | ACO waves/SIMD per family, "
        "spills |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& h : doc["headline"]) md_headline_row(h, md);
  for (const auto& h : doc["headline"]) {
    if (!h.contains("mediump")) continue;
    const json& mp = h["mediump"];
    md << "\n"
       << h["platform"].get<std::string>() << ", " << h["scene"].get<std::string>()
       << ", where the host has no highp in fragment shaders: `" << mp["program"].get<std::string>()
       << "` ";
    if (mp["status"] == "ok" && mp.contains("vs_raw")) {
      md << "costs " << fmt_ratio(mp, "frame_ratio") << " raw per frame and loses accuracy: vs "
         << "raw " << fmt_diff(mp["vs_raw"]) << "; vs float64 " << fmt_diff(mp["vs_reference"])
         << ".\n";
    } else {
      md << "failed.\n";
    }
  }
}

void md_targets(const json& doc, std::ostringstream& md) {
  md << "\n## Targets\n\n";
  for (const auto& t : doc["targets"]) {
    md << "- " << (t["met"].get<bool>() ? "**met**" : "**missed**") << ": "
       << t["target"].get<std::string>() << " — " << t["detail"].get<std::string>() << "\n";
  }
  md << "- The whole eight-variant build (<= 1 s wall, <= 1/3 of the CLI pipeline, < 300 MB): "
        "measured by bench/pipeline_bench, see bench/results/pipeline.md.\n";
}

// "12.3 / 45.6 (×3.71)": flat, then the BVH and its multiple of flat.
std::string flat_bvh(const json& w, const char* key, const char* ratio) {
  auto cell = [&](const json& side) {
    if (!side.contains(key)) return std::string("–");
    const json& v = side[key];
    return v.is_object() ? fmt(v["median"].get<double>(), 1) : v.dump();
  };
  return cell(w["flat"]) + " / " + cell(w["bvh"]) + " (" + fmt_ratio(w, ratio) + ")";
}

void md_walks(const json& doc, std::ostringstream& md) {
  if (!doc.contains("walks") || doc["walks"].empty()) return;
  md << "\n## Flat loops against the BVH\n\nEach shipped variant (the default level, highp) beside "
        "its twin with \"acceleration\" forced the other way; each cell is flat / BVH (BVH × "
        "flat), at the headline point.\n\n| Scene | Target | Ships | Frame ms | First frame ms | "
        "Compile+link ms | Fragment bytes | Both vs raw |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& w : doc["walks"]) {
    md << "| " << w["scene"].get<std::string>() << " | " << w["target"].get<std::string>() << " | "
       << w["ships"].get<std::string>() << " | " << flat_bvh(w, "frame_ms", "frame_ratio") << " | "
       << flat_bvh(w, "first_frame_ms", "first_frame_ratio") << " | "
       << flat_bvh(w, "compile_link_ms", "compile_link_ratio") << " | "
       << flat_bvh(w, "fragment_bytes", "size_ratio") << " | "
       << fmt_psnr(w["flat"].value("vs_raw", json())) << " / "
       << fmt_psnr(w["bvh"].value("vs_raw", json())) << " |\n";
  }
}

void md_programs(const json& doc, std::ostringstream& md) {
  md << "\n## Programs\n\n| Program | Status | Tool ms (stages) | Fragment bytes / lines | × raw "
        "| Compile+link ms | First frame ms | × raw |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : doc["programs"]) {
    md << "| `" << p["id"].get<std::string>() << "` | ";
    if (p["status"] != "ok") {
      std::string e = p.value("error", "");
      std::replace(e.begin(), e.end(), '\n', ' ');
      if (e.size() > 300) e = e.substr(0, 300) + "…";
      std::replace(e.begin(), e.end(), '|', '/');
      md << "**failed**: " << e << " | | | | | | |\n";
      continue;
    }
    md << "ok";
    if (p.contains("cli_valid")) md << (p["cli_valid"].get<bool>() ? ", legal" : ", **illegal**");
    if (p["uninitialized_warnings"].get<bool>()) md << ", Mesa: used uninitialized";
    md << " | " << fmt(p["tool_total_ms"].get<double>(), 1) << " (";
    bool first = true;
    for (const auto& [stage, ms] : p["tool_ms"].items()) {
      md << (first ? "" : ", ") << stage << " " << fmt(ms.get<double>(), 1);
      first = false;
    }
    md << ") | " << p["fragment_bytes"] << " / " << p["fragment_lines"] << " | "
       << fmt_ratio(p, "size_ratio") << " | " << fmt_ms(p["compile_link_ms"]) << " | "
       << fmt_ms(p["first_frame_ms"]) << " | " << fmt_ratio(p, "first_frame_ratio") << " |\n";
  }
}

void md_configurations(const json& doc, std::ostringstream& md) {
  md << "\n## Configurations\n\n| Configuration | Frame ms | × raw | vs float64 | vs raw | "
        "Equivalent |\n|---|---|---|---|---|---|\n";
  for (const auto& c : doc["configurations"]) {
    md << "| `" << c["id"].get<std::string>() << "` | ";
    if (c["status"] != "ok") {
      md << "**failed** (see programs) | | | | |\n";
      continue;
    }
    md << fmt_ms(c["frame_ms"]) << " | " << fmt_ratio(c, "frame_ratio") << " | "
       << fmt_diff(c.value("vs_reference", json())) << " | " << fmt_diff(c.value("vs_raw", json()))
       << " | "
       << (c.contains("equivalent_to_raw") ? (c["equivalent_to_raw"].get<bool>() ? "yes" : "**no**")
                                           : "–")
       << " |\n";
  }
}

void md_references(const json& doc, std::ostringstream& md) {
  md << "\n## Float64 reference renders\n\n";
  for (const auto& r : doc["references"]) {
    md << "- " << r["scene"].get<std::string>() << " " << r["point"].get<std::string>() << ": "
       << (r["status"] == "ok" ? fmt(r["ms"].get<double>(), 0) + " ms"
                               : "failed: " + r.value("error", std::string()))
       << "\n";
  }
}

}  // namespace

std::string report_markdown(const json& doc) {
  std::ostringstream md;
  if (!doc.contains("programs")) {  // `report --field-only`: the field records alone
    md << "# shaderbake field report\n\n" << field_markdown(doc["field"]);
    return md.str();
  }
  md_method(doc, md);
  md_headline(doc, md);
  if (doc.contains("field")) md << field_markdown(doc["field"]);
  md_targets(doc, md);
  md_walks(doc, md);
  md_gpu_section(doc, md);
  md_programs(doc, md);
  md_configurations(doc, md);
  md_references(doc, md);
  return md.str();
}

namespace {

struct Point {
  double x, x_lo, x_hi, y;
  std::string label;
  bool front = false;
};

double log_y(double v) {
  return std::log10(std::max(v, 0.01));
}

// The plot's frame: pixel size, margins and the data range it maps.
struct Frame {
  double W = 760, H = 420, L = 70, R = 150, T = 30, B = 50;
  double xmax = 0, ymin = 1e9, ymax = -1e9;  // ymin, ymax: decades
  double sx(double x) const { return L + (W - L - R) * x / xmax; }
  double sy(double y) const { return T + (H - T - B) * (1 - (log_y(y) - ymin) / (ymax - ymin)); }
};

// Sorts by frame time and marks the points that nothing both faster and more accurate beats.
void mark_pareto_front(std::vector<Point>& pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  double best = 1e300;
  for (auto& p : pts) {
    if (p.y < best) {
      p.front = true;
      best = p.y;
    }
  }
}

void scatter_axes(const Frame& f, const std::string& ylabel, std::ostringstream& s) {
  const double W = f.W, H = f.H, L = f.L, R = f.R, T = f.T, B = f.B;
  s << "<line x1=\"" << L << "\" y1=\"" << H - B << "\" x2=\"" << W - R << "\" y2=\"" << H - B
    << "\" class=\"axis\"/><line x1=\"" << L << "\" y1=\"" << T << "\" x2=\"" << L << "\" y2=\""
    << H - B << "\" class=\"axis\"/>\n";
  for (int i = 0; i <= 5; ++i) {
    double x = f.xmax * i / 5;
    s << "<text x=\"" << f.sx(x) << "\" y=\"" << H - B + 16
      << "\" class=\"tick\" text-anchor=\"middle\">" << fmt(x, x < 10 ? 1 : 0) << "</text>\n";
  }
  for (double e = f.ymin; e <= f.ymax; e += 1) {
    double v = std::pow(10.0, e);
    s << "<text x=\"" << L - 6 << "\" y=\"" << f.sy(v) + 4
      << "\" class=\"tick\" text-anchor=\"end\">"
      << (e < 0 ? fmt(v, static_cast<int>(-e)) : fmt(v, 0)) << "</text>"
      << "<line x1=\"" << L << "\" y1=\"" << f.sy(v) << "\" x2=\"" << W - R << "\" y2=\"" << f.sy(v)
      << "\" class=\"grid\"/>\n";
  }
  s << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 10
    << "\" text-anchor=\"middle\" class=\"label\">frame time, ms (median; bar: min–max)</text>\n";
  s << "<text transform=\"translate(16," << (T + H - B) / 2
    << ") rotate(-90)\" text-anchor=\"middle\" "
       "class=\"label\">"
    << html_escape(ylabel) << " (log)</text>\n";
}

// Each point with its min–max whisker and a label moved off the labels already placed.
void scatter_points(const Frame& f, const std::vector<Point>& pts, std::ostringstream& s) {
  std::vector<std::pair<double, double>> placed;  // label anchor positions
  for (const auto& p : pts) {
    double x = f.sx(p.x), y = f.sy(p.y);
    s << "<line x1=\"" << f.sx(p.x_lo) << "\" y1=\"" << y << "\" x2=\"" << f.sx(p.x_hi)
      << "\" y2=\"" << y << "\" class=\"whisker\"/>";
    s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" class=\""
      << (p.front ? "pt front-pt" : "pt") << "\"><title>" << html_escape(p.label) << ": "
      << fmt(p.x, 2) << " ms, " << fmt(p.y, 3) << "</title></circle>\n";
    double ly = y + 4;
    for (int attempt = 0; attempt < 20; ++attempt) {
      bool clash = false;
      for (auto [px, py] : placed)
        clash = clash || (std::abs(px - x) < 70 && std::abs(py - ly) < 11);
      if (!clash) break;
      ly += (attempt % 2 ? -1 : 1) * 11.0 * (attempt + 1);
    }
    placed.push_back({x, ly});
    s << "<text x=\"" << x + 7 << "\" y=\"" << ly << "\" class=\"ptlabel"
      << (p.front ? " front-label" : "") << "\">" << html_escape(p.label) << "</text>\n";
  }
}

// Error against frame time for one scene, the Pareto front (nothing both faster and more
// accurate) marked in red and every point labelled.
std::string scatter_svg(std::vector<Point> pts, const std::string& title,
                        const std::string& ylabel) {
  Frame f;
  for (const auto& p : pts) {
    f.xmax = std::max(f.xmax, p.x_hi);
    f.ymin = std::min(f.ymin, log_y(p.y));
    f.ymax = std::max(f.ymax, log_y(p.y));
  }
  f.xmax = f.xmax > 0 ? f.xmax * 1.08 : 1;
  f.ymin = std::floor(f.ymin);
  f.ymax = std::max(std::ceil(f.ymax), f.ymin + 1);
  mark_pareto_front(pts);
  std::ostringstream s;
  s << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f.W << "\" height=\""
    << f.H << "\" viewBox=\"0 0 " << f.W << " " << f.H << "\" role=\"img\" aria-label=\""
    << html_escape(title) << "\">\n";
  s << "<text x=\"" << f.L << "\" y=\"18\" class=\"title\">" << html_escape(title) << "</text>\n";
  scatter_axes(f, ylabel, s);
  std::string front_path;
  for (const auto& p : pts) {
    if (!p.front) continue;
    front_path += (front_path.empty() ? "M" : " L") + fmt(f.sx(p.x), 1) + "," + fmt(f.sy(p.y), 1);
  }
  if (!front_path.empty()) s << "<path d=\"" << front_path << "\" class=\"front\"/>\n";
  scatter_points(f, pts, s);
  s << "<text x=\"" << f.W - f.R + 10 << "\" y=\"" << f.T + 10
    << "\" class=\"legend front-label\">● Pareto front</text><text x=\"" << f.W - f.R + 10
    << "\" y=\"" << f.T + 26 << "\" class=\"legend\">○ dominated</text>\n";
  s << "</svg>\n";
  return s.str();
}

struct Bar {
  std::string label;
  double median, lo, hi;
  double ratio;  // against raw; 0 for raw itself
};

std::string bars_svg(const std::vector<Bar>& bars, double raw, const std::string& title) {
  const double W = 760, L = 150, R = 90, T = 30, row = 22;
  const double H = T + row * bars.size() + 40;
  double xmax = raw;
  for (const auto& b : bars) xmax = std::max(xmax, b.hi);
  xmax *= 1.05;
  auto sx = [&](double x) { return L + (W - L - R) * x / xmax; };
  std::ostringstream s;
  s << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\""
    << H << "\" viewBox=\"0 0 " << W << " " << H << "\" role=\"img\" aria-label=\""
    << html_escape(title) << "\">\n<text x=\"10\" y=\"18\" class=\"title\">" << html_escape(title)
    << "</text>\n";
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    double y = T + row * i;
    s << "<text x=\"" << L - 6 << "\" y=\"" << y + 14 << "\" text-anchor=\"end\" class=\"tick\">"
      << html_escape(b.label) << "</text><rect x=\"" << L << "\" y=\"" << y + 3 << "\" width=\""
      << sx(b.median) - L << "\" height=\"" << row - 6 << "\" class=\""
      << (b.ratio == 0 ? "bar raw" : "bar") << "\"><title>" << html_escape(b.label) << ": "
      << fmt(b.median, 1) << " ms</title></rect><line x1=\"" << sx(b.lo) << "\" y1=\""
      << y + row / 2 << "\" x2=\"" << sx(b.hi) << "\" y2=\"" << y + row / 2
      << "\" class=\"whisker\"/>"
      << "<text x=\"" << sx(b.hi) + 5 << "\" y=\"" << y + 14 << "\" class=\"tick\">"
      << fmt(b.median, 0) << " ms" << (b.ratio > 0 ? " ×" + fmt(b.ratio, 2) : " (raw)")
      << "</text>\n";
  }
  double ybottom = T + row * bars.size();
  s << "<line x1=\"" << sx(raw) << "\" y1=\"" << T << "\" x2=\"" << sx(raw) << "\" y2=\"" << ybottom
    << "\" class=\"rawline\"/><text x=\"" << sx(raw) << "\" y=\"" << ybottom + 14
    << "\" text-anchor=\"middle\" class=\"tick\">raw " << fmt(raw, 0) << " ms</text>\n";
  s << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 6
    << "\" text-anchor=\"middle\" class=\"label\">time to first frame, ms (median; line: min–max)"
       "</text>\n</svg>\n";
  return s.str();
}

// Markdown's inline marks, dropped for the page.
std::string plain(std::string s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '`') continue;
    if (s[i] == '*' && i + 1 < s.size() && s[i + 1] == '*') {
      ++i;
      continue;
    }
    out += s[i];
  }
  return html_escape(out);
}

std::string md_table_to_html(const std::string& md) {
  // The report's tables, rendered from the same Markdown text so page and file agree.
  std::istringstream in(md);
  std::ostringstream out;
  bool table = false, header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|", 0) != 0) {
      if (table) out << "</table>\n";
      table = false;
      if (line.rfind("## ", 0) == 0)
        out << "<h2>" << plain(line.substr(3)) << "</h2>\n";
      else if (line.rfind("# ", 0) == 0)
        continue;
      else if (line.rfind("- ", 0) == 0)
        out << "<p class=\"item\">" << plain(line.substr(2)) << "</p>\n";
      else if (!line.empty())
        out << "<p>" << plain(line) << "</p>\n";
      continue;
    }
    if (line.find("|---") == 0) continue;
    if (!table) {
      out << "<table>\n";
      table = true;
      header = true;
    }
    out << "<tr>";
    std::string cell;
    std::istringstream cells(line.substr(1));
    while (std::getline(cells, cell, '|')) {
      out << (header ? "<th>" : "<td>") << plain(cell) << (header ? "</th>" : "</td>");
    }
    out << "</tr>\n";
    header = false;
  }
  if (table) out << "</table>\n";
  return out.str();
}

}  // namespace

namespace {

const char kPageHead[] =
    "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
    "<title>shaderbake report</title>\n<style>\n"
    "body{font:14px/1.4 sans-serif;margin:24px;color:#222;max-width:1400px}"
    "table{border-collapse:collapse;margin:8px 0 20px}td,th{border:1px solid #ccc;"
    "padding:3px 6px;font-size:12px;text-align:left}th{background:#f3f3f3}"
    ".plot{background:#fff;border:1px solid #ddd;margin:6px "
    "0}.title{font-weight:bold;font-size:13px}"
    ".axis{stroke:#333}.grid{stroke:#eee}.tick{font-size:11px;fill:#444}.label{font-size:12px}"
    ".pt{fill:#fff;stroke:#36c;stroke-width:1.5}.front-pt{fill:#d22;stroke:#d22}"
    ".front{fill:none;stroke:#d22;stroke-width:1.5;stroke-dasharray:4 2}"
    ".ptlabel{font-size:10px;fill:#335}.front-label{fill:#b11;font-weight:bold}"
    ".legend{font-size:11px}.whisker{stroke:#999}.bar{fill:#6a9be0}.raw{fill:#aaa}"
    ".rawline{stroke:#d22;stroke-dasharray:5 3}"
    ".thumbs{display:flex;flex-wrap:wrap;gap:8px}.thumbs figure{margin:0;font-size:11px}"
    ".thumbs img{display:block;image-rendering:pixelated;border:1px solid #ccc}"
    ".item{margin:2px 0}\n</style></head><body>\n";

// A scene's two plots: error against frame time (against float64 where the run has it, else
// against raw), and time to first frame per program.
void scene_plots(const json& doc, const std::string& scene, const std::string& point,
                 std::ostringstream& h) {
  std::vector<Point> pts;
  bool with_ref = false;
  std::vector<Bar> bars;
  double raw_ff = 0;
  for (const auto& p : doc["programs"]) {
    if (p["scene"] != scene || p["status"] != "ok") continue;
    const json* c = headline_config(doc, p["id"]);
    if (c && (*c)["status"] == "ok" && c->contains("vs_reference")) with_ref = true;
    const json& ff = p["first_frame_ms"];
    bars.push_back(
        {p["label"], ff["median"], ff["min"], ff["max"], p.value("first_frame_ratio", 0.0)});
    if (p["kind"] == "raw") raw_ff = ff["median"];
  }
  for (const auto& p : doc["programs"]) {
    if (p["scene"] != scene || p["status"] != "ok") continue;
    const json* c = headline_config(doc, p["id"]);
    if (!c || (*c)["status"] != "ok") continue;
    const char* key = with_ref ? "vs_reference" : "vs_raw";
    if (!c->contains(key)) continue;
    const json& f = (*c)["frame_ms"];
    pts.push_back({f["median"], f["min"], f["max"], (*c)[key]["rmse"], p["label"]});
  }
  if (!pts.empty()) {
    h << scatter_svg(pts, scene + ": error against frame time (" + point + ")",
                     with_ref ? "RMSE vs float64 reference (0–255)" : "RMSE vs raw master (0–255)");
  }
  if (!bars.empty()) {
    h << bars_svg(bars, raw_ff, scene + ": time to first frame per variant against the raw source");
  }
}

// The float64 reference and each program's thumbnail with its difference image.
void scene_thumbnails(const json& doc, const std::string& scene, const std::string& point,
                      std::ostringstream& h) {
  h << "<div class=\"thumbs\">\n";
  std::string ref = "img/" + scene + "-reference.png";
  for (const auto& r : doc["references"]) {
    if (r["scene"] == scene && r["point"] == point && r["status"] == "ok") {
      h << "<figure><img src=\"" << ref
        << "\" alt=\"float64 reference\"><figcaption>float64 "
           "reference</figcaption></figure>\n";
    }
  }
  for (const auto& p : doc["programs"]) {
    if (p["scene"] != scene) continue;
    const json* c = headline_config(doc, p["id"]);
    if (!c || !c->contains("image")) continue;
    h << "<figure><img src=\"" << (*c)["image"].get<std::string>() << "\" alt=\""
      << html_escape(p["id"]) << "\">";
    if (c->contains("diff_image")) {
      h << "<img src=\"" << (*c)["diff_image"].get<std::string>() << "\" alt=\"diff of "
        << html_escape(p["id"]) << "\">";
    }
    h << "<figcaption>" << html_escape(p["label"]) << "<br>diff ×8 vs "
      << (p["kind"] == "raw" ? "float64" : "raw") << "</figcaption></figure>\n";
  }
  h << "</div>\n";
}

// Error against frame time per scene, one point per renderer and variant of the field records.
void field_plots(const json& field, std::ostringstream& h) {
  for (const std::string& scene : field_scenes(field)) {
    std::vector<Point> pts;
    for (const FieldPoint& p : field_points(field, scene)) {
      pts.push_back({p.frame_ms, p.frame_ms, p.frame_ms, p.rmse, p.label});
    }
    if (pts.empty()) continue;
    h << scatter_svg(pts, scene + ": error against frame time on each renderer (field records)",
                     "RMSE vs the build's reference (0–255)");
  }
}

}  // namespace

std::string report_html(const json& doc) {
  std::ostringstream h;
  if (!doc.contains("programs")) {
    h << kPageHead << "<h1>shaderbake field report</h1>\n";
    field_plots(doc["field"], h);
    h << md_table_to_html(report_markdown(doc)) << "</body></html>\n";
    return h.str();
  }
  const json& m = doc["machine"];
  h << kPageHead;
  h << "<h1>shaderbake report</h1>\n<p><b>Machine</b>: " << html_escape(m["cpu"]) << ", "
    << m["cores"] << " cores. <b>Driver</b>: " << html_escape(m["gl_renderer"]) << ", OpenGL "
    << html_escape(m["gl_version"]) << ". <b>GPU</b>: " << html_escape(m["gpu"]) << "</p>\n";
  for (const std::string& scene : scene_names(doc)) {
    const json* raw = headline_config(doc, scene + "/raw");
    const std::string point = raw ? std::string((*raw)["point"]) : std::string();
    h << "<h2>" << html_escape(scene) << "</h2>\n";
    scene_plots(doc, scene, point, h);
    scene_thumbnails(doc, scene, point, h);
  }
  if (doc.contains("field")) field_plots(doc["field"], h);
  h << md_table_to_html(report_markdown(doc));
  h << "</body></html>\n";
  return h.str();
}

}  // namespace sb
