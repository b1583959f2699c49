#pragma once
// Typed, checked reads of scene-file values. Every failure throws one InputError
// "file:line:column: /json/pointer: message" that points at the offending text.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/json_value.h"

namespace specula::scene {

// A value of the file and its JSON pointer.
struct Field {
  const JsonValue* value = nullptr;
  std::string pointer;
};

// The member `key` of the object at `object`, or nullopt; no checks (for values read before).
std::optional<Field> member(const Field& object, std::string_view key);

// An allowed interval for a number; infinite ends mean unbounded.
struct NumberRange {
  double min;
  double max;
  bool min_inclusive = true;
  bool max_inclusive = true;
};
inline constexpr double kUnbounded = 1e300;  // far beyond float range: "no limit" for floats
inline constexpr NumberRange kAnyFinite{-kUnbounded, kUnbounded};
inline constexpr NumberRange kPositive{0.0, kUnbounded, false};
inline constexpr NumberRange kNonNegative{0.0, kUnbounded};
inline constexpr NumberRange kUnitInterval{0.0, 1.0};
// A perspective frustum needs 0 < fov < 180 degrees: tan(fov/2) is infinite at 180.
inline constexpr NumberRange kFieldOfViewDegrees{0.0, 180.0, false, false};

class SceneFields {
 public:
  explicit SceneFields(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const Field& field, const std::string& what) const;
  [[noreturn]] void fail_at(TextPosition position, const std::string& pointer,
                            const std::string& what) const;
  void check(bool ok, const Field& field, const std::string& what) const {
    if (!ok) fail(field, what);
  }

  // Each throws for a wrong JSON type; numbers also for non-finite values, or outside `range`.
  void expect_kind(const Field& field, JsonValue::Kind kind) const;
  float number(const Field& field, const NumberRange& range = kAnyFinite) const;
  int integer(const Field& field, int min, int max) const;
  bool boolean(const Field& field) const;
  const std::string& string(const Field& field) const;
  const std::string& non_empty_string(const Field& field) const;
  // One of `names`, with a suggestion when it is not.
  std::size_t choice(const Field& field, std::span<const std::string_view> names) const;
  std::vector<Field> elements(const Field& field) const;
  glm::vec3 vec3(const Field& field, const NumberRange& range = kAnyFinite) const;
  glm::vec4 vec4(const Field& field, const NumberRange& range = kAnyFinite) const;
  // [x, y, z, w]; must have unit length within kUnitQuaternionTolerance.
  glm::quat quaternion(const Field& field) const;

 private:
  std::vector<float> numbers(const Field& field, std::size_t count, const NumberRange& range) const;

  std::string file_;
};

// The members of one JSON object, checked against the keys that object may have: an unknown key
// throws at construction, with a did-you-mean suggestion.
class ObjectFields {
 public:
  ObjectFields(const SceneFields& fields, const Field& object, std::initializer_list<std::string_view> allowed)
      : ObjectFields(fields, object, std::span<const std::string_view>(allowed.begin(), allowed.size())) {}
  ObjectFields(const SceneFields& fields, const Field& object, std::span<const std::string_view> allowed);

  bool has(std::string_view key) const { return object_.value->find(key) != nullptr; }
  std::optional<Field> get(std::string_view key) const;
  Field required(std::string_view key) const;
  const Field& self() const { return object_; }

 private:
  const SceneFields& fields_;
  Field object_;
  std::vector<std::string_view> allowed_;
};

}  // namespace specula::scene
