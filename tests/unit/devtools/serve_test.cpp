// `shaderbake serve`'s path resolution, loopback checks and a real request round trip.
#include "devtools/serve.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "devtools/collect.h"

namespace fs = std::filesystem;

namespace {

// What the file outside the served folder holds: text that appears in no response unless the
// file itself is served.
constexpr const char* kSecret = "contents-of-the-file-outside-the-root";

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

class ServeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() /
            ("sb-serve-" + std::to_string(getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base_);
    variants_ = base_ / "variants";
    web_ = base_ / "web";
    write(variants_ / "manifest.json", "{}");
    write(variants_ / "textures" / "sky.png", "png");
    write(variants_ / ".hidden", "hidden");
    write(web_ / "index.html", "<!doctype html>");
    write(web_ / "viewer.js", "//");
    write(base_ / "secret.txt", kSecret);
    fs::create_symlink(base_ / "secret.txt", variants_ / "out.txt");
    fs::create_symlink(base_, variants_ / "up");
    fs::create_symlink(variants_ / "manifest.json", variants_ / "inside.json");
    mounts_ = {{"/variants/", variants_}, {"/", web_}};
  }
  void TearDown() override { fs::remove_all(base_); }

  sb::ResolvedFile get(const std::string& target) { return sb::resolve_request(mounts_, target); }

  fs::path base_, variants_, web_;
  std::vector<sb::ServeMount> mounts_;
};

TEST_F(ServeTest, ServesFilesUnderEitherRoot) {
  auto r = get("/variants/manifest.json");
  ASSERT_EQ(r.status, sb::ServeStatus::Ok) << r.reason;
  EXPECT_EQ(r.file, fs::canonical(variants_ / "manifest.json"));
  EXPECT_EQ(get("/variants/textures/sky.png?v=1#x").file,
            fs::canonical(variants_ / "textures" / "sky.png"));
  EXPECT_EQ(get("/").file, fs::canonical(web_ / "index.html"));
  EXPECT_EQ(get("/viewer.js").file, fs::canonical(web_ / "viewer.js"));
  EXPECT_EQ(get("/view%65r.js").file, fs::canonical(web_ / "viewer.js"));
  // A symlink that stays inside its root is fine.
  EXPECT_EQ(get("/variants/inside.json").status, sb::ServeStatus::Ok);
}

TEST_F(ServeTest, RefusesTraversal) {
  for (const char* target :
       {"/variants/../secret.txt", "/variants/%2e%2e/secret.txt", "/variants/%2E%2E/secret.txt",
        "/variants/.%2e/secret.txt", "/variants/..%2fsecret.txt", "/variants/..%2Fsecret.txt",
        "/%2e%2e/%2e%2e/etc/passwd", "//etc/passwd", "/variants//etc/passwd", "/%2fetc%2fpasswd",
        "/variants/..%5csecret.txt", "/variants/%00", "/variants/out.txt",
        "/variants/up/secret.txt", "/variants/.hidden", "/./viewer.js"}) {
    auto r = get(target);
    EXPECT_EQ(r.status, sb::ServeStatus::Forbidden) << target << ": " << r.reason;
    EXPECT_TRUE(r.file.empty()) << target;
  }
}

TEST_F(ServeTest, MalformedAndMissing) {
  EXPECT_EQ(get("/variants/%zz").status, sb::ServeStatus::BadRequest);
  EXPECT_EQ(get("/variants/%2").status, sb::ServeStatus::BadRequest);
  EXPECT_EQ(get("etc/passwd").status, sb::ServeStatus::BadRequest);
  EXPECT_EQ(get("http://example.com/").status, sb::ServeStatus::BadRequest);
  EXPECT_EQ(get("/variants/nope.json").status, sb::ServeStatus::NotFound);
  EXPECT_EQ(get("/variants/").status, sb::ServeStatus::NotFound);   // no index, no listing
  EXPECT_EQ(get("/etc/passwd").status, sb::ServeStatus::NotFound);  // under the web root
}

// docs/runtime.md: `serve --collect` takes at most 64 KiB a record (413 past it, before the
// body is read as JSON) and 30 records a minute.
TEST_F(ServeTest, CollectTakesAtMost64KiBAnd30RecordsAMinute) {
  sb::RecordCollector collect(base_ / "collect");
  const std::string at_limit = "{}" + std::string(65536 - 2, ' ');  // JSON, not a record
  EXPECT_EQ(collect.accept("application/json", at_limit).status, 422);
  EXPECT_EQ(collect.accept("application/json", at_limit + " ").status, 413);
  const sb::CollectLimits limits;
  EXPECT_EQ(limits.max_bytes, 65536u);
  EXPECT_EQ(limits.per_window, 30);
  EXPECT_EQ(limits.window, std::chrono::seconds(60));
}

