// Results by key over a BlobStore, as Bazel's remote cache keeps them: each output's bytes in
// `cas` under their sha256, then a result record in `ac` under the action's hash naming every
// output (its name, sha256 and size). The record is a minimal ActionResult protobuf
// (build.bazel.remote.execution.v2), encoded by hand: it is what Bazel and ccache write, so
// bazel-remote accepts it with its AC validation on, and nginx stores it as it stores any
// blob. (The JSON form would depend on the server honouring its content type.)
//
// Every blob read back is re-hashed: a blob whose bytes do not match its name, a record that
// does not parse or names another key, is a miss, never an output. A store that fails (down,
// slow, 5xx, reset, truncated) is given up for the rest of the process after one warning, so
// a dead server costs one timeout, not one per variant; one that refuses the credentials
// (401/403) likewise, with a message that says so.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "store/blob_store.h"

namespace sb::store {

struct NamedBlob {
  std::string name;  // "fragment.glsl", "textures/earth-1024x512.png"
  std::string bytes;
};

// The protobuf's wire bytes for `outputs` (names and digests) and `key` (in stdout_raw, so
// that a record copied under another action's hash is refused).
struct OutputDigest {
  std::string name, sha256;
  std::uint64_t size = 0;
};
std::string encode_action_result(const std::vector<OutputDigest>& outputs, const std::string& key);
std::optional<std::vector<OutputDigest>> decode_action_result(const std::string& bytes,
                                                              std::string* key);

struct ActionCacheStats {
  std::atomic<int> hits{0}, misses{0};
  std::atomic<std::uint64_t> bytes_received{0}, bytes_sent{0};
};

class ActionCache {
 public:
  ActionCache(std::unique_ptr<BlobStore> store, bool read_only)
      : store_(std::move(store)), read_only_(read_only) {}

  // The outputs stored for `action` (a sha256) under `key`, each checked, or std::nullopt.
  std::optional<std::vector<NamedBlob>> get(const std::string& action, const std::string& key);
  // Stores the outputs, then the record (not in read-only mode).
  void put(const std::string& action, const std::string& key,
           const std::vector<NamedBlob>& outputs);

  const ActionCacheStats& stats() const { return stats_; }
  // The one-line messages so far (the first failure or refusal), each once.
  std::vector<std::string> messages() const;
  std::string where() const { return store_->where(); }

 private:
  bool usable() const { return !given_up_.load(); }
  // Records the failure of `r` (when it failed or was refused) and gives the store up.
  void give_up(const Reply& r);

  std::unique_ptr<BlobStore> store_;
  bool read_only_;
  std::atomic<bool> given_up_{false};
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
  ActionCacheStats stats_;
};

}  // namespace sb::store
