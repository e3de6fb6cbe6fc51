#include "runtime/variant_manifest.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "runtime/file_input.h"
#include "runtime/json_text.h"
#include "runtime/limits.h"

namespace sbrt {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kFormatVersion = 1;

std::string child(const std::string& ptr, const std::string& key) {
  return ptr + "/" + json_pointer_token(key);
}
std::string child(const std::string& ptr, std::size_t index) {
  return ptr + "/" + std::to_string(index);
}

const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

// A number a float can hold (converting a larger double to float is undefined behaviour).
bool fits_float(const json& v) {
  if (!v.is_number()) return false;
  const double d = v.get<double>();
  return std::isfinite(d) && std::fabs(d) <= static_cast<double>(FLT_MAX);
}

// Reads typed members of a parsed manifest and collects every problem with its JSON pointer.
// Each getter returns false (and records why) when the member is missing or has the wrong type.
class Reader {
 public:
  Reader(std::string file, std::vector<std::string>* errors)
      : file_(std::move(file)), errors_(errors) {}

  // Past kMaxErrorsReported, errors are counted, not kept: a broken manifest of a million
  // variants must not print millions of lines.
  void error(const std::string& ptr, const std::string& message) {
    ++count_;
    if (count_ <= static_cast<int>(kMaxErrorsReported)) problems_.push_back({ptr, message});
  }
  int count() const { return count_; }
  // The problems as "/pointer: message" lines, without positions.
  std::string plain() const {
    std::string out;
    for (const auto& p : problems_) out += (out.empty() ? "" : "\n") + p.ptr + ": " + p.message;
    return out;
  }

  // Appends the problems to *errors, each "FILE:LINE:COL: error: /pointer: message" at the
  // value the pointer names, or at the object that lacks it. The positions come from parsing
  // `text` again, recording only those pointers: a manifest that loads pays nothing for them.
  void report(const std::string& text) {
    if (problems_.empty()) return;
    std::set<std::string> wanted;
    for (const auto& p : problems_) wanted.insert(p.ptr);
    JsonSyntaxError ignored;  // the text parsed once already
    const auto doc = parse_located_json(text, JsonLimits{}, &ignored,
                                        [&](const std::string& p) { return wanted.count(p) > 0; });
    for (const auto& p : problems_) {
      TextPosition at;
      if (doc) {
        const auto it = doc->positions.find(p.ptr);
        if (it != doc->positions.end()) at = it->second;
      }
      errors_->push_back(file_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                         ": error: " + (p.ptr.empty() ? "(root)" : p.ptr) + ": " + p.message);
    }
    if (count_ > static_cast<int>(kMaxErrorsReported)) {
      errors_->push_back(file_ + ": error: " + std::to_string(count_ - kMaxErrorsReported) +
                         " more errors not shown (the limit is " +
                         std::to_string(kMaxErrorsReported) + ")");
    }
    problems_.clear();
  }

  const json* member(const json& obj, const std::string& ptr, const char* key) {
    auto it = obj.find(key);
    if (it == obj.end()) {
      error(ptr, std::string("missing required member \"") + key + "\"");
      return nullptr;
    }
    return &*it;
  }

  const json* typed(const json& obj, const std::string& ptr, const char* key,
                    bool ok_type(const json&), const char* expected) {
    const json* v = member(obj, ptr, key);
    if (v == nullptr) return nullptr;
    if (!ok_type(*v)) {
      error(child(ptr, key), std::string("expected ") + expected + ", got " + type_name(*v));
      return nullptr;
    }
    return v;
  }

