// Texture sampling and the LOD rule (texture_sampler.h, ray_footprint.h) against values worked out
// by hand: a mip chain whose level k is the constant k/8 makes the sampled value read back lambda.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cstring>

#include "raytrace/frame_tracer.h"
#include "raytrace/ray_footprint.h"
#include "raytrace/sample_hash.h"
#include "raytrace/texture_sampler.h"
#include "raytrace/trace_image.h"
#include "test_scenes.h"

namespace specula::raytrace {
namespace {

// A linear RGBA8 image of size x size whose level k holds the byte 32 k everywhere.
scene::ImportedImage level_coded_image(int size) {
  scene::ImportedImage image;
  image.color_space = scene::ColorSpace::Linear;
  for (int s = size, k = 0; s >= 1; s /= 2, ++k) {
    scene::MipLevel level;
    level.width = level.height = s;
    level.rgba8.assign(size_t(s) * size_t(s) * 4, uint8_t(32 * k));
    image.mips.push_back(std::move(level));
  }
  return image;
}

TEST(RaytraceTextureLod, LambdaIsLog2OfTheLongerScaledDerivative) {
  const LinearTexture t = decode_texture(level_coded_image(64), {});
  EXPECT_FLOAT_EQ(texture_lod(t, {1.0f / 64, 0}, {0, 1.0f / 64}), 0.0f);
  EXPECT_FLOAT_EQ(texture_lod(t, {4.0f / 64, 0}, {0, 1.0f / 64}), 2.0f);
  EXPECT_FLOAT_EQ(texture_lod(t, {3.0f / 64, 4.0f / 64}, {0, 1.0f / 64}), std::log2(5.0f));
  EXPECT_EQ(texture_lod(t, {0, 0}, {0, 0}), -std::numeric_limits<float>::infinity());
}

TEST(RaytraceTextureLod, LinearMipFilterBlendsNeighbouringLevelsAndClampsToTheChain) {
  const LinearTexture t = decode_texture(level_coded_image(64), {});
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.7f}, -2.0f).r, 0.0f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.7f}, 1.0f).r, 32.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.7f}, 2.25f).r, 2.25f * 32.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.7f}, 40.0f).r, 6.0f * 32.0f / 255.0f, 1e-6f);  // 7 levels: 0..6
}

// A 2x1 image without mips: texel 0 black, texel 1 with the given channels.
scene::ImportedImage two_texel_image(scene::ColorSpace space, uint8_t r, uint8_t g, uint8_t b) {
  scene::ImportedImage image;
  image.color_space = space;
  scene::MipLevel level;
  level.width = 2;
  level.height = 1;
  level.rgba8 = {0, 0, 0, 255, r, g, b, 255};
  image.mips.push_back(level);
  return image;
}

TEST(RaytraceTextureLod, BilinearWeightsAndWrapModesFollowVulkan) {
  const scene::ImportedImage image = two_texel_image(scene::ColorSpace::Linear, 255, 0, 0);  // red: 0, 1
  scene::Sampler repeat;
  const LinearTexture r = decode_texture(image, repeat);
  EXPECT_NEAR(sample_texture(r, {0.25f, 0.5f}, 0.0f).r, 0.0f, 1e-6f);   // texel 0's centre
  EXPECT_NEAR(sample_texture(r, {0.5f, 0.5f}, 0.0f).r, 0.5f, 1e-6f);    // between the centres
  EXPECT_NEAR(sample_texture(r, {0.0f, 0.5f}, 0.0f).r, 0.5f, 1e-6f);    // wraps to texel 1
  scene::Sampler clamp;
  clamp.wrap_u = scene::Wrap::ClampToEdge;
  EXPECT_NEAR(sample_texture(decode_texture(image, clamp), {0.0f, 0.5f}, 0.0f).r, 0.0f, 1e-6f);
  scene::Sampler mirror;
  mirror.wrap_u = scene::Wrap::MirroredRepeat;
  EXPECT_NEAR(sample_texture(decode_texture(image, mirror), {1.25f, 0.5f}, 0.0f).r, 1.0f, 1e-6f);  // mirrored: texel 1
  scene::Sampler nearest;
  nearest.mag_filter = scene::Filter::Nearest;
  EXPECT_NEAR(sample_texture(decode_texture(image, nearest), {0.49f, 0.5f}, 0.0f).r, 0.0f, 1e-6f);
}

