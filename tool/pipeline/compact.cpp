#include "pipeline/compact.h"

#include <cctype>
#include <regex>

namespace sb {
namespace {

bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

std::size_t indent_of(const std::string& line) {
  return line.find_first_not_of(' ');
}

// The position of `name` as a whole identifier in `text` at or after `from` (npos if none).
std::size_t find_word(const std::string& text, const std::string& name, std::size_t from = 0) {
  for (std::size_t p = text.find(name, from); p != std::string::npos; p = text.find(name, p + 1)) {
    bool starts = p == 0 || (!is_ident_char(text[p - 1]) && text[p - 1] != '.');
    bool ends = p + name.size() >= text.size() || !is_ident_char(text[p + name.size()]);
    if (starts && ends) return p;
  }
  return std::string::npos;
}

// The line index where `name`, declared at lines[decl] with `indent`, is first mentioned in its
// own block (npos if the block ends first or the mention is nested deeper).
std::size_t first_mention(const std::vector<std::string>& lines, std::size_t decl,
                          std::size_t indent, const std::string& name) {
  for (std::size_t j = decl + 1; j < lines.size(); ++j) {
    std::size_t in = indent_of(lines[j]);
    if (in == std::string::npos) continue;
    if (in < indent) return std::string::npos;
    if (find_word(lines[j], name) != std::string::npos) {
      return in == indent ? j : std::string::npos;
    }
  }
  return std::string::npos;
}

void merge_zero_declarations(std::vector<std::string>& lines) {
  static const std::regex kZeroDecl(
      R"(^( *)(\w+) (\w+) = (?:\w+\((?:0|0\.0|0u|false)\)|0|0\.0|0u|false);$)");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, kZeroDecl)) continue;
    const std::string indent = m[1].str(), type = m[2].str(), name = m[3].str();
    std::size_t j = first_mention(lines, i, indent.size(), name);
    if (j == std::string::npos) continue;
    const std::string head = indent + name + " = ";
    const std::string& use = lines[j];
    if (use.rfind(head, 0) != 0 || use.back() != ';') continue;
    std::string value = use.substr(head.size(), use.size() - head.size() - 1);
    if (find_word(value, name) != std::string::npos) continue;
    lines[j] = indent + type + " " + name + " = " + value + ";";
    lines.erase(lines.begin() + static_cast<long>(i));
    --i;
  }
}

// The index just past the parenthesis that closes the one at `open`.
std::size_t closing_paren(const std::string& s, std::size_t open) {
  int depth = 0;
  for (std::size_t k = open; k < s.size(); ++k) {
    if (s[k] == '(') ++depth;
    if (s[k] == ')' && --depth == 0) return k + 1;
  }
  return std::string::npos;
}

// For `inner` == "c.x ? A.x : B.x, c.y ? A.y : B.y, ...", "A" and "B"; nothing otherwise.
bool split_select(const std::string& inner, const std::string& cond, int n, std::string* a,
                  std::string* b) {
  static const char kComp[] = "xyzw";
  const std::string prefix = cond + ".x ? ";
  if (inner.rfind(prefix, 0) != 0) return false;
  for (std::size_t ea = inner.find(".x : ", prefix.size()); ea != std::string::npos;
       ea = inner.find(".x : ", ea + 1)) {
    std::string ca = inner.substr(prefix.size(), ea - prefix.size());
    std::size_t qb = ea + 5;
    for (std::size_t eb = inner.find(".x", qb); eb != std::string::npos;
         eb = inner.find(".x", eb + 1)) {
      std::string cb = inner.substr(qb, eb - qb);
      std::string rebuilt;
      for (int c = 0; c < n; ++c) {
        std::string k = std::string(".") + kComp[c];
        rebuilt += (c ? ", " : "") + cond + k + " ? " + ca + k + " : " + cb + k;
      }
      if (rebuilt == inner) {
        *a = ca;
        *b = cb;
        return true;
      }
    }
  }
  return false;
}

