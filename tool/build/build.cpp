#include "build/build.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "build/cache.h"
#include "build/manifest.h"
#include "core/depfile.h"
#include "core/fsutil.h"
#include "core/image.h"
#include "core/json_source.h"
#include "core/limits.h"
#include "pipeline/spirv_compile.h"
#include "runtime/file_output.h"
#include "scene/textures.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Job {
  const VariantRequest* request = nullptr;
  const Scene* scene = nullptr;
  std::optional<CompiledVariant> result;
  bool from_cache = false;
  bool from_remote = false;  // from_cache, and from the remote cache
  Diagnostics diags;
  // The data texture's file, where the bake made one: its bytes and manifest entry.
  std::string data_bytes;
  ManifestFile data_file;
};

std::string texture_file(const TextureDef& def) {
  return "textures/" + def.generator + "-" + std::to_string(def.width) + "x" +
         std::to_string(def.height) + ".png";
}

const TextureDef& texture_def(const Scene& scene, const std::string& name) {
  for (const auto& t : scene.textures) {
    if (t.name == name) return t;
  }
  return scene.textures.at(0);  // the baker only samples textures the scene defines
}

// The data textures' files, named by their content so that the targets that bake the same
// tables share one: "data/lattice-0123456789abcdef.rgba32f".
void name_data_files(std::vector<Job>& jobs) {
  for (Job& job : jobs) {
    const DataTexture& d = job.result->baked.data;
    if (d.empty()) continue;
    job.data_bytes = data_texture_bytes(d.rgba);
    const std::string sha = sha256_hex(job.data_bytes);
    job.data_file = {"data/" + job.scene->name + "-" + sha.substr(0, 16) + ".rgba32f", sha,
                     job.data_bytes.size()};
  }
}

// A texture the build writes, made (or read from the cache) by a worker while the variants
// compile: before, the six textures of lite and pro were generated one after another after
// every compile, a third of the build.
struct TextureTask {
  const TextureDef* def = nullptr;
  std::string file;   // texture_file(*def)
  std::string bytes;  // the PNG
  std::string sha256;
  Diagnostics diags;
};

// The cache the generated textures go through: none with --dump, which leaves the cache alone
// for the textures as for the variants (docs/cache.md; CacheTest.DumpLeavesTheCacheAlone).
CacheOptions texture_cache(const BuildOptions& options) {
  if (!options.dump_dir.empty()) return {};
  return CacheOptions{options.cache_dir, options.remote_cache, {}};
}

void make_texture(TextureTask& task, const CacheOptions& cache) {
  if (!cache.dir.empty() || cache.remote) {
    if (auto bytes = load_cached_file(cache, task.file, &task.sha256, task.diags)) {
      task.bytes = std::move(*bytes);
      return;
    }
  }
  const auto kind = texture_kind_from_name(task.def->generator);
  const Image image = generate_texture(*kind, task.def->width, task.def->height);
  auto png = sbrt::encode_png(image.width, image.height, image.rgba.data());
  if (!png) {
    task.diags.error(SourceLoc{}, "PNG encoding failed for " + task.file);
    return;
  }
  task.bytes = std::move(*png);
  task.sha256 = sha256_hex(task.bytes);
  if (!cache.dir.empty() || cache.remote)
    store_cached_file(cache, task.file, task.bytes, task.diags);
}

// The textures the scenes' variants sample, as a bake of each scene names them (a bake takes
// a millisecond or two; the variants' own bakes say the same), largest first.
std::vector<TextureTask> plan_textures(const std::vector<Job>& jobs, const BuildOptions& options) {
  std::vector<TextureTask> tasks;
  std::set<const Scene*> seen;
  for (const Job& job : jobs) {
    if (!seen.insert(job.scene).second) continue;
    Diagnostics ignored;  // a scene that does not bake fails in its variants' jobs
    BakeOptions bo{options.shader_dir.empty() ? default_shader_dir() : options.shader_dir};
    auto baked = bake_scene(*job.scene, bo, ignored);
    if (!baked) continue;
    for (const auto& s : baked->samplers) {
      const TextureDef& def = texture_def(*job.scene, s.texture);
      const std::string file = texture_file(def);
      if (!texture_kind_from_name(def.generator)) continue;
      bool planned = false;
      for (const auto& t : tasks) planned = planned || t.file == file;
      if (!planned) tasks.push_back({&def, file, {}, {}, {}});
    }
  }
  std::stable_sort(tasks.begin(), tasks.end(), [](const TextureTask& a, const TextureTask& b) {
    return a.def->width * a.def->height > b.def->width * b.def->height;
  });
  return tasks;
}

