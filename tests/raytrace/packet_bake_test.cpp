// The packet bake (Tracer::radiance_packet: a tile's hits shaded together, SIMD across its rays,
// mirror bounces regrouped into packets) against the ray-by-ray bake (Tracer::radiance_after per
// texel, the scalar shading model of lambert.cpp): both start from the same primary packet hits,
// so every texel must come out with the same bits. The scenes cover what the lanes can differ
// in: point lights with ranges, a spot cone, a directional sun, textures, projectors, mirror and
// glossy bounces, culled faces and the sky, cached or looked up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "frame/scene_frames.h"
#include "raytrace/bake_probe.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/packet_kernels.h"
#include "raytrace/packet_shading.h"
#include "raytrace/sample_hash.h"
#include "raytrace/texel_tiles.h"
#include "support/frame_queries.h"

namespace specula::raytrace {
namespace {

std::filesystem::path scene_path(const char* name) {
  return std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes" / (std::string(name) + ".json");
}

struct BakeCounts {
  size_t texels = 0;
  size_t surfaces = 0;    // texels whose centre ray sees a surface (not the sky)
  size_t reflective = 0;  // ... a reflective one: its bounce is traced
};

// What the bake at `at` sees, from the tracer's own first-visible-surface query, so that a case
// that exercises nothing (all sky, no mirror) is caught.
BakeCounts count_texels(const Tracer& full, const ProbePlacement& at, const BakeOptions& options) {
  const Tracer tracer = full.seen_by_probe(at.probe);
  const BakeRays rays(tracer, options, BakeRays::Sky::OnEscape);
  BakeCounts out;
  for (int layer = 0; layer < rays.layers(); ++layer)
    for (int y = 0; y < rays.height(); ++y)
      for (int x = 0; x < rays.width(); ++x) {
        ++out.texels;
        const RayFootprint footprint = rays.footprint(at.centre, layer, x, y);
        const auto visible = tracer.visible_hit(footprint.base, at.near, at.far, footprint);
        if (!visible) continue;
        ++out.surfaces;
        const auto& reflective = tracer.scene().instance(visible->hit.instance).draw.reflective;
        if (reflective && reflective->reflectivity > 0.0f) ++out.reflective;
      }
  return out;
}

// The packet kernels chosen for a scope (packet_kernels.h), the previous ones back after it.
class ScopedPacketKernels {
 public:
  explicit ScopedPacketKernels(const PacketKernels& kernels) : previous_(use_packet_kernels(kernels)) {}
  ~ScopedPacketKernels() { use_packet_kernels(previous_); }
  ScopedPacketKernels(const ScopedPacketKernels&) = delete;
  ScopedPacketKernels& operator=(const ScopedPacketKernels&) = delete;

 private:
  const PacketKernels& previous_;
};

// Bakes `at` with packets, in every kernel the CPU runs (the bake itself runs only the widest),
// and ray by ray, with the sky cached and looked up on escape, and expects the same bits in every
// channel of every texel.
void expect_packets_equal_ray_by_ray(const FrameTracer& tracer, const ProbePlacement& at, BakeOptions options,
                                     const std::string& what) {
  for (BakeRays::Sky sky : {BakeRays::Sky::Cached, BakeRays::Sky::OnEscape}) {
    const BakeRays rays(tracer.tracer(), options, sky);
    options.shade_packets = false;
    const envmap::EnvMap ray_by_ray = bake_probe(tracer.tracer(), at, options, rays);
    options.shade_packets = true;
    for (const PacketKernels& kernels : packet_kernels()) {
      const ScopedPacketKernels chosen(kernels);
      const envmap::EnvMap packets = bake_probe(tracer.tracer(), at, options, rays);
      ASSERT_EQ(packets.layers.size(), ray_by_ray.layers.size());
      size_t differing = 0, values = 0;
      float largest = 0.0f;
      for (size_t l = 0; l < packets.layers.size(); ++l) {
        const std::vector<float>& a = packets.layers[l].pixels;
        const std::vector<float>& b = ray_by_ray.layers[l].pixels;
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i, ++values)
          if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0) {
            ++differing;
            largest = std::max(largest, std::abs(a[i] - b[i]));
          }
      }
      EXPECT_EQ(differing, 0u) << what << (sky == BakeRays::Sky::Cached ? " (sky cached, " : " (sky on escape, ")
                               << kernels.name << " kernels): " << differing << " of " << values
                               << " values differ, by up to " << largest;
    }
  }
}

