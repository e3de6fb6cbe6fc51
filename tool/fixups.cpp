#include "fixups.h"

#include <regex>
#include <sstream>
#include <vector>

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

// GLSL ES 1.00 (Appendix A) allows only `for (int i = C; i < C; i++)`-shaped loops. After
// unrolling, the trace loop is the only loop left; SPIRV-Cross writes it as `for (;;)` with
// the exit test inside. `for (;;)` -> `for (int sb_loop = 0; sb_loop < N + 1; sb_loop++)` is
// exact when the loop leaves by its own test within N + 1 passes, which the trace loop's
// counter guarantees; `continue` keeps its meaning.
bool canonicalise_loops(std::vector<std::string>& lines, int trace_steps, Diagnostics& diags,
                        const char* target) {
  static const std::regex kCanonical(
      R"(^\s*for \(int (\w+) = -?\d+; \1 (<|<=|>|>=|!=) -?\d+; (\1\+\+|\1--|\+\+\1|--\1)\)\s*$)");
  static const std::regex kForever(R"(^(\s*)for \(;;\)\s*$)");
  static const std::regex kWhile(R"(^\s*(while \(|do\s*$|\} while \())");
  int rewritten = 0;
  bool ok = true;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string& line = lines[i];
    std::smatch m;
    if (std::regex_match(line, m, kForever)) {
      if (rewritten > 0 || trace_steps <= 0) {
        diags.error({}, std::string(target) + ": emitted line " + std::to_string(i + 1) +
                            ": a second unbounded loop that cannot be made canonical");
        ok = false;
      }
      line = m[1].str() + "for (int sb_loop = 0; sb_loop < " + std::to_string(trace_steps + 1) +
             "; sb_loop++)";
      ++rewritten;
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
void precision_fallback(std::vector<std::string>& lines) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] == "precision highp float;") {
      std::vector<std::string> block = {
          "#ifdef GL_FRAGMENT_PRECISION_HIGH", "precision highp float;",
          "precision highp int;",              "#else",
          "precision mediump float;",          "precision mediump int;",
          "#endif"};
      lines.erase(lines.begin() + static_cast<long>(i));
      if (i < lines.size() && lines[i] == "precision highp int;") {
        lines.erase(lines.begin() + static_cast<long>(i));
      }
      lines.insert(lines.begin() + static_cast<long>(i), block.begin(), block.end());
      return;
    }
  }
}

}  // namespace

std::optional<std::string> apply_target_fixups(const std::string& glsl, const FixupContext& ctx,
                                               Diagnostics& diags) {
  const TargetInfo& info = target_info(ctx.target);
  std::string text = glsl;
  bool legacy = ctx.target == Target::Glsl120 || ctx.target == Target::Glsl100es;
  if (legacy && ctx.stage == Stage::Fragment) replace_all(text, "gl_FragData[0]", "gl_FragColor");
  std::vector<std::string> lines = split_lines(text);
  std::erase_if(lines, [](const std::string& l) {
    return l.rfind("#extension GL_ARB_shading_language_420pack", 0) == 0;
  });
  if (info.es && ctx.stage == Stage::Fragment) precision_fallback(lines);
  if (ctx.target == Target::Glsl100es &&
      !canonicalise_loops(lines, ctx.trace_steps, diags, info.name)) {
    return std::nullopt;
  }
  return join_lines(lines);
}

}  // namespace sb
