// glTF's face-culling rule (frame/face_culling.h) on the cases the specification names: a
// single-sided material culls back faces, a double-sided one does not; a world matrix with a
// negative determinant (one or three axes mirrored) reverses the front-face winding, two mirrored
// axes (a rotation by 180 degrees) do not.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <set>

#include "frame/face_culling.h"

namespace specula::frame {
namespace {

DrawItem item(bool double_sided, const glm::mat4& world) {
  DrawItem d;
  d.material.double_sided = double_sided;
  d.world = world;
  return d;
}

TEST(FaceCulling, SingleSidedCullsBackFacesDoubleSidedDoesNot) {
  EXPECT_TRUE(face_culling(item(false, glm::mat4(1.0f))).cull_back);
  EXPECT_FALSE(face_culling(item(true, glm::mat4(1.0f))).cull_back);
}

TEST(FaceCulling, AnOddNumberOfMirroredAxesReversesTheWinding) {
  const glm::mat4 one = glm::scale(glm::mat4(1.0f), {-1.0f, 1.0f, 1.0f});
  const glm::mat4 two = glm::scale(glm::mat4(1.0f), {-2.0f, -0.5f, 1.0f});
  const glm::mat4 three = glm::scale(glm::mat4(1.0f), {-1.0f, -1.0f, -3.0f});
  const glm::mat4 turned = glm::rotate(glm::translate(glm::mat4(1.0f), {4, 5, 6}), 2.0f, glm::normalize(glm::vec3(1, 2, 3)));
  EXPECT_TRUE(mirrors_winding(one));
  EXPECT_FALSE(mirrors_winding(two));
  EXPECT_TRUE(mirrors_winding(three));
  EXPECT_FALSE(mirrors_winding(turned));
  EXPECT_TRUE(mirrors_winding(turned * one));
  EXPECT_TRUE(face_culling(item(false, one)).mirrored);
  EXPECT_FALSE(face_culling(item(true, turned)).mirrored);
}

TEST(FaceCulling, TheFourVariantsHaveDistinctIndices) {
  std::set<uint32_t> indices;
  for (bool cull : {false, true})
    for (bool mirrored : {false, true}) {
      const uint32_t i = FaceCulling{.cull_back = cull, .mirrored = mirrored}.index();
      EXPECT_LT(i, kFaceCullingVariants);
      indices.insert(i);
    }
  EXPECT_EQ(indices.size(), size_t(kFaceCullingVariants));
}

}  // namespace
}  // namespace specula::frame
