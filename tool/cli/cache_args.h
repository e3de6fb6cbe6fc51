// `compile` and `build`: the local cache (--cache DIR) and the shared one under it (--cache-url
// URL, Bazel's HTTP remote-cache protocol: store/action_cache.h), from the options and the
// environment (docs/cache.md, "Shared cache").
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "build/build.h"
#include "store/action_cache.h"

namespace sb {

struct CacheArgs {
  std::string dir;
  std::string url;  // empty: $SHADERBAKE_CACHE_URL, if set
  bool read_only = false;
};

// Registers --cache, --cache-url and --cache-read-only.
void add_cache_options(CLI::App* cmd, CacheArgs* args);

// The remote cache the options and the environment name, or nullptr when none. Credentials come
// from SHADERBAKE_CACHE_TOKEN (a bearer token) or SHADERBAKE_CACHE_BASIC ("user:password"),
// or from the file that SHADERBAKE_CACHE_TOKEN_FILE or SHADERBAKE_CACHE_BASIC_FILE names (its
// first line); SHADERBAKE_CACHE_READ_ONLY=1 is --cache-read-only. *error: a file that cannot be
// read, a URL that is not http(s).
std::unique_ptr<store::ActionCache> open_remote_cache(const CacheArgs& args, std::string* error);

// "cache: 1 local hit, 15 remote hits, 0 misses; 1843210 bytes received, 0 sent".
std::string cache_stats_line(const BuildResult& built, const store::ActionCache* remote);

}  // namespace sb
