#include "scene/scene_file_fields.h"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "scene/scene_file_suggest.h"

namespace specula::scene {

namespace {

// Hand-written quaternions carry 4 to 6 significant digits; 1e-3 accepts those and still catches
// a forgotten component or a non-rotation.
constexpr double kUnitQuaternionTolerance = 1e-3;

std::string describe_range(const NumberRange& r) {
  if (r.max >= kUnbounded) return fmt::format("must be {} {}", r.min_inclusive ? ">=" : ">", r.min);
  if (r.min <= -kUnbounded) return fmt::format("must be {} {}", r.max_inclusive ? "<=" : "<", r.max);
  return fmt::format("must be in {}{}, {}{}", r.min_inclusive ? '[' : '(', r.min, r.max,
                     r.max_inclusive ? ']' : ')');
}

bool in_range(double v, const NumberRange& r) {
  const bool above_min = r.min_inclusive ? v >= r.min : v > r.min;
  const bool below_max = r.max_inclusive ? v <= r.max : v < r.max;
  return above_min && below_max;
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (const auto name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace

void SceneFields::fail(const Field& field, const std::string& what) const {
  fail_at(field.value->position, field.pointer, what);
}

void SceneFields::fail_at(TextPosition position, const std::string& pointer, const std::string& what) const {
  throw InputError(fmt::format("{}:{}:{}", file_, position.line, position.column),
                   fmt::format("{}: {}", pointer.empty() ? "/" : pointer, what));
}

void SceneFields::expect_kind(const Field& field, JsonValue::Kind kind) const {
  if (field.value->kind != kind)
    fail(field, fmt::format("expected {}, got {}", describe(kind), describe(field.value->kind)));
}

float SceneFields::number(const Field& field, const NumberRange& range) const {
  expect_kind(field, JsonValue::Kind::Number);
  const double v = field.value->number;
  const float f = static_cast<float>(v);
  if (!std::isfinite(f)) fail(field, "must be a finite number that fits a 32-bit float");
  if (!in_range(v, range)) fail(field, fmt::format("{}, got {}", describe_range(range), v));
  return f;
}

int SceneFields::integer(const Field& field, int min, int max) const {
  expect_kind(field, JsonValue::Kind::Number);
  const double v = field.value->number;
  if (!std::isfinite(v) || std::floor(v) != v) fail(field, fmt::format("expected an integer, got {}", v));
  if (v < min || v > max) fail(field, fmt::format("must be in {}..{}, got {}", min, max, v));
  return static_cast<int>(v);
}

bool SceneFields::boolean(const Field& field) const {
  expect_kind(field, JsonValue::Kind::Bool);
  return field.value->boolean;
}

const std::string& SceneFields::string(const Field& field) const {
  expect_kind(field, JsonValue::Kind::String);
  return field.value->string;
}

const std::string& SceneFields::non_empty_string(const Field& field) const {
  const std::string& s = string(field);
  check(!s.empty(), field, "must not be empty");
  return s;
}

std::size_t SceneFields::choice(const Field& field, std::span<const std::string_view> names) const {
  const std::string& s = string(field);
  std::size_t index = 0;
  for (const auto name : names) {
    if (name == s) return index;
    ++index;
  }
  fail(field, fmt::format("unknown value \"{}\"{} (one of: {})", s, did_you_mean(s, names), join(names)));
}

std::vector<Field> SceneFields::elements(const Field& field) const {
  expect_kind(field, JsonValue::Kind::Array);
  std::vector<Field> out;
  out.reserve(field.value->elements.size());
  for (std::size_t i = 0; i < field.value->elements.size(); ++i)
    out.push_back({&field.value->elements[i], json_pointer_child(field.pointer, i)});
  return out;
}

std::vector<float> SceneFields::numbers(const Field& field, std::size_t count, const NumberRange& range) const {
  const auto items = elements(field);
  if (items.size() != count)
    fail(field, fmt::format("expected an array of {} numbers, got {} elements", count, items.size()));
  std::vector<float> out;
  for (const auto& item : items) out.push_back(number(item, range));
  return out;
}

glm::vec3 SceneFields::vec3(const Field& field, const NumberRange& range) const {
  const auto v = numbers(field, 3, range);
  return {v[0], v[1], v[2]};
}

glm::vec4 SceneFields::vec4(const Field& field, const NumberRange& range) const {
  const auto v = numbers(field, 4, range);
  return {v[0], v[1], v[2], v[3]};
}

glm::quat SceneFields::quaternion(const Field& field) const {
  const auto v = numbers(field, 4, kAnyFinite);
  const glm::quat q(v[3], v[0], v[1], v[2]);  // file order x, y, z, w (glTF); glm's is w, x, y, z
  const double length = std::sqrt(double{q.w} * q.w + double{q.x} * q.x + double{q.y} * q.y + double{q.z} * q.z);
  if (std::abs(length - 1.0) > kUnitQuaternionTolerance)
    fail(field, fmt::format("a rotation quaternion [x, y, z, w] must have unit length, got length {:.6g}", length));
  return q;
}

std::optional<Field> member(const Field& object, std::string_view key) {
  const JsonValue* v = object.value->find(key);
  if (v == nullptr) return std::nullopt;
  return Field{v, json_pointer_child(object.pointer, key)};
}

ObjectFields::ObjectFields(const SceneFields& fields, const Field& object, std::span<const std::string_view> allowed)
    : fields_(fields), object_(object), allowed_(allowed.begin(), allowed.end()) {
  fields.expect_kind(object, JsonValue::Kind::Object);
  for (const auto& entry : object.value->members) {
    bool known = false;
    for (const auto key : allowed_) known = known || key == entry.key;
    if (known) continue;
    const std::string suggestion = did_you_mean(entry.key, allowed_);
    fields.fail_at(entry.key_position, json_pointer_child(object.pointer, entry.key),
                   fmt::format("unknown key \"{}\"{}", entry.key,
                               suggestion.empty() ? fmt::format(" (allowed: {})", join(allowed_)) : suggestion));
  }
}

std::optional<Field> ObjectFields::get(std::string_view key) const {
  assert(std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end());
  return member(object_, key);
}

Field ObjectFields::required(std::string_view key) const {
  auto field = get(key);
  if (!field) fields_.fail(object_, fmt::format("missing required key \"{}\"", key));
  return *field;
}

}  // namespace specula::scene
