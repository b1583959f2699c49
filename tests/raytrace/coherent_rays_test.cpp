// The bake's fast path against the slow one it replaces: packets of neighbouring texels
// (TraceScene::intersect_coherent) against rtcIntersect1 one ray at a time, and the whole bake
// (packets, cached triangle setups, bake_probe_into) against Tracer::radiance per texel.
#include <gtest/gtest.h>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "envmap/envmap.h"
#include "raytrace/bake_probe.h"
#include "raytrace/frame_source.h"
#include "raytrace/frame_tracer.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

const std::filesystem::path kCornell = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes" / "cornell-mirror.json";
const std::filesystem::path kGallery = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes" / "gallery.json";

struct Probe {
  render::FrameData frame;
  ProbePlacement at;
};

Probe first_probe(const std::filesystem::path& scene) {
  Probe p{load_frame(scene, {}), {}};
  if (p.frame.probes.empty()) {
    p.at = {.centre = p.frame.camera.position, .near = p.frame.camera.lens.near, .far = p.frame.camera.lens.far};
  } else {
    p.at = placement_of(p.frame, 0);
  }
  return p;
}

TEST(RaytraceCoherentRays, PacketsFindTheHitsOfSingleRays) {
  for (const auto& scene : {kCornell, kGallery}) {
    const Probe probe = first_probe(scene);
    const FrameTracer tracer(probe.frame);
    const uint32_t mask = tracer.tracer().seen_by_probe(probe.at.probe).ray_mask();
    const BakeRays rays(tracer.tracer(), {.mapping = envmap::Mapping::Cube, .size = 32}, BakeRays::Sky::OnEscape);
    const std::vector<glm::vec3>& d = rays.centres();
    size_t hits = 0, ties = 0;
    // Packets of every length from 1 to kCoherentRays, in turn, over all texels in order.
    for (size_t start = 0, length = 1; start < d.size(); start += length, length = length % kCoherentRays + 1) {
      const size_t n = std::min(length, d.size() - start);
      std::optional<Hit> packet[kCoherentRays];
      tracer.scene().intersect_coherent(probe.at.centre, std::span(d.data() + start, n), probe.at.near, probe.at.far, mask,
                                        std::span(packet, n));
      for (size_t i = 0; i < n; ++i) {
        const std::optional<Hit> single = tracer.scene().intersect(probe.at.centre, d[start + i], probe.at.near, probe.at.far, mask);
        ASSERT_EQ(packet[i].has_value(), single.has_value()) << scene << " ray " << start + i;
        if (!single) continue;
        ++hits;
        EXPECT_NEAR(packet[i]->t, single->t, 1e-5f * single->t) << scene << " ray " << start + i;
        if (packet[i]->instance != single->instance || packet[i]->triangle != single->triangle) {
          // The same distance on another triangle: only where two surfaces meet.
          EXPECT_TRUE(test::between_objects(tracer.scene(), probe.at.centre, d[start + i], probe.at.near, probe.at.far) ||
                      packet[i]->instance == single->instance)
              << scene << " ray " << start + i;
          ++ties;
          continue;
        }
        EXPECT_NEAR(packet[i]->u, single->u, 1e-4f);
        EXPECT_NEAR(packet[i]->v, single->v, 1e-4f);
      }
    }
    EXPECT_GT(hits, d.size() / 50) << scene << ": the rays must hit something to compare";
    EXPECT_LE(ties, d.size() / 200) << scene;
  }
}

TEST(RaytraceCoherentRays, MoreRaysThanAPacketAreRefused) {
  const Probe probe = first_probe(kCornell);
  const FrameTracer tracer(probe.frame);
  std::vector<glm::vec3> d(kCoherentRays + 1, glm::vec3(0, 0, 1));
  std::vector<std::optional<Hit>> hits(d.size());
  EXPECT_THROW(tracer.scene().intersect_coherent(glm::vec3(0), d, 0.0f, 1.0f, kMaskAll, hits), std::invalid_argument);
}

// The bake traced the slow way: Tracer::radiance per texel centre, one ray at a time, no cache.
envmap::EnvMap bake_one_ray_at_a_time(const Tracer& full, const ProbePlacement& at, const BakeOptions& options) {
  const Tracer tracer = full.seen_by_probe(at.probe);
  const BakeRays rays(full, options, BakeRays::Sky::OnEscape);
  envmap::EnvMap map = envmap::make_envmap(options.mapping, options.size, 3);
  const int w = rays.width(), h = rays.height();
  for (int l = 0; l < rays.layers(); ++l)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const auto centre = [&](int cx, int cy) { return rays.centres()[(size_t(l) * size_t(h) + size_t(cy)) * size_t(w) + size_t(cx)]; };
        const RayFootprint footprint{.base = {at.centre, centre(x, y)},
                                     .dx = {at.centre, centre(x + 1 < w ? x + 1 : x - 1, y)},
                                     .dy = {at.centre, centre(x, y + 1 < h ? y + 1 : y - 1)},
                                     .valid = true};
        const glm::vec3 c = tracer.radiance(footprint.base, at.near, at.far, footprint);
        std::copy_n(glm::value_ptr(c), 3, map.layers[size_t(l)].at(x, y));
      }
  return map;
}

TEST(RaytraceCoherentRays, TheBakeEqualsTracingEachTexelAlone) {
  for (const auto& scene : {kCornell, kGallery})
    for (const auto mapping : {envmap::Mapping::Cube, envmap::Mapping::Octahedral, envmap::Mapping::Equirect}) {
      const Probe probe = first_probe(scene);
      const FrameTracer tracer(probe.frame);
      // 30 is not a multiple of the 4 x 4 tile: the last tiles of a row and of a layer are partial.
      const BakeOptions options{.mapping = mapping, .size = 30};
      const envmap::EnvMap fast = bake_probe(tracer.tracer(), probe.at, options);
      const envmap::EnvMap slow = bake_one_ray_at_a_time(tracer.tracer(), probe.at, options);
      const BakeRays rays(tracer.tracer(), options, BakeRays::Sky::OnEscape);
      size_t differing = 0, texels = 0;
      for (size_t l = 0; l < fast.layers.size(); ++l)
        for (int y = 0; y < fast.height(); ++y)
          for (int x = 0; x < fast.width(); ++x, ++texels) {
            const glm::vec3 a = glm::make_vec3(fast.layers[l].at(x, y)), b = glm::make_vec3(slow.layers[l].at(x, y));
            if (glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(1e-4f) * (1.0f + glm::abs(b))))) continue;
            ++differing;
            EXPECT_TRUE(test::between_objects(tracer.scene(), probe.at.centre, rays.centres()[texels], probe.at.near, probe.at.far))
                << scene << " mapping " << int(mapping) << " texel " << x << "," << y << " layer " << l << ": " << a.x
                << " against " << b.x;
          }
      EXPECT_LE(differing, texels / 200) << scene << " mapping " << int(mapping);
    }
}

}  // namespace
}  // namespace specula::raytrace
