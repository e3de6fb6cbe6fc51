// Stage (optional, `--minify`): the fixed-up GLSL of one shader in fewer bytes, for the web.
// Runs between the fix-ups and the validation, so the minified text is what glslang and Mesa
// check. Works on tokens (glsl_lexer.h), never on the text's layout:
// - comments and every space or line break that no token needs are dropped; preprocessor lines
//   (#version, #extension, #define, #ifdef ...) and `precision` statements keep a line each,
//   as written; a statement boundary past column kMinifiedLineBreak starts a new line, so that
//   a driver's "line N" still points at a few statements;
// - float literals lose redundant characters ("1.0" -> "1.", "0.5" -> ".5");
// - names the shader declares itself (SPIRV-Cross's `_123` temporaries, locals, functions,
//   constants, structs and their fields) get short names, most used first. Never renamed:
//   anything declared with a storage qualifier at global scope (uniform, in, out, varying,
//   attribute, buffer, shared: the names the other stage and the runtime match) and the structs
//   they use, `main`, names a preprocessor line mentions, built-ins, and names GLSL owns
//   (is_glsl_owned_name). A new name is never one GLSL owns on any target and never one the
//   shader still uses, so declarations, scopes and shadowing stay exactly as they were.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "core/diagnostics.h"

namespace sb {

inline constexpr int kMinifiedLineBreak = 500;

struct MinifiedGlsl {
  std::string text;
  std::map<std::string, std::string> renamed;  // old name -> new name
};

// `file` names the shader in diagnostics ("lite-glsl330.frag"); a character the lexer does not
// know is an error at its line and column of the input.
std::optional<MinifiedGlsl> minify_glsl(const std::string& glsl, const std::string& file,
                                        Diagnostics& diags);

}  // namespace sb
