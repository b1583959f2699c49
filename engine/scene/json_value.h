#pragma once
// A JSON document tree in which every value and object key remembers its line and column, so that
// scene-file errors can point at the offending text (nlohmann::json keeps no positions); read by
// parse_json_with_positions (json_parser.h). Also JSON pointers for the messages.
#include <string>
#include <string_view>
#include <vector>

namespace specula::scene {

// 1-based; the column counts Unicode code points (UTF-8 continuation bytes are not counted) and a
// tab as one column.
struct TextPosition {
  int line = 1;
  int column = 1;
};

struct JsonMember;

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Kind kind = Kind::Null;
  TextPosition position;            // of the value's first character
  bool boolean = false;             // Kind::Bool
  double number = 0.0;              // Kind::Number; ±inf when the literal overflows a double
  std::string string;               // Kind::String, unescaped UTF-8
  std::vector<JsonValue> elements;  // Kind::Array
  std::vector<JsonMember> members;  // Kind::Object, in file order, keys unique

  // The member named `key` of an object, or nullptr.
  const JsonValue* find(std::string_view key) const;
};

struct JsonMember {
  std::string key;
  TextPosition key_position;
  JsonValue value;
};

// "null", "a boolean", "a number", "a string", "an array", "an object".
std::string_view describe(JsonValue::Kind kind);

// `parent` + "/" + key with RFC 6901 escaping ("~" → "~0", "/" → "~1").
std::string json_pointer_child(const std::string& parent, std::string_view key);
std::string json_pointer_child(const std::string& parent, std::size_t index);

}  // namespace specula::scene
