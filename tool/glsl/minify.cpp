#include "glsl/minify.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <string_view>
#include <vector>

#include "glsl/glsl_lexer.h"
#include "glsl/glsl_literal.h"

namespace sb {
namespace {

using Tokens = std::vector<GlslToken>;

bool is(const GlslToken& t, std::string_view text) {
  return t.text == text && t.kind != GlslTokenKind::Directive;
}
bool is_ident(const GlslToken& t) {
  return t.kind == GlslTokenKind::Identifier;
}

// Qualifiers that may open a global declaration; the storage ones name an interface (matched
// by name between the stages or by the host), so what they declare keeps its name.
bool is_storage_qualifier(std::string_view w) {
  for (const char* q : {"uniform", "in", "out", "varying", "attribute", "buffer", "shared"}) {
    if (w == q) return true;
  }
  return false;
}
bool is_leading_qualifier(std::string_view w) {
  for (const char* q : {"const", "invariant", "precise", "flat", "smooth", "noperspective",
                        "centroid", "sample", "patch", "highp", "mediump", "lowp", "coherent",
                        "volatile", "restrict", "readonly", "writeonly"}) {
    if (w == q) return true;
  }
  return is_storage_qualifier(w);
}

// A name made of one swizzle set's letters (xyzw, rgba, stpq), at most four: after a '.', such
// a name may be a vector's components, so a struct field spelt like one keeps its name.
bool looks_like_swizzle(std::string_view w) {
  if (w.empty() || w.size() > 4) return false;
  for (std::string_view set : {"xyzw", "rgba", "stpq"}) {
    if (w.find_first_not_of(set) == std::string_view::npos) return true;
  }
  return false;
}

std::size_t matching_open(const Tokens& t, std::size_t close, std::string_view open_text,
                          std::string_view close_text) {
  int depth = 0;
  for (std::size_t k = close + 1; k-- > 0;) {
    if (is(t[k], close_text)) ++depth;
    if (is(t[k], open_text) && --depth == 0) return k;
  }
  return close;
}

// What the shader declares, and what must keep its name.
struct Analysis {
  std::set<std::string> declared;    // variables, functions, structs
  std::set<std::string> fields;      // fields of structs that may be renamed
  std::set<std::string> kept;        // interface names, macros' words, main
  std::vector<bool> field_position;  // token is a field name (after '.', or its declaration)
  std::vector<std::string> structs;  // struct names, in order
  std::vector<std::pair<std::size_t, std::size_t>> struct_range;  // their {...} token ranges
};

class Analyser {
 public:
  explicit Analyser(const Tokens& t) : t_(t) { a_.field_position.assign(t.size(), false); }

  Analysis run() {
    a_.kept.insert("main");
    for (std::size_t i = 0; i < t_.size(); ++i) step(i);
    keep_interface_structs();
    return std::move(a_);
  }

 private:
  bool is_type(std::size_t k) const {
    const std::string& w = t_[k].text;
    return is_ident(t_[k]) &&
           (is_glsl_builtin_type(w) ||
            std::find(a_.structs.begin(), a_.structs.end(), w) != a_.structs.end());
  }
  // A declarable name: an identifier that is neither a keyword nor a type.
  bool is_name(std::size_t k) const {
    return k < t_.size() && is_ident(t_[k]) && !is_glsl_reserved_word(t_[k].text) && !is_type(k);
  }
  // t[k] is the name in `TYPE name` or `TYPE[N] name`.
  bool follows_type(std::size_t k) const {
    if (k == 0 || (k >= 2 && is(t_[k - 2], "."))) return false;
    if (is(t_[k - 1], "]")) {
      std::size_t open = matching_open(t_, k - 1, "[", "]");
      return open > 0 && open != k - 1 && is_type(open - 1);
    }
    return is_type(k - 1);
  }

  void declare(std::size_t k) {
    if (struct_depth_ > 0 && depth_ == struct_depth_) {
      a_.fields.insert(t_[k].text);
      a_.field_position[k] = true;
    } else {
      a_.declared.insert(t_[k].text);
    }
  }

  // At the start of a global statement: an interface declaration (storage qualifier before the
  // type, after any layout(...)) keeps every name up to its ';'.
  void global_statement(std::size_t i) {
    std::size_t k = i;
    if (is(t_[k], "layout") && k + 1 < t_.size() && is(t_[k + 1], "(")) {
      int parens = 0;
      for (++k; k < t_.size(); ++k) {
        if (is(t_[k], "(")) ++parens;
        if (is(t_[k], ")") && --parens == 0) break;
      }
      ++k;
    }
    for (; k < t_.size() && is_ident(t_[k]) && is_leading_qualifier(t_[k].text); ++k) {
      if (is_storage_qualifier(t_[k].text)) interface_ = true;
    }
  }

