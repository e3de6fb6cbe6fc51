#include "build/cache.h"

#include <elf.h>
#include <link.h>
#include <sys/stat.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "build/manifest.h"
#include "core/fsutil.h"
#include "core/version.h"
#include "pipeline/features.h"
#include "runtime/clock.h"
#include "store/action_cache.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// Bumped when an entry's layout or the key's material changes.
constexpr const char* kCacheFormat = "shaderbake-cache-4";

bool is_compiler_library(const std::string& path) {
  std::string base = fs::path(path).filename().string();
  for (const char* name : {"glslang", "SPIRV", "spirv"}) {
    if (base.find(name) != std::string::npos) return true;
  }
  return false;
}

struct BuildIds {
  std::string text;
  bool executable = false;  // the executable's own build-id was found
};

// Appends the hex GNU build-id of each object that is the executable or a compiler library.
int append_build_ids(dl_phdr_info* info, std::size_t, void* data) {
  BuildIds& ids = *static_cast<BuildIds*>(data);
  std::string& out = ids.text;
  std::string name = info->dlpi_name ? info->dlpi_name : "";
  if (!name.empty() && !is_compiler_library(name)) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const char* desc = p + sizeof(ElfW(Nhdr)) + ((note->n_namesz + 3) & ~3u);
      if (note->n_type == NT_GNU_BUILD_ID) {
        static const char kHex[] = "0123456789abcdef";
        ids.executable = ids.executable || name.empty();
        out += " " + fs::path(name).filename().string() + ":";
        for (unsigned k = 0; k < note->n_descsz; ++k) {
          auto byte = static_cast<unsigned char>(desc[k]);
          out += kHex[byte >> 4];
          out += kHex[byte & 15];
        }
      }
      p = desc + ((note->n_descsz + 3) & ~3u);
    }
  }
  return 0;
}

fs::path entry_path(const fs::path& dir, const std::string& key, const char* extension) {
  return dir / key.substr(0, 2) / (key + extension);
}

// What the build needs of a bake besides its text (the manifest's fields, the textures to
// copy), so that a direct hit does not bake.
nlohmann::json baked_summary(const BakedShader& b) {
  nlohmann::json features = nlohmann::json::array(), uniforms = nlohmann::json::array(),
                 samplers = nlohmann::json::array();
  for (const FeatureInfo& f : feature_table()) {
    if (b.features.has(f.feature)) features.push_back(f.flag);
  }
  for (const auto& u : b.uniforms) uniforms.push_back({u.name, u.type, u.role});
  for (const auto& t : b.samplers) samplers.push_back({t.uniform, t.texture, t.unit});
  return {{"features", features},
          {"uniforms", uniforms},
          {"samplers", samplers},
          {"live_settings", b.live_settings},
          {"max_depth", b.max_depth},
          {"trace_steps", b.trace_steps},
          {"max_loop_trips", b.max_loop_trips},
          {"acceleration", b.acceleration},
          {"bvh_nodes", b.bvh_nodes},
          {"data", b.data.empty() ? nlohmann::json(nullptr)
                                  : nlohmann::json({b.data.uniform, b.data.unit, b.data.width,
                                                    b.data.height})}};
}

