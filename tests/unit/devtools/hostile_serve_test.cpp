// Hostile clients of `shaderbake serve` (issues 13 and 28): slow, idle, pipelining and
// smuggling clients, on loopback sockets and through respond() (no socket). Each test is
// bounded in connections and asserts what the server does, never how fast: the watchdogs are
// the sockets' 30 s receive timeout and ctest's TIMEOUT.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "devtools/serve.h"
#include "support/runtime_test_support.h"

namespace {

using sbrt_test::TempDir;
using sbrt_test::write_all;
namespace fs = std::filesystem;

// ---- serve --------------------------------------------------------------------------------

class HostileServe : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_.path() / "variants");
    write_all(dir_.path() / "variants" / "manifest.json", "0123456789");
    options_.variants_dir = dir_.path() / "variants";
    options_.web_dir = dir_.path() / "variants";
    options_.log_requests = false;
    options_.bind = false;
  }
  std::unique_ptr<sb::StaticServer> server() {
    sb::Diagnostics diags;
    auto s = sb::StaticServer::create(options_, diags);
    EXPECT_NE(s, nullptr) << sb::format_diagnostics(diags);
    return s;
  }
  TempDir dir_{"serve"};
  sb::ServeOptions options_;
};

TEST_F(HostileServe, RangesAreIgnoredAndDuplicateHostRefused) {
  auto s = server();
  const std::string ranged = s->respond(
      "GET /variants/manifest.json HTTP/1.1\r\nHost: 127.0.0.1\r\nRange: bytes=0-1,3-4,6-7\r\n"
      "Connection: close\r\n\r\n");
  EXPECT_EQ(ranged.rfind("HTTP/1.1 200", 0), 0u) << ranged;
  EXPECT_NE(ranged.find("\r\n\r\n0123456789"), std::string::npos) << "the whole file:\n" << ranged;
  EXPECT_NE(ranged.find("Accept-Ranges: none"), std::string::npos);
  // 200 ranges of one file in a short request: one copy of the file, not 200.
  std::string many = "GET /variants/manifest.json HTTP/1.1\r\nHost: 127.0.0.1\r\nRange: bytes=0-9";
  for (int i = 1; i < 200; ++i) many += ",0-9";
  const std::string answer = s->respond(many + "\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(answer.rfind("HTTP/1.1 200", 0), 0u) << answer;
  EXPECT_LT(answer.size(), 1024u) << answer;
  const std::string twice =
      s->respond("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: evil.example\r\n\r\n");
  EXPECT_EQ(twice.rfind("HTTP/1.1 400", 0), 0u) << twice;
  EXPECT_NE(twice.find("Connection: close"), std::string::npos) << twice;
}

// A kept-alive connection serves at most requests_per_connection requests; the last response
// says it closes.
TEST_F(HostileServe, KeepAliveRequestsAreCounted) {
  options_.limits.requests_per_connection = 5;
  auto s = server();
  std::string pipelined;
  for (int i = 0; i < 8; ++i) pipelined += "GET /manifest.json HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  const std::string out = s->respond(pipelined);
  std::size_t answers = 0;
  for (auto at = out.find("HTTP/1.1 200"); at != std::string::npos;
       at = out.find("HTTP/1.1 200", at + 1)) {
    ++answers;
  }
  EXPECT_EQ(answers, 5u) << out;
  const std::size_t last = out.rfind("HTTP/1.1 200");
  EXPECT_NE(out.find("Connection: close", last), std::string::npos) << out;
  EXPECT_EQ(out.substr(0, last).find("Connection: close"), std::string::npos) << out;
}

TEST_F(HostileServe, LogLinesAreEscaped) {
  options_.log_requests = true;
  auto s = server();
  std::stringstream log;
  auto* old = std::cerr.rdbuf(log.rdbuf());
  s->respond("GET /\x1b[2J\x1b[31mforged HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  std::cerr.rdbuf(old);
  EXPECT_EQ(log.str().find('\x1b'), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("\\x1b[2J"), std::string::npos) << log.str();
}

int connect_to(int port) {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    // Generous: a test that waits this long has failed, whatever the machine's load.
    timeval limit{30, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
    return fd;
  }
  ::close(fd);
  return -1;
}

void send_text(int fd, const std::string& text) {
  (void)!::send(fd, text.data(), text.size(), MSG_NOSIGNAL);
}

// Reads until the server closes the connection (or 30 s pass: then "" and `closed` false).
std::string read_to_close(int fd, bool* closed = nullptr) {
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::recv(fd, buf, sizeof buf, 0)) > 0) out.append(buf, static_cast<std::size_t>(n));
  if (closed != nullptr) *closed = n == 0;
  return out;
}