TEST(ServeHosts, LoopbackOnly) {
  for (const char* h : {"127.0.0.1", "127.1.2.3", "::1", "localhost"}) {
    EXPECT_TRUE(sb::is_loopback_host(h)) << h;
  }
  for (const char* h : {"0.0.0.0", "::", "192.168.1.10", "10.0.0.1", "128.0.0.1", "example.com", "",
                        "127.0.0.1.example.com"}) {
    EXPECT_FALSE(sb::is_loopback_host(h)) << h;
  }
  EXPECT_TRUE(sb::is_loopback_host_header("127.0.0.1:8080"));
  EXPECT_TRUE(sb::is_loopback_host_header("localhost"));
  EXPECT_TRUE(sb::is_loopback_host_header("[::1]:80"));
  EXPECT_FALSE(sb::is_loopback_host_header("evil.example:8080"));
  EXPECT_FALSE(sb::is_loopback_host_header("[::1]x"));
  EXPECT_FALSE(sb::is_loopback_host_header(""));
}

TEST(ServeContentTypes, ByExtension) {
  EXPECT_EQ(sb::content_type_for("a/index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(sb::content_type_for("viewer.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(sb::content_type_for("manifest.json"), "application/json");
  EXPECT_EQ(sb::content_type_for("t/sky.PNG"), "image/png");
  EXPECT_EQ(sb::content_type_for("lite-glsl100es.frag"), "text/plain; charset=utf-8");
  EXPECT_EQ(sb::content_type_for("lite-glsl100es.vert"), "text/plain; charset=utf-8");
  EXPECT_EQ(sb::content_type_for("x.bin"), "application/octet-stream");
}

TEST_F(ServeTest, RefusesNonLoopbackHost) {
  for (const char* host : {"0.0.0.0", "192.168.1.10", "::"}) {
    sb::Diagnostics diags;
    sb::ServeOptions o{variants_, web_, host, 0, false};
    EXPECT_EQ(sb::StaticServer::create(o, diags), nullptr) << host;
    ASSERT_TRUE(diags.has_errors());
    EXPECT_NE(sb::format_diagnostics(diags).find("not a loopback address"), std::string::npos);
  }
}

// Sends one raw request and returns the whole response.
std::string request(int port, const std::string& text) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return "";
  }
  (void)!send(fd, text.data(), text.size(), 0);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = recv(fd, buf, sizeof buf, 0)) > 0;) out.append(buf, static_cast<size_t>(n));
  close(fd);
  return out;
}

TEST_F(ServeTest, RealRequests) {
  sb::Diagnostics diags;
  sb::ServeOptions o{variants_, web_, "127.0.0.1", 0, false};
  auto server = sb::StaticServer::create(o, diags);
  ASSERT_NE(server, nullptr) << sb::format_diagnostics(diags);
  ASSERT_GT(server->port(), 0);
  EXPECT_EQ(server->url(), "http://127.0.0.1:" + std::to_string(server->port()) + "/");
  std::thread t([&] { server->run(); });
  const int port = server->port();
  auto get = [&](const std::string& method, const std::string& path,
                 const std::string& host = "127.0.0.1") {
    return request(port, method + " " + path + " HTTP/1.1\r\nHost: " + host +
                             "\r\nConnection: close\r\nContent-Length: 0\r\n\r\n");
  };
  // The listener may need a moment after run() starts.
  std::string ok;
  for (int i = 0; i < 100 && ok.empty(); ++i) {
    ok = get("GET", "/variants/manifest.json");
    if (ok.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(ok.rfind("HTTP/1.1 200", 0), 0u) << ok;
  EXPECT_NE(ok.find("Content-Type: application/json"), std::string::npos) << ok;
  EXPECT_NE(ok.find("\r\n\r\n{}"), std::string::npos) << ok;

  std::string head = get("HEAD", "/viewer.js");
  EXPECT_EQ(head.rfind("HTTP/1.1 200", 0), 0u) << head;
  EXPECT_NE(head.find("text/javascript"), std::string::npos);
  EXPECT_EQ(head.find("\r\n\r\n//"), std::string::npos) << "HEAD has no body";

  std::string up = get("GET", "/variants/%2e%2e/secret.txt");
  EXPECT_EQ(up.rfind("HTTP/1.1 403", 0), 0u) << up;
  EXPECT_EQ(up.find(kSecret), std::string::npos);
  EXPECT_EQ(get("GET", "/variants/out.txt").rfind("HTTP/1.1 403", 0), 0u);
  for (const char* method : {"POST", "PUT", "DELETE", "PATCH", "OPTIONS", "TRACE"}) {
    std::string r = get(method, "/variants/manifest.json");
    EXPECT_EQ(r.rfind("HTTP/1.1 405", 0), 0u) << method << ": " << r;
    EXPECT_NE(r.find("Allow: GET, HEAD"), std::string::npos) << method;
  }
  EXPECT_EQ(get("GET", "/", "rebind.example:80").rfind("HTTP/1.1 403", 0), 0u);
  server->stop();
  t.join();
}

}  // namespace
