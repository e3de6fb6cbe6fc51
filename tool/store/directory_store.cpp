#include <system_error>

#include "core/fsutil.h"
#include "store/blob_store.h"

namespace sb::store {

const char* space_name(Space space) {
  return space == Space::Cas ? "cas" : "ac";
}

bool is_sha256_hex(const std::string& hash) {
  if (hash.size() != 64) return false;
  for (char c : hash) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

namespace {

namespace fs = std::filesystem;

class DirectoryStore : public BlobStore {
 public:
  explicit DirectoryStore(fs::path dir) : dir_(std::move(dir)) {}

  Reply get(Space space, const std::string& hash) override {
    Reply r;
    std::error_code ec;
    if (!is_sha256_hex(hash)) {
      r.error = "not a sha256: " + hash.substr(0, 80);
      return r;
    }
    const fs::path file = path(space, hash);
    if (!fs::exists(file, ec)) {
      r.status = Status::Missing;
      return r;
    }
    auto bytes = read_file(file, &r.error);
    if (!bytes) return r;
    r.status = Status::Found;
    r.bytes = std::move(*bytes);
    return r;
  }

  Reply put(Space space, const std::string& hash, const std::string& bytes) override {
    Reply r;
    if (!is_sha256_hex(hash)) {
      r.error = "not a sha256: " + hash.substr(0, 80);
      return r;
    }
    const fs::path file = path(space, hash);
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    if (ec) {
      r.error = "cannot create " + file.parent_path().string() + ": " + ec.message();
      return r;
    }
    if (write_file_atomic(file, bytes, &r.error)) r.status = Status::Found;
    return r;
  }

  std::string where() const override { return dir_.string(); }

 private:
  fs::path path(Space space, const std::string& hash) const {
    return dir_ / space_name(space) / hash.substr(0, 2) / hash;
  }

  fs::path dir_;
};

}  // namespace

std::unique_ptr<BlobStore> open_directory_store(const std::filesystem::path& dir) {
  return std::make_unique<DirectoryStore>(dir);
}

}  // namespace sb::store
