#include "core/json_source.h"

#include <fstream>
#include <sstream>

#include "runtime/json_text.h"

namespace sb {
namespace {

// Walks text that nlohmann::json has already accepted and records where each value starts.
class PositionScanner {
 public:
  PositionScanner(const std::string& text, JsonDocument& doc) : text_(text), doc_(doc) {}
  void scan() { value(""); }

 private:
  void skip_ws() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      advance();
    }
  }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  std::string string_token() {
    std::string out;
    advance();  // opening quote
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\') {
        advance();
        if (pos_ >= text_.size()) break;
      }
      out += text_[pos_];
      advance();
    }
    if (pos_ < text_.size()) advance();  // closing quote
    return out;
  }
  void value(const std::string& pointer) {
    skip_ws();
    if (pos_ >= text_.size()) return;
    doc_.locations[pointer] = SourceLoc{doc_.file, line_, col_};
    char c = text_[pos_];
    if (c == '{') {
      advance();
      skip_ws();
      while (pos_ < text_.size() && text_[pos_] != '}') {
        std::string key = string_token();
        skip_ws();
        advance();  // ':'
        value(pointer + "/" + sbrt::json_pointer_token(key));
        skip_ws();
        if (pos_ < text_.size() && text_[pos_] == ',') advance();
        skip_ws();
      }
      if (pos_ < text_.size()) advance();
    } else if (c == '[') {
      advance();
      skip_ws();
      int index = 0;
      while (pos_ < text_.size() && text_[pos_] != ']') {
        value(pointer + "/" + std::to_string(index++));
        skip_ws();
        if (pos_ < text_.size() && text_[pos_] == ',') advance();
        skip_ws();
      }
      if (pos_ < text_.size()) advance();
    } else if (c == '"') {
      string_token();
    } else {
      while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '}' &&
             text_[pos_] != ']' && text_[pos_] != ' ' && text_[pos_] != '\n' &&
             text_[pos_] != '\r' && text_[pos_] != '\t') {
        advance();
      }
    }
  }

  const std::string& text_;
  JsonDocument& doc_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
};

}  // namespace

SourceLoc offset_to_loc(const std::string& text, std::size_t offset, const std::string& file) {
  const sbrt::TextPosition at = sbrt::text_position(text, offset);
  return SourceLoc{file, at.line, at.column};
}

SourceLoc JsonDocument::loc(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    auto it = locations.find(p);
    if (it != locations.end()) return it->second;
    if (p.empty()) return SourceLoc{file, 1, 1};
    p = p.substr(0, p.rfind('/'));
  }
}

std::optional<JsonDocument> parse_json(const std::string& text, const std::string& file,
                                       Diagnostics& diags) {
  JsonDocument doc;
  doc.file = file;
  try {
    doc.root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    auto colon = what.find("syntax error");
    diags.error(offset_to_loc(text, offset, file),
                "invalid JSON: " + (colon != std::string::npos ? what.substr(colon) : what));
    return std::nullopt;
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double (1e999): not finite. Point at the literal.
    std::string what = e.what();
    auto quote = what.find('\'');
    std::string literal =
        quote != std::string::npos ? what.substr(quote + 1, what.rfind('\'') - quote - 1) : "";
    std::size_t at = literal.empty() ? 0 : text.find(literal);
    diags.error(offset_to_loc(text, at == std::string::npos ? 0 : at, file),
                "number is not finite (" + (literal.empty() ? what : literal) + " overflows)");
    return std::nullopt;
  }
  PositionScanner(text, doc).scan();
  return doc;
}

std::optional<JsonDocument> load_json(const std::filesystem::path& path, Diagnostics& diags) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.error(SourceLoc{path.string()}, "cannot open file");
    return std::nullopt;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json(buffer.str(), path.string(), diags);
}

}  // namespace sb