// The order the variants start in. Targets that bake alike (the same tables, the same
// unrolling) reach spirv-opt with the same module, which runs once (optimize.cpp); so one
// variant of each such group starts first, and its twins after the groups' firsts, when
// their optimiser result is ready instead of being waited for on another thread.
std::vector<std::size_t> start_order(const std::vector<Job>& jobs) {
  std::vector<std::size_t> firsts, twins;
  std::set<std::tuple<const Scene*, bool, bool, bool, OptLevel>> groups;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const TargetInfo& info = target_info(jobs[i].request->target);
    auto group = std::make_tuple(jobs[i].scene, info.constant_arrays, info.dynamic_indexing,
                                 jobs[i].request->force_mediump, jobs[i].request->opt);
    (groups.insert(group).second ? firsts : twins).push_back(i);
  }
  firsts.insert(firsts.end(), twins.begin(), twins.end());
  return firsts;
}

// The textures and the variants on `options.jobs` threads (default one per core), textures
// first: the largest take longer than most variants.
void run_jobs(std::vector<Job>& jobs, std::vector<TextureTask>& textures,
              const BuildOptions& options) {
  int workers = options.jobs > 0
                    ? options.jobs
                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  initialize_glslang();
  std::atomic<std::size_t> next{0};
  const std::size_t total = textures.size() + jobs.size();
  const std::vector<std::size_t> order = start_order(jobs);
  const CacheOptions cache{options.cache_dir, options.remote_cache, {}};
  const bool cached = !cache.dir.empty() || cache.remote;
  auto work = [&] {
    for (std::size_t i = next++; i < total; i = next++) {
      if (i < textures.size()) {
        make_texture(textures[i], texture_cache(options));
        continue;
      }
      Job& job = jobs[order[i - textures.size()]];
      CompileOptions co;
      co.target = job.request->target;
      co.opt = job.request->opt;
      co.force_mediump = job.request->force_mediump;
      co.minify = job.request->minify;
      co.shader_dir = options.shader_dir.empty() ? default_shader_dir() : options.shader_dir;
      co.validation = options.validation;
      co.keep_intermediates = !options.dump_dir.empty();
      // The cache keeps outputs only; --dump needs every stage run.
      job.result = !cached || co.keep_intermediates
                       ? compile_variant(*job.scene, co, job.diags)
                       : compile_variant_cached(*job.scene, co, cache, &job.from_cache, job.diags);
      job.from_remote = job.result && job.result->stage_ms.count("remote") > 0;
    }
  };
  std::vector<std::thread> threads;
  for (int i = 1; i < std::min<int>(workers, static_cast<int>(total)); ++i) {
    threads.emplace_back(work);
  }
  work();
  for (auto& t : threads) t.join();
}

// "lite-glsl330.spirv.frag.txt" for the stage "spirv.txt".
fs::path dump_file(const fs::path& dir, const std::string& name, const std::string& stage,
                   const char* shader) {
  std::string ext = stage.substr(stage.find('.'));
  std::string base = stage.substr(0, stage.find('.'));
  return dir / (name + "." + base + "." + shader + ext);
}

bool fail_on(const fs::path& path, const std::string& error, Diagnostics& diags) {
  diags.error(SourceLoc{}, error.empty() ? "cannot write " + path.string() : error);
  return false;
}

// The locations the options name, checked before any work: a directory that cannot be
// created, a manifest or depfile that cannot be written. The depfile's folder must exist or be
// one this build creates (the output directory, the manifest's folder).
bool check_locations(const BuildOptions& options, const fs::path& manifest, Diagnostics& diags) {
  std::string error;
  if (!check_output_dir(options.output_dir, &error))
    return fail_on(options.output_dir, error, diags);
  if (!options.dump_dir.empty() && !check_output_dir(options.dump_dir, &error)) {
    return fail_on(options.dump_dir, error, diags);
  }
  if (!check_output_file(manifest, &error, true)) return fail_on(manifest, error, diags);
  if (options.depfile.empty()) return true;
  const fs::path folder = options.depfile.parent_path();
  const bool created = folder.lexically_normal() == options.output_dir.lexically_normal() ||
                       folder.lexically_normal() == manifest.parent_path().lexically_normal();
  if (!check_output_file(options.depfile, &error, created)) {
    return fail_on(options.depfile, error, diags);
  }
  return true;
}

