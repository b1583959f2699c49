#pragma once
// Primary rays from FrameData's camera with the very projection matrix the rasterizer uses
// (CameraData::projection, Vulkan clip space, row 0 at the top): the ray through the framebuffer
// point (px, py) in pixels is the line between that point's unprojections at depth 0 (the near
// plane, where it starts) and depth 1 (the far plane, where it ends), so the tracer sees exactly
// the depth range the rasterizer keeps. Pixel x's centre is px = x + 0.5.
#include <glm/glm.hpp>

#include "frame/frame_data.h"
#include "raytrace/ray_footprint.h"

namespace specula::raytrace {

struct CameraRay {
  Ray ray;            // origin on the near plane, unit direction
  float t_far = 0.0f; // distance from the origin to the far plane along the ray
};

class CameraRays {
 public:
  explicit CameraRays(const frame::CameraData& camera);

  CameraRay through(double px, double py) const;
  // The rays through the centres of the 2x2 quad that holds pixel (x, y): the rasterizer's coarse
  // derivatives (one LOD per quad, as llvmpipe computes them) difference these.
  RayFootprint quad_footprint(int x, int y) const;

 private:
  glm::dmat4 clip_to_world_{1.0};
  double width_ = 1, height_ = 1;
};

}  // namespace specula::raytrace
