// What the two typed JSON readers share: the runtime's manifest reader (variant_manifest.cpp)
// and the tool's located reader for scene files (tool/core/json_source, tool/scene/scene.cpp).
// The readers themselves stay apart: they report in different conventions ("file: error:
// /pointer: ..." lines against diagnostics at the user's line; "missing required member" against
// "missing required field"; integers named apart or not), and tests assert both.
#ifndef SHADERBAKE_RUNTIME_JSON_TEXT_H_
#define SHADERBAKE_RUNTIME_JSON_TEXT_H_

#include <cstddef>
#include <string>

namespace sbrt {

// A member name as one JSON pointer token (RFC 6901: "~" becomes "~0", "/" becomes "~1").
std::string json_pointer_token(const std::string& key);

struct TextPosition {
  int line = 1, column = 1;  // 1-based
};
// Where byte `offset` (0-based) of `text` is.
TextPosition text_position(const std::string& text, std::size_t offset);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_JSON_TEXT_H_
