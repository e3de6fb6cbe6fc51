#include "store/action_cache.h"

#include "runtime/variant_manifest.h"

namespace sb::store {
namespace {

// Protobuf wire format: a tag is (field << 3) | type; type 0 is a varint, 2 a length-prefixed
// run of bytes (strings and embedded messages), 1 and 5 fixed 64 and 32 bits.
void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}

void put_bytes(std::string& out, int field, const std::string& bytes) {
  put_varint(out, static_cast<std::uint64_t>(field) << 3 | 2);
  put_varint(out, bytes.size());
  out += bytes;
}

struct Reader {
  const std::string& s;
  std::size_t at = 0;
  std::size_t end;

  bool varint(std::uint64_t* v) {
    *v = 0;
    for (int shift = 0; shift < 64 && at < end; shift += 7) {
      const auto byte = static_cast<unsigned char>(s[at++]);
      *v |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if (!(byte & 0x80)) return true;
    }
    return false;
  }
  // The next field: its number, type, and for type 2 its bytes (or for 0 its value).
  bool field(int* number, int* type, std::string* bytes, std::uint64_t* value) {
    std::uint64_t tag = 0;
    if (!varint(&tag)) return false;
    *number = static_cast<int>(tag >> 3);
    *type = static_cast<int>(tag & 7);
    switch (*type) {
      case 0:
        return varint(value);
      case 1:
        return skip(8);
      case 5:
        return skip(4);
      case 2: {
        std::uint64_t n = 0;
        if (!varint(&n) || n > end - at) return false;
        *bytes = s.substr(at, n);
        at += n;
        return true;
      }
      default:
        return false;
    }
  }
  bool skip(std::size_t n) {
    if (n > end - at) return false;
    at += n;
    return true;
  }
};

std::string sha256_of(const std::string& bytes) {
  return sbrt::sha256_hex(bytes.data(), bytes.size());
}

// OutputFile { string path = 1; Digest digest = 2; } with Digest { string hash = 1;
// int64 size_bytes = 2; }.
std::optional<OutputDigest> decode_output_file(const std::string& bytes) {
  Reader r{bytes, 0, bytes.size()};
  OutputDigest out;
  bool has_digest = false;
  while (r.at < r.end) {
    int number = 0, type = 0;
    std::string field;
    std::uint64_t value = 0;
    if (!r.field(&number, &type, &field, &value)) return std::nullopt;
    if (number == 1 && type == 2) out.name = field;
    if (number != 2 || type != 2) continue;
    Reader d{field, 0, field.size()};
    while (d.at < d.end) {
      std::string hash;
      if (!d.field(&number, &type, &hash, &value)) return std::nullopt;
      if (number == 1 && type == 2) out.sha256 = hash;
      if (number == 2 && type == 0) out.size = value;
    }
    has_digest = true;
  }
  if (!has_digest || out.name.empty() || !is_sha256_hex(out.sha256)) return std::nullopt;
  return out;
}

}  // namespace

std::string encode_action_result(const std::vector<OutputDigest>& outputs, const std::string& key) {
  std::string out;
  for (const auto& o : outputs) {
    std::string digest;
    put_bytes(digest, 1, o.sha256);
    if (o.size > 0) {
      put_varint(digest, 2 << 3 | 0);
      put_varint(digest, o.size);
    }
    std::string file;
    put_bytes(file, 1, o.name);
    put_bytes(file, 2, digest);
    put_bytes(out, 2, file);  // ActionResult.output_files
  }
  put_bytes(out, 5, key);  // ActionResult.stdout_raw
  return out;
}

std::optional<std::vector<OutputDigest>> decode_action_result(const std::string& bytes,
                                                              std::string* key) {
  Reader r{bytes, 0, bytes.size()};
  std::vector<OutputDigest> out;
  key->clear();
  while (r.at < r.end) {
    int number = 0, type = 0;
    std::string field;
    std::uint64_t value = 0;
    if (!r.field(&number, &type, &field, &value)) return std::nullopt;
    if (number == 2 && type == 2) {
      auto file = decode_output_file(field);
      if (!file) return std::nullopt;
      out.push_back(std::move(*file));
    }
    if (number == 5 && type == 2) *key = field;
  }
  return out;
}

std::vector<std::string> ActionCache::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

void ActionCache::give_up(const Reply& r) {
  if (r.status != Status::Failed && r.status != Status::Denied) return;
  if (given_up_.exchange(true)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (r.status == Status::Denied) {
    messages_.push_back("remote cache " + where() + " refused the credentials (" + r.error +
                        "): check SHADERBAKE_CACHE_TOKEN or SHADERBAKE_CACHE_BASIC; building "
                        "without the remote cache");
  } else {
    messages_.push_back("remote cache " + where() + " not used: " + r.error +
                        "; building without it");
  }
}

std::optional<std::vector<NamedBlob>> ActionCache::get(const std::string& action,
                                                       const std::string& key) {
  if (!usable()) return std::nullopt;
  Reply record = store_->get(Space::Ac, action);
  std::string recorded_key;
  auto digests = record.status == Status::Found ? decode_action_result(record.bytes, &recorded_key)
                                                : std::nullopt;
  stats_.bytes_received += record.bytes.size();
  give_up(record);
  if (!digests || recorded_key != key) {
    ++stats_.misses;
    return std::nullopt;
  }
  std::vector<NamedBlob> out;
  for (const auto& d : *digests) {
    if (d.size == 0 && d.sha256 == sha256_of("")) {  // the empty blob is implied, never fetched
      out.push_back({d.name, ""});
      continue;
    }
    Reply blob = store_->get(Space::Cas, d.sha256);
    stats_.bytes_received += blob.bytes.size();
    give_up(blob);
    if (blob.status == Status::Found &&
        (blob.bytes.size() != d.size || sha256_of(blob.bytes) != d.sha256)) {
      // Altered or cut short on the way or on the server: a miss, and a server not to trust.
      give_up({Status::Failed, "",
               "cas/" + d.sha256.substr(0, 12) + "...: the bytes do not match their sha256"});
      blob.status = Status::Missing;
    }
    if (blob.status != Status::Found) {
      ++stats_.misses;
      return std::nullopt;
    }
    out.push_back({d.name, std::move(blob.bytes)});
  }
  ++stats_.hits;
  return out;
}

void ActionCache::put(const std::string& action, const std::string& key,
                      const std::vector<NamedBlob>& outputs) {
  if (read_only_ || !usable()) return;
  std::vector<OutputDigest> digests;
  for (const auto& o : outputs) {
    const std::string sha = sha256_of(o.bytes);
    digests.push_back({o.name, sha, o.bytes.size()});
    if (o.bytes.empty()) continue;
    Reply r = store_->put(Space::Cas, sha, o.bytes);
    give_up(r);
    if (r.status != Status::Found) return;  // no record naming a blob that is not there
    stats_.bytes_sent += o.bytes.size();
  }
  const std::string record = encode_action_result(digests, key);
  Reply r = store_->put(Space::Ac, action, record);
  give_up(r);
  if (r.status == Status::Found) stats_.bytes_sent += record.size();
}

}  // namespace sb::store
