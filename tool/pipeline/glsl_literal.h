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

}  // namespace sb
