#include "pipeline/preprocess.h"

#include <cctype>
#include <sstream>

#include "core/fsutil.h"
#include "core/limits.h"
#include "runtime/variant_manifest.h"

namespace sb {
namespace {

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Evaluates an #if expression over feature flags: identifiers, 0, 1, !, &&, ||, parentheses.
class FlagExpression {
 public:
  FlagExpression(const std::string& text, const FeatureFlags& flags) : s_(text), flags_(flags) {}

  std::optional<bool> evaluate(std::string* error) {
    bool v = or_expr();
    skip();
    if (error_.empty() && pos_ != s_.size()) error_ = "unexpected '" + s_.substr(pos_) + "'";
    if (!error_.empty()) {
      *error = error_;
      return std::nullopt;
    }
    return v;
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(const char* tok) {
    skip();
    std::string t(tok);
    if (s_.compare(pos_, t.size(), t) == 0) {
      pos_ += t.size();
      return true;
    }
    return false;
  }
  bool or_expr() {
    bool v = and_expr();
    while (eat("||")) v = and_expr() || v;
    return v;
  }
  bool and_expr() {
    bool v = unary();
    while (eat("&&")) v = unary() && v;
    return v;
  }
  bool unary() {
    // Each '!' and '(' recurses: bounded, so that a hostile #if cannot exhaust the stack.
    if (depth_ >= kMaxExpressionDepth) {
      fail("nesting deeper than the limit of " + std::to_string(kMaxExpressionDepth) +
           " parentheses and '!' at column " + std::to_string(pos_ + 1) + " of the expression");
      pos_ = s_.size();
      return false;
    }
    if (eat("!")) {
      ++depth_;
      bool v = !unary();
      --depth_;
      return v;
    }
    if (eat("(")) {
      ++depth_;
      bool v = or_expr();
      --depth_;
      if (!eat(")")) fail("expected ')'");
      return v;
    }
    skip();
    std::size_t start = pos_;
    while (pos_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) {
      ++pos_;
    }
    std::string word = s_.substr(start, pos_ - start);
    if (word == "0" || word == "1") return word == "1";
    if (word.empty()) {
      fail("expected a feature flag");
      return false;
    }
    auto it = flags_.find(word);
    if (it == flags_.end()) {
      fail("unknown feature flag '" + word + "'");
      return false;
    }
    return it->second;
  }
  void fail(const std::string& message) {
    if (error_.empty()) error_ = message;
  }

  const std::string& s_;
  const FeatureFlags& flags_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::string error_;
};

struct Conditional {
  bool active;  // lines in the current branch are kept
  bool taken;   // some branch of this #if was already kept
  bool parent_active;
  SourceLoc loc;
};

class Preprocessor {
 public:
  Preprocessor(const FeatureFlags& flags, const VirtualInclude& vi, Diagnostics& diags,
               std::vector<std::filesystem::path> roots)
      : flags_(flags), virtual_include_(vi), diags_(diags), roots_(std::move(roots)) {}

  // Reads `real` (a canonical path) and preprocesses it; `spelled` is the path as the includes
  // wrote it, which diagnostics and the source map name while it is the same file.
  bool include_file(const std::filesystem::path& real, const std::filesystem::path& spelled,
                    const SourceLoc& from);
  SourceText take() { return std::move(out_); }

 private:
  // The folders a file's includes are resolved against: the real one and the spelled one.
  struct Folder {
    std::filesystem::path real, spelled;
  };
  bool process_line(const std::string& line, const SourceLoc& loc, const Folder& dir,
                    std::vector<Conditional>& stack);
  bool directive(const std::string& word, const std::string& rest, const SourceLoc& loc,
                 const Folder& dir, std::vector<Conditional>& stack);
  std::optional<bool> condition(const std::string& expr, const SourceLoc& loc);
  bool include(const std::string& rest, const SourceLoc& loc, const Folder& dir);
  // Whether the canonical `real` (written `name`) lies inside one of roots_.
  bool confined(const std::string& name, const std::filesystem::path& real) const;

