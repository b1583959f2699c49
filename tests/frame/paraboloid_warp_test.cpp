// The direct dual-paraboloid warp's error bound (frame/paraboloid_warp.h) against the warp itself:
// random edges are warped the way probe_paraboloid.glsl warps them (vertices only, the edge drawn
// straight between them) and their true images sampled densely; the largest distance of the true
// image from the drawn segment must stay within the bound. The edge angles the frame reports are
// checked against triangles whose angles are known in closed form.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "frame/frustum.h"
#include "frame/paraboloid_warp.h"

namespace specula::frame {
namespace {

// The front half's map of a direction (shaders/forward/probe_paraboloid.glsl): st = n.xy / (1 + n.z).
glm::dvec2 warp(const glm::dvec3& d) {
  const glm::dvec3 n = glm::normalize(d);
  return glm::dvec2(n.x, n.y) / std::max(1.0 + n.z, 1e-4);
}

double distance_to_segment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

// The largest distance (st units) of the front-half part of the true image of edge a-b from the
// straight segment the rasterizer draws, clipped where the vertices' z interpolates to 0.
double measured_deviation(const glm::dvec3& a, const glm::dvec3& b) {
  glm::dvec2 sa = warp(a), sb = warp(b);
  const double za = glm::normalize(a).z, zb = glm::normalize(b).z;
  if (za < 0 && zb < 0) return 0.0;
  if ((za < 0) != (zb < 0)) {  // the clip: linear in the vertices' clip-space values
    const double t = za / (za - zb);
    (za < 0 ? sa : sb) = sa + t * (sb - sa);
  }
  double worst = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const glm::dvec3 p = glm::mix(a, b, i / 4000.0);
    if (glm::normalize(p).z < 0) continue;
    worst = std::max(worst, distance_to_segment(warp(p), sa, sb));
  }
  return worst;
}

TEST(ParaboloidWarpBound, TheTrueImageOfAnyEdgeStaysWithinTheBoundOfTheDrawnOne) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int checked = 0, straddling = 0;
  double tightest = 0.0;  // the largest measured / bound
  for (int k = 0; k < 3000; ++k) {
    const glm::dvec3 a = glm::normalize(glm::dvec3(gauss(rng), gauss(rng), gauss(rng))) * (0.3 + 3.0 * uniform(rng));
    // b within 75 degrees of a, at another distance.
    const glm::dvec3 off = glm::normalize(glm::dvec3(gauss(rng), gauss(rng), gauss(rng)));
    const double theta = glm::radians(75.0) * uniform(rng) * uniform(rng);
    const glm::dvec3 axis = glm::normalize(glm::cross(glm::normalize(a), off));
    const glm::dvec3 dir_b = glm::dvec3(glm::rotate(glm::dmat4(1.0), theta, axis) * glm::dvec4(glm::normalize(a), 0.0));
    const glm::dvec3 b = dir_b * (0.3 + 3.0 * uniform(rng));
    const double angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
    const double bound = paraboloid_warp_error_texels(angle, 2);  // N = 2: one texel is one st unit
    if (!std::isfinite(bound)) continue;
    const double measured = measured_deviation(a, b);
    EXPECT_LE(measured, bound * (1.0 + 1e-6) + 1e-9) << "edge of " << glm::degrees(angle) << " degrees";
    ++checked;
    straddling += (glm::normalize(a).z < 0) != (glm::normalize(b).z < 0);
    if (bound > 1e-6) tightest = std::max(tightest, measured / bound);
  }
  EXPECT_GT(checked, 2500);
  EXPECT_GT(straddling, 200);
  // An edge along the rim, where the bound's front-hemisphere part is exact, comes close to it.
  EXPECT_GT(tightest, 0.3);
  std::printf("%d edges (%d crossing the rim): largest measured deviation %.2f of the bound\n", checked, straddling, tightest);
}

