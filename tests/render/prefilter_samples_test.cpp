// The lobe samples per prefiltered level (render/probe_filter.h, prefilter_samples) against the
// same filter at many samples. On probes of real scenes (probe-spheres' 512 cube, cornell-mirror's
// 128 cube) and an environment image (cornell-mirror's sky, resampled to the 128 cube the renderer
// prefilters for probe-less surfaces), each level is filtered with 8 ... 256 samples and with
// kReferenceSamples; its error is the signal-to-error ratio against that reference,
//   10 log10( sum ref^2 / sum (level - ref)^2 )  over the level's texels and colour channels.
// Prints the table docs/probes.md quotes, and holds the counts prefilter_samples chooses to
// kPrefilterAccuracyDb on every level of every probe.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "envmap/envmap_io.h"
#include "envmap/resample.h"
#include "gpu/gpu_test_fixture.h"
#include "render/environment_reflection.h"
#include "render/half_texels.h"
#include "render/probe_conversion.h"
#include "render/probe_filter.h"
#include "render/probe_readback.h"
#include "render/scene_session.h"
#include "render_test_support.h"

namespace specula::render {
namespace {

using envmap::Mapping;
constexpr int kReferenceSamples = 1024;
constexpr int kCandidateSamples[] = {8, 16, 32, 64, 128, 256};

struct LevelAccuracy {
  uint32_t level = 0;
  float roughness = 0.0f;
  std::vector<double> candidate_db;  // per kCandidateSamples
  int chosen_samples = 0;
  double chosen_db = 0.0;
};

double signal_to_error_db(const envmap::EnvMap& got, const envmap::EnvMap& reference) {
  double signal = 0.0, error = 0.0;
  for (size_t layer = 0; layer < reference.layers.size(); ++layer)
    for (int y = 0; y < reference.height(); ++y)
      for (int x = 0; x < reference.width(); ++x)
        for (int c = 0; c < 3; ++c) {
          const double r = reference.layers[layer].at(x, y)[c], g = got.layers[layer].at(x, y)[c];
          signal += r * r;
          error += (g - r) * (g - r);
        }
  return error > 0.0 ? 10.0 * std::log10(signal / error) : 200.0;
}

class PrefilterSamplesTest : public gpu::testing::GpuTest {
 protected:
  // Every level 1.. of the cube `map` (level 0) filtered at each candidate count, at the chosen
  // counts and at kReferenceSamples.
  std::vector<LevelAccuracy> measure(const envmap::EnvMap& map) {
    const int size = map.width();
    gpu::TextureDescriptor desc = probe_texture_descriptor(Mapping::Cube, size, "prefilter samples");
    desc.usage = desc.usage | gpu::TextureUsage::CopyDst;
    const gpu::Texture texture = device.create_texture(desc);
    for (size_t face = 0; face < map.layers.size(); ++face) {
      const std::vector<uint16_t> texels = rgba16f_texels(map.layers[face]);
      queue.write_texture({.texture = texture, .origin = {0, 0, uint32_t(face)}}, std::as_bytes(std::span(texels)), {},
                          {uint32_t(size), uint32_t(size), 1});
    }
    const gpu::Texture pyramid = create_prefilter_pyramid(device, texture);
    ProbeFilter filter(device);
    const uint32_t levels = texture.mip_level_count();
    auto filtered = [&](int samples) {
      gpu::CommandEncoder encoder = device.create_command_encoder({.label = "prefilter samples"});
      filter.filter(encoder, texture, pyramid, Mapping::Cube, ProbeFilter::Levels::Prefiltered, kAllPrefilterLevels, samples);
      queue.submit(encoder.finish());
      std::vector<envmap::EnvMap> out;
      for (uint32_t level = 1; level < levels; ++level) out.push_back(read_probe_map(queue, texture, Mapping::Cube, size, level));
      return out;
    };
    const std::vector<envmap::EnvMap> reference = filtered(kReferenceSamples);
    std::vector<LevelAccuracy> result(levels - 1);
    for (uint32_t level = 1; level < levels; ++level) {
      result[level - 1].level = level;
      result[level - 1].roughness = prefilter_roughness(level, levels);
      result[level - 1].chosen_samples = prefilter_samples(level, levels, Mapping::Cube);
    }
    for (int samples : kCandidateSamples) {
      const std::vector<envmap::EnvMap> got = filtered(samples);
      for (uint32_t level = 1; level < levels; ++level)
        result[level - 1].candidate_db.push_back(signal_to_error_db(got[level - 1], reference[level - 1]));
    }
    const std::vector<envmap::EnvMap> chosen = filtered(0);
    for (uint32_t level = 1; level < levels; ++level)
      result[level - 1].chosen_db = signal_to_error_db(chosen[level - 1], reference[level - 1]);
    return result;
  }

  void check(const std::string& name, const std::vector<LevelAccuracy>& accuracy) {
    for (const LevelAccuracy& a : accuracy) {
      std::string row = "prefilter samples: " + name + " | " + std::to_string(a.level);
      char cell[64];
      std::snprintf(cell, sizeof cell, " | %.2f", a.roughness);
      row += cell;
      for (double db : a.candidate_db) {
        std::snprintf(cell, sizeof cell, " | %.1f", db);
        row += cell;
      }
      std::snprintf(cell, sizeof cell, " | **%d**: %.1f |", a.chosen_samples, a.chosen_db);
      row += cell;
      std::printf("%s\n", row.c_str());
      EXPECT_GE(a.chosen_db, kPrefilterAccuracyDb) << name << " level " << a.level << " with " << a.chosen_samples << " samples";
    }
  }

  envmap::EnvMap probe_level0(const char* scene, const char* probe) {
    SceneSession session(device, queue, testing::source_path(scene), {.width = 64, .height = 36});
    session.render(0);
    const std::optional<envmap::EnvMap> map = session.renderer().read_probe(probe);
    EXPECT_TRUE(map.has_value()) << scene << ": " << probe << " was not updated";
    return map ? *map : envmap::EnvMap{};
  }
};

#ifdef SPECULA_PREFILTER_SAMPLES_512  // test_prefilter_samples_512 (label slow)
TEST_F(PrefilterSamplesTest, TheChosenCountsHoldTheBoundOnProbeSpheres) {
  const envmap::EnvMap map = probe_level0("scenes/probe-spheres.json", "room_probe");
  ASSERT_EQ(map.width(), 512);
  check("probe-spheres 512", measure(map));
}
#else

TEST_F(PrefilterSamplesTest, TheChosenCountsHoldTheBoundOnCornellMirror) {
  const envmap::EnvMap map = probe_level0("scenes/cornell-mirror.json", "room_probe");
  ASSERT_EQ(map.width(), 128);
  check("cornell-mirror 128", measure(map));
}

TEST_F(PrefilterSamplesTest, TheChosenCountsHoldTheBoundOnAnEnvironmentImage) {
  SceneSession session(device, queue, testing::source_path("scenes/cornell-mirror.json"), {.width = 64, .height = 36});
  const frame::FrameData frame = session.extract(0);
  ASSERT_TRUE(frame.environment.has_value());
  const envmap::EnvMap source = envmap::load_envmap(frame.environment->image_path, frame.environment->mapping);
  check("environment (cornell-mirror's sky) 128",
        measure(envmap::resample(source, Mapping::Cube, kEnvironmentReflectionSize)));
}
#endif

}  // namespace
}  // namespace specula::render
