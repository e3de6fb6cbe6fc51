#include "core/depfile.h"

namespace sb {

std::optional<std::string> depfile_escape(const std::string& path) {
  std::string out;
  out.reserve(path.size());
  std::size_t backslashes = 0;  // the run of backslashes just before this character
  for (char c : path) {
    switch (c) {
      case '\n':
      case '\r':
        return std::nullopt;
      case ' ':
      case '\t':
        // GNU make reads 2N+1 backslashes before a space as N backslashes and a space.
        out.append(backslashes, '\\');
        out += '\\';
        break;
      case '#':
        out += '\\';
        break;
      case '$':
        out += '$';
        break;
      default:
        break;
    }
    out += c;
    backslashes = c == '\\' ? backslashes + 1 : 0;
  }
  return out;
}

std::optional<std::string> depfile_text(const std::string& target,
                                        const std::vector<std::string>& deps, std::string* error) {
  auto line = depfile_escape(target);
  if (!line) {
    *error = "cannot write a depfile naming \"" + target + "\": a newline cannot be escaped";
    return std::nullopt;
  }
  std::string text = *line + ":";
  for (const auto& d : deps) {
    auto escaped = depfile_escape(d);
    if (!escaped) {
      *error = "cannot write a depfile naming \"" + d + "\": a newline cannot be escaped";
      return std::nullopt;
    }
    text += " \\\n  " + *escaped;
  }
  return text + "\n";
}

}  // namespace sb