  const FeatureFlags& flags_;
  const VirtualInclude& virtual_include_;
  Diagnostics& diags_;
  std::vector<std::filesystem::path> roots_;  // canonical folders includes may come from
  SourceText out_;
  std::vector<std::string> include_stack_;  // the real paths of the files open
};

bool Preprocessor::confined(const std::string& name, const std::filesystem::path& real) const {
  if (std::filesystem::path(name).is_absolute() || real.empty()) return false;
  for (const auto& root : roots_) {
    auto rel = real.lexically_relative(root);
    if (!rel.empty() && *rel.begin() != "..") return true;
  }
  return false;
}

// The file the kernel opens for `path` (links and "../" resolved as it resolves them), or empty.
std::filesystem::path real_path(const std::filesystem::path& path) {
  std::error_code ec;
  auto real = std::filesystem::weakly_canonical(path, ec);
  return ec ? std::filesystem::path() : real;
}

bool Preprocessor::include_file(const std::filesystem::path& real,
                                const std::filesystem::path& spelled, const SourceLoc& from) {
  // "link/../x" spelled lexically is another file than the one read: then name the real one.
  std::string name = spelled.lexically_normal().string();
  if (real_path(name) != real) name = real.string();
  for (const auto& open : include_stack_) {
    if (open == real.string()) {
      diags_.error(from, "include cycle: \"" + name + "\" includes itself");
      return false;
    }
  }
  if (include_stack_.size() >= static_cast<std::size_t>(kMaxIncludeDepth)) {
    diags_.error(from, "#include nested deeper than the limit of " +
                           std::to_string(kMaxIncludeDepth) + " files");
    return false;
  }
  std::string error;
  auto text = real.empty() ? std::nullopt : read_file(real, &error);
  if (!text) {
    if (real.empty()) error = "no such file or folder";
    diags_.error(from, "cannot open include file \"" + name + "\" (" + error + ")");
    return false;
  }
  std::istringstream in(*text);
  out_.dependencies[real.string()] = sbrt::sha256_hex(text->data(), text->size());
  include_stack_.push_back(real.string());
  std::vector<Conditional> stack;
  std::string line;
  int number = 0;
  bool ok = true;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ok = process_line(line, SourceLoc{name, number, 0}, {real.parent_path(), spelled.parent_path()},
                      stack) &&
         ok;
  }
  for (const auto& open : stack) {
    diags_.error(open.loc, "#if without #endif");
    ok = false;
  }
  include_stack_.pop_back();
  return ok;
}

bool Preprocessor::process_line(const std::string& line, const SourceLoc& loc, const Folder& dir,
                                std::vector<Conditional>& stack) {
  std::string t = trim(line);
  bool active = stack.empty() || stack.back().active;
  if (!t.empty() && t[0] == '#') {
    std::string body = trim(t.substr(1));
    std::size_t end = 0;
    while (end < body.size() && std::isalpha(static_cast<unsigned char>(body[end]))) ++end;
    std::string word = body.substr(0, end);
    std::string rest = trim(body.substr(end));
    if (word == "if" || word == "elif" || word == "else" || word == "endif" ||
        (word == "include" && active)) {
      SourceLoc at = loc;
      at.column = static_cast<int>(line.find('#')) + 1;
      return directive(word, rest, at, dir, stack);
    }
    if (word == "ifdef" || word == "ifndef") {
      diags_.error(loc, "#" + word + " is not allowed in the master shader: use #if FLAG");
      return false;
    }
  }
  if (active) out_.lines.push_back(SourceLine{line, loc});
  return true;
}

bool Preprocessor::directive(const std::string& word, const std::string& rest, const SourceLoc& loc,
                             const Folder& dir, std::vector<Conditional>& stack) {
  bool active = stack.empty() || stack.back().active;
  if (word == "include") return include(rest, loc, dir);
  if (word == "if") {
    std::optional<bool> v = active ? condition(rest, loc) : std::optional<bool>(false);
    stack.push_back({active && v.value_or(false), v.value_or(false), active, loc});
    return v.has_value();
  }
  if (stack.empty()) {
    diags_.error(loc, "#" + word + " without #if");
    return false;
  }
  Conditional& top = stack.back();
  if (word == "endif") {
    stack.pop_back();
    return true;
  }
  if (word == "else") {
    top.active = top.parent_active && !top.taken;
    top.taken = true;
    return true;
  }
  // #elif
  std::optional<bool> v =
      top.parent_active && !top.taken ? condition(rest, loc) : std::optional<bool>(false);
  top.active = top.parent_active && !top.taken && v.value_or(false);
  top.taken = top.taken || v.value_or(false);
  return v.has_value();
}

std::optional<bool> Preprocessor::condition(const std::string& expr, const SourceLoc& loc) {
  std::string error;
  std::string e = expr;
  auto comment = e.find("//");
  if (comment != std::string::npos) e = e.substr(0, comment);
  auto v = FlagExpression(e, flags_).evaluate(&error);
  if (!v) diags_.error(loc, "in #if: " + error);
  return v;
}

bool Preprocessor::include(const std::string& rest, const SourceLoc& loc, const Folder& dir) {
  if (rest.size() < 2 || rest.front() != '"' || rest.find('"', 1) == std::string::npos) {
    diags_.error(loc, "expected #include \"file\"");
    return false;
  }
  std::string name = rest.substr(1, rest.find('"', 1) - 1);
  if (name.rfind("sb:", 0) == 0) {
    auto lines = virtual_include_ ? virtual_include_(name.substr(3)) : std::nullopt;
    if (!lines) {
      diags_.error(loc, "unknown generated include \"" + name + "\"");
      return false;
    }
    out_.lines.insert(out_.lines.end(), lines->begin(), lines->end());
    return true;
  }
  // Resolved once: the confinement check, the read, the depfile and the cache key all see the
  // same file.
  const std::filesystem::path real = real_path(dir.real / name);
  if (!confined(name, real)) {
    diags_.error(loc, "#include \"" + name +
                          "\" is outside the shader folder and the include folders given");
    return false;
  }
  return include_file(real, dir.spelled / name, loc);
}

}  // namespace

std::optional<SourceText> preprocess(const std::filesystem::path& file, const FeatureFlags& flags,
                                     const VirtualInclude& virtual_include, Diagnostics& diags,
                                     const std::vector<std::filesystem::path>& include_dirs) {
  std::vector<std::filesystem::path> roots;
  std::error_code ec;
  for (const auto& dir : include_dirs) roots.push_back(std::filesystem::weakly_canonical(dir, ec));
  auto folder = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  roots.push_back(std::filesystem::weakly_canonical(folder, ec));
  Preprocessor pp(flags, virtual_include, diags, std::move(roots));
  if (!pp.include_file(real_path(file), file, SourceLoc{file.string()})) return std::nullopt;
  return pp.take();
}

}  // namespace sb
