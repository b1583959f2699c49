#pragma once
// The reader of scene-file JSON that keeps every value's position (the tree is json_value.h):
// RFC 8259, plus a nesting limit and a duplicate-key check.
#include <string>
#include <string_view>

#include "scene/json_value.h"

namespace specula::scene {

// Parses `text`; malformed JSON throws InputError("file:line:column", "<JSON pointer of the
// enclosing value>: malformed JSON: <what>").
JsonValue parse_json_with_positions(std::string_view text, const std::string& file);

}  // namespace specula::scene
