#pragma once
// IO_ERROR checks: every buffer and image the document references can be read, with the JSON
// pointer of the uri in the message. Runs before tinygltf, which only warns about missing images
// and names no JSON path for missing buffers.
#include <nlohmann/json.hpp>

#include "scene/gltf_source.h"

namespace specula::scene::detail {

void check_gltf_resources(const nlohmann::json& document, const GltfSource& source);

// "%20" -> " ": glTF URIs are percent-encoded (RFC 3986); tinygltf decodes them the same way.
std::string decode_uri(const std::string& uri);
bool is_data_uri(const std::string& uri);

}  // namespace specula::scene::detail
