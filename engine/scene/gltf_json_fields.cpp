#include "scene/gltf_json_fields.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"

namespace specula::scene::detail {
namespace {

// A short rendering of an offending value for messages; long values are cut so the message stays
// one readable line.
constexpr std::size_t kMaxQuotedValueLength = 40;

std::string quote(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > kMaxQuotedValueLength) text = text.substr(0, kMaxQuotedValueLength) + "...";
  return text;
}

}  // namespace

void JsonFields::fail(const std::string& pointer, const std::string& what) const {
  throw InputError(file_ + ": " + (pointer.empty() ? std::string("/") : pointer), what);
}

std::size_t JsonFields::count_of(const char* array_name) const {
  const auto* array = find(document_, array_name);
  return array && array->is_array() ? array->size() : 0;
}

const nlohmann::json* JsonFields::find(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

void JsonFields::expect_object(const nlohmann::json& value, const std::string& pointer) const {
  if (!value.is_object()) fail(pointer, fmt::format("type mismatch: {} is not an object", quote(value)));
}

const nlohmann::json* JsonFields::object_array(const nlohmann::json& object, const char* key, const std::string& pointer) const {
  const auto* value = find(object, key);
  if (!value) return nullptr;
  if (!value->is_array()) fail(pointer, fmt::format("type mismatch: {} is not an array", quote(*value)));
  for (std::size_t i = 0; i < value->size(); ++i) expect_object((*value)[i], child(pointer, i));
  return value;
}

const nlohmann::json* JsonFields::object_member(const nlohmann::json& object, const char* key, const std::string& pointer) const {
  const auto* value = find(object, key);
  if (value) expect_object(*value, pointer);
  return value;
}

std::optional<std::string> JsonFields::string_member(const nlohmann::json& object, const char* key, const std::string& pointer) const {
  const auto* value = find(object, key);
  if (!value) return std::nullopt;
  if (!value->is_string()) fail(pointer, fmt::format("type mismatch: {} is not a string", quote(*value)));
  return value->get<std::string>();
}

std::optional<double> JsonFields::number_member(const nlohmann::json& object, const char* key, const std::string& pointer) const {
  const auto* value = find(object, key);
  if (!value) return std::nullopt;
  if (!value->is_number()) fail(pointer, fmt::format("type mismatch: {} is not a number", quote(*value)));
  return value->get<double>();
}

std::optional<bool> JsonFields::bool_member(const nlohmann::json& object, const char* key, const std::string& pointer) const {
  const auto* value = find(object, key);
  if (!value) return std::nullopt;
  if (!value->is_boolean()) fail(pointer, fmt::format("type mismatch: {} is not a boolean", quote(*value)));
  return value->get<bool>();
}

std::optional<std::uint64_t> JsonFields::uint_member(const nlohmann::json& object, const char* key, const std::string& pointer) const {
  const auto* value = find(object, key);
  if (!value) return std::nullopt;
  if (!value->is_number()) fail(pointer, fmt::format("type mismatch: {} is not an integer", quote(*value)));
  if (value->is_number_unsigned()) return value->get<std::uint64_t>();
  if (value->is_number_integer()) {
    if (value->get<std::int64_t>() < 0) fail(pointer, fmt::format("{} is negative", quote(*value)));
    return std::uint64_t(value->get<std::int64_t>());
  }
  const double number = value->get<double>();
  // 2^53: beyond it doubles are not exact integers, and no glTF size or count gets near it.
  constexpr double kMaxExactInteger = 9007199254740992.0;
  if (number < 0 || number > kMaxExactInteger || std::floor(number) != number)
    fail(pointer, fmt::format("{} is not a non-negative integer", quote(*value)));
  return std::uint64_t(number);
}

void JsonFields::number_array_member(const nlohmann::json& object, const char* key, const std::string& pointer, std::size_t length) const {
  const auto* value = find(object, key);
  if (!value) return;
  if (!value->is_array()) fail(pointer, fmt::format("type mismatch: {} is not an array", quote(*value)));
  if (length != 0 && value->size() != length) fail(pointer, fmt::format("array has {} elements, expected {}", value->size(), length));
  for (std::size_t i = 0; i < value->size(); ++i)
    if (!(*value)[i].is_number()) fail(child(pointer, i), fmt::format("type mismatch: {} is not a number", quote((*value)[i])));
}

std::optional<std::uint64_t> JsonFields::index_value(const nlohmann::json& value, const std::string& pointer, const char* target) const {
  if (!value.is_number()) fail(pointer, fmt::format("type mismatch: {} is not an integer index", quote(value)));
  const bool non_negative_integer = value.is_number_unsigned() || (value.is_number_integer() && value.get<std::int64_t>() >= 0) ||
                                    (value.is_number_float() && value.get<double>() >= 0 && std::floor(value.get<double>()) == value.get<double>());
  if (!non_negative_integer) fail(pointer, fmt::format("invalid index {}: must be a non-negative integer", quote(value)));
  const double as_double = value.get<double>();
  const std::size_t size = count_of(target);
  if (as_double >= double(size)) fail(pointer, fmt::format("unresolved reference {}: the file has {} {}", quote(value), size, target));
  return value.get<std::uint64_t>();
}

std::optional<std::uint64_t> JsonFields::index_member(const nlohmann::json& object, const char* key, const std::string& pointer, const char* target) const {
  const auto* value = find(object, key);
  if (!value) return std::nullopt;
  return index_value(*value, pointer, target);
}

}  // namespace specula::scene::detail