  void step(std::size_t i) {
    const GlslToken& tok = t_[i];
    if (tok.kind == GlslTokenKind::Directive) {
      keep_words(tok.text);
      at_global_start_ = depth_ == 0;
      return;
    }
    if (at_global_start_) {
      at_global_start_ = false;
      interface_ = false;
      global_statement(i);
    }
    if (is_ident(tok)) {
      if (interface_) a_.kept.insert(tok.text);
      if (i > 0 && is(t_[i - 1], ".")) {
        a_.field_position[i] = true;
      } else if (tok.text == "struct" && is_name(i + 1) && i + 2 < t_.size() &&
                 is(t_[i + 2], "{")) {
        a_.structs.push_back(t_[i + 1].text);
        a_.declared.insert(t_[i + 1].text);
        a_.struct_range.push_back({i + 2, i + 2});
        struct_depth_ = depth_ + 1;
      } else if (is_name(i) && follows_type(i)) {
        declare(i);
        list_parens_ = parens_;
        in_list_ = true;
      }
    } else if (is(tok, ",") && in_list_ && parens_ == list_parens_ && is_name(i + 1) &&
               i + 2 < t_.size() &&
               (is(t_[i + 2], "=") || is(t_[i + 2], ",") || is(t_[i + 2], ";") ||
                is(t_[i + 2], "["))) {
      declare(i + 1);
    } else if (is(tok, "(")) {
      ++parens_;
    } else if (is(tok, ")")) {
      if (--parens_ < list_parens_) in_list_ = false;
    } else if (is(tok, "{")) {
      ++depth_;
      in_list_ = false;
    } else if (is(tok, "}")) {
      if (struct_depth_ > 0 && depth_ == struct_depth_) {
        a_.struct_range.back().second = i;
        struct_depth_ = 0;
      }
      --depth_;
      in_list_ = false;
      // A function body ends its statement; a struct's or block's '}' leaves the ';' to come.
      at_global_start_ =
          depth_ == 0 && !interface_ && i + 1 < t_.size() && !is(t_[i + 1], ";") && !is_name(i + 1);
    } else if (is(tok, ";")) {
      if (parens_ == list_parens_) in_list_ = false;
      at_global_start_ = depth_ == 0 && parens_ == 0;
    }
  }

  void keep_words(const std::string& text) {
    for (std::size_t p = 0; p < text.size();) {
      if (std::isalpha(static_cast<unsigned char>(text[p])) || text[p] == '_') {
        std::size_t e = p;
        while (e < text.size() &&
               (std::isalnum(static_cast<unsigned char>(text[e])) || text[e] == '_')) {
          ++e;
        }
        a_.kept.insert(text.substr(p, e - p));
        p = e;
      } else {
        ++p;
      }
    }
  }

  // A struct an interface uses (uniform S u;) keeps its name and its fields' names, which the
  // host looks up ("u.field"); so do the structs those fields use, and so on.
  void keep_interface_structs() {
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t s = 0; s < a_.structs.size(); ++s) {
        if (!a_.kept.count(a_.structs[s])) continue;
        auto [open, close] = a_.struct_range[s];
        for (std::size_t k = open; k < close; ++k) {
          if (is_ident(t_[k])) grew = a_.kept.insert(t_[k].text).second || grew;
        }
      }
    }
  }

  const Tokens& t_;
  Analysis a_;
  int depth_ = 0, parens_ = 0;
  int struct_depth_ = 0;  // brace depth inside the struct being declared; 0: none
  bool at_global_start_ = true;
  bool interface_ = false;  // the global statement being read declares an interface
  bool in_list_ = false;    // inside a declaration, where `, name` declares another
  int list_parens_ = -1;
};

// The n-th short name: a..z A..Z, then two characters (letter, then letter or digit), ...
std::string short_name(std::size_t n) {
  static constexpr std::string_view kFirst = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
  static constexpr std::string_view kRest =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::size_t count = kFirst.size();
  std::size_t length = 1;
  while (n >= count) {
    n -= count;
    count *= kRest.size();
    ++length;
  }
  std::string out(length, ' ');
  for (std::size_t k = length; k-- > 1;) {
    out[k] = kRest[n % kRest.size()];
    n /= kRest.size();
  }
  out[0] = kFirst[n];
  return out;
}

// Whether token `pos` is renamed, given what the analysis found.
bool renamed_at(const Tokens& t, const Analysis& a, std::size_t pos,
                const std::set<std::string>& renamable) {
  if (!is_ident(t[pos]) || !renamable.count(t[pos].text)) return false;
  return a.field_position[pos] ? a.fields.count(t[pos].text) > 0
                               : a.declared.count(t[pos].text) > 0;
}