  const json* object(const json& obj, const std::string& ptr, const char* key) {
    return typed(
        obj, ptr, key, [](const json& v) { return v.is_object(); }, "an object");
  }
  const json* array(const json& obj, const std::string& ptr, const char* key) {
    return typed(
        obj, ptr, key, [](const json& v) { return v.is_array(); }, "an array");
  }
  bool string(const json& obj, const std::string& ptr, const char* key, std::string* out,
              bool non_empty = true) {
    const json* v = typed(
        obj, ptr, key, [](const json& j) { return j.is_string(); }, "a string");
    if (v == nullptr) return false;
    *out = v->get<std::string>();
    if (non_empty && out->empty()) {
      error(child(ptr, key), "must not be empty");
      return false;
    }
    return true;
  }
  bool integer(const json& obj, const std::string& ptr, const char* key, std::int64_t lo,
               std::int64_t hi, std::int64_t* out) {
    const json* v = typed(
        obj, ptr, key, [](const json& j) { return j.is_number_integer(); }, "an integer");
    if (v == nullptr) return false;
    // Unsigned values above INT64_MAX are out of every range used here.
    if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
      error(child(ptr, key), "must be at most " + std::to_string(hi));
      return false;
    }
    const std::int64_t i = v->get<std::int64_t>();
    if (i < lo || i > hi) {
      error(child(ptr, key), "must be in " + std::to_string(lo) + ".." + std::to_string(hi) +
                                 ", got " + std::to_string(i));
      return false;
    }
    *out = i;
    return true;
  }
  bool int32(const json& obj, const std::string& ptr, const char* key, int lo, int hi, int* out) {
    std::int64_t v = 0;
    if (!integer(obj, ptr, key, lo, hi, &v)) return false;
    *out = static_cast<int>(v);
    return true;
  }
  bool number(const json& obj, const std::string& ptr, const char* key, float* out) {
    const json* v = typed(
        obj, ptr, key, [](const json& j) { return j.is_number(); }, "a number");
    if (v == nullptr) return false;
    if (!fits_float(*v)) {
      error(child(ptr, key), "is out of range for a float");
      return false;
    }
    *out = v->get<float>();
    return true;
  }
  template <typename Vec>
  bool vec3(const json& obj, const std::string& ptr, const char* key, Vec* out) {
    const json* v = array(obj, ptr, key);
    if (v == nullptr) return false;
    if (v->size() != 3 || !fits_float((*v)[0]) || !fits_float((*v)[1]) || !fits_float((*v)[2])) {
      error(child(ptr, key), "expected an array of 3 numbers");
      return false;
    }
    using T = typename Vec::value_type;
    *out = Vec((*v)[0].get<T>(), (*v)[1].get<T>(), (*v)[2].get<T>());
    return true;
  }
  bool strings(const json& obj, const std::string& ptr, const char* key,
               std::vector<std::string>* out) {
    const json* v = array(obj, ptr, key);
    if (v == nullptr) return false;
    bool ok = true;
    for (std::size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_string()) {
        error(child(child(ptr, key), i),
              std::string("expected a string, got ") + type_name((*v)[i]));
        ok = false;
      } else {
        out->push_back((*v)[i].get<std::string>());
      }
    }
    return ok;
  }

 private:
  struct Problem {
    std::string ptr, message;
  };
  std::string file_;
  std::vector<std::string>* errors_;
  std::vector<Problem> problems_;
  int count_ = 0;
};