TEST(RaytracePacketBake, CornellMirrorProbeEqualsTheRayByRayBake) {
  const frame::FrameData frame = frame::load_frame(scene_path("cornell-mirror"), {});
  const FrameTracer tracer(frame);
  const ProbePlacement at = placement_of(frame, size_t(test_support::probe_index(frame, "room_probe")));
  const BakeOptions options{.mapping = envmap::Mapping::Cube, .size = 32};
  const BakeCounts seen = count_texels(tracer.tracer(), at, options);
  ASSERT_GT(seen.surfaces, seen.texels * 9 / 10) << "the room surrounds its probe";
  expect_packets_equal_ray_by_ray(tracer, at, options, "cornell-mirror room_probe");
}

TEST(RaytracePacketBake, ProbeFieldProbeEqualsTheRayByRayBake) {
  const frame::FrameData frame = frame::load_frame(scene_path("probe-field"), {});
  const FrameTracer tracer(frame);
  const ProbePlacement at = placement_of(frame, size_t(test_support::probe_index(frame, "field_probe")));
  const BakeOptions options{.mapping = envmap::Mapping::Octahedral, .size = 48};
  const BakeCounts seen = count_texels(tracer.tracer(), at, options);
  ASSERT_GT(seen.surfaces, seen.texels / 10) << "the boxes around the probe";
  ASSERT_LT(seen.surfaces, seen.texels) << "and the sky between them";
  expect_packets_equal_ray_by_ray(tracer, at, options, "probe-field field_probe");
}

// Maps whose tiles are partial (sizes that are not multiples of four) and whose last column or
// row takes its footprint's neighbour from the other side, down to one texel a face (neighbours
// half a texel past the edge): each tile's footprints are built row by row (BakeRays::
// tile_footprints), the ray-by-ray bake's texel by texel; and partial tiles of sky.
TEST(RaytracePacketBake, SmallAndPartialTileMapsEqualTheRayByRayBake) {
  const frame::FrameData frame = frame::load_frame(scene_path("cornell-mirror"), {});
  const FrameTracer tracer(frame);
  const ProbePlacement at = placement_of(frame, size_t(test_support::probe_index(frame, "room_probe")));
  for (int size : {1, 2, 3, 5, 7})
    for (envmap::Mapping mapping : {envmap::Mapping::Cube, envmap::Mapping::Equirect})
      expect_packets_equal_ray_by_ray(tracer, at, {.mapping = mapping, .size = size},
                                      "cornell-mirror room_probe at size " + std::to_string(size));
  // Probe-field's open sky: tiles whose rays all escape, partial ones among them, which the
  // packet bake copies from the cached sky row by row.
  const frame::FrameData field = frame::load_frame(scene_path("probe-field"), {});
  const FrameTracer field_tracer(field);
  const ProbePlacement field_at = placement_of(field, size_t(test_support::probe_index(field, "field_probe")));
  const Tracer seen = field_tracer.tracer().seen_by_probe(field_at.probe);
  for (int size : {5, 30}) {
    const BakeOptions options{.mapping = envmap::Mapping::Cube, .size = size};
    const BakeRays rays(seen, options);
    const TexelBands bands(rays.layers(), rays.width(), rays.height());
    size_t partial_sky_tiles = 0;
    for (int band = 0; band < bands.count(); ++band)
      bands.for_each_tile(band, [&](const TexelTile& tile) {
        RayLanes lanes;
        lanes.set_origins(field_at.centre);
        HitLanes hits;
        const size_t n = rays.tile_rays(tile, lanes);
        seen.scene().intersect_coherent(lanes, n, field_at.near, field_at.far, seen.ray_mask(), hits);
        partial_sky_tiles += hits.hit == 0 && n < kCoherentRays;
      });
    EXPECT_GT(partial_sky_tiles, 0u) << "size " << size;
    expect_packets_equal_ray_by_ray(field_tracer, field_at, options, "probe-field field_probe at size " + std::to_string(size));
  }
}

