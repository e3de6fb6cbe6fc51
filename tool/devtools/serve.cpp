#include "devtools/serve.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <httplib.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <mutex>
#include <optional>

#include "core/fsutil.h"
#include "devtools/collect.h"

namespace sb {
namespace fs = std::filesystem;

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Strict percent-decoding of one path segment: a malformed escape is an error, not a literal.
std::optional<std::string> percent_decode(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return std::nullopt;
    int hi = hex_value(s[i + 1]), lo = hex_value(s[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

// Whether `path` is `root` or lies under it, component by component (so "/a/bc" is not under
// "/a/b").
bool is_within(const fs::path& root, const fs::path& path) {
  auto r = root.begin(), p = path.begin();
  for (; r != root.end(); ++r, ++p) {
    if (p == path.end() || *r != *p) return false;
  }
  return true;
}

ResolvedFile refuse(ServeStatus status, std::string reason) {
  ResolvedFile r;
  r.status = status;
  r.reason = std::move(reason);
  return r;
}

// Resolves decoded segments under one root; the last may be empty (a trailing slash).
ResolvedFile resolve_under(const fs::path& root, const std::vector<std::string>& segments) {
  std::error_code ec;
  fs::path canonical_root = fs::canonical(root, ec);
  if (ec) return refuse(ServeStatus::NotFound, "the served directory is missing");
  fs::path joined = canonical_root;
  for (const auto& s : segments) {
    if (!s.empty()) joined /= s;
  }
  fs::path resolved = fs::weakly_canonical(joined, ec);
  if (ec) return refuse(ServeStatus::NotFound, "cannot resolve the path");
  if (!is_within(canonical_root, resolved)) {
    return refuse(ServeStatus::Forbidden, "the path leads outside the served directory");
  }
  if (fs::is_directory(resolved, ec)) {
    resolved = fs::weakly_canonical(resolved / "index.html", ec);
    if (ec || !is_within(canonical_root, resolved)) {
      return refuse(ServeStatus::Forbidden, "the path leads outside the served directory");
    }
  }
  if (!fs::is_regular_file(resolved, ec)) return refuse(ServeStatus::NotFound, "no such file");
  ResolvedFile ok;
  ok.status = ServeStatus::Ok;
  ok.file = resolved;
  return ok;
}

int http_status(ServeStatus s) {
  switch (s) {
    case ServeStatus::Ok:
      return 200;
    case ServeStatus::BadRequest:
      return 400;
    case ServeStatus::Forbidden:
      return 403;
    case ServeStatus::NotFound:
      return 404;
  }
  return 500;
}

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Request text in the log: printable ASCII, anything else (escape sequences, newlines) as \xHH,
// so a request cannot rewrite the terminal or forge log lines.
std::string escape_for_log(std::string_view s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

// A connection as BoundedServer reads it: each request gets a deadline for all its reads and
// writes (httplib's own timeouts restart with every byte, so a client sending one byte a
// second held a worker for ever).
class BoundedStream : public httplib::Stream {
 public:
  // Waits until a request starts arriving (true) or `until` passes.
  virtual bool wait_request(Clock::time_point until) = 0;
  // Waits until the request's whole head has arrived (true), or `until` passes.
  virtual bool wait_head(Clock::time_point until) = 0;
  void set_deadline(Clock::time_point t) { deadline_ = t; }

 protected:
  Clock::time_point deadline_ = Clock::now();
};

class SocketStream : public BoundedStream {
 public:
  // `stop_fd` becomes readable when the server stops: every wait ends then.
  SocketStream(int fd, int stop_fd) : fd_(fd), stop_fd_(stop_fd) {}
  bool wait_request(Clock::time_point until) override {
    deadline_ = until;
    return wait(POLLIN);
  }
  // The head is peeked at, not read: httplib then parses it from the socket as before. A head
  // longer than the peek is left for httplib to refuse (its header limit is below it).
  bool wait_head(Clock::time_point until) override {
    deadline_ = until;
    char buf[16384];
    while (true) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_PEEK | MSG_DONTWAIT);
      if (n == 0) return false;
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return false;
      if (n > 0 && (static_cast<std::size_t>(n) == sizeof buf ||
                    ::memmem(buf, static_cast<std::size_t>(n), "\r\n\r\n", 4) != nullptr)) {
        return true;
      }
      // Readable already (a partial head): poll would return at once, so wait a little, or
      // until the peer hangs up or the server stops.
      pollfd p[2] = {{fd_, POLLRDHUP, 0}, {stop_fd_, POLLIN, 0}};
      const int n_ready = ::poll(p, 2, std::min<int>(10, static_cast<int>(left_ms()) + 1));
      if (n_ready > 0 && (p[1].revents != 0 || (p[0].revents & (POLLRDHUP | POLLHUP)) != 0)) {
        return false;
      }
      if (left_ms() <= 0) return false;
    }
  }
  bool is_readable() const override { return wait(POLLIN); }
  bool is_writable() const override { return wait(POLLOUT); }
  ssize_t read(char* ptr, size_t size) override {
    return wait(POLLIN) ? ::recv(fd_, ptr, size, 0) : -1;
  }
  ssize_t write(const char* ptr, size_t size) override {
    return wait(POLLOUT) ? ::send(fd_, ptr, size, MSG_NOSIGNAL) : -1;
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    address(::getpeername, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    address(::getsockname, ip, port);
  }
  socket_t socket() const override { return fd_; }

 private:
  long long left_ms() const {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
  }
  bool wait(short events) const {
    while (true) {
      const auto left = left_ms();
      if (left <= 0) return false;
      pollfd p[2] = {{fd_, events, 0}, {stop_fd_, POLLIN, 0}};
      const int n = ::poll(p, 2, static_cast<int>(left));
      if (n < 0 && errno == EINTR) continue;
      return n > 0 && p[1].revents == 0 && p[0].revents != 0;
    }
  }
  void address(int (*get)(int, sockaddr*, socklen_t*), std::string& ip, int& port) const {
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    char text[INET6_ADDRSTRLEN] = "";
    port = 0;
    if (get(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return;
    if (addr.ss_family == AF_INET) {
      const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
      inet_ntop(AF_INET, &a->sin_addr, text, sizeof text);
      port = ntohs(a->sin_port);
    } else if (addr.ss_family == AF_INET6) {
      const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
      inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof text);
      port = ntohs(a->sin6_port);
    }
    ip = text;
  }

  int fd_;
  int stop_fd_;
};

// Bytes received, bytes answered: the same request path without a socket.
class MemoryStream : public BoundedStream {
 public:
  explicit MemoryStream(const std::string& in) : in_(in) {}
  bool wait_request(Clock::time_point) override { return pos_ < in_.size(); }
  bool wait_head(Clock::time_point) override { return true; }
  bool is_readable() const override { return pos_ < in_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, in_.size() - pos_);
    std::memcpy(ptr, in_.data() + pos_, n);
    pos_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    out_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 0;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    get_remote_ip_and_port(ip, port);
  }
  socket_t socket() const override { return INVALID_SOCKET; }
  const std::string& output() const { return out_; }

 private:
  const std::string& in_;
  std::size_t pos_ = 0;
  std::string out_;
};

// Set by a handler whose answer ends the connection (a refusal, a request whose body is
// left unread); httplib closes only on the request's own "Connection: close", so
// serve_connection reads this after each request. A connection is served on one thread.
thread_local bool t_close_after_response = false;
// Set when a request reaches the handlers; a request httplib answered itself (a request line or
// head it could not parse: 400, 414, ...) ends the connection too, since where the next request
// starts in what follows is unknowable (RFC 9112 9.6; fuzz_serve's framing oracle found it).
thread_local bool t_request_routed = false;
// Whether the connection is a socket: httplib runs a content provider only while its listener
// runs, so respond() (no listener) is answered from memory.
thread_local bool t_on_socket = false;

// httplib's server with the connection handling replaced (process_and_close_socket is its
// hook): a connection limit, an idle limit between requests, a deadline per request and a
// keep-alive count, from ServeLimits.
class BoundedServer : public httplib::Server {
 public:
  BoundedServer() {
    // The workers answer `connections` clients and, beyond that, a few more with 503.
    new_task_queue = [this] { return new httplib::ThreadPool(limits_.connections + 4); };
    // SO_REUSEADDR only: httplib's default SO_REUSEPORT let a second server share the port.
    set_socket_options([](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    set_payload_max_length(64 << 10);
  }
  ~BoundedServer() override {
    if (stop_fd_ >= 0) ::close(stop_fd_);
  }
  // Wakes every worker waiting on a client (SocketStream polls stop_fd_), then stops the
  // listener: httplib joins its workers as it returns, which took up to request_seconds.
  void stop_now() {
    if (stop_fd_ >= 0) {
      const std::uint64_t one = 1;
      (void)!::write(stop_fd_, &one, sizeof one);
    }
    stop();
  }
  void set_limits(const ServeLimits& limits) { limits_ = limits; }
  // httplib listens with a backlog of 5 (compiled into Debian's library): a burst of a few
  // dozen connections then waited seconds on SYN retries before the server even saw them.
  // listen() again on the bound socket only widens the queue.
  void widen_backlog() {
    if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, 128);
  }

  void serve_connection(BoundedStream& strm, bool on_socket) {
    bool closed = false;
    for (int i = 0; i < limits_.requests_per_connection && !closed; ++i) {
      if (on_socket && svr_sock_ == INVALID_SOCKET) break;  // the server is stopping
      if (!strm.wait_request(after(limits_.idle_seconds))) break;
      if (!strm.wait_head(after(limits_.head_seconds))) break;
      strm.set_deadline(after(limits_.request_seconds));
      const bool last = i + 1 == limits_.requests_per_connection;
      // Range requests are answered with the whole file (200): httplib's own ranges answered
      // 200 with a partial body, and 200 ranges of one file made a 100 MB response.
      t_close_after_response = false;
      t_request_routed = false;
      t_on_socket = on_socket;
      if (!process_request(strm, last, closed, [](httplib::Request& req) { req.ranges.clear(); }) ||
          t_close_after_response || !t_request_routed) {
        break;
      }
    }
  }

 private:
  bool process_and_close_socket(socket_t sock) override {
    SocketStream strm(sock, stop_fd_);
    if (active_.fetch_add(1) < limits_.connections) {
      serve_connection(strm, true);
    } else {
      static const char kBusy[] =
          "HTTP/1.1 503 Service Unavailable\r\nConnection: close\r\nRetry-After: 1\r\n"
          "Content-Length: 0\r\n\r\n";
      strm.set_deadline(after(1));
      strm.write(kBusy, sizeof kBusy - 1);
      // What the client already sent is read (without waiting): closing a socket with unread
      // bytes sends a reset, which may destroy the 503 before the client reads it.
      char discard[4096];
      for (int i = 0; i < 16 && ::recv(sock, discard, sizeof discard, MSG_DONTWAIT) > 0; ++i) {
      }
    }
    --active_;
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    return true;
  }

  ServeLimits limits_;
  std::atomic<int> active_{0};
  int stop_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
};

}  // namespace

ResolvedFile resolve_request(const std::vector<ServeMount>& mounts, std::string_view raw_target) {
  std::string_view path = raw_target.substr(0, raw_target.find_first_of("?#"));
  if (path.empty() || path.front() != '/') {
    return refuse(ServeStatus::BadRequest, "the request path must start with '/'");
  }
  // Split the still-encoded path, so that an encoded '/' can never create a segment boundary.
  std::vector<std::string> segments;
  for (std::size_t start = 1;;) {
    std::size_t end = path.find('/', start);
    std::string_view raw = path.substr(start, end == std::string_view::npos ? end : end - start);
    auto decoded = percent_decode(raw);
    if (!decoded) return refuse(ServeStatus::BadRequest, "malformed percent-encoding");
    const bool last = end == std::string_view::npos;
    if (decoded->empty() && !last) {
      return refuse(ServeStatus::Forbidden, "empty path segment (an absolute path?)");
    }
    if (decoded->find_first_of(std::string_view("/\\\0", 3)) != std::string::npos) {
      return refuse(ServeStatus::Forbidden, "encoded separator or NUL in the path");
    }
    if (!decoded->empty() && decoded->front() == '.') {
      return refuse(ServeStatus::Forbidden, "'.', '..' and hidden files are not served");
    }
    segments.push_back(std::move(*decoded));
    if (last) break;
    start = end + 1;
  }
  // Longest prefix first: "/variants/" before "/".
  const ServeMount* best = nullptr;
  for (const auto& m : mounts) {
    if (path.substr(0, m.prefix.size()) == m.prefix &&
        (!best || m.prefix.size() > best->prefix.size())) {
      best = &m;
    }
  }
  if (!best) return refuse(ServeStatus::NotFound, "no such file");
  // The prefix's own segments ("/variants/" -> 1) are not part of the file path.
  std::size_t skip =
      static_cast<std::size_t>(std::count(best->prefix.begin(), best->prefix.end(), '/') - 1);
  if (skip > segments.size()) return refuse(ServeStatus::NotFound, "no such file");
  std::vector<std::string> rest(segments.begin() + static_cast<std::ptrdiff_t>(skip),
                                segments.end());
  return resolve_under(best->root, rest);
}

bool is_loopback_host(std::string_view host) {
  if (host == "localhost") return true;
  std::string h(host);
  in_addr v4{};
  if (inet_pton(AF_INET, h.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (inet_pton(AF_INET6, h.c_str(), &v6) == 1) return IN6_IS_ADDR_LOOPBACK(&v6);
  return false;
}

bool is_loopback_host_header(std::string_view header) {
  std::string_view host = header;
  if (!host.empty() && host.front() == '[') {
    auto close = host.find(']');
    if (close == std::string_view::npos) return false;
    std::string_view after = host.substr(close + 1);
    if (!after.empty() && after.front() != ':') return false;
    host = host.substr(1, close - 1);
  } else {
    host = host.substr(0, host.find(':'));
  }
  return is_loopback_host(host);
}

std::string content_type_for(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".html" || ext == ".htm") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".frag" || ext == ".vert" || ext == ".glsl" || ext == ".txt" || ext == ".md") {
    return "text/plain; charset=utf-8";
  }
  return "application/octet-stream";
}

namespace {

// What a connection holds of a file being sent.
constexpr std::size_t kServeChunkBytes = 64 << 10;

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

bool has_body(const httplib::Request& req) {
  return req.has_header("Transfer-Encoding") ||
         (req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0");
}

// Why a request's framing is refused, or "" (RFC 9112 6.1 and 6.3): Transfer-Encoding with
// Content-Length, a transfer coding other than chunked, or Content-Length values (repeated
// headers, or a comma-separated list) that are not one decimal number.
std::string framing_error(const httplib::Request& req) {
  const auto te = req.headers.equal_range("Transfer-Encoding");
  const auto cl = req.headers.equal_range("Content-Length");
  if (te.first != te.second && cl.first != cl.second) {
    return "both Transfer-Encoding and Content-Length";
  }
  for (auto it = te.first; it != te.second; ++it) {
    std::string coding = trimmed(it->second);
    std::transform(coding.begin(), coding.end(), coding.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (coding != "chunked" || std::next(it) != te.second) {
      return "unsupported Transfer-Encoding (only one \"chunked\")";
    }
  }
  std::optional<std::string> length;
  for (auto it = cl.first; it != cl.second; ++it) {
    std::string_view values = it->second;
    for (std::size_t start = 0; start <= values.size();) {
      const std::size_t comma = std::min(values.find(',', start), values.size());
      const std::string v = trimmed(values.substr(start, comma - start));
      if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos) {
        return "malformed Content-Length";
      }
      if (length && *length != v) return "conflicting Content-Length values";
      length = v;
      start = comma + 1;
    }
  }
  return {};
}

}  // namespace

struct StaticServer::Impl {
  ServeOptions options;
  std::vector<ServeMount> mounts;
  BoundedServer server;
  int port = 0;
  std::mutex log_mutex;
  std::unique_ptr<RecordCollector> collector;  // with --collect

  void log(const httplib::Request& req, int status, const std::string& reason) {
    if (!options.log_requests) return;
    std::lock_guard<std::mutex> lock(log_mutex);
    std::cerr << status << " " << escape_for_log(req.method) << " " << escape_for_log(req.target);
    if (!reason.empty()) std::cerr << " (" << escape_for_log(reason) << ")";
    std::cerr << "\n";
  }

  void refuse(const httplib::Request& req, httplib::Response& res, int status,
              const std::string& reason) {
    res.status = status;
    res.set_content(reason + "\n", "text/plain; charset=utf-8");
    // A refused request's body may be unread (httplib reads none for DELETE or OPTIONS, and
    // none before the pre-routing checks): the connection ends here, so its bytes cannot be
    // parsed as the next request on a kept-alive socket.
    res.set_header("Connection", "close");
    t_close_after_response = true;
    log(req, status, reason);
  }

  // The file is sent in chunks read as the socket takes them: a connection holds one chunk,
  // not the file (32 unread responses of a 16 MiB file took 583 MB when each held it whole).
  void serve_file(const httplib::Request& req, httplib::Response& res) {
    ResolvedFile r = resolve_request(mounts, req.target);
    if (r.status != ServeStatus::Ok) return refuse(req, res, http_status(r.status), r.reason);
    const int fd = ::open(r.file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    struct stat st {};
    if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      if (fd >= 0) ::close(fd);
      return refuse(req, res, 404, "unreadable");
    }
    // A GET's body is not read (httplib reads bodies only where a handler takes one): the
    // connection ends after the answer, so that body is never taken for a next request.
    if (has_body(req)) {
      res.set_header("Connection", "close");
      t_close_after_response = true;
    }
    res.status = 200;
    if (!t_on_socket) {
      ::close(fd);
      std::string error;
      auto data = read_file(r.file, &error);
      if (!data) return refuse(req, res, 404, "unreadable");
      res.set_content(std::move(*data), content_type_for(r.file).c_str());
      log(req, 200, "");
      return;
    }
    res.set_content_provider(
        static_cast<std::size_t>(st.st_size), content_type_for(r.file),
        [fd](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
          char chunk[kServeChunkBytes];
          const ssize_t n =
              ::pread(fd, chunk, std::min(length, sizeof chunk), static_cast<off_t>(offset));
          // A file that shrank while it was sent: the connection is cut, never padded.
          return n > 0 && sink.write(chunk, static_cast<std::size_t>(n));
        },
        [fd](bool) { ::close(fd); });
    log(req, 200, "");
  }

  void install_handlers() {
    server.set_default_headers({{"X-Content-Type-Options", "nosniff"},
                                {"Cache-Control", "no-cache"},
                                {"Cross-Origin-Resource-Policy", "same-origin"},
                                {"Accept-Ranges", "none"}});
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      t_request_routed = true;
      // Two Host headers: which one a proxy or a browser believed is unknowable.
      if (req.get_header_value_count("Host") != 1) {
        refuse(req, res, 400, "a request needs exactly one Host header");
        return httplib::Server::HandlerResponse::Handled;
      }
      if (!is_loopback_host_header(req.get_header_value("Host"))) {
        refuse(req, res, 403, "the Host header must name a loopback address");
        return httplib::Server::HandlerResponse::Handled;
      }
      // A message whose length two headers state differently is where one parser sees a
      // second request that another does not (RFC 9112 6.1, 6.3): 400, and the connection ends.
      if (const std::string why = framing_error(req); !why.empty()) {
        refuse(req, res, 400, why);
        return httplib::Server::HandlerResponse::Handled;
      }
      // Methods with a body get their own handlers below (httplib reads the body first, so
      // keep-alive stays in step); everything else that is not GET or HEAD ends here.
      static const char* const kRouted[] = {"GET",   "HEAD",   "POST",   "PUT",
                                            "PATCH", "DELETE", "OPTIONS"};
      if (std::find(std::begin(kRouted), std::end(kRouted), req.method) == std::end(kRouted)) {
        method_not_allowed(req, res);
        return httplib::Server::HandlerResponse::Handled;
      }
      // Every request with a body ends its connection (this server takes none: a GET's is
      // left unread, the others are refused), and so does one whose body httplib then fails to
      // read: it answers that 400 itself, where no handler of ours could close.
      if (has_body(req)) t_close_after_response = true;
      return httplib::Server::HandlerResponse::Unhandled;
    });
    // [\s\S]: a decoded path may hold a newline, which "." does not match.
    const std::string any = R"([\s\S]*)";
    server.Get(
        any, [this](const httplib::Request& req, httplib::Response& res) { serve_file(req, res); });
    auto reject = [this](const httplib::Request& req, httplib::Response& res) {
      method_not_allowed(req, res);
    };
    if (collector) {
      server.Post("/collect", [this](const httplib::Request& req, httplib::Response& res) {
        collect(req, res);
      });
    }
    server.Post(any, reject);
    server.Put(any, reject);
    server.Patch(any, reject);
    server.Delete(any, reject);
    server.Options(any, reject);
  }

  // A record from the page: only from a page this server gave (an Origin, when sent, names
  // loopback; a cross-site form cannot send application/json without a preflight, which gets
  // 405), then checked and stored by the collector.
  void collect(const httplib::Request& req, httplib::Response& res) {
    const std::string origin = req.get_header_value("Origin");
    const std::string scheme = "http://";
    if (!origin.empty() &&
        (origin.rfind(scheme, 0) != 0 || !is_loopback_host_header(origin.substr(scheme.size())))) {
      refuse(req, res, 403, "records are taken only from this server's own page");
      return;
    }
    const CollectReply reply = collector->accept(req.get_header_value("Content-Type"), req.body);
    if (reply.status != 201) {
      refuse(req, res, reply.status, reply.body);
      return;
    }
    res.status = 201;
    res.set_content(reply.body + "\n", "text/plain; charset=utf-8");
    log(req, 201, "stored " + reply.body);
  }

  void method_not_allowed(const httplib::Request& req, httplib::Response& res) {
    res.set_header("Allow", "GET, HEAD");
    refuse(req, res, 405, "read-only server: only GET and HEAD");
  }
};

namespace {

// The collect folder exists and is neither inside a served root nor holds one: nothing stored
// is ever served back.
bool collect_dir_apart(const ServeOptions& o, Diagnostics& diags) {
  std::error_code ec;
  const fs::path dir = fs::canonical(o.collect_dir, ec);
  if (ec || !fs::is_directory(dir)) {
    diags.error(SourceLoc{o.collect_dir.string()}, "--collect needs an existing directory");
    return false;
  }
  for (const fs::path& root : {o.variants_dir, o.web_dir}) {
    const fs::path served = fs::canonical(root, ec);
    const auto inside = [](const fs::path& a, const fs::path& b) {
      const fs::path rel = a.lexically_relative(b);
      return !rel.empty() && *rel.begin() != "..";
    };
    if (ec || inside(dir, served) || inside(served, dir)) {
      diags.error(SourceLoc{o.collect_dir.string()},
                  "--collect must lie outside the served folders (" + root.string() + ")");
      return false;
    }
  }
  return true;
}

}  // namespace

StaticServer::StaticServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
StaticServer::~StaticServer() = default;

std::unique_ptr<StaticServer> StaticServer::create(const ServeOptions& options,
                                                   Diagnostics& diags) {
  if (!is_loopback_host(options.host)) {
    diags.error({}, "--host " + options.host +
                        " is not a loopback address: shaderbake serve binds only to 127.0.0.1, "
                        "::1 or localhost");
    return nullptr;
  }
  if (options.port < 0 || options.port > 65535) {
    diags.error({}, "--port must be in 0..65535 (0: any free port)");
    return nullptr;
  }
  std::error_code ec;
  for (const auto* dir : {&options.variants_dir, &options.web_dir}) {
    if (!fs::is_directory(*dir, ec)) {
      diags.error(SourceLoc{dir->string()}, "not a directory");
      return nullptr;
    }
  }
  if (!fs::is_regular_file(options.variants_dir / "manifest.json", ec)) {
    diags.warning(SourceLoc{options.variants_dir.string()},
                  "no manifest.json here (build one with `shaderbake build -o DIR`)");
  }
  if (!options.collect_dir.empty() && !collect_dir_apart(options, diags)) return nullptr;
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  if (!options.collect_dir.empty()) {
    impl->collector = std::make_unique<RecordCollector>(options.collect_dir);
  }
  impl->server.set_limits(options.limits);
  impl->mounts = {{"/variants/", options.variants_dir}, {"/", options.web_dir}};
  impl->install_handlers();
  std::string host = options.host == "localhost" ? "127.0.0.1" : options.host;
  impl->options.host = host;
  if (!options.bind) {
    impl->port = 0;
  } else if (options.port == 0) {
    impl->port = impl->server.bind_to_any_port(host);
  } else if (impl->server.bind_to_port(host, options.port)) {
    impl->port = options.port;
  } else {
    impl->port = -1;
  }
  if (options.bind && impl->port <= 0) {
    diags.error(
        {}, "cannot listen on " + host + ":" + std::to_string(options.port) + " (port in use?)");
    return nullptr;
  }
  if (options.bind) impl->server.widen_backlog();
  return std::unique_ptr<StaticServer>(new StaticServer(std::move(impl)));
}

int StaticServer::port() const {
  return impl_->port;
}

std::string StaticServer::url() const {
  const std::string& h = impl_->options.host;
  std::string host = h.find(':') != std::string::npos ? "[" + h + "]" : h;
  return "http://" + host + ":" + std::to_string(impl_->port) + "/";
}

bool StaticServer::run() {
  return impl_->server.listen_after_bind();
}

void StaticServer::stop() {
  impl_->server.stop_now();
}

std::string StaticServer::respond(const std::string& raw) {
  MemoryStream strm(raw);
  impl_->server.serve_connection(strm, false);
  return strm.output();
}

}  // namespace sb