bool is_sha256(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

void read_file_entry(Reader& r, const json& obj, const std::string& ptr, ManifestFile* out) {
  r.string(obj, ptr, "path", &out->path);
  if (r.string(obj, ptr, "sha256", &out->sha256) && !is_sha256(out->sha256)) {
    r.error(child(ptr, "sha256"), "expected 64 lowercase hex digits");
  }
  std::int64_t bytes = 0;
  if (r.integer(obj, ptr, "bytes", 0, INT64_MAX, &bytes)) {
    out->bytes = static_cast<std::uint64_t>(bytes);
  }
}

bool parse_version(const std::string& s, int* major, int* minor) {
  int consumed = 0;
  if (std::sscanf(s.c_str(), "%d.%d%n", major, minor, &consumed) != 2) return false;
  return consumed == static_cast<int>(s.size()) && *major >= 1 && *minor >= 0;
}

void read_host(Reader& r, const json& v, const std::string& ptr, HostRequirement* host) {
  const json* h = r.object(v, ptr, "host");
  if (h == nullptr) return;
  const std::string hp = child(ptr, "host");
  std::string api;
  if (r.string(*h, hp, "api", &api)) {
    if (api == "opengl" || api == "gles") {
      host->es = api == "gles";
    } else {
      r.error(child(hp, "api"), "expected \"opengl\" or \"gles\", got \"" + api + "\"");
    }
  }
  std::string version;
  if (r.string(*h, hp, "version", &version) &&
      !parse_version(version, &host->major, &host->minor)) {
    r.error(child(hp, "version"), "expected MAJOR.MINOR such as \"3.3\", got \"" + version + "\"");
  }
  r.int32(*h, hp, "glsl", 100, 999, &host->glsl);
  r.strings(*h, hp, "extensions", &host->extensions);
  r.string(*h, hp, "fragment_precision", &host->fragment_precision);
}

void read_setting(Reader& r, const json& s, const std::string& ptr, ManifestSetting* out) {
  r.string(s, ptr, "name", &out->name);
  std::string type;
  if (!r.string(s, ptr, "type", &type)) return;
  if (type == "bool") {
    out->is_bool = true;
    const json* d = r.typed(
        s, ptr, "default", [](const json& j) { return j.is_boolean(); }, "a boolean");
    if (d != nullptr) out->default_value = d->get<bool>() ? 1 : 0;
    out->min = 0;
    out->max = 1;
    return;
  }
  if (type != "int") {
    r.error(child(ptr, "type"), "expected \"int\" or \"bool\", got \"" + type + "\"");
    return;
  }
  r.int32(s, ptr, "default", -1000000, 1000000, &out->default_value);
  if (s.contains("values")) {
    r.strings(s, ptr, "values", &out->values);
    out->min = 0;
    out->max = static_cast<int>(out->values.size()) - 1;
  } else {
    r.int32(s, ptr, "min", -1000000, 1000000, &out->min);
    r.int32(s, ptr, "max", -1000000, 1000000, &out->max);
  }
  if (out->max < out->min) {
    r.error(ptr, "the setting has no valid value");
  } else if (out->default_value < out->min || out->default_value > out->max) {
    r.error(child(ptr, "default"), "the default " + std::to_string(out->default_value) +
                                       " is outside " + std::to_string(out->min) + ".." +
                                       std::to_string(out->max));
  }
}

void read_views(Reader& r, const json& v, const std::string& ptr, ManifestVariant* out) {
  const json* views = r.object(v, ptr, "views");
  if (views == nullptr) return;
  const std::string vp = child(ptr, "views");
  for (auto it = views->begin(); it != views->end(); ++it) {
    const std::string p = child(vp, it.key());
    if (!it->is_object()) {
      r.error(p, std::string("expected an object, got ") + type_name(*it));
      continue;
    }
    ManifestView view;
    view.name = it.key();
    r.vec3(*it, p, "position", &view.position);
    r.vec3(*it, p, "target", &view.target);
    if (r.number(*it, p, "fov_y", &view.fov_y_deg) &&
        !(view.fov_y_deg > 0.0f && view.fov_y_deg < 180.0f)) {
      r.error(child(p, "fov_y"), "must be between 0 and 180 degrees");
    }
    out->views.push_back(view);
  }
}

template <typename T, typename ReadOne>
void read_list(Reader& r, const json& obj, const std::string& ptr, const char* key,
               std::vector<T>* out, ReadOne read_one) {
  const json* list = r.array(obj, ptr, key);
  if (list == nullptr) return;
  if (list->size() > kMaxVariants) {
    r.error(child(ptr, key), std::to_string(list->size()) + " entries is over the limit of " +
                                 std::to_string(kMaxVariants));
    return;
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string p = child(child(ptr, key), i);
    if (!(*list)[i].is_object()) {
      r.error(p, std::string("expected an object, got ") + type_name((*list)[i]));
      continue;
    }
    T item;
    read_one((*list)[i], p, &item);
    out->push_back(std::move(item));
  }
}

void read_variant(Reader& r, const json& v, const std::string& ptr, ManifestVariant* out) {
  r.string(v, ptr, "name", &out->name);
  r.string(v, ptr, "scene", &out->scene);
  r.string(v, ptr, "target", &out->target);
  read_host(r, v, ptr, &out->host);
  if (const json* files = r.object(v, ptr, "files")) {
    const std::string fp = child(ptr, "files");
    if (const json* f = r.object(*files, fp, "vertex")) {
      read_file_entry(r, *f, child(fp, "vertex"), &out->vertex);
    }
    if (const json* f = r.object(*files, fp, "fragment")) {
      read_file_entry(r, *f, child(fp, "fragment"), &out->fragment);
    }
  }
  using Attribute = std::pair<std::string, int>;
  read_list<Attribute>(r, v, ptr, "attributes", &out->attributes,
                       [&](const json& a, const std::string& p, Attribute* item) {
                         r.string(a, p, "name", &item->first);
                         r.int32(a, p, "location", 0, 15, &item->second);
                       });
  read_list<ManifestUniform>(r, v, ptr, "uniforms", &out->uniforms,
                             [&](const json& u, const std::string& p, ManifestUniform* item) {
                               r.string(u, p, "name", &item->name);
                               r.string(u, p, "type", &item->type);
                               r.string(u, p, "role", &item->role);
                             });
  read_list<ManifestSampler>(r, v, ptr, "samplers", &out->samplers,
                             [&](const json& s, const std::string& p, ManifestSampler* item) {
                               r.string(s, p, "name", &item->name);
                               r.int32(s, p, "unit", 0, 15, &item->unit);
                               r.string(s, p, "texture", &item->texture);
                               r.string(s, p, "file", &item->file);
                             });
  read_list<ManifestSetting>(r, v, ptr, "live_settings", &out->live_settings,
                             [&](const json& s, const std::string& p, ManifestSetting* item) {
                               read_setting(r, s, p, item);
                             });
  r.strings(v, ptr, "features", &out->features);
  r.int32(v, ptr, "max_depth", kMinDepth, kMaxDepth, &out->max_depth);
  read_views(r, v, ptr, out);
  // Optional (manifests before it are camera-relative to nothing): the world position of the
  // scene's (0, 0, 0).
  if (v.contains("origin")) r.vec3(v, ptr, "origin", &out->origin);
  // Optional (0 when absent): the time period the host reduces the time by (frame.h).
  if (v.contains("time_period")) {
    float period = 0.0f;
    if (r.number(v, ptr, "time_period", &period)) out->time_period = v["time_period"].get<double>();
    if (out->time_period < 0.0) r.error(child(ptr, "time_period"), "must not be negative");
  }
  if (const json* o = r.object(v, ptr, "options")) {
    r.string(*o, child(ptr, "options"), "opt", &out->opt);
    r.string(*o, child(ptr, "options"), "precision", &out->precision);
  }
}

// Rejects what could name a file outside the directory before the file system is asked.
bool lexically_inside(const std::string& p, std::string* why) {
  if (p.find('\\') != std::string::npos || p.find('\0') != std::string::npos) {
    *why = "\"" + p + "\" contains a backslash or NUL (paths are '/'-separated)";
    return false;
  }
  const fs::path path(p);
  if (path.is_absolute() || path.has_root_directory() || path.has_root_name()) {
    *why = "\"" + p + "\" is absolute; paths must be relative to the variant directory";
    return false;
  }
  for (const auto& part : path) {
    if (part == "..") {
      *why = "\"" + p + "\" leaves the variant directory through \"..\"";
      return false;
    }
  }
  return true;
}

// A digest as lowercase hex digits.
std::string digest_hex(const unsigned char* digest, unsigned int length) {
  std::string hex;
  char byte[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

// sha256 of a file read in chunks; "" when it cannot be read.
std::string file_sha256(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) return {};
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in.gcount();
    if (got > 0) EVP_DigestUpdate(ctx.get(), buffer.data(), static_cast<std::size_t>(got));
  }
  if (in.bad()) return {};
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(ctx.get(), digest, &length) != 1) return {};
  return digest_hex(digest, length);
}

