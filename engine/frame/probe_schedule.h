#pragma once
// Probe update scheduling (docs/probes.md): which faces of which probe the renderer draws this
// frame, from the probe's update policy, whether anything visible reads it, and the ECS change
// ticks that extract copied into the frame. Pure CPU logic over FrameData; no GPU.
//
//   std::vector<ProbeUpdateState> states(frame.probes.size());   // kept across frames
//   const std::vector<bool> used = probes_in_use(frame);
//   for (int p = 0; p < int(frame.probes.size()); ++p) {
//     const uint32_t faces = plan_probe_update(frame, p, 6, used[p], states[p]);
//     for (uint32_t f = 0; f < 6; ++f) if (faces & (1u << f)) render_face(p, f);
//   }
#include <cstdint>
#include <vector>

#include "frame/frame_data.h"

namespace specula::frame {

// Faces of a cube-based probe (envmap cube order) and of a directly rendered dual-paraboloid one.
inline constexpr uint32_t kCubeProbeFaces = 6;
inline constexpr uint32_t kDualParaboloidProbeFaces = 2;
// The face mask is a uint32_t, and no mapping has more faces than a cube.
inline constexpr uint32_t kMaxProbeFaces = 6;

// Kept by the renderer for each probe across frames. Value-initialised means "never rendered".
struct ProbeUpdateState {
  bool ever_rendered = false;   // some face has been rendered
  uint32_t next_face = 0;       // time_sliced: the next face of the round robin
  uint64_t seen_tick = 0;       // on_change: FrameData::change_tick of the last update
  // on_change: an order-independent hash of the draw items the probe could see at its last
  // update (see plan_probe_update). A change in that set without a newer tick (an item that
  // moved out of range, or was despawned) still needs a re-render: the map shows it.
  uint64_t seen_items_hash = 0;
};

// Which of the probe's faces to render this frame: bit f = face f. face_count is 6 for
// cube-based probes (faces in envmap cube order) and 2 for directly rendered dual-paraboloid
// probes. `used`: some reflective draw visible this frame reads the probe (probes_in_use);
// unused probes render nothing and keep their state, so they pick up where they left off when
// they are used again (an on_change probe then re-renders if anything changed meanwhile).
//
//  every_frame: all faces.
//  once:        all faces on the first used frame, then never.
//  time_sliced: k = faces_per_frame clamped to [1, face_count]; k faces per frame in round robin
//               order, wrapping across the end (k = 4 of 6: faces 0-3, then 4,5,0,1, then
//               2-5). Every frame costs exactly k faces; any ceil(face_count / k) consecutive
//               used frames render every face, and over face_count / gcd(face_count, k) frames
//               each face is rendered k / gcd times. The first refresh is not special: until it
//               completes, faces not yet rendered hold whatever the renderer cleared them to.
//               k >= face_count (a dual-paraboloid probe with k = 3) renders all faces.
//  on_change:   all faces when never rendered, when the probe's own transform changed
//               (ProbeData::changed_tick > seen_tick), when a draw item the probe can see has
//               changed_tick > seen_tick, or when the set of draw items it can see differs from
//               that of its last update (one left its range or was despawned). "Can see": the
//               item's world_bounds reach the probe's far range and the item does not read this
//               very probe (DrawItem::probe == probe_index; the probe does not see it). The far
//               range is the cube |p - position|_inf <= far for 6 faces (each cube face clips
//               at a far *plane*, so geometry in the cube's corners, up to far * sqrt(3) away,
//               is visible) and the sphere |p - position| <= far for 2 faces (the paraboloid
//               pass clips at a radial distance). Lights, the environment and materials carry
//               no change ticks in FrameData, so changing them alone does not trigger.
// Updates `state` whenever a face is rendered (seen_tick = frame.change_tick). Preconditions:
// 0 <= probe_index < frame.probes.size(), 1 <= face_count <= kMaxProbeFaces.
uint32_t plan_probe_update(const FrameData& frame, int probe_index, uint32_t face_count, bool used,
                           ProbeUpdateState& state);

// For each probe of frame.probes: whether a reflective draw (reflective && reflectivity > 0)
// that reads it survives culling against the camera frustum (frame/frustum.h: the same
// conservative box test the forward renderer uses). With frustum_culling false (the renderer's
// RenderOptions::frustum_culling off) every read probe counts, since every draw is then drawn.
std::vector<bool> probes_in_use(const FrameData& frame, bool frustum_culling = true);
// The same rule over a camera view already culled: `visible[i]` says whether frame.draws[i]
// survived (the forward renderer passes its own queue's culling, so it culls once).
std::vector<bool> probes_in_use(const FrameData& frame, const std::vector<bool>& visible);

// on_change's visibility rule, exposed for tests and tools: whether `box` reaches the far range
// of a probe at `position` rendered with `face_count` faces (see plan_probe_update).
bool within_probe_range(const glm::vec3& position, float far, uint32_t face_count, const Aabb& box);

// The one rule for what a probe renders: probe `probe_index` of `frame` sees `item` when the item
// does not read it (a probe's own mirror is not in its view) and is within its range. The probe
// passes draw these items; on_change watches exactly these for changes.
bool probe_sees(const FrameData& frame, int probe_index, uint32_t face_count, const DrawItem& item);

}  // namespace specula::frame
