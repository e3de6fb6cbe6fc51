#include "devtools/field_record.h"

#include <cmath>
#include <initializer_list>
#include <set>
#include <sstream>

#include "runtime/json_text.h"

namespace sb {
namespace {

using nlohmann::json;

// Collects the first problem; every check returns whether the value passed.
class Check {
 public:
  explicit Check(std::string* error) : error_(error) {}
  bool fail(const std::string& ptr, const std::string& why) {
    if (error_->empty()) *error_ = (ptr.empty() ? "/" : ptr) + ": " + why;
    return false;
  }
  bool ok() const { return error_->empty(); }

  // Only these members, and the required ones present.
  bool members(const json& v, const std::string& ptr, std::initializer_list<const char*> required,
               std::initializer_list<const char*> optional) {
    if (!v.is_object()) return fail(ptr, "expected an object");
    std::set<std::string> known;
    for (const char* k : required) {
      known.insert(k);
      if (!v.contains(k)) return fail(ptr, std::string("missing required member \"") + k + "\"");
    }
    for (const char* k : optional) known.insert(k);
    for (const auto& [key, value] : v.items()) {
      if (!known.count(key)) return fail(ptr, "unknown member \"" + key.substr(0, 64) + "\"");
    }
    return true;
  }
  bool text(const json& v, const std::string& ptr, std::size_t max, std::size_t min = 0) {
    if (!v.is_string()) return fail(ptr, "expected a string");
    const std::size_t n = v.get_ref<const std::string&>().size();
    if (n < min || n > max)
      return fail(ptr, "length outside " + std::to_string(min) + ".." + std::to_string(max));
    return true;
  }
  // A manifest name: [A-Za-z0-9_.-]{1,128}, not "." or "..": never a path.
  bool name(const json& v, const std::string& ptr) {
    if (!text(v, ptr, 128, 1)) return false;
    const std::string& s = v.get_ref<const std::string&>();
    for (char c : s) {
      const bool good = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
      if (!good) return fail(ptr, "a name is letters, digits, '_', '.' and '-' only");
    }
    if (s == "." || s == "..") return fail(ptr, "a name is not \".\" or \"..\"");
    return true;
  }
  bool one_of(const json& v, const std::string& ptr, std::initializer_list<const char*> values) {
    if (v.is_string()) {
      for (const char* s : values) {
        if (v.get_ref<const std::string&>() == s) return true;
      }
    }
    return fail(ptr, "not one of the allowed values");
  }
  bool number(const json& v, const std::string& ptr, double lo, double hi) {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
        v.get<double>() > hi) {
      std::ostringstream range;
      range << "expected a number in " << lo << ".." << hi;
      return fail(ptr, range.str());
    }
    return true;
  }
  bool integer(const json& v, const std::string& ptr, double lo, double hi) {
    if (!v.is_number_integer()) return fail(ptr, "expected an integer");
    return number(v, ptr, lo, hi);
  }
  bool ms(const json& v, const std::string& ptr) { return number(v, ptr, 0, 3600000); }

