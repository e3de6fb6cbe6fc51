// A content-addressed cache of compiled variants (`--cache DIR`). The key is the sha256 of the
// tool's identity (version and build-ids), the target and options, the scene file's bytes and
// every include the master pulled in (name and bytes). A hit restores the variant's outputs and
// its validation result without running glslang, spirv-opt, SPIRV-Cross or the validation.
//
// Entries are written to a temporary file in the cache directory and renamed into place, and
// read back only when whole and consistent, so any number of processes (or machines sharing
// the directory) can fill one cache at once: there are no locks for a crash to leave behind,
// and the worst a race costs is the same entry written twice.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "pipeline/pipeline.h"
#include "store/action_cache.h"

namespace sb {

// This build of the tool: its version and the GNU build-ids of the executable and of the
// compiler libraries it runs (glslang, SPIRV-Tools, SPIRV-Cross), so a rebuilt tool or an
// upgraded library never reads another's entries.
const std::string& tool_identity();

// The cache key of one variant, from the hashes of exactly the bytes that were compiled: the
// scene's text as parsed (Scene::sha256) and every source as the bake read it
// (SourceText::dependencies). Nothing is read again, so a file saved during a compile can
// never file the old shader under the new bytes. A second, direct key of the scene and options
// alone finds it without baking while the sources are unchanged (compile_variant_cached).
std::string variant_cache_key(const Scene& scene, const BakedShader& baked,
                              const CompileOptions& options);

struct CacheOptions {
  std::filesystem::path dir;  // the local cache (created when missing); empty: none
  // The shared cache under the local one (store/action_cache.h), or none: local -> remote ->
  // compile, and a miss is written to both.
  store::ActionCache* remote = nullptr;
  // Tests only: runs after a miss is compiled and before it is stored, the window in which a
  // user's save races the compile (cache_test.cpp).
  std::function<void()> before_store;
};

// compile_variant() through the cache. *hit says whether the result came from it. A cache that
// cannot be read or written is a warning, never an error: the variant is then compiled as
// without a cache. An input that changed on disk during the compile is named in a warning and
// its result is returned but not stored (ccache's rule). A scene not parsed from a text
// (no Scene::sha256) is compiled without the cache.
std::optional<CompiledVariant> compile_variant_cached(const Scene& scene,
                                                      const CompileOptions& options,
                                                      const CacheOptions& cache, bool* hit,
                                                      Diagnostics& diags);

// Mesa's check of one output pair, kept in the cache `dir` (validate.h's CheckRecords): a
// variant whose inputs changed but whose output texts did not (a comment in an include, a scene
// edit that bakes to the same shader) is not checked again. Keyed by the tool, the target and
// both texts; the record holds the driver's logs. compile_variant_cached uses these on a miss.
class CachedChecks : public CheckRecords {
 public:
  explicit CachedChecks(std::filesystem::path dir) : dir_(std::move(dir)) {}
  std::optional<std::string> load(Target target, const std::string& vertex,
                                  const std::string& fragment) const override;
  bool store(Target target, const std::string& vertex, const std::string& fragment,
             const std::string& logs, std::string* error) const override;

 private:
  std::filesystem::path dir_;
};

// A generated output file through the cache: the bytes this tool stored under `name`
// (e.g. "textures/earth-1024x512.png") and their sha256 (checked), or std::nullopt. Generated
// textures depend only on their name and the tool, so they need no other key.
std::optional<std::string> load_cached_file(const CacheOptions& cache, const std::string& name,
                                            std::string* sha256, Diagnostics& diags);
void store_cached_file(const CacheOptions& cache, const std::string& name, const std::string& bytes,
                       Diagnostics& diags);

}  // namespace sb
