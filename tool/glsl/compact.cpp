#include "glsl/compact.h"

#include <cctype>
#include <map>
#include <optional>
#include <regex>
#include <set>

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

std::size_t count_word(const std::string& text, const std::string& name) {
  std::size_t n = 0;
  for (std::size_t p = find_word(text, name); p != std::string::npos;
       p = find_word(text, name, p + name.size())) {
    ++n;
  }
  return n;
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// The shader's own functions, from their definitions (`T name(P p, ...)` on a line of its own,
// `{` on the next): for each, the type of every parameter that is copied in ("vec3",
// "highp float", "inout Hit"), or "" for one that is `out` or an array. An overloaded name maps to
// nothing, and is only listed in `names`, with every other function defined.
std::map<std::string, std::vector<std::string>> function_parameters(
    const std::vector<std::string>& lines, std::set<std::string>* names) {
  static const std::regex kDefinition(R"(^\w[\w ]* (\w+)\(([^()]*)\)$)");
  std::map<std::string, std::vector<std::string>> out;
  std::set<std::string> overloaded;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    std::smatch m;
    if (lines[i + 1] != "{" || !std::regex_match(lines[i], m, kDefinition)) continue;
    std::vector<std::string> types;
    for (const std::string& param : split_arguments(m[2].str())) {
      if (param.empty() || param == "void") continue;
      std::size_t space = param.rfind(' ');
      std::string type = space == std::string::npos ? "" : param.substr(0, space);
      const bool copied_in =
          find_word(type, "out") == std::string::npos && param.find('[') == std::string::npos;
      types.push_back(copied_in ? type : "");
    }
    names->insert(m[1].str());
    if (!out.emplace(m[1].str(), types).second) overloaded.insert(m[1].str());
  }
  for (const std::string& name : overloaded) out.erase(name);
  return out;
}

// The positions in `text` where one of the shader's own functions is called.
std::vector<std::size_t> user_calls(const std::string& text, const std::set<std::string>& names) {
  static const std::regex kCall(R"(([A-Za-z_]\w*)\()");
  std::vector<std::size_t> out;
  for (std::sregex_iterator it(text.begin(), text.end(), kCall), end; it != end; ++it) {
    std::size_t at = static_cast<std::size_t>(it->position(0));
    if (at > 0 && (is_ident_char(text[at - 1]) || text[at - 1] == '.')) continue;
    const std::string name = (*it)[1].str();
    if (names.count(name)) out.push_back(at);
  }
  return out;
}

// An expression that cannot change anything: no assignment, increment or call of the shader's
// own functions (built-in functions and constructors compute values only).
bool is_pure(const std::string& expr, const std::set<std::string>& functions) {
  static const std::regex kWrite(R"((\+\+|--|[^=!<>]=[^=]|^=))");
  return !std::regex_search(expr, kWrite) && user_calls(expr, functions).empty();
}

// A copy `T name = value;` as SPIRV-Cross writes glslang's argument temporaries.
struct Copy {
  std::string indent, type, name, value;
};

std::optional<Copy> parse_copy(const std::string& line) {
  static const std::regex kCopy(R"(^( *)(\w[\w ]*) (\w+) = (.+);$)");
  std::smatch m;
  if (!std::regex_match(line, m, kCopy) || m[2].str() == "return") return std::nullopt;
  return Copy{m[1].str(), m[2].str(), m[3].str(), m[4].str()};
}

// The span of the parentheses (or brackets) that hold [begin, end) of `stmt`, and the name of
// the call they belong to ("" for grouping, an `if`, or an index).
struct Enclosing {
  std::size_t begin, open, close;
  std::string callee;
};

