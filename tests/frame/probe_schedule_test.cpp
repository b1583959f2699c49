// Probe update scheduling: faces per frame for each policy over many animated frames, checked
// against each policy's definition computed here from the frames themselves (positions seen by
// the test, not the ticks the scheduler reads), and which probes a visible mirror reads.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <bit>
#include <numeric>
#include <optional>

#include "frame/probe_schedule.h"
#include "frame/scene_frames.h"
#include "scene/scene_file.h"

namespace specula::frame {
namespace {

const std::filesystem::path kSource = SPECULA_SOURCE_DIR;

// The frames of a scene made in the test, as the renderer sees them, without a GPU.
struct Frames {
  SceneFrames frames;

  FrameData extract(uint64_t frame_index) { return frames.frame({.frame = frame_index, .width = 160, .height = 90}); }
  scene::LoadedScene& scene() { return frames.scene(); }
  uint64_t entity(std::string_view name) const { return scene::find_entity(frames.scene().world, name).to_bits(); }
};

constexpr float kFar = 4.0f;

// A camera at (0, 1, 6) looking down -z at a mirror sphere (radius 0.3) at (0, 1, 0) that reads
// the probe `probe` there (far 4 m); `extra` adds entities (JSON, leading comma).
Frames probe_scene(const std::string& update, const std::string& extra,
                   const std::string& probe_extra = "", const std::string& mirror_extra = "") {
  const std::string assets = (kSource / "scenes/assets").string();
  const std::string text = fmt::format(R"({{
  "assets": {{"gltf": {{"box": "{0}/box.gltf", "sphere": "{0}/sphere.gltf"}}}},
  "entities": [
    {{"name": "cam", "transform": {{"translation": [0, 1, 6]}}, "camera": {{"fov_y_degrees": 60}}}},
    {{"name": "probe", "transform": {{"translation": [0, 1, 0]}}, {3}
     "probe": {{"mapping": "cube", "size": 16, "near": 0.05, "far": {2}, {1}}}}},
    {{"name": "mirror", "transform": {{"translation": [0, 1, 0], "scale": 0.3}}, "mesh": {{"asset": "sphere"}}, {4}
     "material_override": {{"reflective": {{"reflectivity": 0.9, "probe": "probe"}}}}}}
    {5}
  ]
}})",
                                       assets, update, kFar, probe_extra, mirror_extra, extra);
  return {SceneFrames(scene::load_scene_text(text, kSource / "tests/frame/probe_schedule.json"))};
}

// A unit box (scale 0.5) animated along x between the given keyframes (time, x).
std::string moving_box(const std::string& name, std::initializer_list<std::pair<float, float>> keys) {
  std::string k;
  for (const auto& [t, x] : keys) k += fmt::format("{}{{\"time\": {}, \"translation\": [{}, 1, 0]}}", k.empty() ? "" : ", ", t, x);
  return fmt::format(R"(, {{"name": "{}", "transform": {{"translation": [{}, 1, 0], "scale": 0.5}}, "mesh": {{"asset": "box"}},
       "animation": {{"keyframes": [{}]}}}})",
                     name, keys.begin()->second, k);
}

const DrawItem& draw_of(const FrameData& f, uint64_t entity) {
  for (const DrawItem& d : f.draws)
    if (d.entity == entity) return d;
  throw std::runtime_error("no draw item for the entity");
}

uint32_t faces(uint32_t mask) { return uint32_t(std::popcount(mask)); }

// A hand-built frame with one probe of the given policy, for the policies that ignore the scene.
FrameData frame_with_policy(scene::ProbeUpdatePolicy policy) {
  FrameData f;
  f.probes.push_back({.name = "p", .probe = {.update = policy}});
  return f;
}

TEST(ProbeSchedule, EveryFrameRendersAllFacesEachFrame) {
  for (const uint32_t face_count : {kCubeProbeFaces, kDualParaboloidProbeFaces}) {
    const FrameData f = frame_with_policy({.kind = scene::ProbeUpdate::EveryFrame});
    ProbeUpdateState state;
    for (int n = 0; n < 60; ++n) EXPECT_EQ(plan_probe_update(f, 0, face_count, true, state), (1u << face_count) - 1u);
  }
}

