#include "devtools/collect.h"

#include <fcntl.h>
#include <unistd.h>

#include <random>

#include "devtools/field_record.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

// The bytes to `tmp`, created new (O_EXCL), 0644, flushed to disk.
bool write_new(const fs::path& tmp, const std::string& bytes) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  const bool ok = done == bytes.size() && ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}

std::string random_hex(int digits) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  static const char kHex[] = "0123456789abcdef";
  std::string s;
  for (int i = 0; i < digits; ++i) s += kHex[rng() % 16];
  return s;
}

}  // namespace

bool RecordCollector::take_slot() {
  const auto now = std::chrono::steady_clock::now();
  while (!recent_.empty() && now - recent_.front() >= limits_.window) recent_.pop_front();
  if (static_cast<int>(recent_.size()) >= limits_.per_window) return false;
  recent_.push_back(now);
  return true;
}

CollectReply RecordCollector::accept(const std::string& content_type, const std::string& body) {
  if (body.size() > limits_.max_bytes) {
    return {413, "a record is at most " + std::to_string(limits_.max_bytes) + " bytes"};
  }
  const std::string type = content_type.substr(0, content_type.find(';'));
  if (type != "application/json") return {415, "a record is sent as application/json"};
  std::string error;
  if (!parse_field_record(body, &error)) {
    const bool syntax = error.rfind("not valid JSON", 0) == 0;
    return {syntax ? 400 : 422, error};
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (stored_ >= limits_.max_records) {
    return {507, "this server has stored " + std::to_string(stored_) + " records"};
  }
  if (!take_slot()) return {429, "too many records; try again in a minute"};
  const std::string name = "record-" +
                           std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(
                                              std::chrono::system_clock::now().time_since_epoch())
                                              .count()) +
                           "-" + std::to_string(++counter_) + "-" + random_hex(8) + ".json";
  const fs::path tmp = dir_ / ("." + name + ".tmp");
  const fs::path final_path = dir_ / name;
  // link() never replaces: a name that exists (it cannot, by its random part) is an error.
  const bool ok = write_new(tmp, body) && ::link(tmp.c_str(), final_path.c_str()) == 0;
  ::unlink(tmp.c_str());
  if (!ok) return {500, "the record could not be stored"};
  ++stored_;
  return {201, name};
}

}  // namespace sb
