// Mesh clusters for per-face probe culling (render/mesh_clusters.h): the spatial reordering is a
// permutation of whole triangles, clusters partition the indices and bound their triangles, and a
// row-major grid reordered along the Morton curve gives compact tiles instead of thin strips.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "render/mesh_clusters.h"

namespace specula::render {
namespace {

// An n x n grid of quads on the plane z = 0, triangles in row-major order (as a generator writes).
scene::Primitive grid(int n) {
  scene::Primitive p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) p.positions.push_back({float(i), float(j), 0.0f});
  const uint32_t row = uint32_t(n) + 1;
  for (uint32_t j = 0; j < uint32_t(n); ++j)
    for (uint32_t i = 0; i < uint32_t(n); ++i) {
      const uint32_t q = j * row + i;
      for (uint32_t k : {q, q + 1, q + row + 1, q, q + row + 1, q + row}) p.indices.push_back(k);
    }
  return p;
}

std::vector<std::array<uint32_t, 3>> triangles(const std::vector<uint32_t>& indices) {
  std::vector<std::array<uint32_t, 3>> t;
  for (size_t i = 0; i + 2 < indices.size(); i += 3) t.push_back({indices[i], indices[i + 1], indices[i + 2]});
  std::sort(t.begin(), t.end());
  return t;
}

// The longest side of a cluster's box, averaged: what decides how many cube faces it reaches.
double mean_cluster_length(const std::vector<MeshCluster>& clusters) {
  double sum = 0.0;
  for (const MeshCluster& c : clusters) sum += double(std::max(c.bounds.max.x - c.bounds.min.x, c.bounds.max.y - c.bounds.min.y));
  return sum / double(clusters.size());
}

TEST(MeshClusters, ReorderingKeepsEveryTriangleAndItsWinding) {
  const scene::Primitive p = grid(16);
  const std::vector<uint32_t> ordered = spatially_ordered_indices(p);
  ASSERT_EQ(ordered.size(), p.indices.size());
  EXPECT_EQ(triangles(ordered), triangles(p.indices));  // the same (v0, v1, v2) triples, rotations included
  EXPECT_NE(ordered, p.indices);
}

TEST(MeshClusters, ClustersPartitionTheIndicesAndBoundTheirTriangles) {
  const scene::Primitive p = grid(13);  // 338 triangles: the last cluster is short
  const std::vector<uint32_t> ordered = spatially_ordered_indices(p);
  const std::vector<MeshCluster> clusters = build_clusters(p, ordered);
  uint32_t next = 0;
  for (const MeshCluster& c : clusters) {
    EXPECT_EQ(c.first_index, next);
    EXPECT_LE(c.index_count, kTrianglesPerCluster * 3);
    EXPECT_EQ(c.index_count % 3, 0u);
    for (uint32_t i = c.first_index; i < c.first_index + c.index_count; ++i) {
      const glm::vec3& v = p.positions[ordered[i]];
      EXPECT_TRUE(glm::all(glm::greaterThanEqual(v, c.bounds.min)) && glm::all(glm::lessThanEqual(v, c.bounds.max)));
    }
    next += c.index_count;
  }
  EXPECT_EQ(next, uint32_t(ordered.size()));
}

TEST(MeshClusters, MortonOrderMakesCompactTilesOfARowMajorGrid) {
  const scene::Primitive p = grid(64);  // 8192 triangles, 64 quads per row
  const uint32_t quads_per_cluster = kTrianglesPerCluster / 2;
  const double strips = mean_cluster_length(build_clusters(p, p.indices));
  const double tiles = mean_cluster_length(build_clusters(p, spatially_ordered_indices(p)));
  // Row-major: a cluster is a strip of quads_per_cluster quads along a row. A run of the Morton
  // curve of that many quads is a block of about sqrt(quads) on a side (2^k x 2^k or 2^k x 2^(k+1)).
  EXPECT_NEAR(strips, double(quads_per_cluster), 1e-9);
  EXPECT_LE(tiles, 2.0 * std::ceil(std::sqrt(double(quads_per_cluster))));
}

}  // namespace
}  // namespace specula::render