// Repeat is periodic in uv with period 1 on every image width, power of two (wrapped with a mask)
// or not (with a modulo), far to the left of the image too: a ramp of `width` texels sampled at u
// and at u + k, both exactly representable and exactly scaled, reads the same value; and the
// taps wrap across the image's edge (u = 0 mixes the last texel and the first).
TEST(RaytraceTextureLod, RepeatIsPeriodicOnEveryWidth) {
  for (int width : {3, 4, 5, 8}) {
    scene::ImportedImage image;
    image.color_space = scene::ColorSpace::Linear;
    scene::MipLevel level;
    level.width = width;
    level.height = 1;
    for (int x = 0; x < width; ++x) level.rgba8.insert(level.rgba8.end(), {uint8_t(x * 255 / (width - 1)), 0, 0, 255});
    image.mips.push_back(level);
    const LinearTexture t = decode_texture(image, {});
    const float last = float((width - 1) * 255 / (width - 1)) / 255.0f;
    EXPECT_NEAR(sample_texture(t, {0.0f, 0.5f}, 0.0f).r, 0.5f * last, 1e-6f) << width;
    for (float u : {0.0625f, 0.25f, 0.5f, 0.8125f})
      for (float k : {-64.0f, -3.0f, -1.0f, 1.0f, 7.0f}) {
        EXPECT_EQ(sample_texture(t, {u + k, 0.5f}, 0.0f).r, sample_texture(t, {u, 0.5f}, 0.0f).r) << width << " " << u << " " << k;
      }
  }
}

TEST(RaytraceTextureLod, SrgbTexelsAreDecodedBeforeFiltering) {
  const scene::ImportedImage image = two_texel_image(scene::ColorSpace::Srgb, 255, 255, 255);
  EXPECT_NEAR(sample_texture(decode_texture(image, {}), {0.5f, 0.5f}, 0.0f).g, 0.5f, 1e-6f);  // not srgb_to_linear(0.5)
}

// A fronto-parallel textured quad: uv is affine in screen space there, so the quad footprint gives
// the exact texels-per-pixel ratio. 90 degree fov at distance 1 and 64 rows: a pixel is 1/32 m;
// the 2 m quad carries `size` texels across, so lambda = log2(size / 64).
TEST(RaytraceTextureLod, CameraFootprintOnAFrontoParallelQuadGivesTheTexelsPerPixelRatio) {
  for (auto [size, lambda] : {std::pair{64, 0.0f}, {128, 1.0f}, {256, 2.0f}, {512, 3.0f}}) {
    auto asset = test::asset_from_mesh(test::make_quad(1.0f));
    asset->images.push_back(level_coded_image(size));
    asset->textures.push_back({.image = 0});
    frame::FrameData frame;
    frame.draws.push_back(test::draw_of(asset, glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), {1, 0, 0}), {1, 1, 1}));
    frame.draws[0].material.base_color_texture.texture = 0;
    frame.camera = test::look_at_camera({0, 0, 1}, {0, 0, 0}, 64, 64, 90.0f);
    frame.ambient = glm::vec3(1.0f);  // the only light: radiance is the texel
    const Image image = trace_image(FrameTracer(frame));
    const float expected = std::max(lambda, 0.0f) * 32.0f / 255.0f;
    for (auto [x, y] : {std::pair{31, 31}, {32, 32}, {10, 50}}) EXPECT_NEAR(image.at(x, y)[0], expected, 1e-5f) << size;
  }
}

