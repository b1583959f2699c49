#include "frame/paraboloid_warp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "frame/probe_schedule.h"

namespace specula::frame {

double paraboloid_warp_error_texels(double edge_radians, int size) {
  const double theta = std::max(0.0, edge_radians);
  // An edge that reaches 90° or more behind the rim can end at the back pole, where the warp's
  // scale 1 / (1 + z) has no bound; an image longer than half a circle has no sagitta bound.
  if (theta >= 0.5 * M_PI) return std::numeric_limits<double>::infinity();
  const double arc = theta / (1.0 - std::sin(theta));  // the image's length bound, in st units
  if (arc >= M_PI) return std::numeric_limits<double>::infinity();
  return 0.5 * double(size) * (1.0 - std::cos(0.5 * arc));
}

double largest_edge_angle(const FrameData& frame, int probe_index) {
  const glm::dvec3 centre = frame.probes[size_t(probe_index)].position;
  double largest = 0.0;
  for (const DrawItem& item : frame.draws) {
    if (!probe_sees(frame, probe_index, kDualParaboloidProbeFaces, item)) continue;
    const scene::Primitive& prim = item.geometry();
    const glm::dmat4 world(item.world);
    auto direction = [&](uint32_t index) { return glm::dvec3(world * glm::dvec4(prim.positions[index], 1.0)) - centre; };
    for (size_t t = 0; t + 2 < prim.indices.size(); t += 3) {
      const glm::dvec3 d[3] = {direction(prim.indices[t]), direction(prim.indices[t + 1]), direction(prim.indices[t + 2])};
      for (int e = 0; e < 3; ++e) {
        const glm::dvec3& a = d[e];
        const glm::dvec3& b = d[(e + 1) % 3];
        // atan2 of |a × b| and a · b: accurate for small and for nearly opposite directions.
        largest = std::max(largest, std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
      }
    }
  }
  return largest;
}

ParaboloidWarpBound ParaboloidWarpCheck::bound(const FrameData& frame, int probe_index) {
  const ProbeData& probe = frame.probes[size_t(probe_index)];
  scratch_.clear();
  for (const DrawItem& item : frame.draws)
    if (probe_sees(frame, probe_index, kDualParaboloidProbeFaces, item))
      scratch_.push_back({item.asset.get(), item.mesh, item.primitive, item.world});
  recomputed_ = !valid_ || position_ != probe.position || scratch_ != seen_;
  if (recomputed_) {
    edge_radians_ = largest_edge_angle(frame, probe_index);
    position_ = probe.position;
    std::swap(seen_, scratch_);
    valid_ = true;
  }
  return {edge_radians_, paraboloid_warp_error_texels(edge_radians_, probe.probe.size)};
}

}  // namespace specula::frame
