// Stage helper: size rewrites on the emitted GLSL, after the target fix-ups. Each one is exact
// (the shader computes the same values in the same order) and leaves text it does not
// recognise as it is.
#pragma once

#include <string>
#include <vector>

namespace sb {

// - `T x = T(0.0);` whose first mention, in the same block, is `x = e;` (e not reading x)
//   becomes `T x = e;` there: the zero SPIRV-Cross gives every temporary is never read.
// - `bvecN c = bvecN(s);` used only as `vecN(c.x ? a.x : b.x, c.y ? a.y : b.y, ...)` becomes
//   `(s ? a : b)`: the component-wise select of a splatted condition is the plain select.
void compact_glsl(std::vector<std::string>& lines);

// The top-level, comma-separated parts of `inner` (the text between a call's parentheses),
// trimmed.
std::vector<std::string> split_arguments(const std::string& inner);

}  // namespace sb
