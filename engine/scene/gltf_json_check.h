#pragma once
// Structural checks on the glTF JSON before tinygltf sees it, with JSON pointers in every message:
// types of the properties the importer reads (TYPE_MISMATCH), indices that are not non-negative
// integers (INVALID_INDEX) or point past their array (UNRESOLVED_REFERENCE), node loops and nodes
// with two parents, buffer views that do not fit their buffer (BUFFER_VIEW_TOO_LONG), accessors
// that do not fit their buffer view, and external buffers and images that cannot be read
// (IO_ERROR). tinygltf 2.7 skips or silently defaults most of these, so they are checked here.
#include <nlohmann/json.hpp>

#include "scene/gltf_source.h"

namespace specula::scene::detail {

// Throws InputError("<file>: <json pointer>", what) on the first problem found.
void check_gltf_document(const nlohmann::json& document, const GltfSource& source);

}  // namespace specula::scene::detail