// Checks files against the disk, hashing each distinct file once.
class FileChecker {
 public:
  FileChecker(Reader& r, const fs::path& dir, bool verify_hashes)
      : r_(r), dir_(dir), verify_(verify_hashes) {
    std::error_code ec;
    dir_canonical_ = fs::canonical(dir, ec);
  }

  // Checks that `relative` stays inside the directory, also through symlinks, and is a
  // regular file. Reported at `ptr`.
  bool check_path(const std::string& relative, const std::string& ptr) {
    std::string why;
    if (!lexically_inside(relative, &why)) {
      r_.error(ptr, why);
      return false;
    }
    std::error_code ec;
    const fs::path full = dir_ / relative;
    const fs::path real = fs::weakly_canonical(full, ec);
    if (ec) {
      r_.error(ptr, "cannot resolve \"" + relative + "\": " + ec.message());
      return false;
    }
    const fs::path rel = real.lexically_relative(dir_canonical_);
    if (rel.empty() || *rel.begin() == "..") {
      r_.error(ptr, "\"" + relative + "\" resolves to " + real.string() +
                        ", outside the variant directory (a symbolic link escapes it)");
      return false;
    }
    const fs::file_status status = fs::status(real, ec);
    if (ec || !fs::exists(status)) {
      r_.error(ptr, "\"" + relative + "\" does not exist in " + dir_.string());
      return false;
    }
    if (!fs::is_regular_file(status)) {
      r_.error(ptr, "\"" + relative + "\" is not a regular file");
      return false;
    }
    return true;
  }

