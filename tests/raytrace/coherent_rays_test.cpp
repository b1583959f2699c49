// The bake's fast path against the slow one it replaces: packets of neighbouring texels
// (TraceScene::intersect_coherent) against rtcIntersect1 one ray at a time, and the whole bake
// (packets, cached triangle setups, bake_probe_into) against Tracer::radiance per texel.
#include <gtest/gtest.h>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "envmap/map_directions.h"
#include "frame/scene_frames.h"
#include "raytrace/bake_probe.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/ray_lanes.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

const std::filesystem::path kCornell = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes" / "cornell-mirror.json";
const std::filesystem::path kGallery = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes" / "gallery.json";

struct Probe {
  frame::FrameData frame;
  ProbePlacement at;
};

Probe first_probe(const std::filesystem::path& scene) {
  Probe p{frame::load_frame(scene, {}), {}};
  if (p.frame.probes.empty()) {
    p.at = {.centre = p.frame.camera.position, .near = p.frame.camera.lens.near, .far = p.frame.camera.lens.far};
  } else {
    p.at = placement_of(p.frame, 0);
  }
  return p;
}

// Every packet width the CPU may run (a machine without AVX-512 uses 8, one without AVX 4).
constexpr int kPacketWidths[] = {16, 8, 4, 1};

TEST(RaytraceCoherentRays, PacketsFindTheHitsOfSingleRays) {
  for (const auto& scene : {kCornell, kGallery})
    for (int width : kPacketWidths) {
      const Probe probe = first_probe(scene);
      const FrameTracer tracer(probe.frame, {}, {.max_packet_width = width});
      const Tracer seen = tracer.tracer().seen_by_probe(probe.at.probe);
      const uint32_t mask = seen.ray_mask();
      const BakeRays rays(tracer.tracer(), {.mapping = envmap::Mapping::Cube, .size = 32}, BakeRays::Sky::OnEscape);
      const std::vector<glm::vec3>& d = rays.centres();
      size_t hits = 0, ties = 0;
      // Packets of every length from 1 to kCoherentRays, in turn, over all texels in order, each
      // lane from an origin of its own a little off the probe's (a bounce packet's rays have one each).
      for (size_t start = 0, length = 1; start < d.size(); start += length, length = length % kCoherentRays + 1) {
        const size_t n = std::min(length, d.size() - start);
        RayLanes lanes;
        HitLanes packet;
        for (size_t i = 0; i < n; ++i)
          lanes.set(i, {.origin = probe.at.centre + 1e-3f * glm::vec3(float(i % 3), float(i % 5), -float(i % 2)),
                        .direction = d[start + i]});
        tracer.scene().intersect_coherent(lanes, n, probe.at.near, probe.at.far, mask, packet);
        EXPECT_EQ(packet.hit & ~lanes_below(n), 0u) << "lanes from the count on are misses";
        for (size_t i = n; i < kCoherentRays; ++i)
          EXPECT_TRUE(packet.u[i] == 0.0f && packet.v[i] == 0.0f && packet.t[i] == 0.0f && packet.instance[i] == 0 &&
                      packet.triangle[i] == 0);
        for (size_t i = 0; i < n; ++i) {
          const Ray ray = lanes.at(i);
          const std::optional<Hit> single = tracer.scene().intersect(ray.origin, ray.direction, probe.at.near, probe.at.far, mask);
          const std::optional<Hit> lane = packet.at(i);
          ASSERT_EQ(lane.has_value(), single.has_value()) << scene << " width " << width << " ray " << start + i;
          if (!single) continue;
          ++hits;
          EXPECT_NEAR(lane->t, single->t, 1e-5f * single->t) << scene << " width " << width << " ray " << start + i;
          if (lane->instance != single->instance) {
            // The same distance on another object: only where two objects meet.
            EXPECT_TRUE(test::between_objects(seen, ray.origin, ray.direction, probe.at.near, probe.at.far))
                << scene << " width " << width << " ray " << start + i;
            ++ties;
          } else if (lane->triangle == single->triangle) {
            EXPECT_NEAR(lane->u, single->u, 1e-4f);
            EXPECT_NEAR(lane->v, single->v, 1e-4f);
          }
        }
      }
      EXPECT_GT(hits, d.size() / 50) << scene << ": the rays must hit something to compare";
      EXPECT_LE(ties, d.size() / 200) << scene << " width " << width;
    }
}