// Reads one response whose body is `body_bytes` long, leaving the connection open.
std::string read_response(int fd, std::size_t body_bytes) {
  std::string out;
  char buf[4096];
  while (out.find("\r\n\r\n") == std::string::npos ||
         out.size() < out.find("\r\n\r\n") + 4 + body_bytes) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

const std::string kGet = "GET /manifest.json HTTP/1.1\r\nHost: 127.0.0.1\r\n";

// A server on a free port, running on its own thread until the fixture's end.
class HostileServeSocket : public HostileServe {
 protected:
  void start() {
    options_.bind = true;
    options_.port = 0;
    server_ = server();
    ASSERT_NE(server_, nullptr);
    thread_ = std::thread([this] { server_->run(); });
  }
  void TearDown() override {
    for (int fd : fds_) ::close(fd);
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
  }
  // Every deadline an hour but the head's: only the deadline a test is about can end its
  // clients.
  void set_deadlines(double head_seconds) {
    options_.limits.head_seconds = head_seconds;
    options_.limits.idle_seconds = 3600;
    options_.limits.request_seconds = 3600;
  }
  // A connection closed at the end of the test (the listener may need a moment to start).
  int open() {
    int fd = -1;
    for (int i = 0; i < 250 && fd < 0; ++i) {
      fd = connect_to(server_->port());
      if (fd < 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_GE(fd, 0);
    fds_.push_back(fd);
    return fd;
  }
  std::vector<int> open_many(int n) {
    std::vector<int> fds;
    for (int i = 0; i < n; ++i) fds.push_back(open());
    return fds;
  }
  // One complete request on a connection of its own; the whole response.
  std::string get() {
    const int fd = open();
    send_text(fd, kGet + "Connection: close\r\n\r\n");
    return read_to_close(fd);
  }
  // Retries get() until it is answered 200, for up to about 30 s.
  std::string get_until_served() {
    std::string r;
    for (int i = 0; i < 300 && r.rfind("HTTP/1.1 200", 0) != 0; ++i) {
      if (i > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      r = get();
    }
    return r;
  }

  std::unique_ptr<sb::StaticServer> server_;
  std::thread thread_;
  std::vector<int> fds_;
};

// Eight clients each stuck in the middle of a request (a header line at a time) do not keep a
// ninth from being served: the deadline is long here, so a served ninth proves they do not
// hold the workers it needs (before, eight such clients stopped all service).
TEST_F(HostileServeSocket, SlowClientsDoNotBlockOthers) {
  options_.limits.request_seconds = 120;
  start();
  std::vector<int> slow;
  for (int i = 0; i < 8; ++i) {
    slow.push_back(open());
    send_text(slow.back(), "GET / HTTP/1.1\r\nX-Slow: 1\r\n");
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (int fd : slow) send_text(fd, "X-Slower: 2\r\n");
  const std::string r = get();
  EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u) << r;
  EXPECT_NE(r.find("\r\n\r\n0123456789"), std::string::npos) << r;
}

// Beyond the connection limit a client is answered 503 at once, not queued; once a held
// connection ends, service resumes.
TEST_F(HostileServeSocket, ConnectionLimit) {
  options_.limits.connections = 2;
  options_.limits.idle_seconds = 120;
  start();
  // Two kept-alive connections, each answered once, so both are surely held.
  std::vector<int> held;
  for (int i = 0; i < 2; ++i) {
    held.push_back(open());
    send_text(held.back(), kGet + "\r\n");
    const std::string r = read_response(held.back(), 10);
    EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u) << r;
  }
  // The answer comes on accepting, before any request: a third client need not send one.
  const std::string busy = read_to_close(open());
  EXPECT_EQ(busy.rfind("HTTP/1.1 503", 0), 0u) << busy;
  EXPECT_NE(busy.find("Retry-After: 1"), std::string::npos) << busy;
  ::close(held[0]);
  fds_.erase(std::find(fds_.begin(), fds_.end(), held[0]));
  const std::string served = get_until_served();
  EXPECT_EQ(served.rfind("HTTP/1.1 200", 0), 0u) << served;
}

// A hundred connections that never send a byte are closed after idle_seconds, and do not keep
// a real client from being served (before, they stopped all service while they stayed).
TEST_F(HostileServeSocket, IdleConnectionsAreClosedAndDoNotStarveOthers) {
  options_.limits.idle_seconds = 1;
  start();
  const std::vector<int> idle = open_many(100);
  const std::string r = get_until_served();
  EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u) << r;
  for (int fd : idle) {
    bool closed = false;
    read_to_close(fd, &closed);
    EXPECT_TRUE(closed) << "an idle connection was left open";
  }
}

// A kept-alive connection with no next request is closed after idle_seconds.
TEST_F(HostileServeSocket, IdleKeepAliveIsClosed) {
  options_.limits.idle_seconds = 1;
  start();
  const int fd = open();
  send_text(fd, kGet + "\r\n");
  bool closed = false;
  const std::string r = read_to_close(fd, &closed);
  EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u) << r;
  EXPECT_TRUE(closed) << "the server kept an idle connection open";
}

TEST_F(HostileServe, PortInUseAndSlowClients) {
  options_.bind = true;
  options_.port = 0;
  options_.limits.request_seconds = 0.5;
  options_.limits.idle_seconds = 0.5;
  auto first = server();
  ASSERT_NE(first, nullptr);
  std::thread t([&] { first->run(); });
  // A second server on the same port is an error, not a share of the connections.
  options_.port = first->port();
  sb::Diagnostics diags;
  EXPECT_EQ(sb::StaticServer::create(options_, diags), nullptr);
  EXPECT_NE(sb::format_diagnostics(diags).find("port in use"), std::string::npos);
  // A client that sends a header line and then nothing is cut off at the request deadline.
  int fd = -1;
  for (int i = 0; i < 100 && fd < 0; ++i) {
    fd = connect_to(first->port());
    if (fd < 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GE(fd, 0);
  (void)!::send(fd, "GET / HTTP/1.1\r\n", 16, 0);
  char buf[256];
  ssize_t n = 0;
  while ((n = ::recv(fd, buf, sizeof buf, 0)) > 0) {
  }
  // The deadline is 0.5 s: the server closes the connection (recv returns 0). Without it the
  // read would end at connect_to's 30 s receive timeout instead, with -1 (EAGAIN).
  EXPECT_EQ(n, 0) << "the server did not cut the slow client off: " << std::strerror(errno);
  ::close(fd);
  first->stop();
  t.join();
}

// ---- issue 28: framing, streaming, slow heads, stopping ------------------------------------

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// RFC 9112 6.1: a request that states its length twice, or two lengths, is refused with 400
// and its connection closed, so that a request hidden in its body is never answered.
TEST_F(HostileServe, ConflictingFramingIsRefusedAndCloses) {
  auto s = server();
  const std::string hidden = "GET /manifest.json HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  const std::vector<std::string> heads = {
      "POST /x HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 5\r\n"
      "Transfer-Encoding: chunked\r\n\r\n0\r\n\r\n",
      "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n"
      "Content-Length: 0\r\n\r\n",
      "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\nContent-Length: 52\r\n\r\n",
      "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0, 52\r\n\r\n",
      "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -1\r\n\r\n",
      "POST /x HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: gzip, chunked\r\n\r\n",
  };
  for (const auto& head : heads) {
    const std::string out = s->respond(head + hidden);
    EXPECT_EQ(out.rfind("HTTP/1.1 400", 0), 0u) << head << "\n->\n" << out;
    EXPECT_NE(out.find("Connection: close"), std::string::npos) << out;
    EXPECT_EQ(count(out, "HTTP/1.1 "), 1u) << "the hidden request was answered:\n" << out;
  }
  // One length stated twice alike is one length; a GET's unread body ends the connection.
  const std::string same = s->respond(
      "GET /manifest.json HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 3\r\n"
      "Content-Length: 3\r\n\r\nabc" +
      hidden);
  EXPECT_EQ(same.rfind("HTTP/1.1 200", 0), 0u) << same;
  EXPECT_EQ(count(same, "HTTP/1.1 "), 1u) << same;
  // Pipelined requests without bodies still share the connection.
  EXPECT_EQ(count(s->respond(hidden + hidden), "HTTP/1.1 200"), 2u);
}

// A body httplib fails to read (a chunk size that is not hex, a length cut short) is answered
// by httplib itself, 400 without "Connection: close", after the request was routed: its
// connection ends all the same, since where the next request starts is unknowable
// (fuzz_serve's framing oracle found it after 283k runs: fuzz/corpus/serve/body-unreadable).
TEST_F(HostileServe, ABodyThatCannotBeReadEndsTheConnection) {
  auto s = server();
  const std::string hidden = "GET /manifest.json HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  for (const std::string body : {"zz\r\n", "5\r\nab", "4\r\nabcd\r\nq\r\n"}) {
    const std::string out =
        s->respond("POST /x HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n" +
                   body + hidden);
    EXPECT_EQ(out.rfind("HTTP/1.1 4", 0), 0u) << body << "\n->\n" << out;
    EXPECT_EQ(count(out, "HTTP/1.1 "), 1u) << "the hidden request was answered:\n" << out;
  }
}

long rss_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * ::sysconf(_SC_PAGESIZE);
}

