// `serve --collect DIR`: field records POSTed by the web page's self-test, each checked
// (devtools/field_record.h) and stored whole in DIR under a name the server chooses, by
// temporary file and a link that never replaces an existing file. DIR is never served.
#pragma once

#include <chrono>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>

namespace sb {

struct CollectLimits {
  std::size_t max_bytes = 64 << 10;  // a record's body; serve reads no larger one at all
  int per_window = 30;               // records stored per window, from all clients together
  std::chrono::seconds window{60};
  int max_records = 10000;  // stored by one server run, then 507
};

struct CollectReply {
  int status = 500;
  std::string body;  // text/plain
};

class RecordCollector {
 public:
  RecordCollector(std::filesystem::path dir, CollectLimits limits = {})
      : dir_(std::move(dir)), limits_(limits) {}
  // One POST: its Content-Type header and body. 201 with the stored name; 413 too large,
  // 415 not JSON, 400 malformed, 422 not a field record, 429 over the rate, 507 too many.
  CollectReply accept(const std::string& content_type, const std::string& body);

 private:
  bool take_slot();
  std::filesystem::path dir_;
  CollectLimits limits_;
  std::mutex mutex_;
  std::deque<std::chrono::steady_clock::time_point> recent_;
  int stored_ = 0;
  unsigned counter_ = 0;
};

}  // namespace sb