  void check_file(const ManifestFile& f, const std::string& ptr) {
    if (f.path.empty() || !check_path(f.path, child(ptr, "path"))) return;
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(dir_ / f.path, ec);
    if (ec) {
      r_.error(child(ptr, "path"), "cannot read the size of \"" + f.path + "\": " + ec.message());
      return;
    }
    if (size != f.bytes) {
      r_.error(child(ptr, "bytes"), "\"" + f.path + "\" has " + std::to_string(size) +
                                        " bytes, the manifest says " + std::to_string(f.bytes));
      return;
    }
    if (!verify_ || f.sha256.empty()) return;
    auto [it, fresh] = hashes_.emplace(f.path, std::string());
    if (fresh) it->second = file_sha256(dir_ / f.path);
    if (it->second.empty()) {
      r_.error(child(ptr, "path"), "cannot read \"" + f.path + "\"");
    } else if (it->second != f.sha256) {
      r_.error(child(ptr, "sha256"), "\"" + f.path + "\" has sha256 " + it->second +
                                         ", the manifest says " + f.sha256 +
                                         " (the file was changed or corrupted)");
    }
  }

 private:
  Reader& r_;
  fs::path dir_, dir_canonical_;
  bool verify_;
  std::map<std::string, std::string> hashes_;
};

void check_variant_refs(Reader& r, const VariantManifest& m, const ManifestVariant& v,
                        const std::string& ptr) {
  std::set<int> units;
  for (std::size_t i = 0; i < v.samplers.size(); ++i) {
    const ManifestSampler& s = v.samplers[i];
    const std::string p = child(child(ptr, "samplers"), i);
    if (!units.insert(s.unit).second) {
      r.error(child(p, "unit"), "texture unit " + std::to_string(s.unit) + " is used twice");
    }
    bool listed = false;
    for (const auto& t : m.textures) listed = listed || t.file.path == s.file;
    if (!s.file.empty() && !listed) {
      r.error(child(p, "file"), "\"" + s.file + "\" is not among the manifest's textures");
    }
  }
}

