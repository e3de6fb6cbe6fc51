// `shaderbake serve`: a read-only static HTTP server for a variant directory and the WebGL
// viewer, bound to loopback only. The page is served at "/" (from runtime/web) and the variant
// directory under "/variants/". Nothing outside those two roots is reachable: every request
// path is decoded segment by segment, "."/".."/dot-files, encoded separators and empty
// segments are refused, and the joined path is resolved (symlinks included) and must stay
// under its root's canonical path.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostics.h"

namespace sb {

// One served root: request paths starting with `prefix` ("/variants/", "/") map to `root`.
struct ServeMount {
  std::string prefix;
  std::filesystem::path root;
};

enum class ServeStatus { Ok, BadRequest, Forbidden, NotFound };

struct ResolvedFile {
  ServeStatus status = ServeStatus::NotFound;
  std::filesystem::path file;  // set when Ok: a regular file under its mount's root
  std::string reason;          // why a request was refused, for the log and the response body
};

// Maps a raw (percent-encoded) request target such as "/variants/manifest.json?x=1" to a file
// under the first mount whose prefix matches, longest prefix first. A directory serves its
// index.html.
ResolvedFile resolve_request(const std::vector<ServeMount>& mounts, std::string_view raw_target);

// True for 127.0.0.0/8, ::1 and "localhost": the only addresses `serve` binds to.
bool is_loopback_host(std::string_view host);
// True when an HTTP Host header ("127.0.0.1:8080", "localhost", "[::1]:80") names loopback;
// refusing other names keeps DNS-rebinding pages from reading the server.
bool is_loopback_host_header(std::string_view host_header);

// Content-Type by extension: .html, .js, .json, .png, .frag/.vert as text/plain, else
// application/octet-stream.
std::string content_type_for(const std::filesystem::path& file);

// What one client may hold: slow or idle clients are cut off, so they cannot starve others.
// A connection holds a worker thread, so the limits bound how long it may hold one without
// progress: a request's head (its line and headers, a single packet from a browser) must
// arrive within head_seconds of its first byte, so clients trickling headers (slowloris) are
// cut off within a second and, below the connection limit, never delay the others. A
// response is streamed from its file in bounded chunks: memory does not grow with file size
// times connections.
struct ServeLimits {
  int connections = 128;              // held at once; more are answered 503 and closed
  int requests_per_connection = 100;  // keep-alive requests before the server closes
  double idle_seconds = 2;            // waiting for a request (first or next) before closing
  double head_seconds = 1;            // from a request's first byte to the end of its head
  double request_seconds = 10;        // reading one request and writing its response, in all
};

struct ServeOptions {
  std::filesystem::path variants_dir;
  std::filesystem::path web_dir;
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port
  bool log_requests = true;
  bool bind = true;  // false: no socket, only respond() (tests and the fuzz target)
  // `--collect DIR`: POST /collect stores field records there (devtools/collect.h); the
  // folder must lie outside both served roots. Empty: every POST is 405.
  std::filesystem::path collect_dir{};
  ServeLimits limits{};
};

class StaticServer {
 public:
  // Checks the directories and the host (loopback only) and binds the port; errors go to diags.
  static std::unique_ptr<StaticServer> create(const ServeOptions& options, Diagnostics& diags);
  ~StaticServer();
  StaticServer(const StaticServer&) = delete;
  StaticServer& operator=(const StaticServer&) = delete;

  int port() const;
  std::string url() const;  // "http://127.0.0.1:PORT/"
  // Serves until stop() is called from another thread; false if the listener failed.
  bool run();
  // Ends the listener and every connection at once (a worker waiting on a client wakes up),
  // so that run() returns within a fraction of a second.
  void stop();
  // The bytes the server answers to `raw` bytes received on one connection (keep-alive
  // requests included): the socket path without a socket, for tests and fuzzing.
  std::string respond(const std::string& raw);

 private:
  struct Impl;
  explicit StaticServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sb
