#include "devtools/report_format.h"

#include <algorithm>
#include <cstdio>

namespace sb {

using nlohmann::json;

std::string fmt(double v, int digits) {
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

}  // namespace sb
