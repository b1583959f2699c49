// The direct dual-paraboloid warp on a closed room (docs/probes.md, "The direct warp's error
// bound"). The probe is cleared to a sentinel no shading produces (negative radiance) and the room
// drawn without an environment, so a texel inside the disc that keeps the sentinel is one no
// warped triangle covered. Inside the disc: |st| < 1 at the texel centre, uv = (½ + ½s, ½ − ½t).
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "frame/scene_frames.h"
#include "gpu/gpu_test_fixture.h"
#include "render/forward_renderer.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

class ParaboloidWarp : public gpu::testing::GpuTest {};

constexpr gpu::Color kSentinel = {-1.0, -2.0, -3.0, 1.0};

// A quad of `cells` x `cells` quads over x in [-2, 2], y in [0, 3] at z = 0, facing +z.
std::shared_ptr<const scene::ImportedScene> grid_asset(int cells) {
  auto s = std::make_shared<scene::ImportedScene>();
  s->source = "window plug";
  scene::Primitive p;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      p.positions.push_back({-2.0f + 4.0f * float(i) / float(cells), 3.0f * float(j) / float(cells), 0.0f});
      p.normals.push_back({0, 0, 1});
      p.uv0.push_back({float(i) / float(cells), 1.0f - float(j) / float(cells)});
    }
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const uint32_t a = uint32_t(j * (cells + 1) + i), b = a + 1, c = a + uint32_t(cells) + 1, d = c + 1;
      p.indices.insert(p.indices.end(), {a, b, d, a, d, c});  // counter-clockwise seen from +z
    }
  s->meshes.push_back({"plug", {p}});
  return s;
}

// A cornell room's first frame with its probe made a dual-paraboloid of `size` at `position`
// (the scene's own when absent): only the room and the mirror that reads the probe, the room's
// window closed from outside by a quad split as finely as the split room's walls, and no
// environment, so that the probe sees nothing but surfaces.
frame::FrameData room(const std::string& scene, int size, std::optional<glm::vec3> position = std::nullopt) {
  frame::FrameData f = frame::load_frame(testing::source_path(scene), {.frame = 0, .width = 64, .height = 36});
  f.environment.reset();
  std::erase_if(f.draws, [](const frame::DrawItem& d) {
    return !d.reflective && !std::filesystem::path(d.asset->source).filename().string().starts_with("room");
  });
  f.draws.push_back(testing::quad_item(grid_asset(16), glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -2.01f)),
                                       glm::vec3(0.5f)));
  for (frame::ProbeData& p : f.probes) {
    p.probe.mapping = envmap::Mapping::DualParaboloid;
    p.probe.size = size;
    if (position) p.position = *position;
  }
  return f;
}

struct Coverage {
  int uncovered = 0;  // texels whose centre is inside the disc that hold the sentinel
  int inside = 0;     // texels whose centre is inside the disc
  ProbeReport report;
};

Coverage render_coverage(const gpu::Device& device, gpu::Queue& queue, const frame::FrameData& frame, ParaboloidMethod method) {
  ForwardRenderer renderer(device, queue);
  const RenderedFrame rendered = renderer.render(frame, {.paraboloid = method, .probe_clear = kSentinel, .read_back = false});
  Coverage out{.report = rendered.probes.at(0)};
  const std::optional<envmap::EnvMap> map = renderer.read_probe(frame.probes.at(0).name);
  if (!map) {
    ADD_FAILURE() << "the probe was not rendered";
    return out;
  }
  for (int layer = 0; layer < int(map->layers.size()); ++layer) {
    const Image& image = map->layers[size_t(layer)];
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const glm::dvec2 uv((x + 0.5) / image.width, (y + 0.5) / image.height);
        const glm::dvec2 st(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
        if (glm::dot(st, st) >= 1.0) continue;  // the gutter outside the disc
        ++out.inside;
        const float* px = &image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * size_t(image.channels)];
        if (px[0] == float(kSentinel.r) && px[1] == float(kSentinel.g) && px[2] == float(kSentinel.b)) ++out.uncovered;
      }
  }
  return out;
}

TEST_F(ParaboloidWarp, TwoTrianglesPerWallLeaveUncoveredTexelsUnlessTheBoundIsChecked) {
  const frame::FrameData frame = room("scenes/cornell-mirror.json", 64);
  // The failure itself: forced to warp, the long edges' straight chords leave crescents inside the disc.
  const Coverage forced = render_coverage(device, queue, frame, ParaboloidMethod::DirectAlways);
  EXPECT_TRUE(forced.report.paraboloid_direct);
  EXPECT_GT(forced.uncovered, 0);
  // Checked (the default): the bound far exceeds half a texel, so the probe is converted from the cube.
  const Coverage checked = render_coverage(device, queue, frame, ParaboloidMethod::Direct);
  ASSERT_TRUE(checked.report.paraboloid_bound);
  EXPECT_GT(checked.report.paraboloid_bound->error_texels, frame::kParaboloidWarpToleranceTexels);
  EXPECT_FALSE(checked.report.paraboloid_direct);
  EXPECT_TRUE(checked.report.converted);
  EXPECT_EQ(checked.uncovered, 0) << "of " << checked.inside << " texels inside the disc";
  std::printf("cornell-mirror, size 64: %d of %d texels inside the disc uncovered by the forced warp; "
              "largest edge %.1f degrees, bound %.3g texels\n",
              forced.uncovered, forced.inside, glm::degrees(checked.report.paraboloid_bound->edge_radians),
              checked.report.paraboloid_bound->error_texels);
}

TEST_F(ParaboloidWarp, BelowTheBoundTheWarpIsUsedAndCoversTheDisc) {
  // The split room seen from its centre: every edge subtends little enough that the bound stays
  // within the tolerance at this size, so the checked method warps, and covers every texel.
  const glm::vec3 centre(0.0f, 1.5f, 0.0f);
  const Coverage fine = render_coverage(device, queue, room("scenes/cornell-mirror-fine.json", 64, centre), ParaboloidMethod::Direct);
  ASSERT_TRUE(fine.report.paraboloid_bound);
  EXPECT_LE(fine.report.paraboloid_bound->error_texels, frame::kParaboloidWarpToleranceTexels);
  EXPECT_TRUE(fine.report.paraboloid_direct);
  EXPECT_EQ(fine.uncovered, 0) << "of " << fine.inside << " texels inside the disc";
  // The same place in the coarse room: above the bound, and warping it anyway leaves holes.
  const Coverage coarse = render_coverage(device, queue, room("scenes/cornell-mirror.json", 64, centre), ParaboloidMethod::DirectAlways);
  EXPECT_GT(coarse.report.paraboloid_bound->error_texels, frame::kParaboloidWarpToleranceTexels);
  EXPECT_GT(coarse.uncovered, 0);
  std::printf("from the centre, size 64: split room bound %.3g texels (largest edge %.1f degrees), %d uncovered; "
              "two-triangle room bound %.3g texels, %d uncovered\n",
              fine.report.paraboloid_bound->error_texels, glm::degrees(fine.report.paraboloid_bound->edge_radians),
              fine.uncovered, coarse.report.paraboloid_bound->error_texels, coarse.uncovered);
}

}  // namespace
}  // namespace specula::render