// The text and parsed manifest.json of a variant directory; nullopt (with one error) when the
// directory or the file is missing or the file is not JSON.
struct ManifestText {
  std::string text;
  json root;
};
std::optional<ManifestText> parse_manifest_json(const fs::path& dir, const fs::path& path,
                                                std::vector<std::string>* errors) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    errors->push_back(dir.string() +
                      ": error: not a variant directory (it does not exist or is "
                      "not a directory)");
    return std::nullopt;
  }
  std::string error;
  auto text = read_input_file(path, &error);
  if (!text) {
    errors->push_back(file + ": error: cannot open the manifest (" + error + "; is " +
                      dir.string() + " a directory written by `shaderbake build`?)");
    return std::nullopt;
  }
  JsonSyntaxError syntax;
  // No positions yet: they are wanted only for errors (Reader::report).
  auto doc =
      parse_located_json(*text, JsonLimits{}, &syntax, [](const std::string&) { return false; });
  if (!doc) {
    const TextPosition at = text_position(*text, syntax.offset);
    errors->push_back(file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                      ": error: not valid JSON: " + syntax.message);
    return std::nullopt;
  }
  return ManifestText{std::move(*text), std::move(doc->root)};
}

// The manifest's structure and types: its format, the textures and the variants.
void read_manifest(Reader& r, const json& root, VariantManifest* m) {
  std::string format;
  if (r.string(root, "", "format", &format) && format != "shaderbake-manifest") {
    r.error("/format", "expected \"shaderbake-manifest\", got \"" + format + "\"");
  }
  if (r.int32(root, "", "format_version", 1, 1000000, &m->format_version) &&
      m->format_version != kFormatVersion) {
    r.error("/format_version", "this runtime reads format_version " +
                                   std::to_string(kFormatVersion) + ", the manifest has " +
                                   std::to_string(m->format_version));
  }
  if (const json* tool = r.object(root, "", "tool")) {
    std::string name;
    r.string(*tool, "/tool", "name", &name);
    r.string(*tool, "/tool", "version", &m->tool_version);
  }
  read_list<ManifestTexture>(
      r, root, "", "textures", &m->textures,
      [&](const json& t, const std::string& p, ManifestTexture* item) {
        read_file_entry(r, t, p, &item->file);
        if (t.contains("generator")) {
          r.string(t, p, "generator", &item->name);
        }
        r.int32(t, p, "width", 1, kMaxImageSide, &item->width);
        r.int32(t, p, "height", 1, kMaxImageSide, &item->height);
        if (t.contains("format")) {
          r.string(t, p, "format", &item->format);
          if (item->format != "png" && !item->is_data()) {
            r.error(child(p, "format"), "expected \"png\" or \"rgba32f\"");
          }
        }
        const std::uint64_t texels =
            static_cast<std::uint64_t>(item->width) * static_cast<std::uint64_t>(item->height);
        if (item->is_data() && item->file.bytes != texels * 16) {
          r.error(child(p, "bytes"), "a " + std::to_string(item->width) + "x" +
                                         std::to_string(item->height) + " rgba32f texture is " +
                                         std::to_string(texels * 16) + " bytes");
        }
      });
  if (root.contains("references")) {
    read_list<ManifestReference>(r, root, "", "references", &m->references,
                                 [&](const json& t, const std::string& p, ManifestReference* item) {
                                   read_file_entry(r, t, p, &item->file);
                                   r.string(t, p, "scene", &item->scene);
                                   r.string(t, p, "view", &item->view);
                                   r.int32(t, p, "width", 1, kMaxImageSide, &item->width);
                                   r.int32(t, p, "height", 1, kMaxImageSide, &item->height);
                                 });
  }
  read_list<ManifestVariant>(r, root, "", "variants", &m->variants,
                             [&](const json& v, const std::string& p, ManifestVariant* item) {
                               read_variant(r, v, p, item);
                             });
  if (root.contains("variants") && root["variants"].is_array() && root["variants"].empty()) {
    r.error("/variants", "the manifest lists no variants");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < m->variants.size(); ++i) {
    if (!m->variants[i].name.empty() && !names.insert(m->variants[i].name).second) {
      r.error(child(child("/variants", i), "name"),
              "variant \"" + m->variants[i].name + "\" is listed twice");
    }
  }
}

