// A warm frame allocates nothing per draw: heap allocations counted (by replacing the global
// operator new in this test binary) in each stage of a frame of scenes/gallery.json with probes,
// against the same frame with every draw item twice. The second frame prepares, queues and
// records twice the draws; no stage may allocate more for it.
//
// What is counted: every C++ heap allocation on the rendering thread during those two stages
// except those made inside the Khronos validation layer (a C++ library in this process that
// allocates for each command it checks; the test keeps it on, and a caller within it is found by
// walking the stack). Lavapipe's own command memory is allocated with malloc and is not counted.
// Submissions allocate now and then whatever the draw count (the device's in-flight deque grows
// by blocks), so each count is the least over a few frames.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <execinfo.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "frame/scene_frames.h"
#include "gpu/gpu_test_fixture.h"
#include "render/forward_renderer.h"
#include "render_test_support.h"

namespace {

thread_local bool counting = false;
thread_local uint64_t allocations = 0;

bool called_from_validation_layer() {
  void* frames[12];
  const int n = backtrace(frames, 12);
  for (int i = 1; i < n; ++i) {
    Dl_info info;
    if (dladdr(frames[i], &info) && info.dli_fname && std::strstr(info.dli_fname, "VkLayer_khronos_validation"))
      return true;
  }
  return false;
}

void count_allocation() {
  if (!counting) return;
  counting = false;  // the stack walk must not count itself
  if (!called_from_validation_layer()) ++allocations;
  counting = true;
}

void* allocate(std::size_t size) {
  count_allocation();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  count_allocation();
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  count_allocation();
  return std::malloc(size ? size : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace specula::render {
namespace {

class RecordAllocation : public gpu::testing::GpuTest {};

// Heap allocations per stage of one frame.
class AllocationCounter : public FrameStageObserver {
 public:
  void begin(FrameStage) override {
    allocations = 0;
    counting = true;
  }
  void end(FrameStage stage) override {
    counting = false;
    counts[size_t(stage)] = std::min(counts[size_t(stage)], allocations);
  }
  uint64_t counts[5] = {UINT64_MAX, UINT64_MAX, UINT64_MAX, UINT64_MAX, UINT64_MAX};
};

// scenes/gallery.json with a cube probe updated every frame at each mirror, which reads it.
frame::FrameData gallery_with_probes() {
  frame::FrameData f = frame::load_frame(testing::source_path("scenes/gallery.json"), {.width = 96, .height = 54});
  for (frame::DrawItem& item : f.draws) {
    if (!item.is_mirror()) continue;
    frame::ProbeData probe{.name = "probe " + std::to_string(f.probes.size()),
                           .position = 0.5f * (item.world_bounds.min + item.world_bounds.max)};
    probe.probe = {.mapping = envmap::Mapping::Cube, .size = 16, .near = 0.05f, .far = 30.0f,
                   .update = {.kind = scene::ProbeUpdate::EveryFrame}};
    item.probe = int(f.probes.size());
    f.probes.push_back(probe);
  }
  return f;
}

frame::FrameData twice(const frame::FrameData& f) {
  frame::FrameData out = f;
  out.draws.insert(out.draws.end(), f.draws.begin(), f.draws.end());
  return out;
}

TEST_F(RecordAllocation, RecordingAllocatesNothingPerDraw) {
  const frame::FrameData single = gallery_with_probes();
  const frame::FrameData doubled = twice(single);
  ASSERT_GE(single.probes.size(), 2u) << "gallery.json should have mirrors";
  for (const ProbeFaces faces : {ProbeFaces::PerFace, ProbeFaces::Multiview}) {
    SCOPED_TRACE(faces == ProbeFaces::PerFace ? "per-face probe passes" : "multiview probe passes");
    ForwardRenderer renderer(device, queue);
    AllocationCounter counted[2];
    RenderedFrame frames[2];
    // Warm first: assets, pipelines and probe textures made, pooled storage grown to the larger frame.
    for (int round = 0; round < 2; ++round)
      for (int which = 0; which < 2; ++which) frames[which] = renderer.render(which ? doubled : single, {.probe_faces = faces});
    for (int round = 0; round < 4; ++round)
      for (int which = 0; which < 2; ++which)
        frames[which] = renderer.render(which ? doubled : single,
                                        {.probe_faces = faces, .read_back = false, .stage_observer = &counted[which]});
    ASSERT_EQ(frames[1].stats.drawn, 2 * frames[0].stats.drawn);
    ASSERT_GT(frames[0].stats.drawn, 10u);
    uint64_t probe_triangles[2] = {};
    for (int which = 0; which < 2; ++which)
      for (const ProbeReport& p : frames[which].probes) probe_triangles[which] += p.triangles_submitted;
    ASSERT_GT(probe_triangles[0], 0u);
    ASSERT_EQ(probe_triangles[1], 2 * probe_triangles[0]);
    constexpr const char* kStageNames[] = {"prepare", "queue", "probes", "record", "submit"};
    for (const FrameStage stage :
         {FrameStage::Prepare, FrameStage::Queue, FrameStage::Probes, FrameStage::Record, FrameStage::Submit}) {
      const uint64_t single_count = counted[0].counts[size_t(stage)], doubled_count = counted[1].counts[size_t(stage)];
      std::printf("%s stage: %llu allocations for %u camera draws, %llu for %u\n", kStageNames[size_t(stage)],
                  (unsigned long long)single_count, frames[0].stats.drawn, (unsigned long long)doubled_count,
                  frames[1].stats.drawn);
      EXPECT_LE(doubled_count, single_count) << "allocations grow with the draw count";
    }
  }
}

}  // namespace
}  // namespace specula::render
