#include "devtools/report_writers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "pipeline/target.h"

namespace sb {
namespace {

using nlohmann::json;

std::string fmt(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string fmt_ms(const json& s) {
  if (!s.is_object()) return "–";
  int d = s["median"].get<double>() < 10 ? 2 : 1;
  return fmt(s["median"].get<double>(), d) + " [" + fmt(s["min"].get<double>(), d) + "–" +
         fmt(s["max"].get<double>(), d) + "]";
}

std::string fmt_ratio(const json& j, const char* key) {
  return j.contains(key) ? "×" + fmt(j[key].get<double>(), 2) : "–";
}

std::string fmt_psnr(const json& diff) {
  if (!diff.is_object()) return "–";
  if (diff["identical"].get<bool>()) return "identical";
  return fmt(diff["psnr"].get<double>(), 1) + " dB";
}

std::string fmt_diff(const json& diff) {
  if (!diff.is_object()) return "–";
  return "RMSE " + fmt(diff["rmse"].get<double>(), 3) + ", PSNR " + fmt_psnr(diff) + ", max " +
         std::to_string(diff["max"].get<int>()) + ", >1/255 " +
         fmt(100.0 * diff["share_over"].get<double>(), 2) + "%";
}

const json* find_program(const json& doc, const std::string& id) {
  for (const auto& p : doc["programs"]) {
    if (p["id"] == id) return &p;
  }
  return nullptr;
}

// The configuration of a program at the scene's headline point (the first one of its grid).
const json* headline_config(const json& doc, const std::string& program) {
  for (const auto& c : doc["configurations"]) {
    if (c["program"] == program) return &c;
  }
  return nullptr;
}

std::vector<std::string> scene_names(const json& doc) {
  std::vector<std::string> out;
  for (const auto& p : doc["programs"]) {
    std::string s = p["scene"];
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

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

}  // namespace

void add_report_conclusions(json& doc) {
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
      // Candidates: shaderbake's highp variants of this target that rendered and match raw.
      const json* best = nullptr;
      const json* best_config = nullptr;
      for (const auto& p : doc["programs"]) {
        if (p["scene"] != scene || p["kind"] != "shaderbake" || p["target"] != target ||
            p["precision"] != "highp" || p["status"] != "ok") {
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
      json h = {{"platform", platform}, {"target", target}, {"scene", scene}};
      if (!best) {
        h["ship"] = nullptr;
        h["note"] = "no variant of this target rendered and matched the raw master";
        // Still say whether anything was tried.
        headline.push_back(h);
        continue;
      }
      const json& p = *best;
      const json& c = *best_config;
      h["ship"] = p["id"];
      h["opt"] = p["opt"];
      h["frame_ms"] = c["frame_ms"];
      h["first_frame_ms"] = p["first_frame_ms"];
      h["compile_link_ms"] = p["compile_link_ms"];
      h["fragment_bytes"] = p["fragment_bytes"];
      // Ratios only where the raw master of the same run rendered.
      if (c.contains("frame_ratio")) h["frame_ratio"] = c["frame_ratio"];
      for (const char* k : {"first_frame_ratio", "size_ratio"}) {
        if (p.contains(k)) h[k] = p[k];
      }
      h["tool_total_ms"] = p["tool_total_ms"];
      h["vs_reference"] = c.value("vs_reference", json());
      h["vs_raw"] = c.value("vs_raw", json());
      if (const json* cli = find_program(doc, scene + "/cli-" + target)) {
        json cj = {{"status", (*cli)["status"]}, {"valid", cli->value("cli_valid", false)}};
        if ((*cli)["status"] == "ok") {
          if (cli->contains("first_frame_ratio"))
            cj["first_frame_ratio"] = (*cli)["first_frame_ratio"];
          if (const json* cc = headline_config(doc, (*cli)["id"])) {
            if (cc->contains("frame_ratio")) cj["frame_ratio"] = (*cc)["frame_ratio"];
            cj["vs_reference"] = cc->value("vs_reference", json());
          }
        }
        h["cli"] = cj;
      }
      std::string mp = std::string(p["id"]) + "-mediump";
      if (const json* m = find_program(doc, mp)) {
        json mj = {{"program", mp}, {"status", (*m)["status"]}};
        if (const json* mc = headline_config(doc, mp); mc && (*mc)["status"] == "ok") {
          if (mc->contains("frame_ratio")) mj["frame_ratio"] = (*mc)["frame_ratio"];
          mj["vs_reference"] = mc->value("vs_reference", json());
          mj["vs_raw"] = mc->value("vs_raw", json());
        }
        h["mediump"] = mj;
      }
      headline.push_back(h);
    }
  }
  doc["headline"] = headline;

  // The targets, each with the numbers that decide it.
  json targets = json::array();
  auto add = [&](const std::string& name, bool met, const std::string& detail) {
    targets.push_back({{"target", name}, {"met", met}, {"detail", detail}});
  };
  {
    bool met = true, any = false;
    std::string detail, frame_detail;
    bool frame_met = true;
    for (const auto& p : doc["programs"]) {
      if (p["scene"] != "pro" || p["kind"] != "shaderbake" || p["opt"] == "none" ||
          p["precision"] != "highp" || p["status"] != "ok" || !p.contains("first_frame_ratio")) {
        continue;
      }
      any = true;
      double r = p["first_frame_ratio"].get<double>();
      met = met && r <= 0.5;
      detail += std::string(detail.empty() ? "" : ", ") + std::string(p["id"]) + " ×" + fmt(r, 2);
      if (const json* c = headline_config(doc, p["id"]); c && c->contains("frame_ratio")) {
        double fr = (*c)["frame_ratio"].get<double>();
        frame_met = frame_met && fr <= 0.85;
        frame_detail += std::string(frame_detail.empty() ? "" : ", ") + std::string(p["id"]) +
                        " ×" + fmt(fr, 2);
      }
    }
    if (any) {
      add("pro optimised: time to first frame <= 0.5 x raw", met, detail);
      add("pro optimised: frame time <= 0.85 x raw", frame_met, frame_detail);
    } else {
      add("pro optimised: time to first frame <= 0.5 x raw", false, "pro not in this sweep");
    }
  }
  {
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
  {
    int n = 0, bad = 0;
    double worst = 1e9;
    std::string worst_id;
    for (const auto& c : doc["configurations"]) {
      const json* p = find_program(doc, c["program"]);
      if (!p || (*p)["kind"] != "shaderbake" || (*p)["opt"] != "speed" ||
          (*p)["precision"] != "highp" || !c.contains("vs_reference")) {
        continue;
      }
      bool view =
          c["named_view"].get<bool>() || c["id"] == (*headline_config(doc, (*p)["id"]))["id"];
      if (!view) continue;
      ++n;
      double psnr = c["vs_reference"]["identical"].get<bool>()
                        ? 1e9
                        : c["vs_reference"]["psnr"].get<double>();
      if (psnr < 45.0) ++bad;
      if (psnr < worst) {
        worst = psnr;
        worst_id = c["id"];
      }
    }
    if (n == 0) {
      add("PSNR >= 45 dB against float64 on every named view", false,
          "no float64 reference in this run");
    } else {
      std::string scope =
          doc["sweep"] == "full" ? "every named view" : "the main view only (quick sweep)";
      add("PSNR >= 45 dB against float64 on every named view", bad == 0,
          std::to_string(n - bad) + " of " + std::to_string(n) + " shipped-variant views (" +
              scope + ") at >= 45 dB; lowest " + fmt(worst, 1) + " dB (" + worst_id + ")");
    }
  }
  doc["targets"] = targets;
}

std::string report_markdown(const json& doc) {
  std::ostringstream md;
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

  md << "## Which variant should I ship, and what does it cost?\n\n";
  md << "| Platform | Scene | Ship | Frame ms | × raw | First frame ms | × raw | Fragment bytes "
        "(× raw) | vs float64 | vs raw | Khronos CLI instead |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& h : doc["headline"]) {
    md << "| " << h["platform"].get<std::string>() << " | " << h["scene"].get<std::string>()
       << " | ";
    if (h["ship"].is_null()) {
      md << "**none**: " << h["note"].get<std::string>() << " | | | | | | | | |\n";
      continue;
    }
    md << "`" << h["ship"].get<std::string>() << "` | " << fmt_ms(h["frame_ms"]) << " | "
       << fmt_ratio(h, "frame_ratio") << " | " << fmt_ms(h["first_frame_ms"]) << " | "
       << fmt_ratio(h, "first_frame_ratio") << " | " << h["fragment_bytes"] << " ("
       << fmt_ratio(h, "size_ratio") << ") | " << fmt_psnr(h["vs_reference"]) << " | "
       << fmt_psnr(h["vs_raw"]) << " | ";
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
    md << " |\n";
  }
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
  md << "\n## Targets\n\n";
  for (const auto& t : doc["targets"]) {
    md << "- " << (t["met"].get<bool>() ? "**met**" : "**missed**") << ": "
       << t["target"].get<std::string>() << " — " << t["detail"].get<std::string>() << "\n";
  }
  md << "- The whole eight-variant build (<= 1 s wall, <= 1/3 of the CLI pipeline, < 300 MB): "
        "measured by bench/pipeline_bench, see bench/results/pipeline.md.\n";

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
  md << "\n## Float64 reference renders\n\n";
  for (const auto& r : doc["references"]) {
    md << "- " << r["scene"].get<std::string>() << " " << r["point"].get<std::string>() << ": "
       << (r["status"] == "ok" ? fmt(r["ms"].get<double>(), 0) + " ms"
                               : "failed: " + r.value("error", std::string()))
       << "\n";
  }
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

// Error against frame time for one scene, the Pareto front (nothing both faster and more
// accurate) marked in red and every point labelled.
std::string scatter_svg(std::vector<Point> pts, const std::string& title,
                        const std::string& ylabel) {
  const double W = 760, H = 420, L = 70, R = 150, T = 30, B = 50;
  double xmax = 0, ymin = 1e9, ymax = -1e9;
  for (const auto& p : pts) {
    xmax = std::max(xmax, p.x_hi);
    ymin = std::min(ymin, log_y(p.y));
    ymax = std::max(ymax, log_y(p.y));
  }
  xmax = xmax > 0 ? xmax * 1.08 : 1;
  ymin = std::floor(ymin);
  ymax = std::max(std::ceil(ymax), ymin + 1);
  auto sx = [&](double x) { return L + (W - L - R) * x / xmax; };
  auto sy = [&](double y) { return T + (H - T - B) * (1 - (log_y(y) - ymin) / (ymax - ymin)); };
  std::sort(pts.begin(), pts.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  double best = 1e300;
  for (auto& p : pts) {
    if (p.y < best) {
      p.front = true;
      best = p.y;
    }
  }
  std::ostringstream s;
  s << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\""
    << H << "\" viewBox=\"0 0 " << W << " " << H << "\" role=\"img\" aria-label=\""
    << html_escape(title) << "\">\n";
  s << "<text x=\"" << L << "\" y=\"18\" class=\"title\">" << html_escape(title) << "</text>\n";
  s << "<line x1=\"" << L << "\" y1=\"" << H - B << "\" x2=\"" << W - R << "\" y2=\"" << H - B
    << "\" class=\"axis\"/><line x1=\"" << L << "\" y1=\"" << T << "\" x2=\"" << L << "\" y2=\""
    << H - B << "\" class=\"axis\"/>\n";
  for (int i = 0; i <= 5; ++i) {
    double x = xmax * i / 5;
    s << "<text x=\"" << sx(x) << "\" y=\"" << H - B + 16
      << "\" class=\"tick\" text-anchor=\"middle\">" << fmt(x, x < 10 ? 1 : 0) << "</text>\n";
  }
  for (double e = ymin; e <= ymax; e += 1) {
    double v = std::pow(10.0, e);
    s << "<text x=\"" << L - 6 << "\" y=\"" << sy(v) + 4 << "\" class=\"tick\" text-anchor=\"end\">"
      << (e < 0 ? fmt(v, static_cast<int>(-e)) : fmt(v, 0)) << "</text>"
      << "<line x1=\"" << L << "\" y1=\"" << sy(v) << "\" x2=\"" << W - R << "\" y2=\"" << sy(v)
      << "\" class=\"grid\"/>\n";
  }
  s << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 10
    << "\" text-anchor=\"middle\" class=\"label\">frame time, ms (median; bar: min–max)</text>\n";
  s << "<text transform=\"translate(16," << (T + H - B) / 2
    << ") rotate(-90)\" text-anchor=\"middle\" "
       "class=\"label\">"
    << html_escape(ylabel) << " (log)</text>\n";
  std::string front_path;
  for (const auto& p : pts) {
    if (!p.front) continue;
    front_path += (front_path.empty() ? "M" : " L") + fmt(sx(p.x), 1) + "," + fmt(sy(p.y), 1);
  }
  if (!front_path.empty()) s << "<path d=\"" << front_path << "\" class=\"front\"/>\n";
  std::vector<std::pair<double, double>> placed;  // label anchor positions
  for (const auto& p : pts) {
    double x = sx(p.x), y = sy(p.y);
    s << "<line x1=\"" << sx(p.x_lo) << "\" y1=\"" << y << "\" x2=\"" << sx(p.x_hi) << "\" y2=\""
      << y << "\" class=\"whisker\"/>";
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
  s << "<text x=\"" << W - R + 10 << "\" y=\"" << T + 10
    << "\" class=\"legend front-label\">● Pareto front</text><text x=\"" << W - R + 10 << "\" y=\""
    << T + 26 << "\" class=\"legend\">○ dominated</text>\n";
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

std::string report_html(const json& doc) {
  std::ostringstream h;
  const json& m = doc["machine"];
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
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
  h << "<h1>shaderbake report</h1>\n<p><b>Machine</b>: " << html_escape(m["cpu"]) << ", "
    << m["cores"] << " cores. <b>Driver</b>: " << html_escape(m["gl_renderer"]) << ", OpenGL "
    << html_escape(m["gl_version"]) << ". <b>GPU</b>: " << html_escape(m["gpu"]) << "</p>\n";
  for (const std::string& scene : scene_names(doc)) {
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
    std::string point = headline_config(doc, scene + "/raw")
                            ? std::string((*headline_config(doc, scene + "/raw"))["point"])
                            : std::string();
    h << "<h2>" << html_escape(scene) << "</h2>\n";
    if (!pts.empty()) {
      h << scatter_svg(
          pts, scene + ": error against frame time (" + point + ")",
          with_ref ? "RMSE vs float64 reference (0–255)" : "RMSE vs raw master (0–255)");
    }
    if (!bars.empty()) {
      h << bars_svg(bars, raw_ff,
                    scene + ": time to first frame per variant against the raw source");
    }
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
  h << md_table_to_html(report_markdown(doc));
  h << "</body></html>\n";
  return h.str();
}

}  // namespace sb