// Every file the manifest names, against the disk, and the samplers' references.
void check_manifest_files(Reader& r, const VariantManifest& m, const ManifestCheck& check) {
  FileChecker files(r, m.dir, check.verify_hashes);
  for (std::size_t i = 0; i < m.textures.size(); ++i) {
    files.check_file(m.textures[i].file, child("/textures", i));
  }
  for (std::size_t i = 0; i < m.references.size(); ++i) {
    files.check_file(m.references[i].file, child("/references", i));
  }
  for (std::size_t i = 0; i < m.variants.size(); ++i) {
    const ManifestVariant& v = m.variants[i];
    const std::string p = child("/variants", i);
    if (check.variant_files) {
      files.check_file(v.vertex, child(child(p, "files"), "vertex"));
      files.check_file(v.fragment, child(child(p, "files"), "fragment"));
    }
    for (std::size_t s = 0; s < v.samplers.size(); ++s) {
      files.check_path(v.samplers[s].file, child(child(child(p, "samplers"), s), "file"));
    }
    check_variant_refs(r, m, v, p);
  }
}

}  // namespace

const ManifestSetting* ManifestVariant::find_setting(const std::string& uniform) const {
  for (const auto& s : live_settings) {
    if (s.name == uniform) return &s;
  }
  return nullptr;
}

const ManifestView* ManifestVariant::find_view(const std::string& view_name) const {
  for (const auto& v : views) {
    if (v.name == view_name) return &v;
  }
  return nullptr;
}

const ManifestVariant* VariantManifest::find_variant(const std::string& name) const {
  for (const auto& v : variants) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

std::vector<std::string> VariantManifest::scenes() const {
  std::vector<std::string> out;
  for (const auto& v : variants) {
    if (std::find(out.begin(), out.end(), v.scene) == out.end()) out.push_back(v.scene);
  }
  return out;
}

const ManifestReference* VariantManifest::find_reference(const std::string& scene,
                                                         const std::string& view) const {
  for (const auto& r : references) {
    if (r.scene == scene && r.view == view) return &r;
  }
  return nullptr;
}

std::string check_variant_files(const VariantManifest& m, const ManifestVariant& v) {
  std::vector<std::string> ignored;
  Reader r(m.manifest_path.string(), &ignored);
  FileChecker files(r, m.dir, true);
  files.check_file(v.vertex, "/files/vertex");
  files.check_file(v.fragment, "/files/fragment");
  return r.plain();
}

std::string sha256_hex(const void* data, std::size_t size) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(data, size, digest, &length, EVP_sha256(), nullptr) != 1) return {};
  return digest_hex(digest, length);
}

std::optional<VariantManifest> load_variant_manifest(const fs::path& dir,
                                                     std::vector<std::string>* errors,
                                                     const ManifestCheck& check) {
  VariantManifest m;
  m.dir = dir;
  m.manifest_path = dir / "manifest.json";
  const std::optional<ManifestText> parsed = parse_manifest_json(dir, m.manifest_path, errors);
  if (!parsed) return std::nullopt;
  const json& root = parsed->root;
  Reader r(m.manifest_path.string(), errors);
  if (!root.is_object()) {
    r.error("", std::string("expected an object, got ") + type_name(root));
    r.report(parsed->text);
    return std::nullopt;
  }
  read_manifest(r, root, &m);
  // The files are checked only once the structure is sound: every pointer below is valid.
  if (r.count() == 0) check_manifest_files(r, m, check);
  if (r.count() > 0) {
    r.report(parsed->text);
    return std::nullopt;
  }
  return m;
}

}  // namespace sbrt
