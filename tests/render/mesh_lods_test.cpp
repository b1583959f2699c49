// Levels of detail for probe passes (render/mesh_lods.h): the simplified levels of a sphere are
// coarser and their reported errors grow, compared with the deviation from the analytic sphere; the texel angle is the
// smallest angle between neighbouring texels of the map, measured through envmap's own inverse
// mapping; and no level is ever chosen whose error, seen from the probe, exceeds that angle.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "envmap/map_directions.h"
#include "frame/procedural_mesh.h"
#include "render/mesh_lods.h"

namespace specula::render {
namespace {

scene::Primitive sphere(uint32_t rings, uint32_t segments) { return frame::to_primitive(frame::make_uv_sphere(rings, segments)); }

// The farthest any point of the triangles lies from the unit sphere (sampled on a barycentric
// grid): the true geometric error of a level of the sphere, which the simplifier did not compute.
double deviation_from_unit_sphere(const scene::Primitive& p, const std::vector<uint32_t>& indices) {
  double worst = 0.0;
  constexpr int kSteps = 8;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a(p.positions[indices[t]]), b(p.positions[indices[t + 1]]), c(p.positions[indices[t + 2]]);
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const double u = double(i) / kSteps, v = double(j) / kSteps;
        worst = std::max(worst, std::abs(glm::length(a + u * (b - a) + v * (c - a)) - 1.0));
      }
  }
  return worst;
}

TEST(MeshLods, LevelsOfASphereAreCoarserAndTheirErrorsGrowAsMeasured) {
  const scene::Primitive p = sphere(48, 64);
  const std::vector<SimplifiedLevel> levels = simplify_levels(p);
  ASSERT_GE(levels.size(), 3u);
  const double tessellation = deviation_from_unit_sphere(p, p.indices);
  size_t previous = p.indices.size() / 3;
  float previous_error = 0.0f;
  for (const SimplifiedLevel& level : levels) {
    ASSERT_EQ(level.indices.size() % 3, 0u);
    for (uint32_t i : level.indices) ASSERT_LT(i, p.positions.size());
    EXPECT_LE(level.indices.size() / 3, previous / 2);
    EXPECT_GE(level.error, previous_error);
    // The reported error is a quadric estimate, not a bound: on this sphere it is 0.3-0.7 of the
    // deviation measured beyond the full mesh's own (docs/probes.md). Held to within a factor of 4
    // below and 1.5 above, so that a simplifier whose errors drift further is noticed.
    const double measured = deviation_from_unit_sphere(p, level.indices) - tessellation;
    std::printf("level of %zu triangles: reported error %.5f, measured %.5f (ratio %.2f)\n", level.indices.size() / 3,
                double(level.error), measured, double(level.error) / measured);
    EXPECT_GE(double(level.error), 0.25 * measured);
    EXPECT_LE(double(level.error), 1.5 * measured + 1e-6);
    previous = level.indices.size() / 3;
    previous_error = level.error;
  }
}

TEST(MeshLods, SmallOrFlatPrimitivesGetNoLevelsOrExactOnes) {
  EXPECT_TRUE(simplify_levels(sphere(4, 6)).empty());  // 48 triangles: below kMinLodTriangles
  // A flat grid of 32 x 32 quads simplifies to a few triangles with no error.
  scene::Primitive grid;
  const int n = 32;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid.positions.push_back({float(i), float(j), 0.0f});
  for (uint32_t j = 0; j < uint32_t(n); ++j)
    for (uint32_t i = 0; i < uint32_t(n); ++i) {
      const uint32_t q = j * (n + 1) + i, r = q + n + 1;
      grid.indices.insert(grid.indices.end(), {q, q + 1, r + 1, q, r + 1, r});
    }
  const std::vector<SimplifiedLevel> levels = simplify_levels(grid);
  ASSERT_FALSE(levels.empty());
  EXPECT_LE(levels.back().indices.size() / 3, 32u);
  for (const SimplifiedLevel& level : levels) EXPECT_LT(level.error, 1e-4f);
}

// The smallest angle between the centres of two neighbouring texels of a layer, through
// envmap::inverse (over the texels the mapping uses).
double smallest_neighbour_angle(envmap::Mapping mapping, int size) {
  const double n = double(size);
  double smallest = INFINITY;
  for (int layer = 0; layer < envmap::layer_count(mapping); ++layer)
    for (int y = 0; y + 1 < size; ++y)
      for (int x = 0; x + 1 < size; ++x) {
        const glm::dvec2 uv{(x + 0.5) / n, (y + 0.5) / n};
        if (!envmap::uv_in_use(mapping, uv) || !envmap::uv_in_use(mapping, uv + glm::dvec2(1 / n, 0)) ||
            !envmap::uv_in_use(mapping, uv + glm::dvec2(0, 1 / n)))
          continue;
        const glm::dvec3 d = envmap::inverse(mapping, layer, uv);
        for (const glm::dvec2 step : {glm::dvec2(1 / n, 0), glm::dvec2(0, 1 / n)}) {
          const glm::dvec3 e = envmap::inverse(mapping, layer, uv + step);
          smallest = std::min(smallest, std::acos(std::clamp(glm::dot(d, e), -1.0, 1.0)));
        }
      }
  return smallest;
}