TEST(ProbeSchedule, OnceRendersAllFacesOnTheFirstFrameOnly) {
  const FrameData f = frame_with_policy({.kind = scene::ProbeUpdate::Once});
  ProbeUpdateState state;
  EXPECT_EQ(faces(plan_probe_update(f, 0, 6, true, state)), 6u);
  for (int n = 1; n < 60; ++n) EXPECT_EQ(plan_probe_update(f, 0, 6, true, state), 0u) << "frame " << n;
}

TEST(ProbeSchedule, TimeSlicedRendersKFacesRoundRobin) {
  constexpr int kFrames = 60;
  for (int k = 1; k <= 6; ++k) {
    const FrameData f = frame_with_policy({.kind = scene::ProbeUpdate::TimeSliced, .faces_per_frame = k});
    ProbeUpdateState state;
    std::vector<uint32_t> masks;
    std::array<int, 6> count{};
    for (int n = 0; n < kFrames; ++n) {
      masks.push_back(plan_probe_update(f, 0, 6, true, state));
      EXPECT_EQ(faces(masks.back()), uint32_t(k)) << "k " << k << " frame " << n;
      for (int face = 0; face < 6; ++face) count[size_t(face)] += (masks.back() >> face) & 1;
    }
    // 60 * k face renders spread evenly: 60 frames is a whole number of round robin periods.
    for (int face = 0; face < 6; ++face) EXPECT_EQ(count[size_t(face)], kFrames * k / 6) << "k " << k << " face " << face;
    // A full refresh: any ceil(6 / k) consecutive frames cover every face; when k divides 6, each
    // aligned window of 6 / k frames renders each face exactly once (the masks are disjoint).
    const int window = (6 + k - 1) / k;
    for (int n = 0; n + window <= kFrames; ++n) {
      uint32_t covered = 0;
      int total = 0;
      for (int i = n; i < n + window; ++i) covered |= masks[size_t(i)], total += int(faces(masks[size_t(i)]));
      EXPECT_EQ(covered, 0x3fu) << "k " << k << " window at " << n;
      if (6 % k == 0 && n % window == 0) {
        EXPECT_EQ(total, 6) << "k " << k << " window at " << n;
      }
    }
  }
}

TEST(ProbeSchedule, TimeSlicedWithMoreFacesPerFrameThanTheProbeHasRendersAll) {
  const FrameData f = frame_with_policy({.kind = scene::ProbeUpdate::TimeSliced, .faces_per_frame = 3});
  ProbeUpdateState state;
  for (int n = 0; n < 10; ++n) EXPECT_EQ(plan_probe_update(f, 0, kDualParaboloidProbeFaces, true, state), 0x3u);
}

TEST(ProbeSchedule, UnusedProbeRendersNothingAndKeepsItsPlace) {
  // Used on every third frame only: the round robin advances on used frames alone, and `once`
  // renders on its first used frame, however late.
  const FrameData sliced = frame_with_policy({.kind = scene::ProbeUpdate::TimeSliced, .faces_per_frame = 2});
  const FrameData once = frame_with_policy({.kind = scene::ProbeUpdate::Once});
  ProbeUpdateState sliced_state, once_state;
  uint32_t expected_next = 0;
  bool once_done = false;
  for (int n = 0; n < 30; ++n) {
    const bool used = n % 3 == 2;
    const uint32_t s = plan_probe_update(sliced, 0, 6, used, sliced_state);
    const uint32_t o = plan_probe_update(once, 0, 6, used, once_state);
    if (!used) {
      EXPECT_EQ(s, 0u);
      EXPECT_EQ(o, 0u);
      continue;
    }
    EXPECT_EQ(s, (1u << expected_next) | (1u << ((expected_next + 1) % 6))) << "frame " << n;
    expected_next = (expected_next + 2) % 6;
    EXPECT_EQ(faces(o), once_done ? 0u : 6u) << "frame " << n;
    once_done = true;
  }
}