// The packet bake's footprints, built a tile at a time (BakeRays::tile_footprints), are the
// ray-by-ray bake's (BakeRays::footprint) in every lane: full and partial tiles, the last column
// and row (whose neighbours are taken from the other side), maps one texel wide.
TEST(RaytracePacketBake, TileFootprintsAreTheTexelFootprints) {
  const frame::FrameData frame = frame::load_frame(scene_path("cornell-mirror"), {});
  const FrameTracer tracer(frame);
  const glm::vec3 origin(0.1f, 0.2f, 0.3f);
  size_t compared = 0, differing = 0;
  for (int size : {1, 2, 3, 5, 8})
    for (envmap::Mapping mapping : {envmap::Mapping::Cube, envmap::Mapping::Equirect, envmap::Mapping::Octahedral}) {
      const BakeRays rays(tracer.tracer(), {.mapping = mapping, .size = size});
      const TexelBands bands(rays.layers(), rays.width(), rays.height());
      for (int band = 0; band < bands.count(); ++band)
        bands.for_each_tile(band, [&](const TexelTile& tile) {
          FootprintLanes lanes;
          lanes.base.set_origins(origin);
          lanes.right.set_origins(origin);
          lanes.below.set_origins(origin);
          lanes.valid = ~0u;
          const size_t count = rays.tile_footprints(tile, lanes);
          EXPECT_EQ(count, size_t((tile.x1 - tile.x0) * (tile.y1 - tile.y0)));
          size_t n = 0;
          for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x, ++n, ++compared) {
              const RayFootprint expected = rays.footprint(origin, tile.layer, x, y), got = lanes.at(n);
              const glm::vec3 e[] = {expected.base.direction, expected.dx.direction, expected.dy.direction};
              const glm::vec3 g[] = {got.base.direction, got.dx.direction, got.dy.direction};
              if (std::memcmp(e, g, sizeof(e)) != 0) ++differing;
            }
        });
    }
  EXPECT_EQ(differing, 0u) << "of " << compared << " texels";
}

// Lanes on one triangle are resolved together (raytrace/triangle_lanes.h), each texture read
// across them: cornell-mirror's textured floor and box given the checker in every slot the
// lanes read (emissive, metallic-roughness, occlusion; a normal texture sends its lanes to the
// one-ray resolve, which the normal-maps test covers), with an emissive factor and
// an ambient term for the occlusion to darken, so that every slot's read reaches the texels.
TEST(RaytracePacketBake, EveryTextureSlotOnOneTriangleEqualsTheRayByRayBake) {
  const frame::FrameData original = frame::load_frame(scene_path("cornell-mirror"), {});
  frame::FrameData frame = original;
  frame.ambient = glm::vec3(0.5f);
  size_t edited = 0;
  for (frame::DrawItem& d : frame.draws) {
    scene::Material& m = d.material;
    if (!m.base_color_texture.present()) continue;
    m.emissive_texture = m.metallic_roughness_texture = m.occlusion_texture = m.base_color_texture;
    m.emissive_factor = glm::vec3(0.3f, 0.2f, 0.1f);
    m.occlusion_strength = 0.7f;
    ++edited;
  }
  ASSERT_GE(edited, 2u) << "the floor and the box";
  const FrameTracer tracer(frame);
  const ProbePlacement at = placement_of(frame, size_t(test_support::probe_index(frame, "room_probe")));
  const BakeOptions options{.mapping = envmap::Mapping::Cube, .size = 32};
  expect_packets_equal_ray_by_ray(tracer, at, options, "cornell-mirror, every texture slot");
  // The edit reaches the bake: its texels differ from the unedited scene's.
  const FrameTracer plain(original);
  const envmap::EnvMap a = bake_probe(tracer.tracer(), at, options), b = bake_probe(plain.tracer(), at, options);
  size_t differing = 0;
  for (size_t l = 0; l < a.layers.size(); ++l)
    for (size_t i = 0; i < a.layers[l].pixels.size(); ++i) differing += a.layers[l].pixels[i] != b.layers[l].pixels[i];
  EXPECT_GT(differing, a.layers.size() * a.layers[0].pixels.size() / 10);
}

// Near the mirror sphere, with nothing hidden: the sphere is in view, so its lanes' bounces are
// regrouped into packets (up to max_depth), and a spot light with a range lights the room.
TEST(RaytracePacketBake, MirrorBouncesAndASpotLightEqualTheRayByRayBake) {
  frame::FrameData frame = frame::load_frame(scene_path("cornell-mirror"), {});
  frame::LightData spot;
  spot.light = {.type = scene::LightType::Spot, .color = {1.0f, 0.8f, 0.6f}, .intensity = 6.0f, .range = 5.0f,
                .inner_cone_degrees = 15.0f, .outer_cone_degrees = 40.0f};
  spot.position = {0.0f, 2.8f, 0.0f};
  spot.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.2f));
  frame.lights.push_back(spot);
  const ProbePlacement at{.centre = {0.0f, 1.0f, 0.6f}, .near = 0.05f, .far = 50.0f};  // 1.4 m from the sphere
  const BakeOptions options{.mapping = envmap::Mapping::Cube, .size = 32};
  for (int max_depth : {4, 1}) {
    const FrameTracer tracer(frame, TraceSettings{.max_depth = max_depth});
    const BakeCounts seen = count_texels(tracer.tracer(), at, options);
    ASSERT_GT(seen.reflective, 200u) << "the mirror sphere fills part of the view";
    expect_packets_equal_ray_by_ray(tracer, at, options, "cornell-mirror from the camera, max_depth " + std::to_string(max_depth));
  }
}