 private:
  std::string* error_;
};

std::string at(const std::string& ptr, const std::string& key) {
  return ptr + "/" + key;
}
std::string at(const std::string& ptr, std::size_t i) {
  return ptr + "/" + std::to_string(i);
}

bool check_precision(Check& c, const json& v, const std::string& p) {
  return c.members(v, p, {"precision_bits", "range_log2"}, {}) &&
         c.integer(v["precision_bits"], at(p, "precision_bits"), 0, 128) &&
         c.integer(v["range_log2"], at(p, "range_log2"), 0, 1024);
}

bool check_host(Check& c, const json& h, const std::string& p) {
  if (!c.members(
          h, p,
          {"context", "renderer", "vendor", "version", "shading_language_version", "extensions"},
          {"unmasked_renderer", "unmasked_vendor", "environment", "fragment_highp",
           "fragment_mediump"})) {
    return false;
  }
  c.one_of(h["context"], at(p, "context"),
           {"osmesa", "egl-gles2", "egl-gles3", "webgl1", "webgl2"});
  for (const char* k : {"renderer", "vendor", "version", "shading_language_version",
                        "unmasked_renderer", "unmasked_vendor", "environment"}) {
    if (h.contains(k)) c.text(h[k], at(p, k), 256);
  }
  for (const char* k : {"fragment_highp", "fragment_mediump"}) {
    if (h.contains(k)) check_precision(c, h[k], at(p, k));
  }
  const json& e = h["extensions"];
  if (!e.is_object()) return c.fail(at(p, "extensions"), "expected an object");
  if (e.size() > 64) return c.fail(at(p, "extensions"), "more than 64 extensions");
  for (const auto& [name, offered] : e.items()) {
    bool good = !name.empty() && name.size() <= 80;
    for (char ch : name) good = good && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
    if (!good) return c.fail(at(p, "extensions"), "an extension name is [A-Za-z0-9_]{1,80}");
    if (!offered.is_boolean()) return c.fail(at(at(p, "extensions"), name), "expected a boolean");
  }
  return c.ok();
}

bool check_view(Check& c, const json& v, const std::string& p) {
  if (!c.members(v, p, {"name", "median_frame_ms"},
                 {"width", "height", "psnr_db", "over_2_255", "max_diff"})) {
    return false;
  }
  c.name(v["name"], at(p, "name"));
  c.ms(v["median_frame_ms"], at(p, "median_frame_ms"));
  if (v.contains("width")) c.integer(v["width"], at(p, "width"), 1, 4096);
  if (v.contains("height")) c.integer(v["height"], at(p, "height"), 1, 4096);
  if (v.contains("psnr_db") && !v["psnr_db"].is_null())
    c.number(v["psnr_db"], at(p, "psnr_db"), 0, 1000);
  if (v.contains("over_2_255")) c.number(v["over_2_255"], at(p, "over_2_255"), 0, 1);
  if (v.contains("max_diff")) c.integer(v["max_diff"], at(p, "max_diff"), 0, 255);
  return c.ok();
}

bool check_variant(Check& c, const json& v, const std::string& p) {
  if (!c.members(v, p, {"name", "scene", "target", "status"},
                 {"why", "compile_ms", "link_ms", "first_frame_ms", "views", "failure"})) {
    return false;
  }
  c.name(v["name"], at(p, "name"));
  c.name(v["scene"], at(p, "scene"));
  c.one_of(v["target"], at(p, "target"), {"glsl120", "glsl330", "glsl100es", "glsl300es"});
  c.one_of(v["status"], at(p, "status"), {"ran", "failed", "skipped"});
  if (v.contains("why")) c.text(v["why"], at(p, "why"), 256);
  for (const char* k : {"compile_ms", "link_ms", "first_frame_ms"}) {
    if (v.contains(k)) c.ms(v[k], at(p, k));
  }
  if (v.contains("views")) {
    const json& views = v["views"];
    if (!views.is_array() || views.size() > 64)
      return c.fail(at(p, "views"), "expected an array of at most 64");
    for (std::size_t i = 0; i < views.size() && c.ok(); ++i)
      check_view(c, views[i], at(at(p, "views"), i));
  }
  if (v.contains("failure")) {
    const json& f = v["failure"];
    const std::string fp = at(p, "failure");
    if (c.members(f, fp, {"stage", "log"}, {})) {
      c.one_of(f["stage"], at(fp, "stage"), {"files", "compile", "link", "setup", "draw"});
      c.text(f["log"], at(fp, "log"), 16384);
    }
  }
  return c.ok();
}

}  // namespace

bool check_field_record(const json& r, std::string* error) {
  error->clear();
  Check c(error);
  if (!c.members(
          r, "",
          {"format", "format_version", "tool", "client", "manifest", "host", "frames", "variants"},
          {})) {
    return false;
  }
  if (r["format"] != "shaderbake-field-record")
    return c.fail("/format", "expected \"shaderbake-field-record\"");
  if (r["format_version"] != 1)
    return c.fail("/format_version", "this tool reads format_version 1");
  if (c.members(r["tool"], "/tool", {"name", "version"}, {})) {
    c.text(r["tool"]["name"], "/tool/name", 64, 1);
    c.text(r["tool"]["version"], "/tool/version", 64, 1);
  }
  c.one_of(r["client"], "/client", {"native", "web"});
  if (c.members(r["manifest"], "/manifest", {"sha256", "tool_version"}, {})) {
    const json& s = r["manifest"]["sha256"];
    bool hex = s.is_string() && s.get_ref<const std::string&>().size() == 64;
    for (char ch : hex ? s.get_ref<const std::string&>() : std::string()) {
      hex = hex && ((ch >= '0' && ch <= '9') || (ch >= 'a' && ch <= 'f'));
    }
    if (!hex) c.fail("/manifest/sha256", "expected 64 lowercase hex digits");
    c.text(r["manifest"]["tool_version"], "/manifest/tool_version", 64);
  }
  if (!c.ok()) return false;
  check_host(c, r["host"], "/host");
  c.integer(r["frames"], "/frames", 1, 1000);
  const json& v = r["variants"];
  if (!v.is_array() || v.size() > 256)
    return c.fail("/variants", "expected an array of at most 256");
  for (std::size_t i = 0; i < v.size() && c.ok(); ++i) check_variant(c, v[i], at("/variants", i));
  return c.ok();
}

}  // namespace sb

namespace sb {

std::optional<nlohmann::json> parse_field_record(const std::string& text, std::string* error) {
  if (text.size() > kMaxFieldRecordBytes) {
    *error = "a record is at most " + std::to_string(kMaxFieldRecordBytes) + " bytes";
    return std::nullopt;
  }
  sbrt::JsonSyntaxError syntax;
  auto doc = sbrt::parse_located_json(text, sbrt::JsonLimits{}, &syntax,
                                      [](const std::string&) { return false; });
  if (!doc) {
    *error = "not valid JSON: " + syntax.message;
    return std::nullopt;
  }
  if (!check_field_record(doc->root, error)) return std::nullopt;
  return std::move(doc->root);
}

}  // namespace sb
