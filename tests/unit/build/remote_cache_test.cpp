// The shared cache (--cache-url, Bazel's HTTP remote-cache protocol) against a real server,
// Debian's nginx with its WebDAV module, and against a small stand-in that misbehaves in each
// way a server can: every fault ends in a correct local build, byte for byte.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "build/build.h"
#include "build/manifest.h"
#include "core/fsutil.h"
#include "store/action_cache.h"
#include "support/temp_dir.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = SB_SOURCE_DIR;

std::string slurp(const fs::path& file) {
  std::string error;
  return read_file(file, &error).value_or("<" + error + ">");
}

int free_port() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

bool accepts_connections(int port) {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

// Debian's nginx on 127.0.0.1, a free port, with a temporary prefix and config: a WebDAV
// store as docs/cache.md's "Shared cache" section configures it, its worker as `nobody` when the
// test runs as root. Stopped when the test ends.
class Nginx {
 public:
  explicit Nginx(const fs::path& prefix) : prefix_(prefix) {
    for (const char* d : {"root", "tmp"}) fs::create_directories(prefix / d);
    // mkdtemp's folder is the owner's alone: the worker must pass through it.
    const auto open = fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                      fs::perms::others_read | fs::perms::others_exec;
    fs::permissions(prefix.parent_path(), open);
    fs::permissions(prefix, open);
    const bool root = ::geteuid() == 0;
    if (const passwd* nobody = root ? ::getpwnam("nobody") : nullptr) {
      for (const char* d : {"root", "tmp"}) {
        EXPECT_EQ(::chown((prefix / d).c_str(), nobody->pw_uid, nobody->pw_gid), 0);
      }
    }
    for (int attempt = 0; attempt < 3 && pid_ <= 0; ++attempt) start(root);
  }
  ~Nginx() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  bool running() const { return pid_ > 0; }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  fs::path root() const { return prefix_ / "root"; }
  std::string log() const { return slurp(prefix_ / "error.log"); }

 private:
  void start(bool root) {
    port_ = free_port();
    const std::string p = prefix_.string();
    std::string error;
    const std::string conf = std::string(root ? "user nobody nogroup;\n" : "") +
                             "worker_processes 2;\npid " + p + "/nginx.pid;\nerror_log " + p +
                             "/error.log;\nevents { worker_connections 64; }\nhttp {\n"
                             "  access_log off;\n  client_body_temp_path " +
                             p +
                             "/tmp;\n"
                             "  proxy_temp_path " +
                             p + "/tmp;\n  fastcgi_temp_path " + p + "/tmp;\n  uwsgi_temp_path " +
                             p + "/tmp;\n  scgi_temp_path " + p +
                             "/tmp;\n  server {\n    listen 127.0.0.1:" + std::to_string(port_) +
                             ";\n    client_max_body_size 64m;\n    location / {\n      root " + p +
                             "/root;\n      dav_methods PUT DELETE;\n"
                             "      create_full_put_path on;\n      dav_access user:rw;\n"
                             "    }\n  }\n}\n";
    ASSERT_TRUE(write_file_atomic(prefix_ / "nginx.conf", conf, &error)) << error;
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string c = p + "/nginx.conf", e = p + "/error.log";
      ::execlp("nginx", "nginx", "-p", p.c_str(), "-c", c.c_str(), "-e", e.c_str(), "-g",
               "daemon off;", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    for (int i = 0; i < 200; ++i) {  // up to 2 s
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) return;  // exited: the port was taken
      if (accepts_connections(port_)) {
        pid_ = pid;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }

  fs::path prefix_;
  int port_ = 0;
  pid_t pid_ = -1;
};

// Runs the tool; its exit code, with stdout and stderr in *output.
int run_tool(const std::string& args, std::string* output, const std::string& env = "") {
  static std::atomic<int> n{0};
  const fs::path log = fs::temp_directory_path() /
                       ("sb_remote_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
  const std::string cmd =
      env + " " + std::string(SB_SHADERBAKE_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  *output = slurp(log);
  fs::remove(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Every regular file under `dir`, relative path -> bytes.
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[e.path().lexically_relative(dir).string()] = slurp(e.path());
  }
  return out;
}

// The names of the files that differ between two trees (empty: byte-identical).
std::string differences(const std::map<std::string, std::string>& a,
                        const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [name, bytes] : a) {
    if (!b.count(name) || b.at(name) != bytes) out += name + " ";
  }
  for (const auto& [name, bytes] : b) {
    if (!a.count(name)) out += name + " ";
  }
  return out;
}

// Every blob in a server's folder hashes to its name, every record parses and names blobs
// that are there; returns how many records.
int check_server_folder(const fs::path& root) {
  int records = 0;
  for (const auto& e : fs::recursive_directory_iterator(root / "cas")) {
    if (!e.is_regular_file()) continue;
    EXPECT_EQ(sha256_hex(slurp(e.path())), e.path().filename().string()) << e.path();
  }
  for (const auto& e : fs::recursive_directory_iterator(root / "ac")) {
    if (!e.is_regular_file()) continue;
    std::string key;
    auto outputs = store::decode_action_result(slurp(e.path()), &key);
    EXPECT_TRUE(outputs) << e.path();
    EXPECT_EQ(key, e.path().filename().string());
    for (const auto& o : outputs.value_or(std::vector<store::OutputDigest>{})) {
      EXPECT_TRUE(o.size == 0 || fs::exists(root / "cas" / o.sha256)) << o.name;
    }
    ++records;
  }
  return records;
}

const char* kLite = "lite --no-driver-check -j 2";

TEST(RemoteCacheTest, ActionResultIsTheProtobufBazelReads) {
  const std::string sha(64, 'a');
  const std::string bytes = store::encode_action_result({{"f", sha, 3}}, "k");
  // ActionResult{output_files: [{path: "f", digest: {hash, size_bytes: 3}}], stdout_raw: "k"}
  std::string expected =
      "\x12\x49\x0a\x01"
      "f"
      "\x12\x44\x0a\x40" +
      sha +
      "\x10\x03"
      "\x2a\x01k";
  EXPECT_EQ(bytes, expected);
  std::string key;
  auto back =
      store::decode_action_result(bytes + std::string("\x20\x00", 2) /* exit_code 0 */, &key);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 1u);
  EXPECT_EQ((*back)[0].name, "f");
  EXPECT_EQ((*back)[0].sha256, sha);
  EXPECT_EQ((*back)[0].size, 3u);
  EXPECT_EQ(key, "k");
  EXPECT_FALSE(store::decode_action_result(bytes.substr(0, 20), &key));
  EXPECT_FALSE(
      store::decode_action_result(store::encode_action_result({{"f", "../x", 3}}, "k"), &key));
}

// Two machines: two build trees with their own local caches and one nginx. The second restores
// every variant and texture from the server, byte for byte, without compiling.
TEST(RemoteCacheTest, SecondMachineRestoresEveryVariantFromNginx) {
  const fs::path dir = test::fresh_temp_dir("sb_remote_nginx");
  Nginx nginx(dir / "nginx");
  ASSERT_TRUE(nginx.running()) << nginx.log();
  std::string out;
  const std::string url = " --cache-url " + nginx.url();
  ASSERT_EQ(run_tool(std::string("build ") + kLite + " --cache " + (dir / "a-cache").string() +
                         url + " -o " + (dir / "a").string(),
                     &out),
            0)
      << out;
  EXPECT_NE(out.find("cache: 0 local hits, 0 remote hits, 4 misses"), std::string::npos) << out;
  EXPECT_EQ(check_server_folder(nginx.root()), 4 + 5) << "4 variants and lite's 5 textures";
  ASSERT_EQ(run_tool(std::string("build ") + kLite + " --timings --cache " +
                         (dir / "b-cache").string() + url + " -o " + (dir / "b").string(),
                     &out),
            0)
      << out;
  EXPECT_NE(out.find("cache: 0 local hits, 4 remote hits, 0 misses"), std::string::npos) << out;
  EXPECT_EQ(out.find("glslang="), std::string::npos) << "a variant was compiled:\n" << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  EXPECT_EQ(differences(files_under(dir / "b"), files_under(dir / "a")), "");
  // The remote hits were written back: a third build from b's cache needs no server.
  ASSERT_EQ(run_tool(std::string("build ") + kLite + " --cache " + (dir / "b-cache").string() +
                         " --cache-url http://127.0.0.1:1 -o " + (dir / "c").string(),
                     &out),
            0)
      << out;
  EXPECT_NE(out.find("cache: 4 local hits, 0 remote hits, 0 misses"), std::string::npos) << out;
  EXPECT_EQ(differences(files_under(dir / "c"), files_under(dir / "a")), "");
}

// Read-only builders use what is there and write nothing.
TEST(RemoteCacheTest, ReadOnlyBuilderWritesNothing) {
  const fs::path dir = test::fresh_temp_dir("sb_remote_ro");
  Nginx nginx(dir / "nginx");
  ASSERT_TRUE(nginx.running()) << nginx.log();
  std::string out;
  ASSERT_EQ(run_tool("build lite-glsl120 --no-driver-check --cache-read-only --cache-url " +
                         nginx.url() + " -o " + (dir / "a").string(),
                     &out),
            0)
      << out;
  EXPECT_FALSE(fs::exists(nginx.root() / "ac")) << out;
  ASSERT_EQ(run_tool("build lite-glsl120 --no-driver-check -o " + (dir / "b").string(), &out,
                     "SHADERBAKE_CACHE_READ_ONLY=1 SHADERBAKE_CACHE_URL=" + nginx.url()),
            0)
      << out;
  EXPECT_FALSE(fs::exists(nginx.root() / "ac")) << out;
}

// 8 builders at once against one server: every output right, no entry on the server that
// fails its hash.
TEST(RemoteCacheTest, EightConcurrentBuildersAgreeAndLeaveNoCorruptEntry) {
  const fs::path dir = test::fresh_temp_dir("sb_remote_eight");
  Nginx nginx(dir / "nginx");
  ASSERT_TRUE(nginx.running()) << nginx.log();
  std::string out;
  ASSERT_EQ(run_tool("build lite-glsl120 --no-driver-check -o " + (dir / "cold").string(), &out), 0)
      << out;
  std::vector<std::thread> builders;
  std::vector<int> codes(8, -1);
  std::vector<std::string> logs(8);
  for (int i = 0; i < 8; ++i) {
    builders.emplace_back([&, i] {
      const std::string n = std::to_string(i);
      codes[i] = run_tool("build lite-glsl120 --no-driver-check -j 1 --cache " +
                              (dir / ("cache" + n)).string() + " --cache-url " + nginx.url() +
                              " -o " + (dir / ("out" + n)).string(),
                          &logs[i]);
    });
  }
  for (auto& t : builders) t.join();
  const auto cold = files_under(dir / "cold");
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(codes[i], 0) << logs[i];
    EXPECT_EQ(logs[i].find("warning"), std::string::npos) << logs[i];
    EXPECT_EQ(differences(files_under(dir / ("out" + std::to_string(i))), cold), "") << i;
  }
  EXPECT_EQ(check_server_folder(nginx.root()), 1 + 5) << "1 variant and lite's 5 textures";
}

// A stand-in server that stores PUTs in memory and answers GETs honestly or with one fault.
enum class Fault { None, Stall, Error500, Reset, Truncated, Altered, Unauthorized };

class FaultServer {
 public:
  FaultServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(fd_, 64);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { serve(); });
  }
  ~FaultServer() {
    stop_ = true;
    ::shutdown(fd_, SHUT_RDWR);
    ::close(fd_);
    thread_.join();
    for (auto& t : connections_) t.join();
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  void set_fault(Fault f) { fault_ = f; }
  std::size_t stored() {
    std::lock_guard<std::mutex> lock(mutex_);
    return blobs_.size();
  }
  std::string last_authorization() {
    std::lock_guard<std::mutex> lock(mutex_);
    return authorization_;
  }

 private:
  void serve() {
    while (!stop_) {
      int c = ::accept(fd_, nullptr, nullptr);
      if (c < 0) return;
      connections_.emplace_back([this, c] { handle(c); });
    }
  }
  // One request per connection (the reply says "Connection: close").
  void handle(int c) {
    std::string req;
    char buf[65536];
    std::size_t head_end = std::string::npos, length = 0;
    while (true) {
      const ssize_t n = ::recv(c, buf, sizeof buf, 0);
      if (n <= 0) break;
      req.append(buf, static_cast<std::size_t>(n));
      if (head_end == std::string::npos && (head_end = req.find("\r\n\r\n")) != std::string::npos) {
        const std::size_t cl = req.find("Content-Length: ");
        if (cl != std::string::npos && cl < head_end) length = std::stoul(req.substr(cl + 16));
      }
      if (head_end != std::string::npos && req.size() >= head_end + 4 + length) break;
    }
    if (head_end == std::string::npos) return (void)::close(c);
    const std::string method = req.substr(0, req.find(' '));
    const std::string path =
        req.substr(method.size() + 1, req.find(' ', method.size() + 1) - method.size() - 1);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::size_t auth = req.find("Authorization: ");
      if (auth != std::string::npos && auth < head_end) {
        authorization_ = req.substr(auth + 15, req.find("\r\n", auth) - auth - 15);
      }
    }
    const Fault fault = fault_;
    if (fault == Fault::Unauthorized) return reply(c, "401 Unauthorized", "");
    if (method == "PUT") {
      std::lock_guard<std::mutex> lock(mutex_);
      blobs_[path] = req.substr(head_end + 4, length);
      return reply(c, "201 Created", "");
    }
    std::string body;
    bool found = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = blobs_.find(path);
      found = it != blobs_.end();
      if (found) body = it->second;
    }
    if (fault == Fault::Stall) {
      while (!stop_ && ::recv(c, buf, sizeof buf, 0) > 0) {
      }
      return (void)::close(c);
    }
    if (fault == Fault::Error500) return reply(c, "500 Internal Server Error", "oops");
    if (fault == Fault::Reset) {
      linger l{1, 0};
      ::setsockopt(c, SOL_SOCKET, SO_LINGER, &l, sizeof l);
      return (void)::close(c);
    }
    if (!found) return reply(c, "404 Not Found", "");
    if (fault == Fault::Altered && path.rfind("/cas/", 0) == 0) body[body.size() / 2] ^= 1;
    std::string head = "HTTP/1.1 200 OK\r\nContent-Length: " + std::to_string(body.size()) +
                       "\r\nConnection: close\r\n\r\n";
    if (fault == Fault::Truncated) body = body.substr(0, body.size() / 2);
    send_all(c, head + body);
    ::close(c);
  }
  void reply(int c, const std::string& status, const std::string& body) {
    send_all(c, "HTTP/1.1 " + status + "\r\nContent-Length: " + std::to_string(body.size()) +
                    "\r\nConnection: close\r\n\r\n" + body);
    ::close(c);
  }
  static void send_all(int c, const std::string& s) {
    std::size_t at = 0;
    while (at < s.size()) {
      const ssize_t n = ::send(c, s.data() + at, s.size() - at, MSG_NOSIGNAL);
      if (n <= 0) return;
      at += static_cast<std::size_t>(n);
    }
  }

  int fd_ = -1, port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<Fault> fault_{Fault::None};
  std::thread thread_;
  std::vector<std::thread> connections_;
  std::mutex mutex_;
  std::map<std::string, std::string> blobs_;
  std::string authorization_;
};

