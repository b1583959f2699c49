// The primitive state of each face-culling variant (render/surface_pipelines.h): back faces are
// culled for single-sided materials only, and a mirrored mesh reverses the pass's front face,
// whichever winding the pass starts from (counter-clockwise for the camera, clockwise for cube
// faces and the front paraboloid half).
#include <gtest/gtest.h>

#include "render/surface_pipelines.h"

namespace specula::render {
namespace {

using gpu::CullMode;
using gpu::FrontFace;

TEST(RenderSurfacePipelines, VariantsCullSingleSidedBackFacesAndMirrorTheWinding) {
  for (FrontFace pass : {FrontFace::Ccw, FrontFace::Cw}) {
    const FrontFace reversed = pass == FrontFace::Ccw ? FrontFace::Cw : FrontFace::Ccw;
    const gpu::PrimitiveState plain = face_culling_state({.cull_back = true, .mirrored = false}, pass);
    EXPECT_EQ(plain.cull_mode, CullMode::Back);
    EXPECT_EQ(plain.front_face, pass);
    const gpu::PrimitiveState mirrored = face_culling_state({.cull_back = true, .mirrored = true}, pass);
    EXPECT_EQ(mirrored.cull_mode, CullMode::Back);
    EXPECT_EQ(mirrored.front_face, reversed);
    const gpu::PrimitiveState both_sides = face_culling_state({.cull_back = false, .mirrored = true}, pass);
    EXPECT_EQ(both_sides.cull_mode, CullMode::None);
    EXPECT_EQ(both_sides.front_face, reversed);  // gl_FrontFacing still tells the shader which side
  }
}

}  // namespace
}  // namespace specula::render
