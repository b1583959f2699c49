#include "viewer/box_overlay.h"

#include <imgui.h>

#include <glm/glm.hpp>

namespace specula::viewer {

std::vector<ScreenSegment> project_box_edges(const scene::Box& box, const frame::CameraData& camera) {
  const glm::mat4 clip_from_world = camera.view_projection();
  const auto corner = [&](int i) {
    return glm::vec3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
  };
  const auto pixel = [&](const glm::vec4& clip) {
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;  // Vulkan clip space: y already points down
    return glm::vec2((ndc.x * 0.5f + 0.5f) * float(camera.width), (ndc.y * 0.5f + 0.5f) * float(camera.height));
  };
  std::vector<ScreenSegment> segments;
  for (int i = 0; i < 8; ++i)
    for (int axis = 1; axis < 8; axis <<= 1) {
      if (i & axis) continue;  // each edge once, from its corner with the smaller coordinate
      glm::vec4 a = clip_from_world * glm::vec4(corner(i), 1.0f), b = clip_from_world * glm::vec4(corner(i | axis), 1.0f);
      // In front of the near plane is z >= 0 (depth 0..1); cut the edge where it crosses.
      if (a.z < 0 && b.z < 0) continue;
      if (a.z < 0) a = a + (b - a) * (a.z / (a.z - b.z));
      if (b.z < 0) b = b + (a - b) * (b.z / (b.z - a.z));
      segments.push_back({pixel(a), pixel(b)});
    }
  return segments;
}

void draw_probe_boxes(ImDrawList& list, const frame::FrameData& frame, int probe) {
  if (probe < 0 || size_t(probe) >= frame.probes.size()) return;
  const scene::EnvironmentProbe& p = frame.probes[size_t(probe)].probe;
  const auto draw = [&](const scene::Box& box, ImU32 colour) {
    for (const ScreenSegment& s : project_box_edges(box, frame.camera))
      list.AddLine(ImVec2(s.a.x, s.a.y), ImVec2(s.b.x, s.b.y), colour, 2.0f);
  };
  if (p.parallax_box) draw(*p.parallax_box, IM_COL32(255, 220, 40, 255));
  if (p.influence_box) draw(*p.influence_box, IM_COL32(60, 220, 255, 255));
}

}  // namespace specula::viewer
