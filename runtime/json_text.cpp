#include "runtime/json_text.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace sbrt {
namespace {

using nlohmann::json;

// See parse_located_json. Nesting is bounded by limits.depth, which also bounds the recursion
// and, with limits.pointer_bytes, the length of the JSON pointer kept for each value's
// position; the count of values by limits.values. Together they bound the memory: about
// 150 bytes a value plus its pointer (a 1 MB member name above a million values would
// otherwise have asked for a terabyte).
class JsonParser {
 public:
  JsonParser(const std::string& text, const JsonLimits& limits, const JsonPointerFilter& record,
             LocatedJson& doc)
      : text_(text), limits_(limits), record_(record), doc_(doc) {}

  void parse() {
    doc_.root = value("", 0);
    skip_ws();
    if (pos_ < text_.size()) fail("syntax error: unexpected text after the document");
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw JsonSyntaxError{pos_, message}; }
  [[noreturn]] void fail_at(std::size_t at, const std::string& message) const {
    throw JsonSyntaxError{at, message};
  }
  std::string got() const {
    if (pos_ >= text_.size()) return "the end of the file";
    const unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (c < 0x20 || c >= 0x7f) return "byte " + std::to_string(c);
    return std::string("'") + text_[pos_] + "'";
  }
  void skip_ws() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }
  void expect(char c, const char* where) {
    skip_ws();
    if (pos_ >= text_.size() || text_[pos_] != c) {
      fail(std::string("syntax error: expected '") + c + "' " + where + ", got " + got());
    }
    ++pos_;
  }
  bool literal(const char* word) {
    const std::size_t n = std::char_traits<char>::length(word);
    if (text_.compare(pos_, n, word) != 0) return false;
    pos_ += n;
    return true;
  }

  json value(const std::string& pointer, int depth) {
    skip_ws();
    if (pointer.size() > limits_.pointer_bytes) {
      fail("the JSON pointer of this value is " + std::to_string(pointer.size()) +
           " bytes, over the limit of " + std::to_string(limits_.pointer_bytes) +
           " (member names too long)");
    }
    if (++values_ > limits_.values) {
      fail("more values than the limit of " + std::to_string(limits_.values) + " in one document");
    }
    if (!record_ || record_(pointer)) doc_.positions[pointer] = position(pos_);
    if (pos_ >= text_.size()) fail("syntax error: expected a value, got the end of the file");
    const char c = text_[pos_];
    if (c == '{' || c == '[') {
      if (depth >= limits_.depth) {
        fail("nesting deeper than the limit of " + std::to_string(limits_.depth) +
             " arrays and objects");
      }
      return c == '{' ? object(pointer, depth + 1) : array(pointer, depth + 1);
    }
    if (c == '"') return string();
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    if (literal("true")) return true;
    if (literal("false")) return false;
    if (literal("null")) return nullptr;
    fail("syntax error: expected a value, got " + got());
  }

  // The members of an object or the elements of an array: `each` reads one, then a comma
  // continues and `close` ends the sequence.
  template <typename Each>
  void sequence(char close, const char* after, Each each) {
    ++pos_;  // the opening bracket
    skip_ws();
    if (pos_ < text_.size() && text_[pos_] == close) {
      ++pos_;
      return;
    }
    while (true) {
      each();
      skip_ws();
      if (pos_ >= text_.size() || text_[pos_] != ',') break;
      ++pos_;
    }
    expect(close, after);
  }

  json object(const std::string& pointer, int depth) {
    json out = json::object();
    sequence('}', "or ',' after an object member", [&] {
      skip_ws();
      const std::size_t key_at = pos_;
      if (pos_ >= text_.size() || text_[pos_] != '"') {
        fail("syntax error: expected a member name in quotes, got " + got());
      }
      std::string key = string();
      if (out.contains(key)) fail_at(key_at, "duplicate member \"" + key + "\"");
      expect(':', "after a member name");
      out[key] = value(pointer + "/" + json_pointer_token(key), depth);
    });
    return out;
  }

  json array(const std::string& pointer, int depth) {
    json out = json::array();
    sequence(']', "or ',' after an array element",
             [&] { out.push_back(value(pointer + "/" + std::to_string(out.size()), depth)); });
    return out;
  }