std::string output_name(const Job& job) {
  std::string name = variant_name(job.scene->name, job.request->target);
  return job.request->force_mediump ? name + "-mediump" : name;
}

// Two requests that name one variant (two scenes with one "name", or one scene and target
// listed twice) would write one file twice and a manifest its runtime refuses: refused before
// compiling, at the second request.
bool check_names(const std::vector<Job>& jobs, const BuildOptions& options, Diagnostics& diags) {
  std::map<std::string, const Job*> seen;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = jobs[i];
    auto [it, added] = seen.emplace(output_name(job), &job);
    if (added) continue;
    const SourceLoc at =
        i < options.origins.size() ? options.origins[i] : SourceLoc{job.request->scene_file};
    diags.error(at, "variant \"" + it->first + "\" (scene " + job.request->scene_file +
                        ") is already built from scene " + it->second->request->scene_file +
                        ": each variant needs its own scene \"name\" or target");
    return false;
  }
  return true;
}

// Every file the variants read: the scenes and what their bakes included.
std::vector<std::string> dependencies(const std::vector<Job>& jobs) {
  std::set<std::string> deps;
  for (const Job& job : jobs) {
    // The files as they were read: the scene by its real path, as the sources (preprocess.h).
    std::error_code ec;
    const fs::path scene = fs::weakly_canonical(job.request->scene_file, ec);
    if (ec) {
      const fs::path absolute = fs::absolute(job.request->scene_file, ec);
      deps.insert((ec ? fs::path(job.request->scene_file) : absolute).lexically_normal().string());
    } else {
      deps.insert(scene.string());
    }
    for (const auto& [d, sha] : job.result->baked.fragment.dependencies) deps.insert(d);
    for (const auto& [d, sha] : job.result->baked.vertex.dependencies) deps.insert(d);
  }
  return {deps.begin(), deps.end()};
}

// Every file the build is about to write, checked before the first is written, so that a
// refused one (a directory or device in the way, an input, another output) leaves nothing
// behind.
bool check_files(const std::vector<Job>& jobs, const BuildOptions& options,
                 const fs::path& manifest, Diagnostics& diags) {
  std::vector<fs::path> files;
  for (const Job& job : jobs) {
    const std::string name = output_name(job);
    files.push_back(options.output_dir / (name + ".vert"));
    files.push_back(options.output_dir / (name + ".frag"));
    for (const auto& s : job.result->baked.samplers) {
      files.push_back(options.output_dir / texture_file(texture_def(*job.scene, s.texture)));
    }
    if (!job.data_bytes.empty()) files.push_back(options.output_dir / job.data_file.path);
    if (options.dump_dir.empty()) continue;
    for (const auto& [stage, text] : job.result->intermediates) {
      files.push_back(dump_file(options.dump_dir, name, stage, "vert"));
      files.push_back(dump_file(options.dump_dir, name, stage, "frag"));
    }
  }
  std::string error;
  for (const auto& f : files) {
    if (!check_output_file(f, &error, true)) return fail_on(f, error, diags);
  }
  // Textures and data files are shared by variants: each is one output, listed once. The
  // manifest and the depfile are not: naming one of those files twice is the clash to find.
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  files.push_back(manifest);
  if (!options.depfile.empty()) files.push_back(options.depfile);
  std::vector<fs::path> inputs = options.inputs;
  for (const auto& d : dependencies(jobs)) inputs.emplace_back(d);
  if (!check_outputs_apart(inputs, files, &error)) return fail_on({}, error, diags);
  return true;
}

bool write_output(const fs::path& path, const std::string& text, Diagnostics& diags) {
  std::string error;
  if (write_file_atomic(path, text, &error)) return true;
  return fail_on(path, error, diags);
}