std::map<std::string, std::string> choose_names(const Tokens& t, const Analysis& a) {
  std::set<std::string> renamable;
  for (const auto* names : {&a.declared, &a.fields}) {
    for (const auto& n : *names) {
      if (a.kept.count(n) || is_glsl_owned_name(n)) continue;
      if (names == &a.fields && looks_like_swizzle(n)) continue;
      renamable.insert(n);
    }
  }
  // Every name left as it is, except a swizzle after a '.': new names must differ from them.
  std::set<std::string> taken = a.kept;
  std::map<std::string, std::size_t> uses;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!is_ident(t[k])) continue;
    if (renamed_at(t, a, k, renamable)) {
      ++uses[t[k].text];
    } else if (!a.field_position[k] || a.fields.count(t[k].text)) {
      taken.insert(t[k].text);
    }
  }
  std::vector<std::pair<std::string, std::size_t>> order(uses.begin(), uses.end());
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& x, const auto& y) { return x.second > y.second; });
  std::map<std::string, std::string> names;
  std::size_t next = 0;
  for (const auto& [old_name, count] : order) {
    std::string name;
    do {
      name = short_name(next++);
    } while (taken.count(name) || is_glsl_owned_name(name));
    names[old_name] = name;
  }
  return names;
}

// Whether writing `b` right after `a` would lex as something else.
bool needs_space(const std::string& a, const std::string& b) {
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  auto number = [](const std::string& s) {
    return std::isdigit(static_cast<unsigned char>(s[0])) || (s[0] == '.' && s.size() > 1);
  };
  const char x = a.back(), y = b.front();
  if (word(x) && word(y)) return true;
  if (number(a) && (word(y) || y == '.')) return true;  // `1.` `e`, `1` `.5`
  if (word(x) && number(b)) return true;                // `return` `.5`
  const std::string pair{x, y};
  if (pair == "//" || pair == "/*") return true;
  for (const char* op : {"<<", ">>", "++", "--", "<=", ">=", "==", "!=", "&&", "||", "^^",
                         "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^="}) {
    if (pair == op) return true;
  }
  return false;
}

class Writer {
 public:
  void directive(const std::string& text) {
    end_line();
    out_ += text;
    end_line();
  }
  void token(const std::string& text) {
    if (!line_empty() && needs_space(last_, text)) out_ += ' ';
    out_ += text;
    last_ = text;
  }
  void end_line() {
    if (!line_empty()) out_ += '\n';
    last_.clear();
  }
  // A line break where a statement ends past the column limit.
  void maybe_break() {
    if (out_.size() - line_start() >= static_cast<std::size_t>(kMinifiedLineBreak)) end_line();
  }
  std::string take() {
    end_line();
    return std::move(out_);
  }

 private:
  bool line_empty() const { return out_.empty() || out_.back() == '\n'; }
  std::size_t line_start() const {
    std::size_t nl = out_.rfind('\n');
    return nl == std::string::npos ? 0 : nl + 1;
  }
  std::string out_;
  std::string last_;
};

std::string write_minified(const Tokens& t, const Analysis& a,
                           const std::map<std::string, std::string>& names) {
  std::set<std::string> renamable;
  for (const auto& [old_name, name] : names) renamable.insert(old_name);
  Writer w;
  int depth = 0, parens = 0;
  bool precision = false;           // inside a `precision ...;` statement
  std::vector<bool> function_body;  // per open '{': whether a ')' came before it
  for (std::size_t k = 0; k < t.size(); ++k) {
    const GlslToken& tok = t[k];
    if (tok.kind == GlslTokenKind::Directive) {
      w.directive(tok.text);
      continue;
    }
    if (is(tok, "precision")) {
      w.end_line();
      precision = true;
    }
    std::string text = tok.text;
    if (tok.kind == GlslTokenKind::Number) text = tightest_float_literal(text);
    if (renamed_at(t, a, k, renamable)) text = names.at(text);
    w.token(text);
    if (is(tok, "(")) ++parens;
    if (is(tok, ")")) --parens;
    if (is(tok, "{")) {
      function_body.push_back(k > 0 && is(t[k - 1], ")"));
      ++depth;
      w.maybe_break();
    } else if (is(tok, "}")) {
      --depth;
      bool body = !function_body.empty() && function_body.back();
      if (!function_body.empty()) function_body.pop_back();
      if (depth == 0 && body) {
        w.end_line();
      } else {
        w.maybe_break();
      }
    } else if (is(tok, ";") && parens == 0) {
      if (depth == 0 || precision) {
        w.end_line();
      } else {
        w.maybe_break();
      }
      precision = false;
    }
  }
  return w.take();
}

}  // namespace

std::optional<MinifiedGlsl> minify_glsl(const std::string& glsl, const std::string& file,
                                        Diagnostics& diags) {
  Tokens tokens;
  if (!lex_glsl(glsl, file, &tokens, diags)) return std::nullopt;
  Analysis analysis = Analyser(tokens).run();
  MinifiedGlsl out;
  out.renamed = choose_names(tokens, analysis);
  out.text = write_minified(tokens, analysis, out.renamed);
  return out;
}

}  // namespace sb
