// What every command does with its diagnostics: collect them while it runs, print them to
// stderr once, and turn them into the exit code. The core collects; only the CLI prints.
#pragma once

#include <string>

#include "core/diagnostics.h"

namespace sb {

class CommandContext {
 public:
  Diagnostics diags;

  // Prints the diagnostics; the exit code: 1 when one of them is an error, else 0.
  int report() const;
  // Adds message as an error (nothing when empty: the diagnostics already say why), prints the
  // diagnostics and returns the exit code 1.
  int fail(const std::string& message);
};

}  // namespace sb
