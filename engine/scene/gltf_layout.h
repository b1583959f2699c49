#pragma once
// glTF binary layout facts (glTF 2.0 sections 3.6.2 and 5.1): component types, element shapes and
// the byte size of an element, including the column padding of small matrices.
#include <cstdint>
#include <optional>
#include <string_view>

namespace specula::scene::detail {

// componentType values (the OpenGL enums glTF reuses).
inline constexpr std::uint64_t kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123,
                               kUnsignedInt = 5125, kFloat = 5126;

// 0 for an invalid componentType.
inline std::uint64_t component_size_of(std::uint64_t component_type) {
  switch (component_type) {
    case kByte: case kUnsignedByte: return 1;
    case kShort: case kUnsignedShort: return 2;
    case kUnsignedInt: case kFloat: return 4;
    default: return 0;
  }
}

inline bool is_index_component_type(std::uint64_t component_type) {
  return component_type == kUnsignedByte || component_type == kUnsignedShort || component_type == kUnsignedInt;
}

struct ElementShape {
  std::uint64_t rows = 1;
  std::uint64_t columns = 1;  // > 1 only for MATn
  std::uint64_t components() const { return rows * columns; }
  // Matrix columns start on 4-byte boundaries (section 3.6.2.4), so MAT2 of bytes takes 8 bytes.
  std::uint64_t byte_size(std::uint64_t component_size) const {
    if (columns == 1) return rows * component_size;
    const std::uint64_t column_bytes = (rows * component_size + 3) / 4 * 4;
    return column_bytes * columns;
  }
};

inline std::optional<ElementShape> element_shape_of(std::string_view type) {
  if (type == "SCALAR") return ElementShape{1, 1};
  if (type == "VEC2") return ElementShape{2, 1};
  if (type == "VEC3") return ElementShape{3, 1};
  if (type == "VEC4") return ElementShape{4, 1};
  if (type == "MAT2") return ElementShape{2, 2};
  if (type == "MAT3") return ElementShape{3, 3};
  if (type == "MAT4") return ElementShape{4, 4};
  return std::nullopt;
}

// Sampler enums (section 5.26): filters NEAREST 9728, LINEAR 9729 and the four mipmap modes
// 9984..9987; wraps CLAMP_TO_EDGE 33071, MIRRORED_REPEAT 33648, REPEAT 10497.
inline constexpr std::uint64_t kNearest = 9728, kLinear = 9729, kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985,
                               kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
inline constexpr std::uint64_t kClampToEdge = 33071, kMirroredRepeat = 33648, kRepeat = 10497;

inline bool is_valid_sampler_enum(std::string_view key, std::uint64_t value) {
  if (key == "magFilter") return value == kNearest || value == kLinear;
  if (key == "minFilter") return value == kNearest || value == kLinear || (value >= kNearestMipmapNearest && value <= kLinearMipmapLinear);
  return value == kClampToEdge || value == kMirroredRepeat || value == kRepeat;
}

}  // namespace specula::scene::detail