// Runs an on_change probe over `frames` frames and returns the faces rendered per frame.
std::vector<uint32_t> run_on_change(Frames& frames, int count, std::vector<FrameData>* kept = nullptr) {
  ProbeUpdateState state;
  std::vector<uint32_t> out;
  for (int n = 0; n < count; ++n) {
    FrameData f = frames.extract(uint64_t(n));
    EXPECT_EQ(f.probes.size(), 1u);
    out.push_back(faces(plan_probe_update(f, 0, 6, probes_in_use(f)[0], state)));
    if (kept) kept->push_back(std::move(f));
  }
  return out;
}

// Whether the entity's draw moved between frames n - 1 and n; frame 0 counts (the first render).
bool moved(const std::vector<FrameData>& kept, uint64_t entity, size_t n) {
  return n == 0 || draw_of(kept[n], entity).world != draw_of(kept[n - 1], entity).world;
}

// All faces on frame 0, then nothing.
void expect_first_frame_only(const std::vector<uint32_t>& got) {
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got[0], 6u);
  for (size_t n = 1; n < got.size(); ++n) EXPECT_EQ(got[n], 0u) << "frame " << n;
}

TEST(ProbeSchedule, OnChangeStaticSceneRendersOnceThenNever) {
  Frames frames = probe_scene(R"("update": "on_change")",
                              R"(, {"name": "still_box", "transform": {"translation": [1, 1, 0], "scale": 0.5}, "mesh": {"asset": "box"}})");
  expect_first_frame_only(run_on_change(frames, 60));
}

TEST(ProbeSchedule, OnChangeRendersEachFrameABoxInRangeMoves) {
  // Moves during [0, 1] s and [2, 3] s, still in between and after: frames 0..30, 60..90 move.
  Frames frames = probe_scene(R"("update": "on_change")", moving_box("box", {{0, 1}, {1, 2}, {2, 2}, {3, 1}}));
  std::vector<FrameData> kept;
  const std::vector<uint32_t> got = run_on_change(frames, 120, &kept);
  const uint64_t box = frames.entity("box");
  int moving = 0;
  for (size_t n = 0; n < got.size(); ++n) {
    moving += moved(kept, box, n);
    EXPECT_EQ(got[n], moved(kept, box, n) ? 6u : 0u) << "frame " << n;
  }
  EXPECT_GT(moving, 40);   // both phases of the animation were seen
  EXPECT_LT(moving, 100);
}

TEST(ProbeSchedule, OnChangeIgnoresABoxMovingOutsideFar) {
  // From 10 m to 14 m along x: nearest face 9.5 m away, beyond far = 4 m on every axis.
  Frames frames = probe_scene(R"("update": "on_change")", moving_box("box", {{0, 10}, {2, 14}}));
  std::vector<FrameData> kept;
  const std::vector<uint32_t> got = run_on_change(frames, 60, &kept);
  EXPECT_TRUE(moved(kept, frames.entity("box"), 1));
  expect_first_frame_only(got);
}

TEST(ProbeSchedule, OnChangeRendersTheFrameABoxLeavesRangeThenStops) {
  // From 2 m to 12 m along x over 2 s: the probe must drop the box from its map when it leaves,
  // then ignore it. In range while its near face is within far of the probe (same y and z).
  Frames frames = probe_scene(R"("update": "on_change")", moving_box("box", {{0, 2}, {2, 12}}));
  std::vector<FrameData> kept;
  const std::vector<uint32_t> got = run_on_change(frames, 80, &kept);
  const uint64_t box = frames.entity("box");
  auto in_range = [&](size_t n) { return draw_of(kept[n], box).world_bounds.min.x - kept[n].probes[0].position.x <= kFar; };
  int inside = 0;
  for (size_t n = 0; n < got.size(); ++n) {
    const bool visible_change = n == 0 || (moved(kept, box, n) && (in_range(n) || in_range(n - 1)));
    inside += in_range(n);
    EXPECT_EQ(got[n], visible_change ? 6u : 0u) << "frame " << n;
  }
  EXPECT_GT(inside, 5);
  EXPECT_LT(inside, 40);
}

