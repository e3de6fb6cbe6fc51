// Bazel's HTTP cache protocol on libcurl. libcurl rather than cpp-httplib (which `serve`
// uses): Debian 12's cpp-httplib 0.11 bounds each read and write but not a whole request, so a
// server that sends a byte every few seconds would hold a build for as long as it liked;
// libcurl's CURLOPT_TIMEOUT_MS bounds the request from connect to the last byte. It also gives
// HTTPS, proxies and connection reuse.
#include <curl/curl.h>

#include <mutex>

#include "core/limits.h"
#include "store/blob_store.h"

namespace sb::store {
namespace {

// The URL for messages: without "user:password@".
std::string without_credentials(const std::string& url) {
  const std::size_t scheme = url.find("://");
  const std::size_t at = url.find('@');
  const std::size_t slash = url.find('/', scheme == std::string::npos ? 0 : scheme + 3);
  if (scheme == std::string::npos || at == std::string::npos || at > slash) return url;
  return url.substr(0, scheme + 3) + url.substr(at + 1);
}

struct Body {
  std::string bytes;
  bool too_large = false;
};

std::size_t on_data(char* data, std::size_t size, std::size_t count, void* user) {
  auto* body = static_cast<Body*>(user);
  if (body->bytes.size() + size * count > kMaxInputBytes) {
    body->too_large = true;
    return 0;  // aborts the transfer
  }
  body->bytes.append(data, size * count);
  return size * count;
}

// One handle per thread, reused: its connection stays open between requests.
struct Handle {
  CURL* curl = nullptr;
  Handle() : curl(curl_easy_init()) {}
  ~Handle() { curl_easy_cleanup(curl); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

class HttpStore : public BlobStore {
 public:
  explicit HttpStore(HttpStoreOptions options) : options_(std::move(options)) {
    static std::once_flag once;
    std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
    while (!options_.url.empty() && options_.url.back() == '/') options_.url.pop_back();
  }

  Reply get(Space space, const std::string& hash) override { return request(space, hash, nullptr); }
  Reply put(Space space, const std::string& hash, const std::string& bytes) override {
    return request(space, hash, &bytes);
  }
  std::string where() const override { return without_credentials(options_.url); }

 private:
  Reply request(Space space, const std::string& hash, const std::string* upload);

  HttpStoreOptions options_;
};

Reply HttpStore::request(Space space, const std::string& hash, const std::string* upload) {
  Reply r;
  if (!is_sha256_hex(hash)) {
    r.error = "not a sha256: " + hash.substr(0, 80);
    return r;
  }
  thread_local Handle handle;
  CURL* curl = handle.curl;
  if (curl == nullptr) {
    r.error = "libcurl could not start";
    return r;
  }
  curl_easy_reset(curl);
  const std::string url = options_.url + "/" + space_name(space) + "/" + hash;
  Body body;
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, options_.connect_timeout_ms);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, options_.request_timeout_ms);
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, on_data);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &body);
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
  if (!options_.bearer_token.empty()) {
    curl_easy_setopt(curl, CURLOPT_HTTPAUTH, CURLAUTH_BEARER);
    curl_easy_setopt(curl, CURLOPT_XOAUTH2_BEARER, options_.bearer_token.c_str());
  } else if (!options_.basic_auth.empty()) {
    curl_easy_setopt(curl, CURLOPT_HTTPAUTH, CURLAUTH_BASIC);
    curl_easy_setopt(curl, CURLOPT_USERPWD, options_.basic_auth.c_str());
  }
  curl_slist* headers = nullptr;
  if (upload) {
    headers = curl_slist_append(headers, "Content-Type: application/octet-stream");
    headers = curl_slist_append(headers, "Expect:");  // no 100-continue round trip
    curl_easy_setopt(curl, CURLOPT_CUSTOMREQUEST, "PUT");
    curl_easy_setopt(curl, CURLOPT_POSTFIELDS, upload->data());
    curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(upload->size()));
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  }
  const CURLcode code = curl_easy_perform(curl);
  curl_slist_free_all(headers);
  long status = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
  const std::string what =
      std::string(upload ? "PUT " : "GET ") + space_name(space) + "/" + hash.substr(0, 12) + "...";
  if (code != CURLE_OK) {
    r.error = what + ": " +
              (body.too_large ? "reply larger than the input limit"
                              : std::string(curl_easy_strerror(code)));
    return r;
  }
  if (status == 401 || status == 403) {
    r.status = Status::Denied;
    r.error = what + ": HTTP " + std::to_string(status);
  } else if (!upload && status == 404) {
    r.status = Status::Missing;
  } else if (status >= 200 && status < 300) {
    r.status = Status::Found;
    if (!upload) r.bytes = std::move(body.bytes);
  } else {
    r.error = what + ": HTTP " + std::to_string(status);
  }
  return r;
}

}  // namespace

std::unique_ptr<BlobStore> open_http_store(const HttpStoreOptions& options) {
  return std::make_unique<HttpStore>(options);
}

}  // namespace sb::store