// Textures a set of variants samples, written once each: name -> manifest file entry. Their
// bytes come from the workers (TextureTask); one they did not plan is made here.
bool write_textures(const std::vector<Job>& jobs, std::vector<TextureTask>& tasks,
                    const fs::path& dir, const CacheOptions& cache,
                    std::map<const Scene*, std::map<std::string, ManifestFile>>& out,
                    nlohmann::json& listing, Diagnostics& diags) {
  std::map<std::string, ManifestFile> written;  // file path -> entry
  for (const Job& job : jobs) {
    for (const auto& s : job.result->baked.samplers) {
      const TextureDef* def = &texture_def(*job.scene, s.texture);
      std::string rel = texture_file(*def);
      if (!written.count(rel)) {
        std::string error;
        if (!make_output_dir(dir / "textures", &error)) return fail_on(dir / rel, error, diags);
        TextureTask* task = nullptr;
        for (auto& t : tasks) task = t.file == rel ? &t : task;
        if (task == nullptr) {
          task = &tasks.emplace_back(TextureTask{def, rel, {}, {}, {}});
          make_texture(*task, cache);
        }
        diags.append(task->diags);
        if (task->bytes.empty() || !write_output(dir / rel, task->bytes, diags)) return false;
        written[rel] = ManifestFile{rel, task->sha256, task->bytes.size()};
        listing.push_back({{"path", rel},
                           {"sha256", task->sha256},
                           {"bytes", task->bytes.size()},
                           {"generator", def->generator},
                           {"width", def->width},
                           {"height", def->height}});
      }
      out[job.scene][s.texture] = written[rel];
    }
  }
  return true;
}

bool write_data_textures(const std::vector<Job>& jobs, const fs::path& dir, nlohmann::json& listing,
                         Diagnostics& diags) {
  std::set<std::string> written;
  for (const Job& job : jobs) {
    const ManifestFile& f = job.data_file;
    if (job.data_bytes.empty() || !written.insert(f.path).second) continue;
    std::string error;
    if (!make_output_dir(dir / "data", &error)) return fail_on(dir / f.path, error, diags);
    if (!write_output(dir / f.path, job.data_bytes, diags)) return false;
    const DataTexture& d = job.result->baked.data;
    listing.push_back({{"path", f.path},
                       {"sha256", f.sha256},
                       {"bytes", f.bytes},
                       {"format", "rgba32f"},
                       {"width", d.width},
                       {"height", d.height}});
  }
  return true;
}