// The inverse of baked_summary, for an entry whose check already passed (so well formed).
bool restore_summary(const nlohmann::json& j, BakedShader* b) {
  try {
    for (const FeatureInfo& f : feature_table()) {
      const auto& on = j.at("features");
      b->features.set(f.feature, std::find(on.begin(), on.end(), f.flag) != on.end());
    }
    for (const auto& u : j.at("uniforms")) b->uniforms.push_back({u.at(0), u.at(1), u.at(2)});
    for (const auto& t : j.at("samplers")) b->samplers.push_back({t.at(0), t.at(1), t.at(2)});
    b->live_settings = j.at("live_settings").get<std::vector<std::string>>();
    b->max_depth = j.at("max_depth");
    b->trace_steps = j.at("trace_steps");
    b->max_loop_trips = j.at("max_loop_trips");
    b->acceleration = j.at("acceleration");
    b->bvh_nodes = j.at("bvh_nodes");
    if (const auto& d = j.at("data"); !d.is_null()) {
      b->data.uniform = d.at(0);
      b->data.unit = d.at(1);
      b->data.width = d.at(2);
      b->data.height = d.at(3);
    }
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return true;
}

// An entry is the format line, a one-line JSON header (the key, the three texts' sizes, the
// bake's summary and a check over all of it) and the texts' bytes as they are: no escaping to
// undo, so a hit reads a 200 KB shader without parsing it.
std::string entry_check(const std::string& key, const std::string& vertex,
                        const std::string& fragment, const std::string& logs,
                        const std::string& data, const nlohmann::json& summary) {
  return sha256_hex(key + "\n" + sha256_hex(vertex) + sha256_hex(fragment) + sha256_hex(logs) +
                    sha256_hex(data) + summary.dump());
}

// A variant from its stored parts, when they are well formed.
std::optional<CompiledVariant> restore_variant(std::string vertex, std::string fragment,
                                               std::string logs, const std::string& data,
                                               const nlohmann::json& summary) {
  CompiledVariant v;
  if (!restore_summary(summary, &v.baked) || !data_texture_floats(data, &v.baked.data.rgba) ||
      v.baked.data.rgba.size() !=
          static_cast<std::size_t>(v.baked.data.width) * v.baked.data.height * 4) {
    return std::nullopt;
  }
  v.vertex = std::move(vertex);
  v.fragment = std::move(fragment);
  v.validation.driver_logs = std::move(logs);
  return v;
}

// A variant as the remote cache's outputs (store/action_cache.h), and back.
std::vector<store::NamedBlob> variant_blobs(const CompiledVariant& v) {
  return {{"vertex.glsl", v.vertex},
          {"fragment.glsl", v.fragment},
          {"driver_logs.txt", v.validation.driver_logs},
          {"data.rgba32f", data_texture_bytes(v.baked.data.rgba)},
          {"baked.json", baked_summary(v.baked).dump()}};
}

std::optional<CompiledVariant> variant_from_blobs(std::vector<store::NamedBlob> blobs) {
  std::map<std::string, std::string> parts;
  for (auto& b : blobs) parts[b.name] = std::move(b.bytes);
  for (const char* name :
       {"vertex.glsl", "fragment.glsl", "driver_logs.txt", "data.rgba32f", "baked.json"}) {
    if (!parts.count(name)) return std::nullopt;
  }
  auto summary = nlohmann::json::parse(parts["baked.json"], nullptr, false);
  if (summary.is_discarded()) return std::nullopt;
  return restore_variant(std::move(parts["vertex.glsl"]), std::move(parts["fragment.glsl"]),
                         std::move(parts["driver_logs.txt"]), parts["data.rgba32f"], summary);
}

// The entry for `key`, when it is whole and its contents are what it says.
std::optional<CompiledVariant> load_entry(const fs::path& dir, const std::string& key) {
  std::string error;
  auto text = read_file(entry_path(dir, key, ".entry"), &error);
  if (!text) return std::nullopt;
  const std::size_t line1 = text->find('\n');
  const std::size_t line2 = line1 == std::string::npos ? line1 : text->find('\n', line1 + 1);
  if (line2 == std::string::npos || text->compare(0, line1, kCacheFormat) != 0) {
    return std::nullopt;
  }
  auto head =
      nlohmann::json::parse(text->begin() + line1 + 1, text->begin() + line2, nullptr, false);
  if (!head.is_object()) return std::nullopt;
  try {
    if (head.at("key") != key) return std::nullopt;
    std::size_t sizes[4] = {};
    const char* fields[4] = {"vertex", "fragment", "driver_logs", "data"};
    const std::size_t at = line2 + 1;
    std::size_t rest = text->size() - at;
    for (int i = 0; i < 4; ++i) {
      const auto& n = head.at(fields[i]);
      if (!n.is_number_unsigned() || n.get<std::uint64_t>() > rest) return std::nullopt;
      sizes[i] = n.get<std::size_t>();
      rest -= sizes[i];
    }
    if (rest != 0) return std::nullopt;
    std::string vertex = text->substr(at, sizes[0]);
    std::string fragment = text->substr(at + sizes[0], sizes[1]);
    std::string logs = text->substr(at + sizes[0] + sizes[1], sizes[2]);
    const std::string data = text->substr(at + sizes[0] + sizes[1] + sizes[2]);
    const nlohmann::json& summary = head.at("baked");
    if (head.at("check") != entry_check(key, vertex, fragment, logs, data, summary)) {
      return std::nullopt;
    }
    return restore_variant(std::move(vertex), std::move(fragment), std::move(logs), data, summary);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

bool write_entry(const fs::path& path, const std::string& text, std::string* error) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) {
    *error = "cannot create " + path.parent_path().string() + ": " + ec.message();
    return false;
  }
  return write_file_atomic(path, text, error);
}

bool store_entry(const fs::path& dir, const std::string& key, const CompiledVariant& v,
                 std::string* error) {
  nlohmann::json summary = baked_summary(v.baked);
  const std::string data = data_texture_bytes(v.baked.data.rgba);
  nlohmann::json head = {
      {"key", key},
      {"vertex", v.vertex.size()},
      {"fragment", v.fragment.size()},
      {"driver_logs", v.validation.driver_logs.size()},
      {"data", data.size()},
      {"baked", summary},
      {"check", entry_check(key, v.vertex, v.fragment, v.validation.driver_logs, data, summary)}};
  return write_entry(entry_path(dir, key, ".entry"),
                     std::string(kCacheFormat) + "\n" + head.dump() + "\n" + v.vertex + v.fragment +
                         v.validation.driver_logs + data,
                     error);
}

// An include's name in the key: relative to the shader directory, so that two checkouts (or
// two machines) of the same master share entries. Both are canonical (preprocess.h).
std::string include_name(const fs::path& file, const fs::path& shader_dir) {
  fs::path rel = file.lexically_relative(shader_dir);
  return rel.empty() || *rel.begin() == ".." ? file.string() : rel.string();
}

}  // namespace