  unsigned hex4() {
    if (pos_ + 4 > text_.size()) fail("syntax error: \\u needs four hex digits");
    unsigned v = 0;
    for (int i = 0; i < 4; ++i, ++pos_) {
      const char h = text_[pos_];
      const int d = std::isdigit(static_cast<unsigned char>(h))        ? h - '0'
                    : (h >= 'a' && h <= 'f') || (h >= 'A' && h <= 'F') ? (h | 0x20) - 'a' + 10
                                                                       : -1;
      if (d < 0) fail("syntax error: \\u needs four hex digits, got " + got());
      v = v * 16 + static_cast<unsigned>(d);
    }
    return v;
  }
  static void append_utf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xc0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xe0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    } else {
      out += static_cast<char>(0xf0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    }
  }
  void escape(std::string& out) {
    ++pos_;  // '\'
    if (pos_ >= text_.size()) fail("syntax error: unterminated string");
    const char e = text_[pos_];
    static const std::string kFrom = "\"\\/bfnrt", kTo = "\"\\/\b\f\n\r\t";
    if (auto k = kFrom.find(e); k != std::string::npos) {
      out += kTo[k];
      ++pos_;
      return;
    }
    if (e != 'u') fail("syntax error: unknown escape \\" + std::string(1, e));
    ++pos_;
    unsigned cp = hex4();
    if (cp >= 0xd800 && cp < 0xdc00) {  // a high surrogate: its low half must follow
      if (!literal("\\u")) fail("syntax error: a UTF-16 surrogate pair is incomplete");
      const unsigned low = hex4();
      if (low < 0xdc00 || low >= 0xe000) fail("syntax error: invalid UTF-16 surrogate pair");
      cp = 0x10000 + ((cp - 0xd800) << 10) + (low - 0xdc00);
    } else if (cp >= 0xdc00 && cp < 0xe000) {
      fail("syntax error: invalid UTF-16 surrogate pair");
    }
    append_utf8(cp, out);
  }
  // The length of a well-formed UTF-8 sequence at pos_, or 0 (nlohmann::json refuses to dump
  // invalid UTF-8, so none may enter a document).
  std::size_t utf8_length() const {
    const auto at = [&](std::size_t i) {
      return pos_ + i < text_.size() ? static_cast<unsigned char>(text_[pos_ + i]) : 0u;
    };
    const unsigned c = at(0);
    const auto cont = [&](std::size_t i, unsigned lo = 0x80, unsigned hi = 0xbf) {
      return at(i) >= lo && at(i) <= hi;
    };
    if (c >= 0xc2 && c <= 0xdf) return cont(1) ? 2 : 0;
    if (c >= 0xe0 && c <= 0xef) {
      const bool second = c == 0xe0 ? cont(1, 0xa0) : c == 0xed ? cont(1, 0x80, 0x9f) : cont(1);
      return second && cont(2) ? 3 : 0;
    }
    if (c >= 0xf0 && c <= 0xf4) {
      const bool second = c == 0xf0 ? cont(1, 0x90) : c == 0xf4 ? cont(1, 0x80, 0x8f) : cont(1);
      return second && cont(2) && cont(3) ? 4 : 0;
    }
    return 0;
  }
  std::string string() {
    std::string out;
    ++pos_;  // opening quote
    while (true) {
      if (pos_ >= text_.size()) fail("syntax error: unterminated string");
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"') break;
      if (c == '\\') {
        escape(out);
      } else if (c < 0x20) {
        fail("syntax error: control character (byte " + std::to_string(c) + ") in a string");
      } else if (c < 0x80) {
        out += static_cast<char>(c);
        ++pos_;
      } else {
        const std::size_t n = utf8_length();
        if (n == 0) fail("syntax error: invalid UTF-8 in a string");
        out.append(text_, pos_, n);
        pos_ += n;
      }
    }
    ++pos_;  // closing quote
    return out;
  }

  json number() {
    const std::size_t start = pos_;
    const auto digits = [&] {
      const std::size_t from = pos_;
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      return pos_ > from;
    };
    if (text_[pos_] == '-') ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '0') {
      ++pos_;
    } else if (!digits()) {
      fail("syntax error: expected a digit, got " + got());
    }
    bool integer = true;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      integer = false;
      if (!digits()) fail("syntax error: expected a digit after '.', got " + got());
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      integer = false;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (!digits()) fail("syntax error: expected a digit in the exponent, got " + got());
    }
    const std::string token = text_.substr(start, pos_ - start);
    // As nlohmann::json reads numbers: integers exactly where they fit, doubles otherwise.
    if (integer) {
      errno = 0;
      char* end = nullptr;
      if (token[0] == '-') {
        const long long v = std::strtoll(token.c_str(), &end, 10);
        if (errno == 0) return static_cast<std::int64_t>(v);
      } else {
        const unsigned long long v = std::strtoull(token.c_str(), &end, 10);
        if (errno == 0) return static_cast<std::uint64_t>(v);
      }
    }
    const double v = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(v)) {
      fail_at(start, "number is not finite (" + token + " overflows a double)");
    }
    return v;
  }

  // Lines are counted incrementally: positions are asked for in increasing order.
  TextPosition position(std::size_t offset) {
    for (; line_pos_ < offset && line_pos_ < text_.size(); ++line_pos_) {
      if (text_[line_pos_] == '\n') {
        ++line_;
        line_start_ = line_pos_ + 1;
      }
    }
    return TextPosition{line_, static_cast<int>(offset - line_start_) + 1};
  }

  const std::string& text_;
  const JsonLimits limits_;
  std::size_t values_ = 0;
  const JsonPointerFilter& record_;
  LocatedJson& doc_;
  std::size_t pos_ = 0;
  std::size_t line_pos_ = 0, line_start_ = 0;
  int line_ = 1;
};

}  // namespace

std::string json_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

TextPosition text_position(const std::string& text, std::size_t offset) {
  TextPosition at;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++at.line;
      at.column = 1;
    } else {
      ++at.column;
    }
  }
  return at;
}

std::optional<LocatedJson> parse_located_json(const std::string& text, const JsonLimits& limits,
                                              JsonSyntaxError* error,
                                              const JsonPointerFilter& record) {
  LocatedJson doc;
  try {
    JsonParser(text, limits, record, doc).parse();
  } catch (const JsonSyntaxError& e) {
    *error = e;
    return std::nullopt;
  }
  return doc;
}

}  // namespace sbrt
