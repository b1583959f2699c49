// Soak (ctest -L soak; not run by CI or the default preset): SPECULA_SOAK_FRAMES (default 10,000)
// animated frames of scenes/probe-field.json, whose probe updates every frame. A tenth of the
// objects move on circles every frame, so the probe's faces, culling and sorting change each time.
// After a warm-up, resident memory may grow by at most 5% and the median frame time of the last
// 1,000 frames may exceed that of the first 1,000 by at most 25% (a leak or a list that grows
// frame by frame shows as both); the validation layer stays silent throughout. Frame time is this
// process's CPU time (all its threads, lavapipe's included): on a shared machine the wall clock
// of a ten-minute run follows the other processes' load, which says nothing about drift. The
// wall-clock medians and the load averages at both ends are printed beside it.
#include <gtest/gtest.h>
#include <time.h>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "frame/frustum.h"
#include "frame/scene_frames.h"
#include "gpu/gpu_test_fixture.h"
#include "render/forward_renderer.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

class Soak : public gpu::testing::GpuTest {};

double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

double load_average() {
  double load = 0;
  return getloadavg(&load, 1) == 1 ? load : -1.0;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Frame `n` of the field with every tenth item moved along a circle of 0.3 m about its place.
frame::FrameData animated(const frame::FrameData& base, uint64_t n) {
  frame::FrameData f = base;
  f.frame_index = n;
  for (size_t i = 0; i < f.draws.size(); i += 10) {
    const float a = 0.05f * float(n) + float(i);
    const glm::mat4 move = glm::translate(glm::mat4(1.0f), 0.3f * glm::vec3(std::cos(a), 0.0f, std::sin(a)));
    f.draws[i].world = move * f.draws[i].world;
    f.draws[i].world_bounds = frame::transform_aabb(move, f.draws[i].world_bounds);
  }
  return f;
}

TEST_F(Soak, ProbeFieldRunsFlatInMemoryAndTime) {
  const char* env = std::getenv("SPECULA_SOAK_FRAMES");
  const uint64_t frames = env ? std::strtoull(env, nullptr, 10) : 10000;
  constexpr uint64_t kWarmUp = 200, kWindow = 1000;
  ASSERT_GE(frames, kWarmUp + 2 * kWindow) << "SPECULA_SOAK_FRAMES too small";
  frame::SceneFrames scene(testing::source_path("scenes/probe-field.json"));
  const frame::FrameData base = scene.frame({.frame = 0, .width = 64, .height = 36});
  ASSERT_FALSE(base.probes.empty());
  ForwardRenderer renderer(device, queue);
  std::vector<double> cpu_ms, wall_ms;
  double warm_mb = 0, warm_load = 0;
  for (uint64_t n = 0; n < frames; ++n) {
    const frame::FrameData f = animated(base, n);
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_ms();
    const RenderedFrame out = renderer.render(f, {.read_back = false});
    device.poll(false);
    cpu_ms.push_back(process_cpu_ms() - cpu_start);
    wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    ASSERT_EQ(out.probes.size(), base.probes.size());
    if (n + 1 == kWarmUp) warm_mb = resident_mb(), warm_load = load_average();
    if ((n + 1) % 1000 == 0) std::fprintf(stderr, "soak: frame %llu, %.1f MB resident\n", (unsigned long long)(n + 1), resident_mb());
  }
  const double end_mb = resident_mb();
  const auto first_window = [](const std::vector<double>& v) {
    return median({v.begin() + long(kWarmUp), v.begin() + long(kWarmUp + kWindow)});
  };
  const auto last_window = [](const std::vector<double>& v) { return median({v.end() - long(kWindow), v.end()}); };
  const double first = first_window(cpu_ms), last = last_window(cpu_ms);
  std::printf("soak: %llu frames; resident %.1f MB after warm-up, %.1f MB at the end (%+.1f%%); "
              "median CPU time per frame %.2f ms first, %.2f ms last (%+.1f%%); wall clock %.2f ms, %.2f ms; "
              "load average %.1f, %.1f\n",
              (unsigned long long)frames, warm_mb, end_mb, 100.0 * (end_mb / warm_mb - 1.0), first, last,
              100.0 * (last / first - 1.0), first_window(wall_ms), last_window(wall_ms), warm_load, load_average());
  EXPECT_LE(end_mb, 1.05 * warm_mb);
  EXPECT_LE(last, 1.25 * first);
}

}  // namespace
}  // namespace specula::render
