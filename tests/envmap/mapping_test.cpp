// The mappings against the textbook formulas of docs/mappings.md (written here literally, in double)
// and against the Vulkan cube face table.
#include <gtest/gtest.h>

#include <cmath>

#include "envmap/map_directions.h"
#include "envmap/sweep.h"

namespace specula::envmap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kUvTolerance = 2e-6f;  // float formulas against double references

// Literal textbook forms (docs/mappings.md) in double, biased to [0,1] with image top = +y where
// the engine says so.
glm::dvec2 textbook(Mapping m, const glm::dvec3& r, int& layer) {
  layer = 0;
  switch (m) {
    case Mapping::Cylindrical: return {std::atan2(r.x, r.z) / (2 * kPi) + 0.5, 0.5 - 0.5 * r.y};
    case Mapping::CylindricalAtan: return {std::atan(r.x / r.z) / (2 * kPi) + 0.5, 0.5 - 0.5 * r.y};
    case Mapping::Hemispherical:
    case Mapping::Spherical: {
      const double m2 = std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));  // GL_SPHERE_MAP
      return {0.5 + 0.5 * r.x / m2, 0.5 - 0.5 * r.y / m2};
    }
    case Mapping::DualParaboloid:
      layer = r.z >= 0 ? 0 : 1;
      return r.z >= 0 ? glm::dvec2(0.5 + 0.5 * r.x / (1 + r.z), 0.5 - 0.5 * r.y / (1 + r.z))
                      : glm::dvec2(0.5 + 0.5 * r.x / (1 - r.z), 0.5 - 0.5 * r.y / (1 - r.z));
    case Mapping::Equirect: return {std::atan2(r.x, -r.z) / (2 * kPi) + 0.5, std::acos(r.y) / kPi};
    case Mapping::Octahedral: {
      glm::dvec3 p = r / (std::abs(r.x) + std::abs(r.y) + std::abs(r.z));
      if (p.z < 0) {
        const double px = p.x, py = p.y;
        p.x = (1 - std::abs(py)) * (px >= 0 ? 1 : -1);
        p.y = (1 - std::abs(px)) * (py >= 0 ? 1 : -1);
      }
      return {0.5 + 0.5 * p.x, 0.5 + 0.5 * p.y};
    }
    case Mapping::Cube: break;
  }
  return {};
}

TEST(Envmap, ForwardMatchesTextbookFormulas) {
  for (Mapping m : kAllMappings) {
    if (m == Mapping::Cube) continue;  // the face table has its own test
    for (const glm::vec3& d : random_directions(20000, 7)) {
      const glm::dvec3 r(d);
      if (m != Mapping::DualParaboloid && m != Mapping::Octahedral && r.z < -0.99) continue;  // GL form loses digits
      int layer = 0;
      const glm::dvec2 expected = textbook(m, glm::normalize(r), layer);
      const MapCoord got = forward(m, d);
      ASSERT_EQ(got.layer, layer) << mapping_name(m);
      double du = std::abs(got.uv.x - expected.x);
      if (m == Mapping::Cylindrical || m == Mapping::Equirect) du = std::min(du, 1.0 - du);  // seam wrap
      ASSERT_LT(du, kUvTolerance) << mapping_name(m) << " at " << d.x << "," << d.y << "," << d.z;
      ASSERT_LT(std::abs(got.uv.y - expected.y), kUvTolerance) << mapping_name(m);
    }
  }
}

