// The field record's format (schema/field-record.schema.json) checked in C++: what
// `report --field` reads and `serve --collect` accepts. The checks are the schema's, one for
// one: required members, types, enums, ranges, string lengths, name patterns; members the
// schema does not name are refused too, so nothing unchecked is ever stored.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace sb {

// Largest record accepted, in bytes (a record of 256 variants with logs fits).
inline constexpr std::size_t kMaxFieldRecordBytes = 1 << 20;

// True when `record` is a valid field record; else false with *error "/json/pointer: why".
bool check_field_record(const nlohmann::json& record, std::string* error);

}  // namespace sb

namespace sb {

// The text of a record, parsed within limits (at most kMaxFieldRecordBytes, runtime/json_text's
// nesting and value limits, no duplicate members) and checked; nullopt with *error otherwise.
std::optional<nlohmann::json> parse_field_record(const std::string& text, std::string* error);

}  // namespace sb
