#include "pipeline/fixups.h"

#include <regex>
#include <sstream>
#include <vector>

#include "glsl/compact.h"
#include "glsl/glsl_literal.h"

namespace sb {
namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos)) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
}

// `for (int i = 0; i < 3; a = b, i++)`: SPIRV-Cross puts phi copies into the increment,
// which Appendix A forbids. They move to the end of the body, which is exact when the body has
// no `continue` (it would skip them); otherwise the loop is refused.
bool hoist_continue_copies(std::vector<std::string>& lines, std::size_t header,
                           const std::smatch& m, Diagnostics& diags, const char* target) {
  std::string indent = m[1].str();
  std::size_t open = header + 1;
  if (open >= lines.size() || lines[open] != indent + "{") return false;
  std::size_t close = open + 1;
  while (close < lines.size() && lines[close] != indent + "}") {
    if (lines[close].find("continue;") != std::string::npos) {
      diags.error({}, std::string(target) + ": emitted line " + std::to_string(header + 1) +
                          ": loop with continue and phi copies cannot be made canonical");
      return false;
    }
    ++close;
  }
  if (close >= lines.size()) return false;
  std::vector<std::string> copies;
  std::string list = m[5].str();
  std::size_t start = 0;
  for (std::size_t comma = list.find(", ");; comma = list.find(", ", start)) {
    copies.push_back(indent + "    " + list.substr(start, comma - start) + ";");
    if (comma == std::string::npos) break;
    start = comma + 2;
  }
  lines[header] = indent + "for (int " + m[2].str() + " = " + m[3].str() + "; " + m[2].str() +
                  " < " + m[4].str() + "; " + m[2].str() + "++)";
  lines.insert(lines.begin() + static_cast<long>(close), copies.begin(), copies.end());
  return true;
}

// The body of the loop whose header is lines[header]: the lines strictly between its braces
// at the header's indent, or false when it has a `continue` (code put at its end would be
// skipped) or no braces of its own.
bool loop_body(const std::vector<std::string>& lines, std::size_t header, const std::string& indent,
               std::size_t* open, std::size_t* close) {
  *open = header + 1;
  if (*open >= lines.size() || lines[*open] != indent + "{") return false;
  for (*close = *open + 1; *close < lines.size() && lines[*close] != indent + "}"; ++*close) {
    if (lines[*close].find("continue;") != std::string::npos) return false;
  }
  return *close < lines.size();
}

// Two loop shapes SPIRV-Cross writes for loops with more than one loop-carried int (the BVH
// walks' node index beside their step counter), put into the shapes canonicalise_loops takes:
// `for (int i = 0, n = 0; ...)` declares n before the loop; `for (; n < 4; copies, n++)`
// (n declared earlier) becomes `for (;;)` testing n at the top of its body and stepping it at
// the bottom, exact because the body has no `continue`.
bool split_loop_headers(std::vector<std::string>& lines, Diagnostics& diags, const char* target) {
  static const std::regex kExtraInit(
      R"(^(\s*)for \(int (\w+ = -?\d+), ((?:\w+ = -?\d+, )*\w+ = -?\d+); (.*)$)");
  static const std::regex kNoInit(
      R"(^(\s*)for \(; (\w+) (<|<=|>|>=|!=) (-?\d+); ((?:\w+ = \w+, )*)\2\+\+\)\s*$)");
  bool ok = true;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    std::string line = lines[i];
    if (std::regex_match(line, m, kExtraInit)) {
      std::string indent = m[1].str(), extra = m[3].str();
      lines[i] = indent + "for (int " + m[2].str() + "; " + m[4].str();
      lines.insert(lines.begin() + static_cast<long>(i), indent + "int " + extra + ";");
      ++i;
    } else if (std::regex_match(line, m, kNoInit)) {
      std::string indent = m[1].str(), var = m[2].str(), copies = m[5].str();
      std::size_t open, close;
      if (!loop_body(lines, i, indent, &open, &close)) {
        diags.error({}, std::string(target) + ": emitted line " + std::to_string(i + 1) +
                            ": loop without an initialiser cannot be made canonical: " + line);
        ok = false;
        continue;
      }
      std::vector<std::string> tail;
      for (std::size_t c = 0, e; c < copies.size(); c = e + 2) {
        e = copies.find(", ", c);
        tail.push_back(indent + "    " + copies.substr(c, e - c) + ";");
      }
      tail.push_back(indent + "    " + var + "++;");
      lines.insert(lines.begin() + static_cast<long>(close), tail.begin(), tail.end());
      lines.insert(lines.begin() + static_cast<long>(open) + 1,
                   indent + "    if (!(" + var + " " + m[3].str() + " " + m[4].str() + ")) break;");
      lines[i] = indent + "for (;;)";
    }
  }
  return ok;
}

