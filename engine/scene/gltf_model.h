#pragma once
// The tinygltf side of the import: a checked document loaded into a tinygltf::Model, plus the
// still-encoded image bytes (images are decoded by gltf_images.cpp with OpenImageIO, so that
// decoding errors name the image's JSON pointer). Internal to engine/scene.
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "scene/gltf_source.h"

namespace specula::scene::detail {

struct LoadedModel {
  tinygltf::Model model;
  // encoded_images[i]: the PNG/JPEG/... bytes of /images/i (empty if tinygltf could not get them).
  std::vector<std::vector<std::uint8_t>> encoded_images;
};

// Loads buffers (external, data URI or GLB BIN chunk) and image bytes. Throws InputError.
LoadedModel load_gltf_model(const GltfSource& source, const nlohmann::json& document);

// Throws InputError("<file>: <pointer>", what).
[[noreturn]] void fail_at(const std::string& file, const std::string& pointer, const std::string& what);

}  // namespace specula::scene::detail