// Rewrites each `vecN(c.x ? ...)` of `cond` in `line`; true if any was.
bool fold_selects(std::string& line, const std::string& cond, const std::string& splat, int n) {
  static const std::regex kCtor(R"((?:^|[^\w.])([iub]?vec\d)\($)");
  bool changed = false;
  const std::string needle = "(" + cond + ".x ? ";
  for (std::size_t open = line.find(needle); open != std::string::npos;
       open = line.find(needle, open + 1)) {
    std::smatch m;
    std::string before = line.substr(0, open + 1);
    if (!std::regex_search(before, m, kCtor) || m[1].str().back() - '0' != n) continue;
    std::size_t close = closing_paren(line, open);
    if (close == std::string::npos) continue;
    std::string a, b;
    if (!split_select(line.substr(open + 1, close - open - 2), cond, n, &a, &b)) continue;
    std::size_t start = open - m[1].length();
    std::string select = splat + " ? " + a + " : " + b;
    // A whole right-hand side (`x = vecN(...);`) needs no parentheses.
    bool whole = start >= 3 && line.compare(start - 3, 3, " = ") == 0 && close + 1 == line.size();
    line.replace(start, close - start, whole ? select : "(" + select + ")");
    changed = true;
  }
  return changed;
}

// The identifiers an expression reads.
std::vector<std::string> identifiers(const std::string& expr) {
  static const std::regex kIdent(R"([A-Za-z_]\w*)");
  std::vector<std::string> out;
  for (std::sregex_iterator it(expr.begin(), expr.end(), kIdent), end; it != end; ++it) {
    out.push_back(it->str());
  }
  return out;
}

bool mentions_any(const std::string& line, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    if (find_word(line, n) != std::string::npos) return true;
  }
  return false;
}

// The end of the block that holds lines[decl]: the first line indented less.
std::size_t block_end(const std::vector<std::string>& lines, std::size_t decl) {
  std::size_t indent = indent_of(lines[decl]);
  for (std::size_t j = decl + 1; j < lines.size(); ++j) {
    std::size_t in = indent_of(lines[j]);
    if (in != std::string::npos && in < indent) return j;
  }
  return lines.size();
}

void fold_splat_selects(std::vector<std::string>& lines) {
  // The condition moves from the declaration to its uses: only a plain value or comparison,
  // and only where nothing it reads is mentioned in between.
  static const std::regex kSplat(R"(^ *bvec([234]) (\w+) = bvec\1\((\w+(?: == [\w.]+)?)\);$)");
  static const std::regex kSimple(R"(^\w+$)");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, kSplat)) continue;
    const int n = m[1].str()[0] - '0';
    const std::string cond = m[2].str();
    std::string splat = m[3].str();
    const std::vector<std::string> reads = identifiers(splat);
    if (!std::regex_match(splat, kSimple)) splat = "(" + splat + ")";
    std::vector<std::size_t> uses;
    bool read_seen = false, blocked = false;  // blocked: a use lies past a mention of a read
    for (std::size_t j = i + 1, end = block_end(lines, i); j < end && !blocked; ++j) {
      if (find_word(lines[j], cond) == std::string::npos) {
        read_seen = read_seen || mentions_any(lines[j], reads);
      } else if (read_seen) {
        blocked = true;
      } else {
        uses.push_back(j);
      }
    }
    bool still_used = uses.empty() || blocked;
    for (std::size_t j : uses) {
      fold_selects(lines[j], cond, splat, n);
      still_used = still_used || find_word(lines[j], cond) != std::string::npos;
    }
    if (!still_used) lines.erase(lines.begin() + static_cast<long>(i--));
  }
}

}  // namespace

void compact_glsl(std::vector<std::string>& lines) {
  fold_splat_selects(lines);
  merge_zero_declarations(lines);
}

}  // namespace sb