// 16 clients asking for a 16 MiB file and reading nothing: each connection holds a chunk of
// it, not the file (before, 32 such clients took 583 MB). One client reads its copy whole.
TEST_F(HostileServeSocket, FilesAreStreamedWithBoundedMemory) {
  std::string big(16 << 20, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>('a' + i % 23);
  write_all(dir_.path() / "variants" / "big.frag", big);
  start();
  const long before = rss_bytes();
  const std::string request = "GET /big.frag HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  for (int i = 0; i < 16; ++i) send_text(open(), request);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const long grown = rss_bytes() - before;
  EXPECT_LT(grown, 64l << 20) << "16 unread responses of a 16 MiB file took " << (grown >> 20)
                              << " MiB";
  const int fd = open();
  send_text(fd, request);
  const std::string r = read_response(fd, big.size());
  const auto body = r.find("\r\n\r\n");
  ASSERT_NE(body, std::string::npos);
  EXPECT_NE(r.find("Content-Length: 16777216"), std::string::npos) << r.substr(0, body);
  EXPECT_TRUE(r.compare(body + 4, std::string::npos, big) == 0) << "the streamed copy differs";
}

// How a client's connection stands, without waiting: the server has sent nothing and keeps it
// open, has sent bytes (an answer), or has closed it.
enum class Peer { Open, Answered, Closed };

Peer peer(int fd) {
  char c = 0;
  const ssize_t n = ::recv(fd, &c, 1, MSG_PEEK | MSG_DONTWAIT);
  if (n > 0) return Peer::Answered;
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return Peer::Open;
  return Peer::Closed;  // 0 (closed), or ECONNRESET (closed with our bytes unread)
}

// Reads until the server ends the connection: true when it did (recv's 0, or ECONNRESET), false
// at connect_to's 30 s receive timeout.
bool ended(int fd) {
  char buf[65536];
  ssize_t n;
  while ((n = ::recv(fd, buf, sizeof buf, 0)) > 0) {
  }
  return n == 0 || errno == ECONNRESET;
}

// Slowloris: 40 clients sending their heads a byte at a time. GETs beside them are served
// while every one of them is still held (before, they were answered 503 for 10 s): every
// deadline is an hour here, so a GET answered with the slow clients open did not wait for them.
TEST_F(HostileServeSocket, SlowHeadsDoNotBlockGets) {
  set_deadlines(3600);
  start();
  const std::vector<int> slow = open_many(40);
  const std::string head = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: abcdefgh";
  for (std::size_t byte = 0; byte < 6; ++byte) {
    for (int fd : slow) send_text(fd, head.substr(byte, 1));
    const std::string r = get();
    EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u) << r.substr(0, 80);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  int held = 0;
  for (int fd : slow) held += peer(fd) == Peer::Open;
  EXPECT_EQ(held, 40) << "slow clients were answered or closed: the GETs may have waited on them";
}

// Slow heads are cut off at the head deadline (1 s), unanswered: the clients keep sending a
// byte every 0.1 s, and the idle and request limits are an hour, so only the head deadline can
// close them. The head is long enough to last a minute: the test's only watchdog.
TEST_F(HostileServeSocket, SlowHeadsAreCutOffAtTheHeadDeadline) {
  set_deadlines(1);
  start();
  const std::vector<int> slow = open_many(40);
  const std::string head = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + std::string(600, 'a');
  std::vector<Peer> seen(slow.size(), Peer::Open);
  for (std::size_t byte = 0; byte < head.size(); ++byte) {
    bool open_left = false;
    for (std::size_t i = 0; i < slow.size(); ++i) {
      if (seen[i] == Peer::Open) seen[i] = peer(slow[i]);
      if (seen[i] != Peer::Open) continue;
      send_text(slow[i], head.substr(byte, 1));
      open_left = true;
    }
    if (!open_left) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), Peer::Closed), 40)
      << std::count(seen.begin(), seen.end(), Peer::Open) << " still open, "
      << std::count(seen.begin(), seen.end(), Peer::Answered) << " answered";
  // And a GET after them is served.
  const std::string r = get();
  EXPECT_EQ(r.rfind("HTTP/1.1 200", 0), 0u) << r.substr(0, 80);
}

// stop() ends run() and every connection, whatever they are doing: idle, mid-head, or being sent
// a response they do not read (before, Ctrl-C took 5-9 s: it waited for them). Every deadline
// is an hour here, so run() returning means stop() ended them rather than outwaited them; no
// clock (a stop that waited would hang until ctest's TIMEOUT).
TEST_F(HostileServeSocket, StopEndsEveryConnection) {
  set_deadlines(3600);
  write_all(dir_.path() / "variants" / "big.frag", std::string(16 << 20, 'x'));
  start();
  const int streaming = open();
  send_text(streaming, "GET /big.frag HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  const int mid_head = open();
  send_text(mid_head, "GET / HTTP/1.1\r\n");
  const int idle = open();
  // The response has begun, so its worker is in the middle of sending it.
  char first = 0;
  ASSERT_EQ(::recv(streaming, &first, 1, 0), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the other two accepted
  server_->stop();
  thread_.join();
  EXPECT_TRUE(ended(streaming)) << "the streamed response's connection was left open";
  EXPECT_TRUE(ended(mid_head)) << "the mid-head connection was left open";
  EXPECT_TRUE(ended(idle)) << "the idle connection was left open";
}

}  // namespace
