// The one way the tool touches files, on the runtime's reader and writer (the lowest layer both
// use). Outputs are written whole or not at all: to a temporary file beside the target, then
// renamed over it, so an error never leaves a half-written output behind; an existing target
// that is not a regular file (a directory, a device, a fifo) is refused, never replaced
// (runtime/file_output). Inputs are read from regular files only, up to a size cap, so that
// `--scene /dev/zero` is an error rather than a read until memory runs out (runtime/file_input).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/limits.h"
#include "runtime/file_input.h"
#include "runtime/file_output.h"

namespace sb {

// Whether `path` may be written as an output file: absent or a regular file, in a folder that
// exists (or, with `folder_created`, that check_output_dir accepts because the command creates
// it). Commands check every output before writing any, so a refusal leaves nothing behind.
bool check_output_file(const std::filesystem::path& path, std::string* error,
                       bool folder_created = false);
// Whether `dir` is a directory or can be created as one (its nearest existing ancestor is).
bool check_output_dir(const std::filesystem::path& dir, std::string* error);
bool make_output_dir(const std::filesystem::path& dir, std::string* error);

// Whether a command's outputs are apart from its inputs and from each other, compared by the
// identity of the file (device and inode, symlinks followed; for a file not there yet, the
// identity of its nearest existing folder and the rest of the path), not by spelling: `-o S`
// for an input ./S, a hard link, a symlink or "dir/../S" are all caught. Commands call it with
// every file they read and every file they will write, before writing any. On a clash returns
// false with *error "output X is also input Y" or "outputs X and Y are the same file".
bool check_outputs_apart(const std::vector<std::filesystem::path>& inputs,
                         const std::vector<std::filesystem::path>& outputs, std::string* error);

using sbrt::write_file_atomic;
std::optional<std::string> read_file(const std::filesystem::path& path, std::string* error,
                                     std::uintmax_t max_bytes = kMaxInputBytes);

}  // namespace sb
