// One diagnostic type for the whole tool: the core collects, the CLI prints.
#pragma once

#include <string>
#include <vector>

namespace sb {

enum class Severity { Error, Warning, Note };

struct SourceLoc {
  std::string file;  // empty: no location
  int line = 0;      // 1-based; 0: whole file
  int column = 0;    // 1-based; 0: whole line
};

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;
};

class Diagnostics {
 public:
  void error(SourceLoc loc, std::string message);
  void warning(SourceLoc loc, std::string message);
  void note(SourceLoc loc, std::string message);
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void append(const Diagnostics& other);

  bool has_errors() const;
  const std::vector<Diagnostic>& all() const { return items_; }

 private:
  std::vector<Diagnostic> items_;
};

// GCC style: "file:line:col: error: message".
std::string format_diagnostic(const Diagnostic& d);
std::string format_diagnostics(const Diagnostics& d);

}  // namespace sb
