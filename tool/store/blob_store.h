// Content-addressed storage below the cache, in the layout of Bazel's remote cache: two spaces,
// `cas` (a blob named by the sha256 of its bytes) and `ac` (a result record named by the sha256
// of an action's key). A local folder (Bazel's --disk_cache layout) and an HTTP server that
// speaks Bazel's HTTP cache protocol (GET and PUT on /cas/HASH and /ac/HASH: bazel-remote, or
// nginx with WebDAV PUT) are the two stores. The cache's keys are made above (build/cache.h);
// a store only moves bytes, and says whether it failed.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

namespace sb::store {

enum class Space { Cas, Ac };
const char* space_name(Space space);  // "cas", "ac"
// 64 lowercase hex digits: the only names a store accepts (a hostile record cannot name a path).
bool is_sha256_hex(const std::string& hash);

enum class Status {
  Found,    // get: `bytes` holds the blob; put: stored
  Missing,  // get: the store has no such blob
  Failed,   // the store is down, slow or answered nonsense: `error` says how
  Denied,   // the store refused the credentials (HTTP 401/403)
};

struct Reply {
  Status status = Status::Failed;
  std::string bytes;  // get's blob
  std::string error;  // one line, never a credential
};

// Every method may be called from several threads at once.
class BlobStore {
 public:
  virtual ~BlobStore() = default;
  virtual Reply get(Space space, const std::string& hash) = 0;
  virtual Reply put(Space space, const std::string& hash, const std::string& bytes) = 0;
  // Where the store is, for messages: a folder, or a URL without its user and password.
  virtual std::string where() const = 0;
};

// DIR/cas/ab/abcd... and DIR/ac/ab/abcd..., written atomically (renamed into place).
std::unique_ptr<BlobStore> open_directory_store(const std::filesystem::path& dir);

struct HttpStoreOptions {
  std::string url;  // http(s)://host:port/prefix; /cas/HASH and /ac/HASH are below it
  // Credentials: a bearer token, or "user:password" for basic auth. Never printed.
  std::string bearer_token;
  std::string basic_auth;
  long connect_timeout_ms = 1000;
  long request_timeout_ms = 10000;  // the whole request, from connect to the last byte
};

// The store behind Bazel's HTTP cache protocol, on libcurl (whole-request timeouts, HTTPS,
// proxies from the environment). Each thread keeps its own connection.
std::unique_ptr<BlobStore> open_http_store(const HttpStoreOptions& options);

}  // namespace sb::store
