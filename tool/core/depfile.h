// Make-style depfiles ("target: dep dep ..."), escaped as `gcc -MD` writes them, so that Make
// and Ninja read back the paths that were written: a space or tab becomes "\ " (with the
// backslashes before it doubled), '#' becomes "\#", '$' becomes "$$"; other backslashes stay.
// A newline cannot be escaped in either tool's syntax, so a path holding one is refused.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sb {

// One path as it goes into a depfile; nullopt when it holds a newline (or carriage return).
std::optional<std::string> depfile_escape(const std::string& path);

// "target: \\\n  dep1 \\\n  dep2\n"; nullopt with *error naming the path that cannot be written.
std::optional<std::string> depfile_text(const std::string& target,
                                        const std::vector<std::string>& deps, std::string* error);

}  // namespace sb
