#include "render/mesh_clusters.h"

#include <algorithm>

namespace specula::render {

std::vector<MeshCluster> build_clusters(const scene::Primitive& primitive, uint32_t triangles_per_cluster) {
  std::vector<MeshCluster> clusters;
  const uint32_t index_count = uint32_t(primitive.indices.size() / 3 * 3);
  const uint32_t step = std::max(1u, triangles_per_cluster) * 3;
  for (uint32_t first = 0; first < index_count; first += step) {
    MeshCluster c{first, std::min(step, index_count - first), {}};
    const glm::vec3& p0 = primitive.positions[primitive.indices[first]];
    c.bounds = {p0, p0};
    for (uint32_t i = first; i < first + c.index_count; ++i) {
      const glm::vec3& p = primitive.positions[primitive.indices[i]];
      c.bounds.min = glm::min(c.bounds.min, p);
      c.bounds.max = glm::max(c.bounds.max, p);
    }
    clusters.push_back(c);
  }
  return clusters;
}

}  // namespace specula::render
