#pragma once
// The Embree scene of one extracted frame (frame/frame_data.h): one triangle geometry (its own
// bottom-level BVH) per distinct glTF primitive, and one instance of it per DrawItem carrying the
// item's world matrix. Instance i of the top-level scene is draws[i], so a hit names its DrawItem.
//
// When objects move, update() writes the new transforms into the instances and recommits the
// top-level scene only: the per-primitive BVHs are never touched (Embree's REFIT quality applies to
// vertex-buffer changes, which instancing avoids). rebuild() starts from scratch. Both report
// their cost; `specula bench-trace` charts them.
#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

#include "frame/face_culling.h"
#include "frame/frame_data.h"
#include "raytrace/embree_device.h"

namespace specula::raytrace {

struct RayLanes;  // raytrace/ray_lanes.h
struct HitLanes;

struct TraceSceneOptions {
  // Top-level BVH for scenes whose objects move every frame: RTC_SCENE_FLAG_DYNAMIC with
  // RTC_BUILD_QUALITY_LOW commits faster and traces a little slower.
  bool dynamic = false;
  // The widest packet intersect_coherent may use (16, 8, 4; 1: one ray at a time), below what the
  // CPU runs natively. Tests force each width; everything else leaves the default.
  int max_packet_width = 16;
};

// A DrawItem as the tracer shades it, with the matrices derived once.
struct TraceInstance {
  frame::DrawItem draw;
  glm::mat3 normal_matrix{1.0f};  // inverse transpose of the world matrix's upper 3x3
  frame::FaceCulling culling;      // which faces the rasterizer draws (frame/face_culling.h)
  float front_face_sign = 1.0f;   // -1 when culling.mirrored: clockwise triangles are then front faces
  bool traced = false;            // false for primitives without triangles (no Embree instance)
};

struct Hit {
  uint32_t instance = 0;   // index into FrameData::draws
  uint32_t triangle = 0;   // triangle index within the primitive
  float u = 0, v = 0;      // Embree barycentrics: p = (1-u-v) p0 + u p1 + v p2
  float t = 0;             // ray parameter (world units when the direction is unit length)
};

// Embree ray masks (rtcSetGeometryMask on each instance) that let a probe's bake skip the surfaces
// reading that probe without a second intersection: an instance that reads probe p < 31 carries
// bit 1 + p, every other instance bit 0. Probes from 31 on share bit 0, so for them the tracer's
// exact per-hit test (Tracer, "a probe does not see its readers") does the work alone.
inline constexpr uint32_t kMaskAll = 0xFFFFFFFFu;
uint32_t instance_mask(int probe);
// The ray mask that hides the instances reading `probe` (-1: hides nothing).
uint32_t ray_mask_without(int probe);

// The most rays TraceScene::intersect_coherent takes at once: Embree's widest packet.
inline constexpr size_t kCoherentRays = 16;

struct UpdateCost {
  double milliseconds = 0;
  uint32_t moved_instances = 0;
  bool rebuilt = false;  // true when update() had to fall back to a rebuild
};

class TraceScene {
 public:
  explicit TraceScene(const frame::FrameData& frame, const TraceSceneOptions& options = {});
  ~TraceScene();
  TraceScene(const TraceScene&) = delete;
  TraceScene& operator=(const TraceScene&) = delete;

  // Moves the instances to `frame`'s world matrices. The frame must draw the same primitives in the
  // same order (the same entities, animated); otherwise this rebuilds and says so.
  UpdateCost update(const frame::FrameData& frame);
  // Throws everything away and builds `frame` from scratch (bottom-level BVHs included).
  UpdateCost rebuild(const frame::FrameData& frame);

  // Closest hit along origin + t * direction for t in [t_near, t_far] among the instances whose
  // mask shares a bit with `mask`; direction need not be unit.
  std::optional<Hit> intersect(const glm::vec3& origin, const glm::vec3& direction, float t_near, float t_far,
                               uint32_t mask = kMaskAll) const;
  // The closest hits of rays [0, count) of `rays` (count at most kCoherentRays), answered lane by
  // lane in `hits` (ray_lanes.h): rays from one origin or nearby ones, in nearby directions (a
  // tile of a probe's texels), traced together as one Embree packet (rtcIntersect16, 8 or 4, the
  // widest the CPU runs natively; one by one where none is), so that they walk the BVH together
  // and share its node loads. Embree's packet is filled from the lanes and read back into them,
  // with no per-ray Hit in between. Lane i answers ray i: the hit intersect() gives that ray
  // alone, to float rounding, except where a ray meets two surfaces at one distance (a box's edge
  // on the floor), a tie a packet may break the other way. Lanes from `count` on are set as
  // misses (zero fields), so that lane code may read whole vectors.
  void intersect_coherent(const RayLanes& rays, size_t count, float t_near, float t_far, uint32_t mask,
                          HitLanes& hits) const;

  const TraceInstance& instance(uint32_t index) const { return instances_[index]; }
  size_t instance_count() const { return instances_.size(); }
  size_t distinct_primitive_count() const { return bottom_levels_.size(); }
  uint64_t triangle_count() const { return triangle_count_; }  // over all instances

 private:
  using PrimitiveKey = std::tuple<const scene::ImportedScene*, uint32_t, uint32_t>;
  void build(const frame::FrameData& frame);
  void release();
  RTCScene bottom_level(const frame::DrawItem& draw);

  EmbreeDevice device_;
  int packet_width_ = 1;  // the packet intersect_coherent uses: native width, at most max_packet_width
  TraceSceneOptions options_;
  RTCScene top_ = nullptr;
  std::map<PrimitiveKey, RTCScene> bottom_levels_;
  std::vector<TraceInstance> instances_;
  std::vector<RTCGeometry> instance_geometries_;  // parallel to instances_; nullptr when untraced
  uint64_t triangle_count_ = 0;
};

// The matrices of TraceInstance for a world matrix.
TraceInstance make_trace_instance(const frame::DrawItem& draw);

}  // namespace specula::raytrace
