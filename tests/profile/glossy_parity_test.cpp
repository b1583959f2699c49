// Glossy reflections end to end (docs/probes.md, "The reflection term"): scenes/glossy.json's four
// spheres (roughness 0.1, 0.25, 0.5 and 0.8, each with its own cube probe) rendered by `specula
// render` (prefiltered probe levels, split sum) against `specula trace --spp` (the GGX lobe
// sampled), on each sphere's pixels. Each must reach its stated PSNR, and beat the same frame
// rendered with mirror lookups (roughness 0) by a margin that grows with roughness: the
// prefiltered reflection, not the mirror, is what matches the lobe.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"
#include "frame/scene_frames.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/reflective_mask.h"
#include "scene/scene_file.h"
#include "support/cli.h"
#include "support/display_psnr.h"

namespace specula {
namespace {

using test_support::display_values;
using test_support::masked_psnr;
using test_support::run_specula;

constexpr uint32_t kWidth = 320, kHeight = 180;
constexpr uint32_t kSpp = 256;

struct Sphere {
  double roughness;
  double min_psnr_db;    // raster against the trace on this sphere's pixels
  double min_gain_db;    // over the mirror lookup's PSNR on the same pixels
};
// Probe i of scenes/glossy.json is read by the sphere of roughness kSpheres[i]. The bounds lie
// 1.5 dB under what lavapipe measured (23.2, 21.9, 27.0, 26.8 dB; mirror lookups 21.9, 19.7, 17.9,
// 17.8 dB): the split sum's n = v = r assumption, box parallax applied to the lobe's axis only,
// the 256-spp reference's own noise. The low roughnesses lost about 2 dB (from 25.0 and 24.1) when
// the metallic-roughness BRDF landed; likely causes, not isolated: the point lights' sharp GGX
// highlights on these metal spheres, shaded once per pixel by the rasterizer (MSAA 4 measured the
// same: it does not supersample shading) but averaged over 256 rays by the tracer, and the room's
// view-dependent specular, which a probe holds as seen from its centre.
constexpr std::array<Sphere, 4> kSpheres = {{{0.1, 21.7, 0.3}, {0.25, 20.4, 0.8}, {0.5, 25.5, 4.0}, {0.8, 25.3, 5.0}}};

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SPECULA_BINARY_DIR) / "tests/profile/scratch" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path render(const std::filesystem::path& scene, const std::filesystem::path& png) {
  const auto r = run_specula({"render", scene.string(), "-o", png.string(), "--width", std::to_string(kWidth), "--height",
                              std::to_string(kHeight)});
  EXPECT_EQ(r.exit_code, 0) << r.output();
  return png;
}

TEST(GlossyParity, PrefilteredProbesMatchTheTracedLobePerRoughness) {
  const std::filesystem::path dir = scratch("glossy");
  const std::filesystem::path scene = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes/glossy.json";
  // The same scene with every material a mirror: what the renderer showed before glossy lookups.
  scene::LoadedScene mirrors = scene::load_scene(scene);
  mirrors.world.each<scene::MaterialOverride>([](ecs::Entity, scene::MaterialOverride& m) {
    if (m.reflective) m.roughness = 0.0f;
  });
  const std::filesystem::path mirror_scene = dir / "glossy-as-mirrors.json";
  scene::save_scene(mirrors, mirror_scene);

  const Image glossy = display_values(render(scene, dir / "glossy.png"));
  const Image mirror = display_values(render(mirror_scene, dir / "mirror.png"));
  const std::filesystem::path reference_png = dir / "reference.png";
  const auto t = run_specula({"trace", scene.string(), "-o", reference_png.string(), "--width", std::to_string(kWidth),
                              "--height", std::to_string(kHeight), "--spp", std::to_string(kSpp)});
  ASSERT_EQ(t.exit_code, 0) << t.output();
  const Image reference = display_values(reference_png);

  const frame::FrameData frame = frame::load_frame(scene, {.width = kWidth, .height = kHeight});
  ASSERT_EQ(frame.probes.size(), kSpheres.size());
  const raytrace::FrameTracer tracer(frame);
  for (size_t p = 0; p < kSpheres.size(); ++p) {
    const Sphere& sphere = kSpheres[p];
    SCOPED_TRACE(fmt::format("roughness {}", sphere.roughness));
    const std::vector<uint8_t> mask = raytrace::reflective_pixel_mask(tracer, 0, int(p));
    const double glossy_db = masked_psnr(glossy, reference, mask), mirror_db = masked_psnr(mirror, reference, mask);
    std::printf("roughness %.2f: glossy %.2f dB, mirror lookup %.2f dB (bound %.1f dB, gain at least %.1f dB)\n",
                sphere.roughness, glossy_db, mirror_db, sphere.min_psnr_db, sphere.min_gain_db);
    EXPECT_GE(glossy_db, sphere.min_psnr_db);
    EXPECT_GE(glossy_db - mirror_db, sphere.min_gain_db);
  }
}

}  // namespace
}  // namespace specula