// lite for two targets through a fresh local cache and `remote`; the warnings' text.
std::optional<BuildResult> build_lite(const fs::path& out, const fs::path& cache,
                                      store::ActionCache* remote, std::string* warnings) {
  BuildOptions options;
  options.output_dir = out;
  options.cache_dir = cache;
  options.remote_cache = remote;
  options.validation.driver = false;
  options.jobs = 2;
  Diagnostics diags;
  const std::string scene = (kSourceDir / "variants/lite.json").string();
  auto built =
      build_variants({{scene, Target::Glsl120}, {scene, Target::Glsl300es}}, options, diags);
  EXPECT_TRUE(built) << format_diagnostics(diags);
  *warnings = format_diagnostics(diags);
  return built;
}

std::unique_ptr<store::ActionCache> open_store(const std::string& url, long timeout_ms = 2000,
                                               const std::string& token = "") {
  store::HttpStoreOptions o;
  o.url = url;
  o.request_timeout_ms = timeout_ms;
  o.bearer_token = token;
  return std::make_unique<store::ActionCache>(store::open_http_store(o), false);
}

// docs/cache.md: "Connecting is given 1 s and a request 10 s in all" (the CLI's store takes
// these defaults, tool/cli/cache_args.cpp).
TEST(RemoteCacheTest, TimeoutsAreTheDocumentedOnes) {
  const store::HttpStoreOptions o;
  EXPECT_EQ(o.connect_timeout_ms, 1000);
  EXPECT_EQ(o.request_timeout_ms, 10000);
}