std::optional<Enclosing> enclosing(const std::string& stmt, std::size_t begin, std::size_t end) {
  int depth = 0;
  for (std::size_t k = begin; k-- > 0;) {
    if (stmt[k] == ')' || stmt[k] == ']') ++depth;
    if ((stmt[k] == '(' || stmt[k] == '[') && depth-- == 0) {
      int d = 0;
      for (std::size_t c = k; c < stmt.size(); ++c) {
        if (stmt[c] == '(' || stmt[c] == '[') ++d;
        if ((stmt[c] == ')' || stmt[c] == ']') && --d == 0) {
          if (c < end) return std::nullopt;
          std::size_t name = k;
          while (stmt[k] == '(' && name > 0 && is_ident_char(stmt[name - 1])) --name;
          return Enclosing{name, k, c + 1, stmt.substr(name, k - name)};
        }
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

// The call in `stmt` whose parentheses hold the identifier at [at, at + length).
struct Call {
  std::size_t begin = 0, open = 0, close = 0;  // the callee's name, its `(`, just past its `)`
  std::string callee;
  std::vector<std::string> args;
};

std::optional<Call> enclosing_call(const std::string& stmt, std::size_t at, std::size_t length) {
  auto e = enclosing(stmt, at, at + length);
  if (!e || stmt[e->open] != '(' || e->callee.empty()) return std::nullopt;
  return Call{e->begin, e->open, e->close, e->callee,
              split_arguments(stmt.substr(e->open + 1, e->close - e->open - 2))};
}

// The text of `stmt` that may be evaluated before the arguments of the call at [begin, end):
// within each call around it, the arguments to its left; within grouping parentheses, and
// outside the outermost, everything but it (GLSL leaves the order of operands open).
std::string evaluated_before(const std::string& stmt, std::size_t begin, std::size_t end) {
  std::string out;
  while (auto e = enclosing(stmt, begin, end)) {
    bool call = !e->callee.empty() && e->callee != "if" && e->callee != "return";
    out += ' ' + stmt.substr(e->open + 1, begin - e->open - 1);
    if (!call) out += ' ' + stmt.substr(end, e->close - 1 - end);
    begin = e->begin;
    end = e->close;
  }
  return out + ' ' + stmt.substr(0, begin) + ' ' + stmt.substr(end);
}

// A copy moved into its call, with the index of the argument it becomes.
struct CopyArg {
  Copy copy;
  std::size_t pos;
};

// Whether moving the copies of `group` into `call` keeps every value computed in the same order
// (inline_copies_into says why).
bool keeps_order(const std::string& stmt, const Call& call, const std::vector<CopyArg>& group,
                 const std::set<std::string>& names) {
  const std::size_t first = group.back().pos, last = group.front().pos;
  std::vector<bool> in_group(call.args.size(), false);
  for (const CopyArg& a : group) in_group[a.pos] = true;
  bool calls_in_copies = false;
  for (const CopyArg& a : group) calls_in_copies = calls_in_copies || !is_pure(a.copy.value, names);
  if (calls_in_copies) {
    // A copy that calls a shader function ran before the whole statement: it still must, so
    // the call is the statement's first evaluation and the copies its first arguments.
    static const std::regex kPlain(R"(^ *(?:return |if \(|\w[\w ]* \w+ = |\w+ = )?$)");
    const std::string rest = stmt.substr(call.close);
    if (!std::regex_match(stmt.substr(0, call.begin), kPlain) || (rest != ";" && rest != ")") ||
        first != 0) {
      return false;
    }
    for (std::size_t q = 0; q < last; ++q) {
      if (!in_group[q]) return false;
    }
  } else {
    // Nothing evaluated before a rewritten argument calls a shader function.
    std::string before = evaluated_before(stmt, call.begin, call.close);
    for (std::size_t q = 0; q < last; ++q) {
      if (!in_group[q]) before += ' ' + call.args[q];
    }
    if (!user_calls(before, names).empty()) return false;
  }
  return true;
}

// glslang passes every argument through a temporary (SPIR-V passes pointers), which SPIRV-Cross
// writes back as copies before the call: `T param = e;` for an `in` argument, and for an
// `inout` one the same copy with `x = param;` after the call. The copies just before a
// statement that are arguments of one call of a shader function in it, in argument order, of
// exactly the parameter's type (precision included) and read nowhere else, become the
// arguments themselves: `f(e)` (`f(x)` for `inout`). It is exact: GLSL copies an argument in
// (and out) anyway, and evaluates arguments once, left to right, so each value is computed in
// the same order as before. That is why nothing that could change a value (a call of a shader
// function) may be evaluated before a rewritten argument, and why a copy that calls one may
// only move where nothing else of the statement is evaluated before it.
// Returns how many copies it removed before lines[s].
std::size_t inline_copies_into(std::vector<std::string>& lines, std::size_t s,
                               const std::map<std::string, std::vector<std::string>>& fns,
                               const std::set<std::string>& names) {
  static const std::regex kLoop(R"(^ *(for|while|do)\b)");
  static const std::regex kIdent(R"(^\w+$)");
  const std::string stmt = lines[s];
  const std::size_t indent = indent_of(stmt);
  if (indent == std::string::npos || indent == 0 || stmt[indent] == '}' || stmt[indent] == '{' ||
      std::regex_search(stmt, kLoop) || stmt.find("++") != std::string::npos ||
      stmt.find("--") != std::string::npos) {
    return 0;
  }
  // The copies just before it, nearest first, while they fit one call.
  std::vector<CopyArg> group;
  std::optional<Call> call;
  bool has_inout = false;
  for (std::size_t d = s; d-- > 0;) {
    auto copy = parse_copy(lines[d]);
    if (!copy || copy->indent.size() != indent) break;
    std::size_t at = find_word(stmt, copy->name);
    if (at == std::string::npos || count_word(stmt, copy->name) != 1) break;
    auto c = enclosing_call(stmt, at, copy->name.size());
    if (!c || (call && c->open != call->open)) break;
    auto fn = fns.find(c->callee);
    if (fn == fns.end() || fn->second.size() != c->args.size()) break;
    std::size_t pos = 0;
    while (pos < c->args.size() && c->args[pos] != copy->name) ++pos;
    if (pos == c->args.size() || (!group.empty() && pos >= group.back().pos)) break;
    const std::string& param = fn->second[pos];
    const bool inout = param == "inout " + copy->type;
    if (!inout && (param.empty() || param != copy->type)) break;
    // An inout argument: one per call, a variable written back right after, and nothing else
    // in the statement naming it.
    if (inout &&
        (has_inout || !std::regex_match(copy->value, kIdent) || s + 1 >= lines.size() ||
         lines[s + 1] != std::string(indent, ' ') + copy->value + " = " + copy->name + ";" ||
         find_word(stmt, copy->value) != std::string::npos)) {
      break;
    }
    // The temporary is read by this statement (and its write-back) only.
    std::size_t reads = 0;
    for (std::size_t j = d + 1; j < lines.size() && lines[j] != "}" && reads < 3; ++j) {
      reads += count_word(lines[j], copy->name);
    }
    if (reads != (inout ? 2u : 1u)) break;
    // Declarations between it and the statement may not shadow what it reads.
    bool shadowed = false;
    for (const CopyArg& a : group) {
      shadowed = shadowed || find_word(copy->value, a.copy.name) != std::string::npos;
    }
    if (shadowed) break;
    has_inout = has_inout || inout;
    call = c;
    group.push_back({*copy, pos});
  }
  if (group.empty() || !keeps_order(stmt, *call, group, names)) return 0;
  std::vector<std::string> args = call->args;
  for (const CopyArg& a : group) args[a.pos] = a.copy.value;
  std::string joined;
  for (std::size_t k = 0; k < args.size(); ++k) joined += (k ? ", " : "") + args[k];
  lines[s] = stmt.substr(0, call->open + 1) + joined + stmt.substr(call->close - 1);
  if (has_inout) lines.erase(lines.begin() + static_cast<long>(s) + 1);
  lines.erase(lines.begin() + static_cast<long>(s - group.size()),
              lines.begin() + static_cast<long>(s));
  return group.size();
}

void inline_argument_copies(std::vector<std::string>& lines) {
  std::set<std::string> names;  // every function the shader defines
  const auto fns = function_parameters(lines, &names);
  // A statement whose copies moved in is looked at again: its calls' own arguments may be
  // copies of the lines above.
  for (std::size_t s = 1; s < lines.size();) {
    const std::size_t removed = inline_copies_into(lines, s, fns, names);
    if (removed == 0) ++s;
    s -= removed;
  }
}

}  // namespace

std::vector<std::string> split_arguments(const std::string& inner) {
  std::vector<std::string> out;
  int depth = 0;
  std::size_t from = 0;
  for (std::size_t k = 0; k <= inner.size(); ++k) {
    char c = k < inner.size() ? inner[k] : ',';
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(inner.substr(from, k - from)));
      from = k + 1;
    }
  }
  return out;
}

void compact_glsl(std::vector<std::string>& lines) {
  fold_splat_selects(lines);
  merge_zero_declarations(lines);
  inline_argument_copies(lines);
}

}  // namespace sb
