// Rules the probe renderer shares with the bake (docs/baking.md, "Probe bakes"): a probe does not
// see the surfaces that read it; texel directions are rotated world_from_map; which pixels show a
// mirror. And the environment lookup every escaped ray pays, against envmap's own sampler.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "envmap/map_directions.h"
#include "envmap/mapping.h"
#include "frame/scene_frames.h"
#include "raytrace/bake_probe.h"
#include "raytrace/camera_rays.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/reflective_mask.h"
#include "raytrace/sample_hash.h"
#include "support/frame_queries.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

using test_support::probe_index;

const std::filesystem::path kCornell = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes" / "cornell-mirror.json";

// Texels of two maps whose radiance differs by more than `tolerance` in any channel, as indices
// into BakeRays::centres.
std::vector<size_t> differing_texels(const envmap::EnvMap& a, const envmap::EnvMap& b, float tolerance) {
  std::vector<size_t> out;
  for (size_t l = 0; l < a.layers.size(); ++l)
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x) {
        const glm::vec3 p = glm::make_vec3(a.layers[l].at(x, y)), q = glm::make_vec3(b.layers[l].at(x, y));
        if (glm::any(glm::greaterThan(glm::abs(p - q), glm::vec3(tolerance))))
          out.push_back((l * size_t(a.height()) + size_t(y)) * size_t(a.width()) + size_t(x));
      }
  return out;
}

// Fraction of texels whose radiance differs by more than 1% of the larger value.
double fraction_differing(const envmap::EnvMap& a, const envmap::EnvMap& b) {
  size_t differing = 0, texels = 0;
  for (size_t l = 0; l < a.layers.size(); ++l)
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x, ++texels) {
        const glm::vec3 p = glm::make_vec3(a.layers[l].at(x, y)), q = glm::make_vec3(b.layers[l].at(x, y));
        if (glm::length(p - q) > 0.01f * std::max(glm::length(p), glm::length(q))) ++differing;
      }
  return double(differing) / double(texels);
}

TEST(RaytraceBake, AProbeDoesNotSeeTheSurfacesThatReadIt) {
  frame::FrameData frame = frame::load_frame(kCornell, {});
  const size_t room = size_t(probe_index(frame, "room_probe"));
  // The mirror sphere is centred on its probe. Made double-sided, its inside would fill the whole
  // bake; the rule must leave it out all the same.
  int readers = 0;
  for (frame::DrawItem& d : frame.draws)
    if (d.probe == int(room)) d.material.double_sided = true, ++readers;
  ASSERT_GT(readers, 0);
  frame::FrameData without = frame;
  std::erase_if(without.draws, [&](const frame::DrawItem& d) { return d.probe == int(room); });

  const BakeOptions options{.mapping = envmap::Mapping::Cube, .size = 16};
  const FrameTracer with_sphere(frame), no_sphere(without);
  const ProbePlacement at = placement_of(frame, room);
  ASSERT_EQ(at.probe, int(room));
  const envmap::EnvMap baked = bake_probe(with_sphere.tracer(), at, options);
  const envmap::EnvMap reference = bake_probe(no_sphere.tracer(), {.centre = at.centre, .near = at.near, .far = at.far}, options);
  // The bake sees the room as if the sphere were not there: the same texels, except where a ray
  // meets two objects at once (a tie either scene may break its own way), and those are few.
  const BakeRays rays(no_sphere.tracer(), options, BakeRays::Sky::OnEscape);
  const auto same_room = [&](const envmap::EnvMap& bake, const char* what) {
    const std::vector<size_t> differing = differing_texels(bake, reference, 1e-5f);
    EXPECT_LE(differing.size(), rays.centres().size() / 200) << what;
    for (size_t texel : differing)
      EXPECT_TRUE(test::between_objects(no_sphere.tracer(), at.centre, rays.centres()[texel], at.near, at.far))
          << what << ": texel " << texel << " differs and its ray hits one object only";
  };
  same_room(baked, "the double-sided sphere, left out");

  // Without the rule every direction would hit the sphere's inside.
  const envmap::EnvMap inside = bake_probe(with_sphere.tracer(), {.centre = at.centre, .near = at.near, .far = at.far}, options);
  EXPECT_GT(fraction_differing(inside, reference), 0.9);

  // The scene as shipped (single-sided sphere, culled from inside): the same room.
  const frame::FrameData shipped = frame::load_frame(kCornell, {});
  const FrameTracer shipped_tracer(shipped);
  same_room(bake_probe(shipped_tracer.tracer(), placement_of(shipped, room), options), "the shipped sphere");
}

