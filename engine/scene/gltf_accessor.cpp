#include "scene/gltf_accessor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "scene/gltf_layout.h"

namespace specula::scene::detail {
namespace {

template <class T>
T load(const std::uint8_t* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

// Normalized integer to float, glTF 2.0 section 3.11 ("Animations", table of the normalization).
float component_to_float(const std::uint8_t* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? load<std::uint8_t>(p) / 255.0f : float(load<std::uint8_t>(p));
    case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? std::max(load<std::int8_t>(p) / 127.0f, -1.0f) : float(load<std::int8_t>(p));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? load<std::uint16_t>(p) / 65535.0f : float(load<std::uint16_t>(p));
    case TINYGLTF_COMPONENT_TYPE_SHORT: return normalized ? std::max(load<std::int16_t>(p) / 32767.0f, -1.0f) : float(load<std::int16_t>(p));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return float(load<std::uint32_t>(p));
    default: return 0.0f;
  }
}

std::uint32_t component_to_uint(const std::uint8_t* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<std::uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<std::uint32_t>(p);
    default: return 0;
  }
}

// Where the elements of a buffer view region start, and how far apart they are.
struct ByteRegion {
  const std::uint8_t* base = nullptr;
  std::size_t stride = 0;
};

ByteRegion region_of(const AccessorContext& c, int view_index, std::size_t byte_offset, std::size_t count, std::size_t element_size,
                     const std::string& pointer) {
  const auto& view = c.model.bufferViews.at(std::size_t(view_index));
  const auto& data = c.model.buffers.at(std::size_t(view.buffer)).data;
  const std::size_t stride = view.byteStride != 0 ? view.byteStride : element_size;
  const std::size_t start = view.byteOffset + byte_offset;
  const std::size_t end = start + stride * (count - 1) + element_size;  // ranges were bounded by the JSON check
  if (count == 0 || end > data.size() || end > view.byteOffset + view.byteLength)
    fail_at(c.file, pointer, fmt::format("reads bytes up to {} beyond buffer view {} or its buffer", end, view_index));
  return {data.data() + start, stride};
}

template <class T, class Convert>
std::vector<T> read_accessor(const AccessorContext& c, int accessor_index, Convert convert) {
  const auto& accessor = c.model.accessors.at(std::size_t(accessor_index));
  const std::string pointer = fmt::format("/accessors/{}", accessor_index);
  const auto components = std::size_t(accessor_components(accessor));
  const auto shape = *element_shape_of(accessor.type == TINYGLTF_TYPE_SCALAR ? "SCALAR"
                                       : accessor.type == TINYGLTF_TYPE_VEC2 ? "VEC2"
                                       : accessor.type == TINYGLTF_TYPE_VEC3 ? "VEC3"
                                       : accessor.type == TINYGLTF_TYPE_VEC4 ? "VEC4"
                                       : accessor.type == TINYGLTF_TYPE_MAT2 ? "MAT2"
                                       : accessor.type == TINYGLTF_TYPE_MAT3 ? "MAT3" : "MAT4");
  const std::size_t component_size = component_size_of(std::uint64_t(accessor.componentType));
  const std::size_t element_size = shape.byte_size(component_size);
  const std::size_t column_bytes = shape.columns == 1 ? element_size : element_size / shape.columns;
  std::vector<T> out(accessor.count * components, T{});

  auto read_elements = [&](const ByteRegion& region, std::size_t count, auto&& destination_of) {
    for (std::size_t e = 0; e < count; ++e) {
      const std::uint8_t* element = region.base + e * region.stride;
      T* dst = destination_of(e);
      for (std::size_t col = 0; col < shape.columns; ++col)
        for (std::size_t row = 0; row < shape.rows; ++row)
          dst[col * shape.rows + row] = convert(element + col * column_bytes + row * component_size, accessor);
    }
  };
  // Without a bufferView the accessor is all zeros (glTF 2.0 section 3.6.2.3), until sparse values apply.
  if (accessor.bufferView >= 0) {
    const auto region = region_of(c, accessor.bufferView, accessor.byteOffset, accessor.count, element_size, pointer);
    read_elements(region, accessor.count, [&](std::size_t e) { return out.data() + e * components; });
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    const auto count = std::size_t(sparse.count);
    const auto index_size = component_size_of(std::uint64_t(sparse.indices.componentType));
    const auto indices = region_of(c, sparse.indices.bufferView, std::size_t(sparse.indices.byteOffset), count, index_size, pointer + "/sparse/indices");
    std::vector<std::size_t> targets(count);
    for (std::size_t i = 0; i < count; ++i) {
      targets[i] = component_to_uint(indices.base + i * indices.stride, sparse.indices.componentType);
      if (targets[i] >= accessor.count)
        fail_at(c.file, pointer + "/sparse/indices", fmt::format("sparse index {} at element {} is out of range (count {})", targets[i], i, accessor.count));
    }
    const auto values = region_of(c, sparse.values.bufferView, std::size_t(sparse.values.byteOffset), count, element_size, pointer + "/sparse/values");
    read_elements(values, count, [&](std::size_t e) { return out.data() + targets[e] * components; });
  }
  return out;
}

}  // namespace

int accessor_components(const tinygltf::Accessor& accessor) { return tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type)); }

std::vector<float> read_accessor_floats(const AccessorContext& context, int accessor_index) {
  return read_accessor<float>(
      context, accessor_index, [](const std::uint8_t* p, const tinygltf::Accessor& a) { return component_to_float(p, a.componentType, a.normalized); });
}

std::vector<std::uint32_t> read_accessor_uints(const AccessorContext& context, int accessor_index) {
  const auto& accessor = context.model.accessors.at(std::size_t(accessor_index));
  if (!is_index_component_type(std::uint64_t(accessor.componentType)) || accessor.type != TINYGLTF_TYPE_SCALAR)
    fail_at(context.file, fmt::format("/accessors/{}", accessor_index), "indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  return read_accessor<std::uint32_t>(
      context, accessor_index, [](const std::uint8_t* p, const tinygltf::Accessor& a) { return component_to_uint(p, a.componentType); });
}

}  // namespace specula::scene::detail
