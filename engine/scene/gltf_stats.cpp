// The validator's counting rules (see gltf_stats.h), reproduced from its report behaviour: a
// primitive's vertex count is the count of its attribute accessors, and its triangle count comes
// from the index count (vertex count when non-indexed) and the mode. Counted on the checked JSON
// document, as the validator does, so primitives the importer skips (draco) still count.
#include "scene/gltf_convert.h"

namespace specula::scene::detail {
namespace {

using nlohmann::json;

constexpr std::int64_t kModeTriangles = 4, kModeTriangleStrip = 5, kModeTriangleFan = 6;

std::int64_t accessor_count(const json& document, const json& index) {
  return document["accessors"][index.get<std::size_t>()]["count"].get<std::int64_t>();
}

std::int64_t primitive_triangle_count(std::int64_t element_count, std::int64_t mode) {
  if (mode == kModeTriangles) return element_count > 0 ? element_count / 3 : 0;
  if (mode == kModeTriangleStrip || mode == kModeTriangleFan) return element_count > 2 ? element_count - 2 : 0;
  return 0;
}

std::int64_t array_size(const json& document, const char* key) {
  auto it = document.find(key);
  return it == document.end() ? 0 : std::int64_t(it->size());
}

}  // namespace

GltfStats compute_gltf_stats(const json& document) {
  GltfStats stats;
  if (auto meshes = document.find("meshes"); meshes != document.end()) {
    for (const auto& mesh : *meshes) {
      const auto& primitives = mesh["primitives"];
      stats.draw_call_count += std::int64_t(primitives.size());
      for (const auto& primitive : primitives) {
        const auto& attributes = primitive["attributes"];
        // No attributes: the validator counts no vertices (and -1 elements, so no triangles).
        const std::int64_t vertices = attributes.empty() ? -1 : accessor_count(document, attributes.begin().value());
        if (vertices > 0) stats.total_vertex_count += vertices;
        auto indices = primitive.find("indices");
        const std::int64_t elements = indices != primitive.end() ? accessor_count(document, *indices) : vertices;
        auto mode = primitive.find("mode");
        stats.total_triangle_count += primitive_triangle_count(elements, mode != primitive.end() ? mode->get<std::int64_t>() : kModeTriangles);
      }
    }
  }
  stats.material_count = array_size(document, "materials");
  stats.node_count = array_size(document, "nodes");
  stats.mesh_count = array_size(document, "meshes");
  stats.texture_count = array_size(document, "textures");
  return stats;
}

}  // namespace specula::scene::detail
