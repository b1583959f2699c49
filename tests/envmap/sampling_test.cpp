// Filtered sampling: exact on constant and texel-centre inputs, seamless across cube faces.
#include <gtest/gtest.h>

#include "envmap/env_map.h"
#include "envmap/map_directions.h"
#include "envmap/sweep.h"

namespace specula::envmap {
namespace {

EnvMap constant_map(Mapping m, int size, float value) {
  EnvMap map = make_envmap(m, size, 3);
  for (Image& layer : map.layers) std::fill(layer.pixels.begin(), layer.pixels.end(), value);
  return map;
}

TEST(Envmap, SamplingAConstantMapGivesTheConstantEverywhere) {
  for (Mapping m : kAllMappings) {
    const EnvMap map = constant_map(m, 8, 0.25f);
    for (const auto& d : random_directions(2000, 11)) ASSERT_FLOAT_EQ(sample(map, d).x, 0.25f) << mapping_name(m);
    for (const auto& s : special_directions()) ASSERT_FLOAT_EQ(sample(map, s.vector).y, 0.25f) << mapping_name(m);
  }
}

TEST(Envmap, SamplingATexelCentreReturnsThatTexel) {
  for (Mapping m : kRobustMappings) {
    EnvMap map = make_envmap(m, 16, 1);
    for (size_t l = 0; l < map.layers.size(); ++l)
      for (size_t i = 0; i < map.layers[l].pixels.size(); ++i) map.layers[l].pixels[i] = float(i + 1000 * l);
    const int x = 5, y = 6, layer = layer_count(m) - 1;
    const glm::vec3 d = inverse(m, layer, glm::vec2((x + 0.5f) / map.width(), (y + 0.5f) / map.height()));
    EXPECT_NEAR(sample(map, d).x, map.layers[size_t(layer)].at(x, y)[0], 1e-2f) << mapping_name(m);
  }
}

TEST(Envmap, SeamlessCubeFilteringBlendsTheNeighbourFaceAtAnEdge) {
  // +x face is 1, every other face 0. Exactly on the +x/+z edge the seamless filter reads half a
  // texel of each face: 0.5. The clamped-face filter reads only the face it picked.
  EnvMap map = constant_map(Mapping::Cube, 8, 0.0f);
  std::fill(map.layers[0].pixels.begin(), map.layers[0].pixels.end(), 1.0f);
  const glm::vec3 edge = glm::normalize(glm::vec3(1, 0.1f, 1));
  EXPECT_NEAR(sample(map, edge).x, 0.5f, 1e-5f);
  EXPECT_NEAR(sample_cube_clamped_faces(map, edge).x, 1.0f, 1e-5f);  // tie goes to +x
}

TEST(Envmap, OctahedralBorderIsMirrored) {
  // A texel on the left edge and its mirror image (same edge, mirrored row) are the same direction
  // class: sampling at the edge midpoint region reads both. Check the directions agree.
  const int n = 16;
  for (int y = 0; y < n; ++y) {
    const glm::vec3 a = inverse(Mapping::Octahedral, 0, glm::vec2(0.0f, (y + 0.5f) / n));
    const glm::vec3 b = inverse(Mapping::Octahedral, 0, glm::vec2(0.0f, (n - 1 - y + 0.5f) / n));
    EXPECT_LT(glm::length(a - b), 1e-6f);
  }
}

}  // namespace
}  // namespace specula::envmap
