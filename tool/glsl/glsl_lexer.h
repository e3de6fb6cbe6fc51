// Stage helper: GLSL text as tokens, and the names GLSL itself owns. The minifier (minify.h)
// reads the emitted shaders through it; the word tables are the union over every target
// (GLSL 1.10-4.60, GLSL ES 1.00-3.20), so a name that is free here is free on all of them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostics.h"

namespace sb {

enum class GlslTokenKind {
  Identifier,  // keywords and type names included: [A-Za-z_][A-Za-z0-9_]*
  Number,      // 1, 0x1F, 7u, 1.5, .5, 1e-06, 2.0lf
  Punct,       // operators and punctuation, longest match: <<=, ++, {, ...
  Directive,   // a whole preprocessor line from its '#' (continuations joined), trimmed
};

struct GlslToken {
  GlslTokenKind kind = GlslTokenKind::Punct;
  std::string text;
  int line = 0;  // 1-based, where the token starts
  int column = 0;
};

// Comments and whitespace are dropped. A character GLSL has no token for, or a comment left
// open, is an error at its line and column (`file` names the text in the message).
bool lex_glsl(const std::string& text, const std::string& file, std::vector<GlslToken>* out,
              Diagnostics& diags);

// Keywords and words reserved for future use, in any GLSL or GLSL ES version.
bool is_glsl_reserved_word(std::string_view word);
// Type names built into the language (void, float, vec3, mat4x3, sampler2D, image2D, ...).
bool is_glsl_builtin_type(std::string_view word);
// Built-in functions (and extension functions such as texture2DLodEXT) in any version.
bool is_glsl_builtin_function(std::string_view word);
// What a shader may not declare: reserved words, built-in types and functions, names starting
// with "gl_" (or WebGL's "webgl_" and "_webgl_") and names containing "__".
bool is_glsl_owned_name(std::string_view word);

}  // namespace sb
