#include "pipeline/cache.h"

#include <elf.h>
#include <link.h>
#include <sys/stat.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <set>

#include "core/fsutil.h"
#include "core/version.h"
#include "pipeline/manifest.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// Bumped when an entry's layout or the key's material changes.
constexpr const char* kCacheFormat = "shaderbake-cache-1";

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

std::string entry_material(const std::string& key, const std::string& vertex,
                           const std::string& fragment, const std::string& logs) {
  return key + "\n" + sha256_hex(vertex) + sha256_hex(fragment) + sha256_hex(logs);
}

fs::path entry_path(const fs::path& dir, const std::string& key) {
  return dir / key.substr(0, 2) / (key + ".json");
}

// The entry for `key`, when it is whole and its contents are what it says.
std::optional<CompiledVariant> load_entry(const fs::path& dir, const std::string& key) {
  std::string error;
  auto text = read_file(entry_path(dir, key), &error);
  if (!text) return std::nullopt;
  auto doc = nlohmann::json::parse(*text, nullptr, false);
  if (!doc.is_object()) return std::nullopt;
  for (const char* field : {"format", "key", "vertex", "fragment", "driver_logs", "check"}) {
    if (!doc.contains(field) || !doc[field].is_string()) return std::nullopt;
  }
  CompiledVariant v;
  v.vertex = doc["vertex"].get<std::string>();
  v.fragment = doc["fragment"].get<std::string>();
  v.validation.driver_logs = doc["driver_logs"].get<std::string>();
  if (doc["format"] != kCacheFormat || doc["key"] != key ||
      doc["check"] !=
          sha256_hex(entry_material(key, v.vertex, v.fragment, v.validation.driver_logs))) {
    return std::nullopt;
  }
  return v;
}

bool store_entry(const fs::path& dir, const std::string& key, const CompiledVariant& v,
                 std::string* error) {
  nlohmann::json doc = {
      {"format", kCacheFormat},
      {"key", key},
      {"vertex", v.vertex},
      {"fragment", v.fragment},
      {"driver_logs", v.validation.driver_logs},
      {"check", sha256_hex(entry_material(key, v.vertex, v.fragment, v.validation.driver_logs))}};
  fs::path path = entry_path(dir, key);
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) {
    *error = "cannot create " + path.parent_path().string() + ": " + ec.message();
    return false;
  }
  return write_file_atomic(path, doc.dump(), error);
}

// An include's name in the key: relative to the shader directory, so that two checkouts (or
// two machines) of the same master share entries.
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

std::optional<std::string> variant_cache_key(const Scene& scene, const BakedShader& baked,
                                             const CompileOptions& options, std::string* error) {
  std::string material = std::string(kCacheFormat) + "\n" + tool_identity() + "\n";
  material += std::string("target ") + target_info(options.target).name + " opt " +
              std::string(opt_level_name(options.opt)) + " mediump " +
              (options.force_mediump ? "1" : "0") + " minify " + (options.minify ? "1" : "0") +
              " driver " + (options.validation.driver ? "1" : "0") + "\n";
  auto add_file = [&](const std::string& label, const fs::path& file) {
    auto bytes = read_file(file, error);
    if (!bytes) return false;
    material += label + " " + std::to_string(bytes->size()) + "\n" + *bytes + "\n";
    return true;
  };
  if (!add_file("scene", scene.file)) return std::nullopt;
  const fs::path shader_dir = fs::absolute(options.shader_dir).lexically_normal();
  std::set<std::string> includes(baked.fragment.dependencies.begin(),
                                 baked.fragment.dependencies.end());
  includes.insert(baked.vertex.dependencies.begin(), baked.vertex.dependencies.end());
  for (const auto& file : includes) {
    if (!add_file("include " + include_name(file, shader_dir), file)) return std::nullopt;
  }
  return sha256_hex(material);
}

std::optional<CompiledVariant> compile_variant_cached(const Scene& scene,
                                                      const CompileOptions& options,
                                                      const fs::path& dir, bool* hit,
                                                      Diagnostics& diags) {
  auto start = std::chrono::steady_clock::now();
  *hit = false;
  auto baked = bake_scene(scene, bake_options(options), diags);
  if (!baked) return std::nullopt;
  std::string error;
  auto key = variant_cache_key(scene, *baked, options, &error);
  if (key) {
    if (auto v = load_entry(dir, *key)) {
      v->baked = std::move(*baked);
      v->stage_ms["cache"] =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      *hit = true;
      return v;
    }
  }
  auto v = compile_variant(scene, options, diags);
  if (v && (!key || !store_entry(dir, *key, *v, &error))) {
    diags.warning(SourceLoc{dir.string()}, "cache not used: " + error);
  }
  return v;
}

// A file entry is one line "FORMAT SHA256-OF-BYTES" and the bytes, checked when read.
std::optional<std::string> load_cached_file(const fs::path& dir, const std::string& name) {
  std::string key = sha256_hex(std::string(kCacheFormat) + "\n" + tool_identity() + "\n" + name);
  std::string error;
  auto text = read_file(dir / key.substr(0, 2) / (key + ".file"), &error);
  if (!text) return std::nullopt;
  std::size_t eol = text->find('\n');
  if (eol == std::string::npos) return std::nullopt;
  std::string bytes = text->substr(eol + 1);
  if (text->substr(0, eol) != std::string(kCacheFormat) + " " + sha256_hex(bytes)) {
    return std::nullopt;
  }
  return bytes;
}

void store_cached_file(const fs::path& dir, const std::string& name, const std::string& bytes,
                       Diagnostics& diags) {
  std::string key = sha256_hex(std::string(kCacheFormat) + "\n" + tool_identity() + "\n" + name);
  fs::path path = dir / key.substr(0, 2) / (key + ".file");
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  std::string error;
  if (!write_file_atomic(path, std::string(kCacheFormat) + " " + sha256_hex(bytes) + "\n" + bytes,
                         &error)) {
    diags.warning(SourceLoc{dir.string()}, "cache not used: " + error);
  }
}

}  // namespace sb
