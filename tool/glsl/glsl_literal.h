// GLSL float literals: the shortest text that reads back to the same float32. The baker writes
// the scene's numbers with it, and the emit stage rewrites SPIRV-Cross's literals with it
// (SPIRV-Cross prints every float with 32 significant digits: 0.300000011920928955078125).
#pragma once

#include <string>

namespace sb {

// A float as a GLSL literal that reads back to the same float32 ("1.0", "-0.25", "1e-06").
std::string glsl_float(double v);

// `text` with every unsuffixed decimal float literal (one with a '.' or an exponent) replaced by
// glsl_float of its float32 value. Integers, hex, suffixed literals and digits inside
// identifiers are left as they are; signs are separate tokens in GLSL, so they stay too.
std::string shorten_float_literals(const std::string& text);

// A decimal float literal in its fewest characters, same text value: no trailing zeros in the
// fraction nor leading zeros before it, no '+' or leading zeros in the exponent ("1.0" -> "1.",
// "0.25" -> ".25", "1e-06" -> "1e-6", "1.0e5" -> "1e5", "0.0" -> "0."; GLSL ES 1.00 and GLSL 1.10
// both take `1.` and `.5`). Anything else (integers, hex, suffixed literals) comes back as it is.
std::string tightest_float_literal(const std::string& literal);

}  // namespace sb