TEST(MeshLods, TexelAngleIsTheSmallestAngleBetweenNeighbouringTexels) {
  for (int size : {32, 128}) {
    const double cube = smallest_neighbour_angle(envmap::Mapping::Cube, size);
    std::printf("size %d: smallest cube texel angle %.6f, rule %.6f\n", size, cube, double(probe_texel_angle(size)));
    // The rule's angle is what the finest texel shows, to within the texels' own variation (a
    // centre-to-centre angle is a texel's width measured half a texel further in).
    EXPECT_LE(probe_texel_angle(size), cube);
    EXPECT_GE(probe_texel_angle(size), cube * 0.95);
  }
}

TEST(MeshLods, MaxScaleIsTheLargestStretchOfAnyDirection) {
  const glm::mat4 m = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3))) *
                      glm::scale(glm::mat4(1.0f), {0.5f, 3.0f, 1.5f}) * glm::rotate(glm::mat4(1.0f), 1.1f, {0, 1, 0});
  double largest = 0.0;  // over many directions of the unit sphere
  for (int i = 0; i < 20000; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 20000.0, phi = i * 2.399963;
    const glm::dvec3 d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
    largest = std::max(largest, glm::length(glm::dmat3(glm::mat3(m)) * d));
  }
  EXPECT_NEAR(max_scale(m), largest, 1e-3);
  EXPECT_NEAR(max_scale(glm::scale(glm::mat4(1.0f), glm::vec3(2.5f))), 2.5f, 1e-5);
}

// Over probes at every distance and direction, item scales and map sizes: whatever level is
// chosen, its error seen from the probe (recomputed here) is within the
// texel angle, and the next coarser level's is not (the coarsest acceptable one is drawn).
TEST(MeshLods, NoLevelIsChosenWhoseErrorExceedsTheTexelAngle) {
  const scene::Primitive p = sphere(48, 64);
  std::vector<MeshLod> lods;
  for (const SimplifiedLevel& level : simplify_levels(p)) lods.push_back({0, uint32_t(level.indices.size()), level.error, {}});
  ASSERT_GE(lods.size(), 3u);
  int chosen[8] = {};
  int checked = 0;
  for (float scale : {0.1f, 0.25f, 1.0f, 3.0f})
    for (int size : {32, 128, 512})
      for (float distance = 0.2f; distance < 200.0f; distance *= 1.15f)
        for (const glm::vec3 direction : {glm::vec3(1, 0, 0), glm::normalize(glm::vec3(1, 1, 1)), glm::normalize(glm::vec3(-2, 1, 0.3f))}) {
          const glm::mat4 world = glm::translate(glm::mat4(1.0f), {1, 2, 3}) * glm::scale(glm::mat4(1.0f), glm::vec3(scale));
          const frame::Aabb bounds{glm::vec3(1, 2, 3) - scale, glm::vec3(1, 2, 3) + scale};
          const glm::vec3 eye = glm::vec3(1, 2, 3) + direction * (scale + distance);
          const float texel = probe_texel_angle(size);
          const int level = choose_lod(lods, max_scale(world), bounds, eye, texel);
          ++chosen[level + 1];
          ++checked;
          // The distance to the box: the gaps past its slabs, axis by axis.
          double gap2 = 0.0;
          for (int axis = 0; axis < 3; ++axis) {
            const double g = std::max({0.0, double(bounds.min[axis] - eye[axis]), double(eye[axis] - bounds.max[axis])});
            gap2 += g * g;
          }
          const double nearest = std::sqrt(gap2);
          auto angle = [&](int l) {
            const double e = double(lods[size_t(l)].error) * double(scale);
            return e >= nearest ? M_PI / 2 : std::asin(e / nearest);
          };
          if (level >= 0) {
            EXPECT_LE(angle(level), double(texel) * (1 + 1e-4)) << "distance " << distance << " size " << size;
          }
          if (level + 1 < int(lods.size())) {
            EXPECT_GT(angle(level + 1), double(texel) * (1 - 1e-4)) << "distance " << distance << " size " << size;
          }
        }
  std::printf("%d cases: full detail %d", checked, chosen[0]);
  for (size_t l = 0; l < lods.size(); ++l) std::printf(", level %zu %d", l, chosen[l + 1]);
  std::printf("\n");
  // Every level is chosen somewhere, full detail too: the sweep covers the rule's whole range.
  for (size_t l = 0; l <= lods.size(); ++l) EXPECT_GT(chosen[l], 0) << "level " << int(l) - 1;
}

}  // namespace
}  // namespace specula::render