// Glossy mirrors (one GGX-lobe sample per bounce, hashed per texel and depth) and textured,
// metallic-rough materials; projectors (their light added per lane after the packet); an
// emissive texture, and COLOR_0 (the lamps' vertex colours).
TEST(RaytracePacketBake, GlossyTexturedAndProjectorScenesEqualTheRayByRayBake) {
  for (const char* name : {"glossy", "metal-rough", "projector", "emissive", "lamps"}) {
    const frame::FrameData frame = frame::load_frame(scene_path(name), {});
    const FrameTracer tracer(frame);
    const ProbePlacement at{.centre = frame.camera.position, .near = frame.camera.lens.near, .far = frame.camera.lens.far};
    const BakeOptions options{.mapping = envmap::Mapping::Cube, .size = 24};
    const BakeCounts seen = count_texels(tracer.tracer(), at, options);
    ASSERT_GT(seen.surfaces, 100u) << name << ": the scene is in view";
    if (std::string(name) == "glossy") {
      ASSERT_GT(seen.reflective, 20u) << "the glossy mirrors are in view";
    }
    expect_packets_equal_ray_by_ray(tracer, at, options, name);
  }
}

// Normal maps (the shading normal through the texture on the tangent frame) and roughness and
// metallic from a metallic-roughness texture, on ClearCoatTest's spheres: the lanes' shading
// inputs come from textures the scenes above do not have.
TEST(RaytracePacketBake, NormalMappedAndRoughnessTexturedSceneEqualsTheRayByRayBake) {
  const frame::FrameData frame = frame::load_frame(scene_path("normal-maps"), {});
  const FrameTracer tracer(frame);
  const ProbePlacement at{.centre = frame.camera.position, .near = frame.camera.lens.near, .far = frame.camera.lens.far};
  const BakeOptions options{.mapping = envmap::Mapping::Cube, .size = 48};
  // What the bake sees through those textures, from the tracer's own first-visible-surface query.
  const BakeRays rays(tracer.tracer(), options, BakeRays::Sky::OnEscape);
  size_t normal_mapped = 0, roughness_textured = 0;
  for (int layer = 0; layer < rays.layers(); ++layer)
    for (int y = 0; y < rays.height(); ++y)
      for (int x = 0; x < rays.width(); ++x) {
        const RayFootprint footprint = rays.footprint(at.centre, layer, x, y);
        const auto visible = tracer.tracer().visible_hit(footprint.base, at.near, at.far, footprint);
        if (!visible) continue;
        const scene::Material& material = tracer.tracer().scene().instance(visible->hit.instance).draw.material;
        if (material.normal_texture.present()) ++normal_mapped;
        if (material.metallic_roughness_texture.present()) ++roughness_textured;
      }
  ASSERT_GT(normal_mapped, 100u) << "the normal-mapped spheres are in view";
  ASSERT_GT(roughness_textured, 20u) << "and the one with a metallic-roughness texture: " << roughness_textured;
  expect_packets_equal_ray_by_ray(tracer, at, options, "normal-maps");
}

// The kernels this CPU can run: the baseline always, and each wider one exactly where the CPU
// has its instruction set, so that the test below holds every one of them (on an AVX-512 machine
// the SSE2 and AVX2 kernels too, though shade_surface_packet runs only the widest).
TEST(RaytracePacketBake, PacketKernelsAreThoseTheCpuSupports) {
  const std::span<const PacketKernels> kernels = packet_kernels();
  ASSERT_FALSE(kernels.empty());
  std::vector<std::string> names;
  for (size_t k = 0; k < kernels.size(); ++k) {
    names.emplace_back(kernels[k].name);
    if (k > 0) {
      EXPECT_LT(kernels[k].width, kernels[k - 1].width) << "widest first";
    }
  }
  EXPECT_EQ(kernels.back().width, 4u);
#if defined(__x86_64__)
  const auto listed = [&](const char* name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  EXPECT_TRUE(listed("sse2"));
  // Against the operating system's report, not the cpuid query the dispatch itself makes: Linux
  // lists a flag in /proc/cpuinfo only where it also saves that instruction set's registers.
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line) && line.rfind("flags", 0) != 0) {
  }
  if (line.rfind("flags", 0) != 0) GTEST_SKIP() << "no /proc/cpuinfo flags line to compare the kernels with";
  std::istringstream words(line.substr(line.find(':') + 1));
  std::set<std::string> flags{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
  EXPECT_EQ(listed("avx2"), flags.contains("avx2"));
  EXPECT_EQ(listed("avx512f"), flags.contains("avx512f") && flags.contains("avx2"));
#endif
}