TEST(RaytraceBake, ProbesFromTheThirtySecondOnAreLeftOutWithoutARayMaskBitToo) {
  // Probes 0..30 get their own Embree mask bit; later ones rely on the per-hit test alone.
  const glm::vec3 sky(0.3f, 0.4f, 0.5f);
  for (int probe : {3, 40}) {
    frame::FrameData frame;
    frame.probes.resize(41);
    frame.draws.push_back(test::draw_of(test::asset_from_mesh(frame::make_uv_sphere(12, 24)), glm::mat4(1.0f),
                                        glm::vec3(0.0f), glm::vec3(5.0f)));
    frame.draws[0].material.double_sided = true;
    frame.draws[0].probe = probe;
    const FrameTracer tracer(frame, EnvironmentRadiance(test::uniform_envmap(envmap::Mapping::Equirect, 8, sky), 1.0f));
    const envmap::EnvMap seen = bake_probe(tracer.tracer(), {.probe = probe}, {.mapping = envmap::Mapping::Octahedral, .size = 8});
    const envmap::EnvMap other = bake_probe(tracer.tracer(), {.probe = probe - 1}, {.mapping = envmap::Mapping::Octahedral, .size = 8});
    for (size_t i = 0; i < seen.layers[0].pixels.size(); ++i) {
      ASSERT_FLOAT_EQ(seen.layers[0].pixels[i], sky[int(i % 3)]) << "probe " << probe;
      ASSERT_FLOAT_EQ(other.layers[0].pixels[i], 5.0f) << "probe " << probe - 1 << " sees the sphere";
    }
  }
}

TEST(RaytraceBake, WorldFromMapTurnsEveryTexelDirectionIntoTheWorld) {
  // An emissive sphere at world +x in a direction-dependent sky; the map frame turned so that its
  // -z (and more) looks elsewhere. Every texel must show what its world direction R * d_map meets:
  // the sphere (analytic ray-sphere test, with the tessellation's inner and outer radius as margin)
  // or the sky in that direction.
  const glm::vec3 centre(6.0f, 0.5f, -1.0f), glow(2.0f, 1.0f, 0.5f);
  const float radius = 2.0f;
  frame::FrameData frame;
  frame.draws.push_back(test::draw_of(test::asset_from_mesh(frame::make_uv_sphere(24, 48)),
                                      glm::scale(glm::translate(glm::mat4(1.0f), centre), glm::vec3(radius)), glm::vec3(0.0f), glow));
  const envmap::EnvMap sky = test::gradient_envmap(64);
  const FrameTracer tracer(frame, EnvironmentRadiance(sky, 1.0f));
  const glm::mat3 world_from_map = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), {0, 1, 0}) *
                                             glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), {1, 0, 0}));
  const auto meets = [&](const glm::vec3& d, float r) {
    const float b = glm::dot(d, centre), c = glm::dot(centre, centre) - r * r;
    return b > 0.0f && b * b - c > 0.0f;
  };
  for (envmap::Mapping m : {envmap::Mapping::Cube, envmap::Mapping::Hemispherical, envmap::Mapping::Octahedral}) {
    const envmap::EnvMap rotated = bake_probe(tracer.tracer(), {}, {.mapping = m, .size = 16, .world_from_map = world_from_map});
    const envmap::EnvMap identity = bake_probe(tracer.tracer(), {}, {.mapping = m, .size = 16});
    int sphere_texels = 0, sky_texels = 0, identity_differs = 0;
    for (int layer = 0; layer < int(rotated.layers.size()); ++layer)
      for (int y = 0; y < rotated.height(); ++y)
        for (int x = 0; x < rotated.width(); ++x) {
          const glm::vec2 uv((x + 0.5f) / float(rotated.width()), (y + 0.5f) / float(rotated.height()));
          const glm::vec3 d = world_from_map * envmap::inverse<float>(m, layer, uv);
          const glm::vec3 got = glm::make_vec3(rotated.layers[size_t(layer)].at(x, y));
          glm::vec3 expected;
          if (meets(d, 0.98f * radius)) {
            expected = glow, ++sphere_texels;
          } else if (!meets(d, radius)) {
            expected = glm::vec3(envmap::sample(sky, d)), ++sky_texels;
          } else {
            continue;  // on the tessellated silhouette
          }
          ASSERT_LT(glm::length(got - expected), 1e-5f) << envmap::mapping_name(m) << " layer " << layer << " texel " << x << "," << y;
          if (glm::length(glm::make_vec3(identity.layers[size_t(layer)].at(x, y)) - expected) > 1e-3f) ++identity_differs;
        }
    EXPECT_GT(sphere_texels, 4) << envmap::mapping_name(m);
    EXPECT_GT(sky_texels, 4) << envmap::mapping_name(m);
    EXPECT_GT(identity_differs, (sphere_texels + sky_texels) / 2) << envmap::mapping_name(m) << ": the rotation must matter";
  }
}