// GLSL ES 1.00 (Appendix A) allows only `for (int i = C; i < C; i++)`-shaped loops. After
// unrolling, the loops left are the master's constant-bound loops (the trace loop, the light
// loop); SPIRV-Cross writes them as `for (;;)` with the exit test inside, because their
// loop-carried values are phis. `for (;;)` -> `for (int sb_loopN = 0; sb_loopN < M + 1;
// sb_loopN++)` is exact when M is at least the loop's own trip count, since the loop still
// leaves by its own test first; `continue` keeps its meaning. M is the largest constant loop
// bound of the baked source.
bool canonicalise_loops(std::vector<std::string>& lines, int max_loop_trips, Diagnostics& diags,
                        const char* target) {
  static const std::regex kCanonical(
      R"(^\s*for \(int (\w+) = -?\d+; \1 (<|<=|>|>=|!=) -?\d+; (\1\+\+|\1--|\+\+\1|--\1)\)\s*$)");
  static const std::regex kForever(R"(^(\s*)for \(;;\)\s*$)");
  static const std::regex kWhile(R"(^\s*(while \(|do\s*$|\} while \())");
  static const std::regex kPhiCopies(
      R"(^(\s*)for \(int (\w+) = (-?\d+); \2 < (-?\d+); ((?:\w+ = \w+, )*\w+ = \w+), \2\+\+\)\s*$)");
  int rewritten = 0;
  bool ok = true;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string& line = lines[i];
    std::smatch m;
    if (std::regex_match(line, m, kForever)) {
      if (max_loop_trips <= 0) {
        diags.error({}, std::string(target) + ": emitted line " + std::to_string(i + 1) +
                            ": an unbounded loop where the source has none");
        ok = false;
      }
      std::string var = "sb_loop" + std::to_string(rewritten);
      line = m[1].str() + "for (int " + var + " = 0; " + var + " < " +
             std::to_string(max_loop_trips + 1) + "; " + var + "++)";
      ++rewritten;
    } else if (std::regex_match(line, m, kPhiCopies)) {
      if (!hoist_continue_copies(lines, i, m, diags, target)) ok = false;
    } else if (line.find("for (") != std::string::npos && !std::regex_match(line, kCanonical)) {
      diags.error({}, std::string(target) + ": emitted line " + std::to_string(i + 1) +
                          ": loop is not in GLSL ES 1.00 canonical form: " + line);
      ok = false;
    } else if (std::regex_search(line, kWhile)) {
      diags.error({}, std::string(target) + ": emitted line " + std::to_string(i + 1) +
                          ": while/do loops are not allowed in GLSL ES 1.00: " + line);
      ok = false;
    }
  }
  return ok;
}

// highp where the host has it; GLSL ES 1.00 and 3.00 fragment shaders need not support it.
void precision_fallback(std::vector<std::string>& lines, bool force_mediump) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] == "precision highp float;") {
      std::vector<std::string> block = {"#ifdef GL_FRAGMENT_PRECISION_HIGH",
                                        "precision highp float;",
                                        "precision highp int;",
                                        "#else",
                                        "precision mediump float;",
                                        "precision mediump int;",
                                        "#endif"};
      if (force_mediump) block = {"precision mediump float;", "precision mediump int;"};
      lines.erase(lines.begin() + static_cast<long>(i));
      if (i < lines.size() && lines[i] == "precision highp int;") {
        lines.erase(lines.begin() + static_cast<long>(i));
      }
      lines.insert(lines.begin() + static_cast<long>(i), block.begin(), block.end());
      return;
    }
  }
}

// `T a[N] = T[](e0, e1, ...);`: GLSL ES 1.00 has no array constructors. The array is declared
// bare and each element assigned in order, which gives it the same values.
void split_array_initialisers(std::vector<std::string>& lines) {
  static const std::regex kInit(R"(^( *)(\w[\w ]*) (\w+)\[(\d+)\] = \w+\[\]\((.*)\);$)");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, kInit)) continue;
    const std::string indent = m[1].str(), name = m[3].str(), inner = m[5].str();
    const std::vector<std::string> elements = split_arguments(inner);
    if (std::to_string(elements.size()) != m[4].str()) continue;
    std::vector<std::string> out = {indent + m[2].str() + " " + name + "[" + m[4].str() + "];"};
    for (std::size_t k = 0; k < elements.size(); ++k) {
      out.push_back(indent + name + "[" + std::to_string(k) + "] = " + elements[k] + ";");
    }
    lines.erase(lines.begin() + static_cast<long>(i));
    lines.insert(lines.begin() + static_cast<long>(i), out.begin(), out.end());
    i += out.size() - 1;
  }
}

}  // namespace

std::optional<std::string> apply_target_fixups(const std::string& glsl, const FixupContext& ctx,
                                               Diagnostics& diags) {
  const TargetInfo& info = target_info(ctx.target);
  // SPIRV-Cross writes 32 significant digits per float; the shortest exact form reads back to
  // the same float32, so the shader computes exactly what it did.
  std::string text = shorten_float_literals(glsl);
  if (info.fragment_output == FragmentOutput::GlFragColor && ctx.stage == Stage::Fragment) {
    replace_all(text, "gl_FragData[0]", "gl_FragColor");
  }
  std::vector<std::string> lines = split_lines(text);
  std::erase_if(lines, [](const std::string& l) {
    return l.rfind("#extension GL_ARB_shading_language_420pack", 0) == 0;
  });
  if (info.precision_block && ctx.stage == Stage::Fragment) {
    precision_fallback(lines, ctx.force_mediump);
  }
  if (!info.constant_arrays) split_array_initialisers(lines);
  if (!info.general_loops && (!split_loop_headers(lines, diags, info.name) ||
                              !canonicalise_loops(lines, ctx.max_loop_trips, diags, info.name))) {
    return std::nullopt;
  }
  compact_glsl(lines);
  return join_lines(lines);
}

}  // namespace sb
