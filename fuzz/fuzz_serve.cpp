// `serve`'s request path without sockets: the bytes of one connection (keep-alive requests
// included) through httplib's parser, the Host and method checks, the framing checks
// (Content-Length, Transfer-Encoding: RFC 9112 6.1), the resolver and the file handler, which
// streams a file larger than its chunk, over a variant folder and a page folder with a file
// outside both; and POST /collect (`serve --collect`): the record check and the store.
// fuzz/serve.dict gives libFuzzer the header names and codings.
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <string_view>

#include "devtools/serve.h"
#include "fuzz/fuzz_support.h"

namespace {

bool starts_with_ci(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  }
  return true;
}

// Whether the first request's head has a header line starting `name` (lower case, with ':').
// Lines end at LF, with or without CR, and the head at the first empty line, as httplib reads
// them (RFC 9112 2.2 lets a recipient take a bare LF): a head that ended at "\n\r\n" was
// taken to run on into the next request's headers.
bool first_head_has(std::string_view raw, std::string_view name) {
  std::size_t at = raw.find('\n');  // past the request line
  while (at != std::string_view::npos) {
    const std::size_t end = raw.find('\n', at + 1);
    std::string_view line = raw.substr(at + 1, end == std::string_view::npos ? end : end - at - 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) return false;
    if (starts_with_ci(line, name)) return true;
    at = end;
  }
  return false;
}

std::size_t count(std::string_view text, std::string_view what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string_view::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sb::StaticServer* server = [] {
    const auto root = sb::fuzz::scratch_dir() / "serve";
    std::filesystem::create_directories(root / "variants");
    std::filesystem::create_directories(root / "web");
    std::filesystem::create_directories(root / "collect");
    std::ofstream(root / "variants" / "manifest.json") << "{}";
    std::ofstream(root / "variants" / "big.frag") << std::string(200 << 10, 'x');
    std::ofstream(root / "web" / "index.html") << "<!doctype html>";
    std::ofstream(root / "secret.txt") << "outside";
    sb::ServeOptions options;
    options.variants_dir = root / "variants";
    options.web_dir = root / "web";
    options.log_requests = false;
    options.bind = false;
    options.collect_dir = root / "collect";
    sb::Diagnostics diags;
    return sb::StaticServer::create(options, diags).release();
  }();
  const std::string raw = sb::fuzz::as_text(data, size);
  const std::string out = server->respond(raw);
  // Only a valid record is stored, and only under a name the server chose.
  for (const auto& e :
       std::filesystem::directory_iterator(sb::fuzz::scratch_dir() / "serve" / "collect")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("record-", 0) != 0 && name.rfind(".record-", 0) != 0) std::abort();
  }
  // A request that states its length twice (Transfer-Encoding and Content-Length) is answered
  // once and its connection closed: a request hidden in its body is never answered.
  if (first_head_has(raw, "transfer-encoding:") && first_head_has(raw, "content-length:") &&
      count(out, "HTTP/1.1 ") > 1) {
    std::abort();
  }
  return 0;
}
