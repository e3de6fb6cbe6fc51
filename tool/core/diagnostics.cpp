#include "core/diagnostics.h"

#include "core/limits.h"

namespace sb {

void Diagnostics::error(SourceLoc loc, std::string message) {
  items_.push_back({Severity::Error, std::move(loc), std::move(message)});
}

void Diagnostics::warning(SourceLoc loc, std::string message) {
  items_.push_back({Severity::Warning, std::move(loc), std::move(message)});
}

void Diagnostics::note(SourceLoc loc, std::string message) {
  items_.push_back({Severity::Note, std::move(loc), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::has_errors() const {
  for (const auto& d : items_) {
    if (d.severity == Severity::Error) return true;
  }
  return false;
}

std::string format_diagnostic(const Diagnostic& d) {
  std::string out;
  if (!d.loc.file.empty()) {
    out += d.loc.file;
    if (d.loc.line > 0) out += ":" + std::to_string(d.loc.line);
    if (d.loc.line > 0 && d.loc.column > 0) out += ":" + std::to_string(d.loc.column);
    out += ": ";
  }
  switch (d.severity) {
    case Severity::Error:
      out += "error: ";
      break;
    case Severity::Warning:
      out += "warning: ";
      break;
    case Severity::Note:
      out += "note: ";
      break;
  }
  return out + d.message;
}

std::string format_diagnostics(const Diagnostics& d) {
  std::string out;
  std::size_t printed = 0, errors_left = 0;
  for (const auto& item : d.all()) {
    if (printed < kMaxErrorsReported) {
      out += format_diagnostic(item) + "\n";
      ++printed;
    } else if (item.severity == Severity::Error) {
      ++errors_left;
    }
  }
  if (printed < d.all().size()) {
    out += "note: " + std::to_string(d.all().size() - printed) + " more diagnostics (" +
           std::to_string(errors_left) + " errors) not shown: the limit is " +
           std::to_string(kMaxErrorsReported) + "\n";
  }
  return out;
}

}  // namespace sb