TEST(RaytraceBake, HemisphericalMapsAreBakedInTheCamerasEyeFrame) {
  frame::FrameData frame;
  const glm::vec3 eye(1.0f, 2.0f, 3.0f), target(-2.0f, 0.5f, 0.0f);
  frame.camera = test::look_at_camera(eye, target, 8, 8);
  const glm::mat3 r = map_frame(frame, envmap::Mapping::Hemispherical);
  // The eye looks down its -z and has +y up: in the world, towards the target and upwards.
  EXPECT_LT(glm::length(r * glm::vec3(0, 0, -1) - glm::normalize(target - eye)), 1e-5f);
  EXPECT_GT((r * glm::vec3(0, 1, 0)).y, 0.0f);
  const glm::mat3 rtr = glm::transpose(r) * r;  // a rotation: orthonormal
  for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(rtr[c] - glm::mat3(1.0f)[c]), 1e-5f);
  EXPECT_EQ(map_frame(frame, envmap::Mapping::Cube), glm::mat3(1.0f));
}

TEST(RaytraceBake, ReusedBakeRaysGiveTheSameBytesOnOneAndTwoThreads) {
  frame::FrameData frame = frame::load_frame(kCornell, {});
  const FrameTracer tracer(frame);
  const ProbePlacement at = placement_of(frame, probe_index(frame, "room_probe"));
  const BakeOptions one{.mapping = envmap::Mapping::Octahedral, .size = 24, .threads = 1};
  BakeOptions two = one;
  two.threads = 2;
  const BakeRays rays(tracer.tracer(), one);
  const envmap::EnvMap a = bake_probe(tracer.tracer(), at, one), b = bake_probe(tracer.tracer(), at, two, rays);
  ASSERT_EQ(a.layers[0].pixels.size(), b.layers[0].pixels.size());
  EXPECT_EQ(std::memcmp(a.layers[0].pixels.data(), b.layers[0].pixels.data(), a.layers[0].pixels.size() * sizeof(float)), 0);
  EXPECT_THROW(bake_probe(tracer.tracer(), at, {.mapping = envmap::Mapping::Cube, .size = 24}, rays), std::invalid_argument);

  // Rebaking in place over another probe position's texels leaves nothing of them behind.
  envmap::EnvMap reused = bake_probe(tracer.tracer(), {.centre = at.centre + glm::vec3(0.3f, 0.0f, 0.2f)}, two, rays);
  bake_probe_into(tracer.tracer(), at, two, rays, reused);
  EXPECT_EQ(std::memcmp(a.layers[0].pixels.data(), reused.layers[0].pixels.data(), a.layers[0].pixels.size() * sizeof(float)), 0);
}

