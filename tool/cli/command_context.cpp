#include "cli/command_context.h"

#include <iostream>

namespace sb {

int CommandContext::report() const {
  std::cerr << format_diagnostics(diags);
  return diags.has_errors() ? 1 : 0;
}

int CommandContext::fail(const std::string& message) {
  if (!message.empty()) diags.error({}, message);
  std::cerr << format_diagnostics(diags);
  return 1;
}

}  // namespace sb
