// Stage: target fix-ups on the emitted GLSL, for what SPIRV-Cross leaves outside a target's
// rules; then the exact size rewrites (shortest float literals, compact.h). Each target rewrite
// is checked: text it does not recognise is an error, never passed on.
#pragma once

#include <optional>
#include <string>

#include "core/diagnostics.h"
#include "pipeline/target.h"

namespace sb {

struct FixupContext {
  Target target = Target::Glsl330;
  Stage stage = Stage::Fragment;
  // The largest trip count of a loop the master keeps as a loop (trace loop, light loop).
  int max_loop_trips = 0;
  // ES fragment precision: highp where GL_FRAGMENT_PRECISION_HIGH says the host has it
  // (mediump otherwise), or mediump always (to measure what a mediump-only host shows).
  bool force_mediump = false;
};

std::optional<std::string> apply_target_fixups(const std::string& glsl, const FixupContext& ctx,
                                               Diagnostics& diags);

}  // namespace sb