TEST(ProbeSchedule, OnChangeRendersWhenTheProbeItselfMoves) {
  // The probe moves up during the first second, then stays; its mirror does not move.
  Frames frames = probe_scene(R"("update": "on_change")", "",
                              R"("animation": {"keyframes": [{"time": 0, "translation": [0, 1, 0]}, {"time": 1, "translation": [0, 1.5, 0]}]},)");
  std::vector<FrameData> kept;
  const std::vector<uint32_t> got = run_on_change(frames, 60, &kept);
  for (size_t n = 0; n < got.size(); ++n) {
    const bool moved = n == 0 || kept[n].probes[0].position != kept[n - 1].probes[0].position;
    EXPECT_EQ(got[n], moved ? 6u : 0u) << "frame " << n;
  }
  EXPECT_EQ(got[10], 6u);
  EXPECT_EQ(got[50], 0u);
}

TEST(ProbeSchedule, OnChangeDoesNotSeeTheMirrorThatReadsIt) {
  Frames frames = probe_scene(R"("update": "on_change")", "", "",
                              R"("animation": {"keyframes": [{"time": 0, "translation": [0, 1, 0]}, {"time": 2, "translation": [0, 2, 0]}]},)");
  std::vector<FrameData> kept;
  const std::vector<uint32_t> got = run_on_change(frames, 60, &kept);
  EXPECT_TRUE(moved(kept, frames.entity("mirror"), 30));
  expect_first_frame_only(got);
}

TEST(ProbeSchedule, OnChangeRendersWhenAVisibleEntityIsDespawned) {
  Frames frames = probe_scene(R"("update": "on_change")",
                              R"(, {"name": "still_box", "transform": {"translation": [1, 1, 0], "scale": 0.5}, "mesh": {"asset": "box"}})");
  ProbeUpdateState state;
  EXPECT_EQ(faces(plan_probe_update(frames.extract(0), 0, 6, true, state)), 6u);
  EXPECT_EQ(plan_probe_update(frames.extract(1), 0, 6, true, state), 0u);
  ASSERT_TRUE(frames.scene().world.despawn(scene::find_entity(frames.scene().world, "still_box")));
  EXPECT_EQ(faces(plan_probe_update(frames.extract(2), 0, 6, true, state)), 6u);
  EXPECT_EQ(plan_probe_update(frames.extract(3), 0, 6, true, state), 0u);
}

TEST(ProbeSchedule, OnChangeUnusedProbeCatchesUpWhenUsedAgain) {
  // The box moves during [0, 1] s; the probe is unused for frames 1..39, so it misses the motion
  // while unused and renders once when used again, then stays (the box has stopped).
  Frames frames = probe_scene(R"("update": "on_change")", moving_box("box", {{0, 1}, {1, 2}}));
  ProbeUpdateState state;
  for (int n = 0; n < 60; ++n) {
    const FrameData f = frames.extract(uint64_t(n));
    const bool used = n == 0 || n >= 40;
    const uint32_t got = faces(plan_probe_update(f, 0, 6, used, state));
    EXPECT_EQ(got, (n == 0 || n == 40) ? 6u : 0u) << "frame " << n;
  }
}

TEST(ProbeSchedule, CornellMirrorOnChangeFollowsTheMovingBox) {
  // The bundled scene with its probe switched to on_change: the looping box always moves and is
  // within far (20 m), so every frame re-renders; its mirror (which reads the probe) is ignored.
  Frames frames{SceneFrames(kSource / "scenes/cornell-mirror.json")};
  auto& probe = frames.scene().world.get_mut<scene::EnvironmentProbe>(scene::find_entity(frames.scene().world, "room_probe"));
  probe.update = {.kind = scene::ProbeUpdate::OnChange};
  std::vector<FrameData> kept;
  const std::vector<uint32_t> got = run_on_change(frames, 30, &kept);
  const uint64_t box = frames.entity("moving_box");
  for (size_t n = 0; n < got.size(); ++n) EXPECT_EQ(got[n], moved(kept, box, n) ? 6u : 0u) << "frame " << n;
  EXPECT_EQ(std::accumulate(got.begin(), got.end(), 0u), 6u * 30u);
}