const std::string& tool_identity() {
  static const std::string id = [] {
    BuildIds ids{std::string("shaderbake ") + kVersion};
    dl_iterate_phdr(append_build_ids, &ids);
    std::string out = ids.text;
    if (!ids.executable) {
      // No build-id on the executable: its size and time stand in (never shared, never stale).
      struct stat st {};
      if (::stat("/proc/self/exe", &st) == 0) {
        out += " exe:" + std::to_string(st.st_size) + "." + std::to_string(st.st_mtime);
      }
    }
    return out;
  }();
  return id;
}

namespace {

// The options and the tool, which both keys hold.
std::string key_preamble(const CompileOptions& options) {
  return std::string(kCacheFormat) + "\n" + tool_identity() + "\n" + "target " +
         target_info(options.target).name + " opt " + std::string(opt_level_name(options.opt)) +
         " mediump " + (options.force_mediump ? "1" : "0") + " minify " +
         (options.minify ? "1" : "0") + " driver " + (options.validation.driver ? "1" : "0") + "\n";
}

// The direct key (as ccache's direct mode): the options, the tool and the scene's bytes, but
// not the includes, which are only known after a bake. Its entry names the includes the bake
// read, with their hashes, and the full key they gave; when every include still hashes the
// same, the full key is known without baking.
std::string direct_key(const Scene& scene, const CompileOptions& options) {
  return sha256_hex(key_preamble(options) + "direct\nscene " + scene.sha256 + "\n");
}

fs::path include_file(const std::string& name, const fs::path& shader_dir) {
  fs::path p(name);
  return p.is_absolute() ? p : (shader_dir / p).lexically_normal();
}

// Every file the bake read -> the sha256 of the bytes it read (preprocess.h).
std::map<std::string, std::string> baked_includes(const BakedShader& baked) {
  std::map<std::string, std::string> out = baked.fragment.dependencies;
  out.insert(baked.vertex.dependencies.begin(), baked.vertex.dependencies.end());
  return out;
}

fs::path canonical_dir(const fs::path& dir) {
  std::error_code ec;
  fs::path real = fs::weakly_canonical(dir, ec);
  if (!ec) return real;
  fs::path absolute = fs::absolute(dir, ec);  // fails only without a working directory
  return (ec ? dir : absolute).lexically_normal();
}

// The full key a direct entry gives, with the includes it names, when they are unchanged.
std::optional<std::string> lookup_direct(const fs::path& dir, const std::string& direct,
                                         const fs::path& shader_dir,
                                         std::map<std::string, std::string>* includes) {
  std::string error;
  auto text = read_file(entry_path(dir, direct, ".direct"), &error);
  const std::string format = std::string(kCacheFormat) + " direct\n";
  if (!text || text->compare(0, format.size(), format) != 0) return std::nullopt;
  auto doc = nlohmann::json::parse(text->begin() + format.size(), text->end(), nullptr, false);
  try {
    if (!doc.is_object() || doc.at("direct") != direct) return std::nullopt;
    for (const auto& inc : doc.at("includes")) {
      const fs::path file = include_file(inc.at(0), shader_dir);
      auto bytes = read_file(file, &error);
      if (!bytes || sha256_hex(*bytes) != inc.at(1)) return std::nullopt;
      (*includes)[file.string()] = inc.at(1);
    }
    return doc.at("key").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// The direct entry names the hashes the bake recorded, never a second read of the files: an
// include saved since the bake makes the entry a miss, never a stale hit.
bool store_direct(const fs::path& dir, const std::string& direct, const std::string& key,
                  const BakedShader& baked, const fs::path& shader_dir, std::string* error) {
  nlohmann::json includes = nlohmann::json::array();
  for (const auto& [file, sha] : baked_includes(baked)) {
    includes.push_back({include_name(file, shader_dir), sha});
  }
  nlohmann::json doc = {{"direct", direct}, {"key", key}, {"includes", includes}};
  return write_entry(entry_path(dir, direct, ".direct"),
                     std::string(kCacheFormat) + " direct\n" + doc.dump() + "\n", error);
}

// ccache's rule: an input whose bytes on disk are no longer the ones compiled (saved during
// the compile) is named, and the result is not stored. The keys would still be right; this
// keeps a half-saved or mid-edit state of a file out of a cache others may share.
std::optional<std::string> changed_input(const Scene& scene, const BakedShader& baked) {
  std::string error;
  std::error_code ec;
  if (!scene.file.empty() && fs::exists(scene.file, ec)) {  // not a scene parsed from memory
    auto bytes = read_file(scene.file, &error);
    if (!bytes || sha256_hex(*bytes) != scene.sha256) return scene.file;
  }
  for (const auto& [file, sha] : baked_includes(baked)) {
    auto bytes = read_file(file, &error);
    if (!bytes || sha256_hex(*bytes) != sha) return file;
  }
  return std::nullopt;
}

// The variant stored for `key` in the remote cache, its fetch timed as "remote".
std::optional<CompiledVariant> load_remote(const CacheOptions& cache, const std::string& key) {
  if (!cache.remote) return std::nullopt;
  const auto start = sbrt::Clock::now();
  auto blobs = cache.remote->get(key, key);  // the key is a sha256: the action's hash
  auto v = blobs ? variant_from_blobs(std::move(*blobs)) : std::nullopt;
  if (v) v->stage_ms["remote"] = sbrt::ms_since(start);
  return v;
}

}  // namespace

std::string variant_cache_key(const Scene& scene, const BakedShader& baked,
                              const CompileOptions& options) {
  std::string material = key_preamble(options) + "scene " + scene.sha256 + "\n";
  const fs::path shader_dir = canonical_dir(options.shader_dir);
  for (const auto& [file, sha] : baked_includes(baked)) {
    material += "include " + include_name(file, shader_dir) + " " + sha + "\n";
  }
  return sha256_hex(material);
}

std::optional<CompiledVariant> compile_variant_cached(const Scene& scene,
                                                      const CompileOptions& options,
                                                      const CacheOptions& cache, bool* hit,
                                                      Diagnostics& diags) {
  *hit = false;
  if (scene.sha256.empty()) return compile_variant(scene, options, diags);  // nothing to key
  const fs::path& dir = cache.dir;
  const bool local = !dir.empty();
  auto start = sbrt::Clock::now();
  const fs::path shader_dir = canonical_dir(options.shader_dir);
  const std::string direct = direct_key(scene, options);
  std::map<std::string, std::string> includes;
  if (auto key = local ? lookup_direct(dir, direct, shader_dir, &includes) : std::nullopt) {
    if (auto v = load_entry(dir, *key)) {
      v->baked.fragment.dependencies = std::move(includes);  // for the depfile
      v->stage_ms["cache"] = sbrt::ms_since(start);
      *hit = true;
      return v;
    }
  }
  auto bake_start = sbrt::Clock::now();
  auto baked = bake_scene(scene, bake_options(options), diags);
  if (!baked) return std::nullopt;
  const std::string key = variant_cache_key(scene, *baked, options);
  const double bake_ms = sbrt::ms_since(bake_start);
  std::string error;
  if (auto v = local ? load_entry(dir, key) : std::nullopt) {
    v->baked = std::move(*baked);
    v->stage_ms["bake"] = bake_ms;
    store_direct(dir, direct, key, v->baked, shader_dir, &error);
    v->stage_ms["cache"] = sbrt::ms_since(start);
    *hit = true;
    return v;
  }
  if (auto v = load_remote(cache, key)) {            // written back to the local cache
    v->baked.fragment = std::move(baked->fragment);  // the sources read, for the depfile
    v->baked.vertex = std::move(baked->vertex);
    v->stage_ms["bake"] = bake_ms;
    if (local && (!store_entry(dir, key, *v, &error) ||
                  !store_direct(dir, direct, key, v->baked, shader_dir, &error))) {
      diags.warning(SourceLoc{dir.string()}, "cache not used: " + error);
    }
    *hit = true;
    return v;
  }
  CompileOptions checked = options;  // Mesa's check of unchanged output texts is kept too
  const CachedChecks checks(dir);
  if (local) checked.validation.records = &checks;
  auto v = compile_baked(std::move(*baked), checked, diags);
  if (!v) return std::nullopt;
  v->stage_ms["bake"] = bake_ms;
  if (cache.before_store) cache.before_store();
  if (auto changed = changed_input(scene, v->baked)) {
    diags.warning(SourceLoc{*changed}, "changed during the compile: the result is not cached");
    return v;
  }
  if (local && (!store_entry(dir, key, *v, &error) ||
                !store_direct(dir, direct, key, v->baked, shader_dir, &error))) {
    diags.warning(SourceLoc{dir.string()}, "cache not used: " + error);
  }
  if (cache.remote) cache.remote->put(key, key, variant_blobs(*v));
  return v;
}

namespace {

std::string check_key(Target target, const std::string& vertex, const std::string& fragment) {
  return sha256_hex(std::string(kCacheFormat) + " check\n" + tool_identity() + "\n" +
                    target_info(target).name + "\n" + std::to_string(vertex.size()) + "\n" +
                    vertex + "\n" + fragment);
}

}  // namespace

// A check record is one line "FORMAT check KEY SHA256-OF-LOGS" and the logs, checked when read.
std::optional<std::string> CachedChecks::load(Target target, const std::string& vertex,
                                              const std::string& fragment) const {
  const fs::path& dir = dir_;
  const std::string key = check_key(target, vertex, fragment);
  std::string error;
  auto text = read_file(entry_path(dir, key, ".check"), &error);
  const std::size_t eol = text ? text->find('\n') : std::string::npos;
  if (eol == std::string::npos) return std::nullopt;
  std::string logs = text->substr(eol + 1);
  if (text->compare(0, eol, std::string(kCacheFormat) + " check " + key + " " + sha256_hex(logs)) !=
      0) {
    return std::nullopt;
  }
  return logs;
}

bool CachedChecks::store(Target target, const std::string& vertex, const std::string& fragment,
                         const std::string& logs, std::string* error) const {
  const fs::path& dir = dir_;
  const std::string key = check_key(target, vertex, fragment);
  return write_entry(
      entry_path(dir, key, ".check"),
      std::string(kCacheFormat) + " check " + key + " " + sha256_hex(logs) + "\n" + logs, error);
}

namespace {

std::string file_key(const std::string& name) {
  return sha256_hex(std::string(kCacheFormat) + "\n" + tool_identity() + "\n" + name);
}

// A file entry is one line "FORMAT SHA256-OF-BYTES" and the bytes, checked when read.
std::optional<std::string> load_local_file(const fs::path& dir, const std::string& key) {
  std::string error;
  auto text = read_file(entry_path(dir, key, ".file"), &error);
  if (!text) return std::nullopt;
  std::size_t eol = text->find('\n');
  if (eol == std::string::npos) return std::nullopt;
  std::string head = text->substr(0, eol);
  text->erase(0, eol + 1);
  if (head != std::string(kCacheFormat) + " " + sha256_hex(*text)) return std::nullopt;
  return text;
}

bool store_local_file(const fs::path& dir, const std::string& key, const std::string& bytes,
                      std::string* error) {
  return write_entry(entry_path(dir, key, ".file"),
                     std::string(kCacheFormat) + " " + sha256_hex(bytes) + "\n" + bytes, error);
}

}  // namespace

std::optional<std::string> load_cached_file(const CacheOptions& cache, const std::string& name,
                                            std::string* sha256, Diagnostics& diags) {
  const std::string key = file_key(name);
  std::optional<std::string> bytes;
  if (!cache.dir.empty()) bytes = load_local_file(cache.dir, key);
  if (!bytes && cache.remote) {
    auto blobs = cache.remote->get(key, key);
    if (blobs && blobs->size() == 1 && blobs->front().name == name) {
      bytes = std::move(blobs->front().bytes);
      std::string error;
      if (!cache.dir.empty() && !store_local_file(cache.dir, key, *bytes, &error)) {
        diags.warning(SourceLoc{cache.dir.string()}, "cache not used: " + error);
      }
    }
  }
  if (bytes) *sha256 = sha256_hex(*bytes);
  return bytes;
}

void store_cached_file(const CacheOptions& cache, const std::string& name, const std::string& bytes,
                       Diagnostics& diags) {
  const std::string key = file_key(name);
  std::string error;
  if (!cache.dir.empty() && !store_local_file(cache.dir, key, bytes, &error)) {
    diags.warning(SourceLoc{cache.dir.string()}, "cache not used: " + error);
  }
  if (cache.remote) cache.remote->put(key, key, {{name, bytes}});
}

}  // namespace sb