TEST(ParaboloidWarpBound, TheBoundGrowsWithTheMapAndIsUnboundedAtARightAngle) {
  EXPECT_EQ(paraboloid_warp_error_texels(0.0, 128), 0.0);
  EXPECT_NEAR(paraboloid_warp_error_texels(0.1, 256), 2.0 * paraboloid_warp_error_texels(0.1, 128), 1e-12);
  EXPECT_FALSE(std::isfinite(paraboloid_warp_error_texels(glm::radians(90.0), 128)));
  EXPECT_LT(paraboloid_warp_error_texels(0.05, 128), paraboloid_warp_error_texels(0.06, 128));
}

// One triangle with the given corners (world space), seen by a probe at the origin.
FrameData one_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, const glm::mat4& world = glm::mat4(1.0f)) {
  auto asset = std::make_shared<scene::ImportedScene>();
  scene::Primitive p;
  p.positions = {a, b, c};
  p.normals.assign(3, glm::vec3(0, 0, 1));
  p.indices = {0, 1, 2};
  asset->meshes.push_back({"triangle", {p}});
  FrameData f;
  DrawItem item;
  item.asset = asset;
  item.world = world;
  item.world_bounds = transform_aabb(world, {glm::min(glm::min(a, b), c), glm::max(glm::max(a, b), c)});
  f.draws.push_back(item);
  ProbeData probe;
  probe.name = "probe";
  probe.probe.mapping = envmap::Mapping::DualParaboloid;
  probe.probe.size = 64;
  probe.probe.far = 100.0f;
  f.probes.push_back(probe);
  return f;
}

TEST(ParaboloidWarpBound, TheLargestEdgeAngleIsThatOfTheTrianglesWidestEdge) {
  // Corners on the three axes at different distances: every edge subtends 90 degrees.
  EXPECT_NEAR(largest_edge_angle(one_triangle({1, 0, 0}, {0, 2, 0}, {0, 0, 3}), 0), M_PI / 2, 1e-6);
  // An isoceles triangle at distance 2: its base of 2 subtends 2 atan(1/2); its sides less.
  EXPECT_NEAR(largest_edge_angle(one_triangle({-1, 0, -2}, {1, 0, -2}, {0, 0.5f, -2}), 0), 2 * std::atan(0.5), 1e-6);
  // The instance transform counts: scaled by 4 about the probe, the same triangle's angles stay;
  // moved 10 m away, its base subtends 2 atan(1/12).
  EXPECT_NEAR(largest_edge_angle(one_triangle({-1, 0, -2}, {1, 0, -2}, {0, 0.5f, -2}, glm::scale(glm::mat4(1.0f), glm::vec3(4))), 0),
              2 * std::atan(0.5), 1e-6);
  EXPECT_NEAR(largest_edge_angle(one_triangle({-1, 0, -2}, {1, 0, -2}, {0, 0.5f, -2},
                                              glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -10))), 0),
              2 * std::atan(1.0 / 12.0), 1e-6);
}

TEST(ParaboloidWarpBound, TheCheckWalksTheTrianglesAgainOnlyWhenSomethingMoved) {
  FrameData f = one_triangle({-1, 0, -2}, {1, 0, -2}, {0, 0.5f, -2});
  ParaboloidWarpCheck check;
  EXPECT_NEAR(check.bound(f, 0).edge_radians, 2 * std::atan(0.5), 1e-6);
  EXPECT_TRUE(check.recomputed());
  check.bound(f, 0);
  EXPECT_FALSE(check.recomputed());
  f.probes[0].position = {0, 0, 1};  // the probe moved: the base now subtends 2 atan(1/3)
  EXPECT_NEAR(check.bound(f, 0).edge_radians, 2 * std::atan(1.0 / 3.0), 1e-6);
  EXPECT_TRUE(check.recomputed());
  f.draws[0].world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 1));  // the item moved with it
  EXPECT_NEAR(check.bound(f, 0).edge_radians, 2 * std::atan(0.5), 1e-6);
  EXPECT_TRUE(check.recomputed());
  f.draws.clear();  // it went
  EXPECT_EQ(check.bound(f, 0).edge_radians, 0.0);
  EXPECT_TRUE(check.recomputed());
}

}  // namespace
}  // namespace specula::frame
