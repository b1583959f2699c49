// Cube seams on the GPU (issue 4): a 32² RGBA32F cube holding the analytic reference pattern at
// every texel centre is sampled along directions that cross the 12 face edges, (a) seamlessly as a
// samplerCube and (b) as six clamp-to-edge 2D layers (face and uv from envmap.glsl), the legacy
// behaviour. Both are compared with envmap's CPU filters: `sample` (seamless, a tap beyond an edge
// reads the neighbouring face) is the reference for (a) and the ideal for (b);
// `sample_cube_clamped_faces` checks that (b) really is the legacy filter. Required: the seamless
// edge error is near zero (filter-weight rounding only) and the clamped one at least 5× larger;
// in face interiors the two GPU paths are the same filter.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "envmap/env_map.h"
#include "envmap/map_directions.h"
#include "envmap/reference_pattern.h"
#include "envmap_gpu_fixture.h"

namespace specula::envmap::testing {
namespace {

constexpr int kFace = 32;
// Sampling positions across an edge: from 3 texels inside one face to 3 texels inside the other.
constexpr int kAcrossSteps = 24;
constexpr float kAcrossTexels = 3.0f;
constexpr int kAlongSteps = 15;
// Along an edge stay 2 texels from the corners: there the three faces' missing corner texel is
// an average on the GPU (Vulkan "Cube Map Edge Handling") but not in the CPU filter.
constexpr float kAlongLimit = 1.0f - 2.0f * 2.0f / kFace;
// Filter-weight rounding of a device with 8 sub-texel bits (what lavapipe reports): weights off by
// up to 1/512, times a neighbour difference of at most ~0.4 in this pattern. lavapipe in fact
// filters in float and stays below 1e-6.
constexpr float kSeamlessBound = 2e-3f;

EnvMap pattern_cube() {
  EnvMap map = make_envmap(Mapping::Cube, kFace, 4);
  for (int face = 0; face < 6; ++face)
    for (int y = 0; y < kFace; ++y)
      for (int x = 0; x < kFace; ++x) {
        const glm::vec2 uv((float(x) + 0.5f) / kFace, (float(y) + 0.5f) / kFace);
        const glm::vec4 c = reference_pattern(inverse(Mapping::Cube, face, uv));
        std::copy(&c[0], &c[0] + 4, map.layers[size_t(face)].at(x, y));
      }
  return map;
}

// Directions crossing each of the 12 edges. An edge is where |d[a]| = |d[b]| = 1 on the unit cube,
// with the third axis free; the offset (in texels, 2/kFace face units each) moves into the face of
// axis a when positive, of axis b when negative. A bilinear footprint reaches across the edge only
// within half a texel of it: `in_band` selects those (|offset| < ½) or the others (½ <= |offset| <= 3).
std::vector<glm::vec3> edge_crossings(bool in_band) {
  std::vector<glm::vec3> dirs;
  const int axes[3][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
  for (const auto& [a, b, free] : axes)
    for (float sa : {1.0f, -1.0f})
      for (float sb : {1.0f, -1.0f})
        for (int j = 0; j < kAlongSteps; ++j)
          for (int i = 0; i <= kAcrossSteps; ++i) {
            const float texels = (2.0f * float(i) / kAcrossSteps - 1.0f) * kAcrossTexels;
            if ((std::abs(texels) < 0.5f) != in_band) continue;
            const float offset = texels * 2.0f / kFace;
            glm::vec3 p;
            p[a] = sa * (offset < 0 ? 1.0f + offset : 1.0f);
            p[b] = sb * (offset > 0 ? 1.0f - offset : 1.0f);
            p[free] = kAlongLimit * (2.0f * float(j) / (kAlongSteps - 1) - 1.0f);
            dirs.push_back(glm::normalize(p));
          }
  return dirs;
}

// Directions at least 2 texels inside every face edge, where no filter footprint crosses a seam.
std::vector<glm::vec3> face_interiors() {
  std::vector<glm::vec3> dirs;
  const float limit = 1.0f - 2.0f * 2.0f / kFace;
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 9; ++i) {
        const glm::vec2 uv(0.5f + 0.5f * limit * (float(i) / 4 - 1), 0.5f + 0.5f * limit * (float(j) / 4 - 1));
        dirs.push_back(inverse(Mapping::Cube, face, uv));
      }
  return dirs;
}

float max_channel_difference(const glm::vec4& a, const glm::vec4& b) {
  const glm::vec3 d = glm::abs(glm::vec3(a) - glm::vec3(b));
  return std::max(d.x, std::max(d.y, d.z));
}

struct Samples {
  std::vector<glm::vec4> seamless, clamped;
};

class EnvmapGpuCubeSeams : public EnvmapGpuTest {
 protected:
  Samples sample_on_gpu(const EnvMap& map, const std::vector<glm::vec3>& dirs) {
    gpu::Texture cube = device.create_texture(
        {.label = "pattern cube", .size = {kFace, kFace, 6}, .format = gpu::TextureFormat::RGBA32Float,
         .usage = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::CopyDst});
    std::vector<float> texels;
    for (const Image& face : map.layers) texels.insert(texels.end(), face.pixels.begin(), face.pixels.end());
    queue.write_texture({.texture = cube}, std::as_bytes(std::span(texels)), {}, {kFace, kFace, 6});

    std::vector<glm::vec4> padded;
    for (const glm::vec3& d : dirs) padded.emplace_back(d, 0.0f);
    gpu::Buffer directions = input_buffer(padded, "directions");
    gpu::Buffer seamless = output_buffer(dirs.size(), "seamless"), clamped = output_buffer(dirs.size(), "clamped");
    gpu::BindGroupLayout layout = device.create_bind_group_layout(
        {.label = "cube seams",
         .entries = {{0, gpu::ShaderStage::Compute, gpu::TextureBindingLayout{.view_dimension = gpu::TextureViewDimension::Cube}},
                     {1, gpu::ShaderStage::Compute, gpu::TextureBindingLayout{.view_dimension = gpu::TextureViewDimension::D2Array}},
                     {2, gpu::ShaderStage::Compute, gpu::SamplerBindingLayout{}},
                     storage_entry(3, true), storage_entry(4, false), storage_entry(5, false)}});
    gpu::BindGroup group = device.create_bind_group(
        {.label = "cube seams", .layout = layout,
         .entries = {{0, cube.create_view({.dimension = gpu::TextureViewDimension::Cube})},
                     {1, cube.create_view({.dimension = gpu::TextureViewDimension::D2Array})},
                     {2, device.create_sampler(gpu::SamplerDescriptor::linear_clamp())},
                     {3, gpu::BufferBinding{directions}}, {4, gpu::BufferBinding{seamless}},
                     {5, gpu::BufferBinding{clamped}}}});
    dispatch(compute_pipeline("tests/envmap_cube_seams.comp", layout, sizeof(uint32_t)), group,
             uint32_t(dirs.size()), dirs.size());
    return {read_as<glm::vec4>(seamless), read_as<glm::vec4>(clamped)};
  }
};

struct SeamErrors {
  float seamless = 0, clamped = 0;            // against the CPU seamless filter
  float clamped_vs_cpu_clamped = 0;           // the legacy emulation against its CPU twin
  float seamless_vs_exact = 0, clamped_vs_exact = 0;  // against the analytic pattern
};

SeamErrors measure(const EnvMap& map, const std::vector<glm::vec3>& dirs, const Samples& gpu) {
  SeamErrors e;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const glm::vec4 ideal = sample(map, dirs[i]), exact = reference_pattern(dirs[i]);
    e.seamless = std::max(e.seamless, max_channel_difference(gpu.seamless[i], ideal));
    e.clamped = std::max(e.clamped, max_channel_difference(gpu.clamped[i], ideal));
    e.clamped_vs_cpu_clamped =
        std::max(e.clamped_vs_cpu_clamped, max_channel_difference(gpu.clamped[i], sample_cube_clamped_faces(map, dirs[i])));
    e.seamless_vs_exact = std::max(e.seamless_vs_exact, max_channel_difference(gpu.seamless[i], exact));
    e.clamped_vs_exact = std::max(e.clamped_vs_exact, max_channel_difference(gpu.clamped[i], exact));
  }
  return e;
}

TEST_F(EnvmapGpuCubeSeams, ClampedFacesErrClearlyMoreThanSeamlessSampling) {
  const EnvMap map = pattern_cube();
  const std::vector<glm::vec3> band = edge_crossings(true), beside = edge_crossings(false), interiors = face_interiors();
  const SeamErrors edge = measure(map, band, sample_on_gpu(map, band));
  const SeamErrors near_edge = measure(map, beside, sample_on_gpu(map, beside));
  const SeamErrors interior = measure(map, interiors, sample_on_gpu(map, interiors));

  std::printf("cube %d² of the reference pattern; max over RGB against the CPU seamless filter (seamless,\n"
              "clamped), the CPU clamped-face filter and the exact pattern:\n", kFace);
  std::printf("  %-28s %5s %10s %10s %15s %15s %14s\n", "directions", "count", "seamless", "clamped", "clamped vs CPU",
              "seamless-exact", "clamped-exact");
  const std::pair<const char*, const SeamErrors*> rows[] = {
      {"edge band, < 1/2 texel", &edge}, {"1/2 to 3 texels from an edge", &near_edge}, {"face interiors", &interior}};
  const size_t counts[] = {band.size(), beside.size(), interiors.size()};
  for (size_t r = 0; r < 3; ++r) {
    const SeamErrors& e = *rows[r].second;
    std::printf("  %-28s %5zu %10.3g %10.3g %15.3g %15.3g %14.3g\n", rows[r].first, counts[r], e.seamless, e.clamped,
                e.clamped_vs_cpu_clamped, e.seamless_vs_exact, e.clamped_vs_exact);
  }
  std::printf("  edge error ratio clamped / seamless: %.3g\n", edge.clamped / std::max(edge.seamless, 1e-12f));

  EXPECT_LE(edge.seamless, kSeamlessBound);
  EXPECT_GE(edge.clamped, 5.0f * edge.seamless);
  EXPECT_GE(edge.clamped, 10.0f * kSeamlessBound);  // not only relatively larger: a visible seam
  EXPECT_GT(edge.clamped_vs_exact, edge.seamless_vs_exact);
  // The legacy path is the CPU's clamped-face filter, so its error is the seam and nothing else...
  for (const SeamErrors* e : {&edge, &near_edge, &interior}) EXPECT_LE(e->clamped_vs_cpu_clamped, kSeamlessBound);
  // ...and once the footprint stays on one face the two GPU paths are one bilinear filter.
  for (const SeamErrors* e : {&near_edge, &interior}) {
    EXPECT_LE(e->seamless, kSeamlessBound);
    EXPECT_LE(e->clamped, kSeamlessBound);
  }
}

}  // namespace
}  // namespace specula::envmap::testing