TEST(RaytraceCoherentRays, MoreRaysThanAPacketAreRefused) {
  const Probe probe = first_probe(kCornell);
  const FrameTracer tracer(probe.frame);
  RayLanes rays;
  rays.set_origins(glm::vec3(0.0f));
  HitLanes hits;
  EXPECT_THROW(tracer.scene().intersect_coherent(rays, kCoherentRays + 1, 0.0f, 1.0f, kMaskAll, hits), std::invalid_argument);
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
        const RayFootprint footprint = rays.footprint(at.centre, l, x, y);
        const glm::vec3 c = tracer.radiance(footprint.base, at.near, at.far, footprint);
        std::copy_n(glm::value_ptr(c), 3, map.layers[size_t(l)].at(x, y));
      }
  return map;
}

// Texels of `fast` that differ from `slow` by more than float rounding; each must be a ray that
// meets two objects (a tie), and they must be few.
void expect_same_but_ties(const envmap::EnvMap& fast, const envmap::EnvMap& slow, const Tracer& seen,
                          const BakeRays& rays, const ProbePlacement& at, const std::string& what) {
  size_t differing = 0, texel = 0;
  for (size_t l = 0; l < fast.layers.size(); ++l)
    for (int y = 0; y < fast.height(); ++y)
      for (int x = 0; x < fast.width(); ++x, ++texel) {
        const glm::vec3 a = glm::make_vec3(fast.layers[l].at(x, y)), b = glm::make_vec3(slow.layers[l].at(x, y));
        if (glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(1e-4f) * (1.0f + glm::abs(b))))) continue;
        ++differing;
        EXPECT_TRUE(test::between_objects(seen, at.centre, rays.centres()[texel], at.near, at.far))
            << what << " texel " << x << "," << y << " layer " << l << ": " << a.x << " against " << b.x;
      }
  EXPECT_LE(differing, texel / 200) << what;
}

TEST(RaytraceCoherentRays, TheBakeEqualsTracingEachTexelAlone) {
  for (const auto& scene : {kCornell, kGallery})
    for (int width : {16, 4})
      for (const auto mapping : {envmap::Mapping::Cube, envmap::Mapping::Octahedral, envmap::Mapping::Equirect}) {
        const Probe probe = first_probe(scene);
        const FrameTracer tracer(probe.frame, {}, {.max_packet_width = width});
        const Tracer seen = tracer.tracer().seen_by_probe(probe.at.probe);
        // 30 is not a multiple of the 4 x 4 tile: the last tiles of a row and of a layer are partial.
        const BakeOptions options{.mapping = mapping, .size = 30};
        const envmap::EnvMap slow = bake_one_ray_at_a_time(tracer.tracer(), probe.at, options);
        const BakeRays rays(tracer.tracer(), options, BakeRays::Sky::OnEscape);
        const std::string what = scene.filename().string() + " width " + std::to_string(width) + " mapping " +
                                 std::to_string(int(mapping));
        // As `specula bake` bakes (the sky looked up where a ray escapes) and as a probe rebaked
        // every frame does (the sky along every texel cached in its BakeRays).
        expect_same_but_ties(bake_probe(tracer.tracer(), probe.at, options), slow, seen, rays, probe.at, what);
        const BakeRays cached(tracer.tracer(), options, BakeRays::Sky::Cached);
        ASSERT_FALSE(cached.sky().empty());
        expect_same_but_ties(bake_probe(tracer.tracer(), probe.at, options, cached), slow, seen, rays, probe.at,
                             what + " sky cached");
      }
}

}  // namespace
}  // namespace specula::raytrace
