// `serve`'s request path without sockets: the bytes of one connection (keep-alive requests
// included) through httplib's parser, the Host and method checks, the resolver and the file
// handler, over a variant folder and a page folder with a file outside both.
#include <fstream>

#include "devtools/serve.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sb::StaticServer* server = [] {
    const auto root = sb::fuzz::scratch_dir() / "serve";
    std::filesystem::create_directories(root / "variants");
    std::filesystem::create_directories(root / "web");
    std::ofstream(root / "variants" / "manifest.json") << "{}";
    std::ofstream(root / "web" / "index.html") << "<!doctype html>";
    std::ofstream(root / "secret.txt") << "outside";
    sb::ServeOptions options;
    options.variants_dir = root / "variants";
    options.web_dir = root / "web";
    options.log_requests = false;
    options.bind = false;
    sb::Diagnostics diags;
    return sb::StaticServer::create(options, diags).release();
  }();
  server->respond(sb::fuzz::as_text(data, size));
  return 0;
}
