// What the two typed JSON readers share: the runtime's manifest reader (variant_manifest.cpp)
// and the tool's located reader for scene files (tool/core/json_source, tool/scene/scene.cpp),
// among them the one JSON parser both use, which knows where each value was written.
// The readers themselves stay apart: they report in different conventions ("file: error:
// /pointer: ..." lines against diagnostics at the user's line; "missing required member" against
// "missing required field"; integers named apart or not), and tests assert both.
#ifndef SHADERBAKE_RUNTIME_JSON_TEXT_H_
#define SHADERBAKE_RUNTIME_JSON_TEXT_H_

#include <cstddef>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "runtime/limits.h"

namespace sbrt {

// A member name as one JSON pointer token (RFC 6901: "~" becomes "~0", "/" becomes "~1").
std::string json_pointer_token(const std::string& key);

struct TextPosition {
  int line = 1, column = 1;  // 1-based
};
// Where byte `offset` (0-based) of `text` is.
TextPosition text_position(const std::string& text, std::size_t offset);

// A parsed document and where its values start (nlohmann::json keeps no positions).
struct LocatedJson {
  nlohmann::json root;
  std::map<std::string, TextPosition> positions;  // JSON pointer ("/objects/3/radius") -> value
};
struct JsonSyntaxError {
  std::size_t offset = 0;  // 0-based byte
  std::string message;     // "syntax error: ...", "nesting deeper than the limit of N ...", ...
};
// Which pointers to keep positions for; an empty filter keeps all.
using JsonPointerFilter = std::function<bool(const std::string& pointer)>;

// How large a document parse_located_json accepts.
struct JsonLimits {
  int depth = kMaxJsonDepth;                         // arrays and objects inside one another
  std::size_t values = kMaxJsonValues;               // values of any kind, containers included
  std::size_t pointer_bytes = kMaxJsonPointerBytes;  // a value's JSON pointer
};

// Parses JSON (RFC 8259) and records where each value starts as it reads it, so that every
// error position comes from the parse, never from a text search. Stricter than nlohmann::json:
// a duplicate member name is an error, strings must be valid UTF-8, and `limits` bound the
// nesting, the number of values and the length of a value's pointer. On failure returns nullopt and
// sets *error.
std::optional<LocatedJson> parse_located_json(const std::string& text, const JsonLimits& limits,
                                              JsonSyntaxError* error,
                                              const JsonPointerFilter& record = {});

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_JSON_TEXT_H_