bool write_dumps(const Job& job, const std::string& name, const fs::path& dir, Diagnostics& diags) {
  std::string error;
  if (!make_output_dir(dir, &error)) return fail_on(dir, error, diags);
  for (const auto& [stage, text] : job.result->intermediates) {
    if (!write_output(dump_file(dir, name, stage, "vert"), text.vertex, diags) ||
        !write_output(dump_file(dir, name, stage, "frag"), text.fragment, diags)) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<std::vector<VariantRequest>> load_variant_matrix(const fs::path& file,
                                                               Diagnostics& diags,
                                                               std::vector<SourceLoc>* origins) {
  auto doc = load_json(file, diags);
  if (!doc) return std::nullopt;
  std::vector<VariantRequest> out;
  const auto& root = doc->root;
  if (!root.is_object() || !root.contains("variants") || !root["variants"].is_array()) {
    diags.error(doc->loc(""), "expected {\"variants\": [...]}");
    return std::nullopt;
  }
  for (std::size_t i = 0; i < root["variants"].size(); ++i) {
    const auto& v = root["variants"][i];
    std::string ptr = "/variants/" + std::to_string(i);
    if (!v.is_object() || !v.contains("scene") || !v["scene"].is_string() ||
        !v.contains("targets") || !v["targets"].is_array()) {
      diags.error(doc->loc(ptr), ptr + ": expected {\"scene\": FILE, \"targets\": [...]}");
      return std::nullopt;
    }
    OptLevel opt = kDefaultOptLevel;
    if (v.contains("opt")) {
      auto o =
          v["opt"].is_string() ? opt_level_from_name(v["opt"].get<std::string>()) : std::nullopt;
      if (!o) {
        diags.error(doc->loc(ptr + "/opt"), ptr + "/opt: expected " + opt_level_names_text());
        return std::nullopt;
      }
      opt = *o;
    }
    if (v.contains("minify") && !v["minify"].is_boolean()) {
      diags.error(doc->loc(ptr + "/minify"), ptr + "/minify: expected true or false");
      return std::nullopt;
    }
    const bool minify = v.value("minify", false);
    for (std::size_t k = 0; k < v["targets"].size(); ++k) {
      const auto& t = v["targets"][k];
      auto target = t.is_string() ? target_from_name(t.get<std::string>()) : std::nullopt;
      std::string tptr = ptr + "/targets/" + std::to_string(k);
      if (!target) {
        diags.error(doc->loc(tptr),
                    tptr + ": unknown target (expected " + target_names_text() + ")");
        return std::nullopt;
      }
      if (out.size() == kMaxVariants) {
        diags.error(doc->loc(tptr),
                    tptr + ": more variants than the limit of " + std::to_string(kMaxVariants));
        return std::nullopt;
      }
      out.push_back({(file.parent_path() / v["scene"].get<std::string>()).string(), *target, opt,
                     false, minify});
      if (origins != nullptr) origins->push_back(doc->loc(tptr));
    }
  }
  return out;
}

std::optional<BuildResult> build_variants(const std::vector<VariantRequest>& requests,
                                          const BuildOptions& options, Diagnostics& diags) {
  auto start = Clock::now();
  const fs::path manifest =
      options.manifest_path.empty() ? options.output_dir / "manifest.json" : options.manifest_path;
  if (!check_locations(options, manifest, diags)) return std::nullopt;
  std::map<std::string, std::optional<Scene>> scenes;
  for (const auto& r : requests) {
    if (!scenes.count(r.scene_file)) scenes[r.scene_file] = load_scene(r.scene_file, diags);
  }
  if (diags.has_errors()) return std::nullopt;
  std::vector<Job> jobs(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    jobs[i].request = &requests[i];
    jobs[i].scene = &*scenes[requests[i].scene_file];
  }
  if (!check_names(jobs, options, diags)) return std::nullopt;
  std::vector<TextureTask> texture_tasks = plan_textures(jobs, options);
  run_jobs(jobs, texture_tasks, options);
  if (options.remote_cache) {  // its first failure, once, whatever thread met it
    for (const auto& m : options.remote_cache->messages()) diags.warning(SourceLoc{}, m);
  }
  bool ok = true;
  for (Job& job : jobs) {
    diags.append(job.diags);
    ok = ok && job.result.has_value();
  }
  if (!ok) return std::nullopt;
  name_data_files(jobs);
  if (!check_files(jobs, options, manifest, diags)) return std::nullopt;
  std::string error;
  std::optional<std::string> depfile;
  if (!options.depfile.empty() &&
      !(depfile = depfile_text(
            options.depfile_target.empty() ? manifest.string() : options.depfile_target,
            dependencies(jobs), &error))) {
    fail_on(options.depfile, error, diags);
    return std::nullopt;
  }
  if (!make_output_dir(options.output_dir, &error) ||
      (manifest.has_parent_path() && !make_output_dir(manifest.parent_path(), &error))) {
    fail_on(options.output_dir, error, diags);
    return std::nullopt;
  }
  std::map<const Scene*, std::map<std::string, ManifestFile>> textures;
  nlohmann::json texture_listing = nlohmann::json::array();
  if (!write_textures(jobs, texture_tasks, options.output_dir, texture_cache(options), textures,
                      texture_listing, diags) ||
      !write_data_textures(jobs, options.output_dir, texture_listing, diags)) {
    return std::nullopt;
  }
  BuildResult result;
  nlohmann::json entries = nlohmann::json::array();
  for (const Job& job : jobs) {
    const CompiledVariant& v = *job.result;
    const std::string name = output_name(job);
    ManifestFile vert{name + ".vert", sha256_hex(v.vertex), v.vertex.size()};
    ManifestFile frag{name + ".frag", sha256_hex(v.fragment), v.fragment.size()};
    if (!write_output(options.output_dir / vert.path, v.vertex, diags) ||
        !write_output(options.output_dir / frag.path, v.fragment, diags)) {
      return std::nullopt;
    }
    if (!options.dump_dir.empty() && !write_dumps(job, name, options.dump_dir, diags)) {
      return std::nullopt;
    }
    entries.push_back(manifest_variant_entry(name, *job.scene, *job.request, v, vert, frag,
                                             textures[job.scene],
                                             job.data_bytes.empty() ? nullptr : &job.data_file));
    result.variants.push_back(
        {name, vert.path, frag.path, frag.bytes, job.from_cache, job.from_remote, v.stage_ms});
  }
  if (!write_output(manifest, manifest_document(entries, texture_listing).dump(2) + "\n", diags)) {
    return std::nullopt;
  }
  if (!options.depfile.empty() && !write_output(options.depfile, *depfile, diags)) {
    return std::nullopt;
  }
  result.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

}  // namespace sb
