// Helpers shared by the golden-file tests: the update switch and a readable diff.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace sb::golden {

// SB_UPDATE_GOLDEN=1 asks a golden test to rewrite its golden (after re-validating it).
inline bool update_requested() {
  const char* v = std::getenv("SB_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

// A unified diff of two texts (LCS on lines), with `context` lines around each change, cut
// after `max_lines` lines of output.
inline std::string unified_diff(const std::string& expected, const std::string& actual,
                                const std::string& expected_name, const std::string& actual_name,
                                int context = 3, int max_lines = 80) {
  const auto a = split_lines(expected), b = split_lines(actual);
  const std::size_t n = a.size(), m = b.size();
  // lcs[i][j]: the LCS length of a[i..] and b[j..].
  std::vector<std::vector<int>> lcs(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = m; j-- > 0;) {
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    }
  }
  struct Op {
    char kind;           // ' ', '-', '+'
    std::size_t ia, ib;  // the line index in a and b before this op
  };
  std::vector<Op> ops;
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      ops.push_back({' ', i++, j++});
    } else if (i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1])) {
      ops.push_back({'-', i++, j});
    } else {
      ops.push_back({'+', i, j++});
    }
  }
  std::string out = "--- " + expected_name + "\n+++ " + actual_name + "\n";
  int printed = 0;
  std::size_t k = 0;
  while (k < ops.size()) {
    if (ops[k].kind == ' ') {
      ++k;
      continue;
    }
    // A hunk: from `context` lines before this change to `context` lines after the last change
    // that is at most 2 * context lines further on.
    std::size_t begin = k >= static_cast<std::size_t>(context) ? k - context : 0;
    std::size_t end = k;
    for (std::size_t q = k; q < ops.size(); ++q) {
      if (ops[q].kind != ' ') end = q;
      if (q - end > static_cast<std::size_t>(2 * context)) break;
    }
    end = std::min(ops.size(), end + context + 1);
    std::size_t a_count = 0, b_count = 0;
    for (std::size_t q = begin; q < end; ++q) {
      a_count += ops[q].kind != '+';
      b_count += ops[q].kind != '-';
    }
    out += "@@ -" + std::to_string(ops[begin].ia + 1) + "," + std::to_string(a_count) + " +" +
           std::to_string(ops[begin].ib + 1) + "," + std::to_string(b_count) + " @@\n";
    for (std::size_t q = begin; q < end; ++q) {
      if (printed++ >= max_lines) return out + "... (diff cut)\n";
      const std::string& text = ops[q].kind == '+' ? b[ops[q].ib] : a[ops[q].ia];
      out += ops[q].kind + text + "\n";
    }
    k = end;
  }
  return out;
}

inline std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace sb::golden
