#pragma once
// Typed access to glTF JSON properties with the JSON pointer of each value, for the structural
// checks (gltf_json_check.cpp, gltf_resources_check.cpp). Each accessor throws InputError naming the
// file and pointer when a present value has the wrong type; absent optional values give nullopt.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace specula::scene::detail {

class JsonFields {
 public:
  JsonFields(std::string file, const nlohmann::json& document) : file_(std::move(file)), document_(document) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;

  const nlohmann::json& document() const { return document_; }
  // Number of elements of a top-level array such as "accessors" (0 when absent).
  std::size_t count_of(const char* array_name) const;

  static const nlohmann::json* find(const nlohmann::json& object, const char* key);

  void expect_object(const nlohmann::json& value, const std::string& pointer) const;
  // The array at object[key], checked to hold only objects; nullptr when absent.
  const nlohmann::json* object_array(const nlohmann::json& object, const char* key, const std::string& pointer) const;
  const nlohmann::json* object_member(const nlohmann::json& object, const char* key, const std::string& pointer) const;

  std::optional<std::string> string_member(const nlohmann::json& object, const char* key, const std::string& pointer) const;
  std::optional<double> number_member(const nlohmann::json& object, const char* key, const std::string& pointer) const;
  std::optional<bool> bool_member(const nlohmann::json& object, const char* key, const std::string& pointer) const;
  // A non-negative integer such as byteOffset or count.
  std::optional<std::uint64_t> uint_member(const nlohmann::json& object, const char* key, const std::string& pointer) const;
  // An array of exactly `length` numbers (length 0: any length).
  void number_array_member(const nlohmann::json& object, const char* key, const std::string& pointer, std::size_t length) const;

  // An index into the top-level array `target` (e.g. "accessors"): must be a non-negative integer
  // (INVALID_INDEX) below that array's size (UNRESOLVED_REFERENCE).
  std::optional<std::uint64_t> index_value(const nlohmann::json& value, const std::string& pointer, const char* target) const;
  std::optional<std::uint64_t> index_member(const nlohmann::json& object, const char* key, const std::string& pointer, const char* target) const;

  template <class T>
  T required(std::optional<T> value, const std::string& pointer) const {
    if (!value) fail(pointer, "required property is missing");
    return *value;
  }

 private:
  std::string file_;
  const nlohmann::json& document_;
};

// "/meshes/0" + "primitives" -> "/meshes/0/primitives"
inline std::string child(const std::string& pointer, const std::string& key) { return pointer + "/" + key; }
inline std::string child(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

}  // namespace specula::scene::detail