// Each kernel alone against shade_surface, on points the scenes may not reach: random positions,
// normals, view directions (some facing away) and materials, under every kind of light (ranged and
// not, a spot with a soft cone and one with equal cones, lights on the surface), every packet size.
TEST(RaytracePacketBake, PacketShadingEqualsShadeSurfaceOnRandomPoints) {
  uint32_t counter = 0;
  const auto uniform = [&](float lo, float hi) {
    const Uniform2 u = sample_uniform2(0x5eedu, counter++, 0);
    return lo + (hi - lo) * u.x;
  };
  const auto unit = [&] { return glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) + 1e-3f); };
  std::vector<frame::LightData> lights;
  const auto light = [&](scene::LightType type, std::optional<float> range, float inner, float outer, glm::vec3 position) {
    frame::LightData l;
    l.light = {.type = type, .color = {uniform(0, 1), uniform(0, 1), uniform(0, 1)}, .intensity = uniform(0.5f, 8.0f),
               .range = range, .inner_cone_degrees = inner, .outer_cone_degrees = outer};
    l.position = position;
    l.direction = unit();
    lights.push_back(l);
  };
  light(scene::LightType::Directional, std::nullopt, 0, 45, {});
  light(scene::LightType::Point, std::nullopt, 0, 45, {0.5f, 2.0f, -0.3f});
  light(scene::LightType::Point, 1.5f, 0, 45, {-0.4f, 0.8f, 0.2f});
  light(scene::LightType::Spot, 4.0f, 10, 50, {0.0f, 1.5f, 0.0f});
  light(scene::LightType::Spot, std::nullopt, 30, 30, {0.2f, -1.0f, 0.4f});
  light(scene::LightType::Point, std::nullopt, 0, 45, {0.1f, 0.1f, 0.1f});  // among the points: some lie on it
  const std::vector<ShadingLight> shading = shading_lights(lights);
  const glm::vec3 ambient(0.05f, 0.07f, 0.02f);
  const std::span<const PacketKernels> kernels = packet_kernels();
  size_t compared = 0, lit = 0;
  std::vector<size_t> differing(kernels.size(), 0);
  for (int round = 0; round < 400; ++round) {
    SurfacePacket packet;
    packet.count = 1 + size_t(round) % kCoherentRays;
    SurfaceSample samples[kCoherentRays];
    for (size_t i = 0; i < packet.count; ++i) {
      SurfaceSample& s = samples[i];
      // Every seventh packet lies closer to the last light than kMinLightDistance.
      s.position = round % 7 == 0 ? glm::vec3(0.1f) + 2e-5f * unit() : glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      s.normal = unit();
      s.to_viewer = unit();
      s.base_color = {uniform(0, 1), uniform(0, 1), uniform(0, 1)};
      s.metallic = uniform(0, 1) < 0.3f ? 1.0f : uniform(0, 1);
      s.roughness = uniform(0, 1) < 0.2f ? 0.0f : uniform(0, 1);
      s.occlusion = uniform(0, 1);
      s.emissive = glm::vec3(uniform(0, 0.2f));
      packet.set(i, s);
    }
    packet.pad();
    glm::vec3 expected[kCoherentRays];
    for (size_t i = 0; i < packet.count; ++i, ++compared) {
      expected[i] = shade_surface(samples[i], shading, ambient);
      if (expected[i] != samples[i].emissive + samples[i].base_color * (ambient * samples[i].occlusion)) ++lit;
    }
    for (size_t k = 0; k < kernels.size(); ++k) {
      glm::vec3 out[kCoherentRays];
      kernels[k].shade(packet, shading, ambient, std::span(out));
      for (size_t i = 0; i < packet.count; ++i)
        if (std::memcmp(&expected[i], &out[i], sizeof(glm::vec3)) != 0) ++differing[k];
    }
  }
  EXPECT_GT(lit, compared / 2) << "most points are lit by some light";
  for (size_t k = 0; k < kernels.size(); ++k)
    EXPECT_EQ(differing[k], 0u) << "the " << kernels[k].name << " kernel (" << kernels[k].width << " lanes), of " << compared
                                << " points";
}

}  // namespace
}  // namespace specula::raytrace
