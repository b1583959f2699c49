#pragma once
// A probe's boxes (its parallax box and influence box) drawn as lines over the 3D view: the twelve
// edges projected by the frame's camera, each clipped to the near plane first so an edge that
// passes behind the camera still draws its visible part.
#include <glm/vec2.hpp>

#include <vector>

#include "frame/frame_data.h"
#include "scene/probe.h"

struct ImDrawList;

namespace specula::viewer {

struct ScreenSegment {
  glm::vec2 a, b;  // pixels, (0, 0) the top-left corner of the image
};

// The visible parts of the box's edges in the camera's image (its width and height).
std::vector<ScreenSegment> project_box_edges(const scene::Box& box, const frame::CameraData& camera);

// The parallax box (yellow) and influence box (cyan) of frame.probes[probe], where it has them.
void draw_probe_boxes(ImDrawList& list, const frame::FrameData& frame, int probe);

}  // namespace specula::viewer