// Vulkan spec, "Cube Map Face Selection": major axis, sc, tc per face.
TEST(Envmap, CubeFaceSelectionFollowsVulkanTable) {
  struct Case {
    glm::vec3 r;
    int face;
    float sc, tc, ma;
  };
  const Case cases[] = {
      {{1.0f, 0.5f, 0.25f}, 0, -0.25f, -0.5f, 1.0f},  {{-1.0f, 0.5f, 0.25f}, 1, 0.25f, -0.5f, 1.0f},
      {{0.5f, 1.0f, 0.25f}, 2, 0.5f, 0.25f, 1.0f},    {{0.5f, -1.0f, 0.25f}, 3, 0.5f, -0.25f, 1.0f},
      {{0.5f, 0.25f, 1.0f}, 4, 0.5f, -0.25f, 1.0f},   {{0.5f, 0.25f, -1.0f}, 5, -0.5f, -0.25f, 1.0f},
  };
  for (const Case& c : cases) {
    const MapCoord got = forward(Mapping::Cube, c.r);
    EXPECT_EQ(got.layer, c.face);
    EXPECT_NEAR(got.uv.x, 0.5f * (c.sc / c.ma + 1), 1e-6f);
    EXPECT_NEAR(got.uv.y, 0.5f * (c.tc / c.ma + 1), 1e-6f);
  }
}

TEST(Envmap, KnownDirectionsLandWhereTheConventionsSay) {
  EXPECT_NEAR(forward(Mapping::Equirect, glm::vec3(0, 0, -1)).uv.x, 0.5f, 1e-7f);
  EXPECT_NEAR(forward(Mapping::Equirect, glm::vec3(1, 0, 0)).uv.x, 0.75f, 1e-7f);
  EXPECT_NEAR(forward(Mapping::Equirect, glm::vec3(0, 1, 0)).uv.y, 0.0f, 1e-7f);
  EXPECT_NEAR(forward(Mapping::Cylindrical, glm::vec3(0, 0, 1)).uv.x, 0.5f, 1e-7f);
  EXPECT_NEAR(forward(Mapping::Hemispherical, glm::vec3(0, 1, 0)).uv.y, 0.5f - 0.5f / std::sqrt(2.0f), 1e-7f);
  EXPECT_EQ(forward(Mapping::DualParaboloid, glm::vec3(0, 0, -1)).layer, 1);
  const MapCoord oct = forward(Mapping::Octahedral, glm::vec3(0, 0, -1));
  EXPECT_TRUE((oct.uv.x == 0.0f || oct.uv.x == 1.0f) && (oct.uv.y == 0.0f || oct.uv.y == 1.0f));
}

TEST(Envmap, InverseIsUnitAndForwardInvertsItAtTexelCentres) {
  constexpr int kSize = 32;
  for (Mapping m : kRobustMappings) {
    const LayerExtent e = layer_extent(m, kSize);
    for (int layer = 0; layer < layer_count(m); ++layer)
      for (int y = 0; y < e.height; ++y)
        for (int x = 0; x < e.width; ++x) {
          const glm::vec2 uv((x + 0.5f) / e.width, (y + 0.5f) / e.height);
          if (is_disc_map(m) && glm::length(uv - 0.5f) > 0.5f) continue;
          const glm::vec3 d = inverse(m, layer, uv);
          ASSERT_NEAR(glm::length(d), 1.0f, 1e-6f) << mapping_name(m);
          const MapCoord c = forward(m, d);
          ASSERT_EQ(c.layer, layer) << mapping_name(m);
          ASSERT_LT(glm::length(c.uv - uv), 1e-5f) << mapping_name(m) << " texel " << x << "," << y;
        }
  }
}

TEST(Envmap, MappingNamesRoundTrip) {
  for (Mapping m : kAllMappings) EXPECT_EQ(parse_mapping(mapping_name(m)), m);
  EXPECT_FALSE(parse_mapping("cubic").has_value());
}

TEST(Envmap, SphericalUsesTheMapAxisAndHemisphericalTheView) {
  const glm::vec3 axis = glm::normalize(glm::vec3(1, 0, 1));
  const MapCoord centre = spherical_forward(axis, axis);
  EXPECT_NEAR(centre.uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(centre.uv.y, 0.5f, 1e-6f);
  // A camera turned 90° about y: the world direction -x is straight back towards the viewer (+z eye).
  const glm::mat3 view = frame_from_axis(glm::vec3(-1, 0, 0));
  const MapCoord back = hemispherical_forward(eye_direction(view, glm::vec3(-1, 0, 0)));
  EXPECT_NEAR(back.uv.x, 0.5f, 1e-6f);
}

}  // namespace
}  // namespace specula::envmap