// The tracer's one-call read (LOD from the derivatives, magnified reads skipping the log2) against
// sample_texture at texture_lod's lambda, bit for bit, from strong magnification to past the chain.
TEST(RaytraceTextureLod, SamplingAtDerivativesEqualsSamplingAtTheirLambda) {
  scene::ImportedImage image = level_coded_image(64);
  // Texels that differ within each level, so that taps and blends all show.
  for (scene::MipLevel& level : image.mips)
    for (size_t i = 0; i < level.rgba8.size(); ++i) level.rgba8[i] = uint8_t(level.rgba8[i] + (i * 37) % 29);
  uint32_t counter = 0;
  const auto uniform = [&](float lo, float hi) { return lo + (hi - lo) * sample_uniform2(0x10d5u, counter++, 0).x; };
  size_t compared = 0, differing = 0, magnified = 0, minified = 0;
  for (scene::Filter mip : {scene::Filter::Linear, scene::Filter::Nearest}) {
    const LinearTexture texture = decode_texture(image, {.mip_filter = mip});
    for (int i = 0; i < 20000; ++i, ++compared) {
      const glm::vec2 uv(uniform(-1, 2), uniform(-1, 2));
      // |derivative| * 64 from 2^-4 to 2^8 texels per pixel; every 50th exactly one texel (lambda 0).
      const float scale = std::exp2(uniform(-4, 8)) / 64.0f;
      const bool one_texel = i % 50 == 0;
      const glm::vec2 dx = one_texel ? glm::vec2(1.0f / 64.0f, 0.0f) : scale * glm::vec2(uniform(-1, 1), uniform(-1, 1));
      const glm::vec2 dy = one_texel ? glm::vec2(0.0f, uniform(-1, 1) / 64.0f) : scale * glm::vec2(uniform(-1, 1), uniform(-1, 1));
      const float lambda = texture_lod(texture, dx, dy);
      ++(lambda > 0.0f ? minified : magnified);
      const glm::vec4 expected = sample_texture(texture, uv, lambda), got = sample_texture(texture, uv, dx, dy);
      if (std::memcmp(&expected, &got, sizeof(glm::vec4)) != 0) ++differing;
    }
  }
  EXPECT_GT(magnified, compared / 5);
  EXPECT_GT(minified, compared / 2);
  EXPECT_EQ(differing, 0u) << "of " << compared << " reads";
}

// The footprint's three plane intersections, one SIMD lane each, against plane_barycentrics one ray
// at a time, bit for bit: random triangles (some degenerate), footprints from one origin (a probe's)
// and from three, and rays parallel to the plane or nearly so, which have no barycentrics.
TEST(RaytraceTextureLod, FootprintBarycentricsInLanesEqualThemRayByRay) {
  uint32_t counter = 0;
  const auto uniform = [&](float lo, float hi) { return lo + (hi - lo) * sample_uniform2(0xba7cu, counter++, 0).x; };
  const auto point = [&] { return glm::vec3(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3)); };
  size_t compared = 0, differing = 0, with_barycentrics = 0, without = 0;
  for (int round = 0; round < 20000; ++round) {
    const glm::vec3 p0 = point(), p1 = point();
    // Every tenth triangle degenerate (a repeated corner).
    const glm::vec3 p2 = round % 10 == 0 ? p1 : point();
    const TrianglePlane plane = make_triangle_plane(p0, p1, p2);
    RayFootprint footprint;
    footprint.valid = true;
    Ray* rays[3] = {&footprint.base, &footprint.dx, &footprint.dy};
    const glm::vec3 shared = point();
    for (int k = 0; k < 3; ++k) {
      rays[k]->origin = round % 2 == 0 ? shared : point();
      rays[k]->direction = glm::normalize(point() + 1e-3f);
      // Every seventh ray runs in the plane (or within rounding of it).
      if ((round + k) % 7 == 0 && !plane.degenerate)
        rays[k]->direction = glm::normalize(glm::cross(plane.normal, rays[k]->direction));
    }
    std::array<glm::vec2, 3> lanes;
    const bool found = footprint_plane_barycentrics(plane, footprint, lanes);
    bool expected_found = true;
    for (int k = 0; k < 3; ++k) {
      const std::optional<glm::vec2> one = plane_barycentrics(plane, *rays[k]);
      expected_found = expected_found && one.has_value();
      if (found && one) {
        ++compared;
        if (std::memcmp(&*one, &lanes[size_t(k)], sizeof(glm::vec2)) != 0) ++differing;
      }
    }
    EXPECT_EQ(found, expected_found) << "round " << round;
    ++(found ? with_barycentrics : without);
  }
  EXPECT_GT(with_barycentrics, 10000u);
  EXPECT_GT(without, 2000u) << "degenerate triangles and parallel rays were tried";
  EXPECT_EQ(differing, 0u) << "of " << compared << " barycentrics";
}

}  // namespace
}  // namespace specula::raytrace