TEST(ProbeSchedule, CornellMirrorProbeIsInUse) {
  Frames frames{SceneFrames(kSource / "scenes/cornell-mirror.json")};
  const FrameData f = frames.extract(0);
  ASSERT_EQ(f.probes.size(), 1u);
  EXPECT_EQ(probes_in_use(f), std::vector<bool>{true});
}

// A frame whose camera at the origin looks down -z, with two probes and one mirror reading
// probe 0 placed at `mirror_at`.
FrameData mirror_frame(glm::vec3 mirror_at, float reflectivity) {
  FrameData f;
  f.camera.position = glm::vec3(0.0f);
  f.camera.view = glm::lookAt(glm::vec3(0.0f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
  f.camera.lens.fov_y_degrees = 60.0f;
  f.camera.lens.near = 0.1f;
  f.camera.lens.far = 50.0f;
  f.camera.width = f.camera.height = 64;
  f.probes.resize(2);
  DrawItem mirror;
  mirror.reflective = scene::Reflective{.reflectivity = reflectivity};
  mirror.probe = 0;
  mirror.world_bounds = {mirror_at - glm::vec3(0.5f), mirror_at + glm::vec3(0.5f)};
  f.draws.push_back(mirror);
  return f;
}

TEST(ProbeSchedule, ProbeInUseOnlyWhenItsMirrorIsVisible) {
  EXPECT_EQ(probes_in_use(mirror_frame({0, 0, -5}, 0.9f)), (std::vector<bool>{true, false}));
  EXPECT_EQ(probes_in_use(mirror_frame({0, 0, 5}, 0.9f)), (std::vector<bool>{false, false}));   // behind
  EXPECT_EQ(probes_in_use(mirror_frame({0, 0, -5}, 0.0f)), (std::vector<bool>{false, false}));  // not a mirror
  // With culling off, as the renderer then draws everything, the mirror behind counts.
  EXPECT_EQ(probes_in_use(mirror_frame({0, 0, 5}, 0.9f), false), (std::vector<bool>{true, false}));
  FrameData env = mirror_frame({0, 0, -5}, 0.9f);
  env.draws[0].probe = -1;  // reads the environment, no probe
  EXPECT_EQ(probes_in_use(env), (std::vector<bool>{false, false}));
}

TEST(ProbeSchedule, CubeRangeReachesTheCornersTheSphereDoesNot) {
  // A small box 0.9 far out on every axis: 1.56 far away, inside the cube faces' far planes.
  const glm::vec3 c(0.9f * kFar);
  const Aabb corner{c - 0.01f, c + 0.01f};
  EXPECT_TRUE(within_probe_range(glm::vec3(0.0f), kFar, kCubeProbeFaces, corner));
  EXPECT_FALSE(within_probe_range(glm::vec3(0.0f), kFar, kDualParaboloidProbeFaces, corner));
  const Aabb axis{{kFar + 0.1f, -1, -1}, {kFar + 1, 1, 1}};  // just past far along +x
  EXPECT_FALSE(within_probe_range(glm::vec3(0.0f), kFar, kCubeProbeFaces, axis));
  EXPECT_FALSE(within_probe_range(glm::vec3(0.0f), kFar, kDualParaboloidProbeFaces, axis));
  const Aabb around{glm::vec3(-100.0f), glm::vec3(100.0f)};  // contains the probe
  EXPECT_TRUE(within_probe_range(glm::vec3(0.0f), kFar, kDualParaboloidProbeFaces, around));
}

}  // namespace
}  // namespace specula::frame