// Each fault: one warning, a local compile, outputs byte-identical to a cold build, and a
// local cache that serves the next build whole.
TEST(RemoteCacheTest, EveryServerFaultFallsBackToACorrectLocalBuild) {
  const fs::path dir = test::fresh_temp_dir("sb_remote_faults");
  FaultServer server;
  std::string warnings;
  auto honest = open_store(server.url());
  ASSERT_TRUE(build_lite(dir / "cold", dir / "cold-cache", honest.get(), &warnings));
  EXPECT_EQ(warnings, "");
  ASSERT_GE(server.stored(), 4u);
  const auto cold = files_under(dir / "cold");
  const std::pair<Fault, const char*> faults[] = {
      {Fault::Stall, "Timeout"},  {Fault::Error500, "HTTP 500"},
      {Fault::Reset, "not used"}, {Fault::Truncated, "not used"},
      {Fault::Altered, "sha256"}, {Fault::Unauthorized, "refused the credentials"},
  };
  int i = 0;
  for (const auto& [fault, message] : faults) {
    const std::string n = std::to_string(i++);
    server.set_fault(fault);
    auto remote = open_store(server.url(), 300, "s3cret-token");
    // No wall-clock bound (tests never time): a stalled server is cut by the store's own
    // request timeout, which the "Timeout" warning below says fired.
    auto built = build_lite(dir / ("out" + n), dir / ("cache" + n), remote.get(), &warnings);
    ASSERT_TRUE(built) << n;
    for (const auto& v : built->variants) EXPECT_FALSE(v.from_remote) << n;
    EXPECT_EQ(differences(files_under(dir / ("out" + n)), cold), "") << n;
    EXPECT_NE(warnings.find(message), std::string::npos) << n << ": " << warnings;
    EXPECT_EQ(std::count(warnings.begin(), warnings.end(), '\n'), 1) << n << ": " << warnings;
    EXPECT_EQ(warnings.find("s3cret"), std::string::npos) << warnings;
    EXPECT_EQ(server.last_authorization(), "Bearer s3cret-token");
    server.set_fault(Fault::None);
    auto again = build_lite(dir / ("again" + n), dir / ("cache" + n), nullptr, &warnings);
    ASSERT_TRUE(again);
    for (const auto& v : again->variants) EXPECT_TRUE(v.from_cache) << n;
    EXPECT_EQ(differences(files_under(dir / ("again" + n)), cold), "") << n;
  }
  // A server that is not there at all.
  auto down = open_store("http://127.0.0.1:1");
  ASSERT_TRUE(build_lite(dir / "down", dir / "down-cache", down.get(), &warnings));
  EXPECT_EQ(differences(files_under(dir / "down"), cold), "");
  EXPECT_NE(warnings.find("not used"), std::string::npos) << warnings;
}

}  // namespace
}  // namespace sb
