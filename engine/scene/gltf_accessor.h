#pragma once
// Reading glTF accessors into flat arrays, sparse substitution included. Contract: the document
// passed check_gltf_document (so indices resolve and byte ranges fit the declared lengths); the
// reader still checks every byte range against the loaded buffer data before touching it.
#include <cstdint>
#include <string>
#include <vector>

#include "scene/gltf_model.h"

namespace specula::scene::detail {

struct AccessorContext {
  const tinygltf::Model& model;
  const std::string& file;
};

// count * components floats, element-major. Integer components convert as the glTF spec says:
// normalized ones map to [0,1] or [-1,1], others keep their integer value.
std::vector<float> read_accessor_floats(const AccessorContext& context, int accessor_index);
// count scalars of an unsigned integer accessor (u8/u16/u32), e.g. indices.
std::vector<std::uint32_t> read_accessor_uints(const AccessorContext& context, int accessor_index);
int accessor_components(const tinygltf::Accessor& accessor);

}  // namespace specula::scene::detail