TEST(RaytraceReflectiveMask, CornellMirrorSphereCoversThePixelsAnAnalyticSphereDoes) {
  const frame::FrameData frame = frame::load_frame(kCornell, {.width = 160, .height = 90});
  const FrameTracer tracer(frame);
  const std::vector<uint8_t> mask = reflective_pixel_mask(tracer);
  ASSERT_EQ(mask.size(), size_t(160 * 90));

  // The one reflective item: a uv sphere. Its tessellation lies between the sphere through its
  // vertices and the sphere touching its nearest face plane.
  const auto mirror = std::find_if(frame.draws.begin(), frame.draws.end(), [](const frame::DrawItem& d) {
    return d.reflective && d.reflective->reflectivity > 0.0f;
  });
  ASSERT_NE(mirror, frame.draws.end());
  const scene::Primitive& p = mirror->geometry();
  float outer = 0.0f, inner = 1e30f;
  for (const glm::vec3& v : p.positions) outer = std::max(outer, glm::length(v));
  for (size_t t = 0; t < p.triangle_count(); ++t) {
    const glm::vec3 a = p.positions[p.indices[3 * t]], b = p.positions[p.indices[3 * t + 1]], c = p.positions[p.indices[3 * t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) > 1e-12f) inner = std::min(inner, std::abs(glm::dot(glm::normalize(n), a)));
  }
  const float scale = glm::length(glm::vec3(mirror->world[0]));
  const glm::vec3 centre(mirror->world[3]);
  const auto hits = [&](const Ray& ray, float r) {
    const glm::vec3 oc = ray.origin - centre;
    const float b = glm::dot(oc, ray.direction), c = glm::dot(oc, oc) - r * r;
    return b * b - c >= 0.0f && -b - std::sqrt(std::max(b * b - c, 0.0f)) > 0.0f;
  };
  const CameraRays rays(frame.camera);
  int masked = 0, inner_count = 0;
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 160; ++x) {
      const Ray ray = rays.through(x + 0.5, y + 0.5).ray;
      const bool in_mask = mask[size_t(y) * 160 + size_t(x)] == 1;
      masked += in_mask;
      if (hits(ray, inner * scale)) {
        ++inner_count;
        EXPECT_TRUE(in_mask) << "pixel " << x << "," << y << " sees the sphere";
      }
      if (in_mask) {
        EXPECT_TRUE(hits(ray, outer * scale)) << "pixel " << x << "," << y << " is outside the sphere";
      }
    }
  EXPECT_GT(inner_count, 200);
  EXPECT_GE(masked, inner_count);

  // Made diffuse, nothing is masked.
  frame::FrameData diffuse = frame;
  for (frame::DrawItem& d : diffuse.draws) d.reflective.reset();
  const std::vector<uint8_t> none = reflective_pixel_mask(FrameTracer(diffuse));
  EXPECT_EQ(std::count(none.begin(), none.end(), uint8_t(1)), 0);
}

envmap::EnvMap hashed_envmap(envmap::Mapping mapping, int size, int channels) {
  envmap::EnvMap map = envmap::make_envmap(mapping, size, channels);
  for (size_t l = 0; l < map.layers.size(); ++l)
    for (size_t i = 0; i < map.layers[l].pixels.size(); ++i) map.layers[l].pixels[i] = float(pcg_hash(uint32_t(i * 7 + l)) >> 8) / 16777216.0f;
  map.world_to_map = glm::mat3(glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3))));
  return map;
}

// Every fourth direction moved onto a cube edge (two components of equal size) and every eighth onto
// a corner, where the seams of the mappings' addressing are.
glm::vec3 on_seams(glm::vec3 d, uint32_t i) {
  if (i % 4 != 0) return d;
  const glm::vec3 a = glm::abs(d);
  const float big = std::max({a.x, a.y, a.z});
  const int smallest = a.x <= a.y && a.x <= a.z ? 0 : a.y <= a.z ? 1 : 2;
  glm::vec3 out(big);
  if (i % 8 != 0) out[smallest] = a[smallest];
  return glm::sign(d) * out;
}

TEST(RaytraceEnvironment, PaddedLookupEqualsEnvmapSampleExactlyInEveryMapping) {
  for (envmap::Mapping m : envmap::kRobustMappings)
    for (int channels : {1, 3, 4}) {
      const envmap::EnvMap map = hashed_envmap(m, 9, channels);
      const EnvironmentRadiance environment(map, 1.5f);
      for (uint32_t i = 0; i < 20000; ++i) {
        const Uniform2 r = sample_uniform2(7, i, 0);
        const float z = 1.0f - 2.0f * r.x, s = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 6.2831853f * r.y;
        const glm::vec3 d = on_seams(glm::vec3(s * std::cos(phi), s * std::sin(phi), z), i);
        const glm::vec4 v = envmap::sample(map, d);
        const glm::vec3 expected = 1.5f * (channels == 1 ? glm::vec3(v.r) : glm::vec3(v));
        const glm::vec3 got = environment(d);
        ASSERT_EQ(std::memcmp(&got, &expected, sizeof(got)), 0)
            << envmap::mapping_name(m) << " channels " << channels << " direction " << d.x << "," << d.y << "," << d.z;
      }
    }
}

}  // namespace
}  // namespace specula::raytrace
