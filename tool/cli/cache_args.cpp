#include "cli/cache_args.h"

#include <cstdlib>

#include "core/fsutil.h"

namespace sb {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// $NAME, or the first line of the file $NAME_FILE names.
bool secret(const std::string& name, std::string* out, std::string* error) {
  *out = env(name.c_str());
  const std::string file = env((name + "_FILE").c_str());
  if (!out->empty() || file.empty()) return true;
  auto text = read_file(file, error);
  if (!text) {
    *error = name + "_FILE: " + *error;
    return false;
  }
  *out = text->substr(0, text->find_first_of("\r\n"));
  return true;
}

std::string plural(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

void add_cache_options(CLI::App* cmd, CacheArgs* args) {
  cmd->add_option("--cache", args->dir,
                  "Restore unchanged variants from this cache (docs/cache.md)");
  cmd->add_option("--cache-url", args->url,
                  "A shared cache under --cache: a Bazel HTTP remote cache such as bazel-remote "
                  "or nginx with WebDAV (default: $SHADERBAKE_CACHE_URL; docs/cache.md)");
  cmd->add_flag("--cache-read-only", args->read_only,
                "Read the shared cache, never write it (untrusted builders)");
}

std::unique_ptr<store::ActionCache> open_remote_cache(const CacheArgs& args, std::string* error) {
  store::HttpStoreOptions options;
  options.url = args.url.empty() ? env("SHADERBAKE_CACHE_URL") : args.url;
  if (options.url.empty()) return nullptr;
  if (options.url.rfind("http://", 0) != 0 && options.url.rfind("https://", 0) != 0) {
    *error = "--cache-url must be an http:// or https:// URL";
    return nullptr;
  }
  if (!secret("SHADERBAKE_CACHE_TOKEN", &options.bearer_token, error) ||
      !secret("SHADERBAKE_CACHE_BASIC", &options.basic_auth, error)) {
    return nullptr;
  }
  const bool read_only = args.read_only || env("SHADERBAKE_CACHE_READ_ONLY") == "1";
  return std::make_unique<store::ActionCache>(store::open_http_store(options), read_only);
}

std::string cache_stats_line(const BuildResult& built, const store::ActionCache* remote) {
  std::uint64_t local = 0, from_remote = 0, misses = 0;
  for (const auto& v : built.variants) {
    local += v.from_cache && !v.from_remote;
    from_remote += v.from_remote;
    misses += !v.from_cache;
  }
  std::string line = "cache: " + plural(local, "local hit", "local hits") + ", " +
                     plural(from_remote, "remote hit", "remote hits") + ", " +
                     plural(misses, "miss", "misses");
  if (remote) {
    line += "; " + std::to_string(remote->stats().bytes_received.load()) + " bytes received, " +
            std::to_string(remote->stats().bytes_sent.load()) + " sent";
  }
  return line;
}

}  // namespace sb
