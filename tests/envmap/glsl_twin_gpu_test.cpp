// shaders/envmap.glsl and engine/envmap are one definition written twice (issue 4). 1M seeded
// random directions plus every special direction of sweep.h go through envmap_forward on the GPU
// and forward<float> on the CPU, for every mapping; the texel centres those directions fall into
// (512-grid) go through both inverses. Required: the same layer and uv within 1e-5, where
//   * u and u±1 are the same point for the wrapping panoramas (a direction on the seam may land on
//     either side; GPUs do not promise the sign of atan2(±0, x<0));
//   * a direction within 1e-6 of a layer boundary (cube edge or corner, paraboloid rim) may land on
//     either layer, but only if both results map back to the same direction;
//   * cylindrical-atan's special directions with z = ±0 are left out: it divides by ±0 on purpose
//     (x/±0 = ±inf), and a GPU may flush a subnormal z to a zero of either sign, which flips the
//     result between s = ¼ and s = ¾. Those cases are the mapping's documented failure anyway.
// The inverses must agree within 1e-5 rad.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "envmap/direction.h"
#include "envmap/map_directions.h"
#include "envmap/mapping.h"
#include "envmap/sweep.h"
#include "envmap_gpu_fixture.h"

namespace specula::envmap::testing {
namespace {

constexpr size_t kRandomCount = size_t(1) << 20;
constexpr uint64_t kSeed = 4;  // issue 4
constexpr int kCentreGridSize = 512;
constexpr double kUvTolerance = 1e-5;
constexpr double kDirectionToleranceRad = 1e-5;
constexpr double kSeamMargin = 1e-6;

struct TwinPush {
  int32_t mapping;
  uint32_t count;
};

struct Sweep {
  std::vector<glm::vec3> vectors;
  std::vector<std::string> names;  // special directions' names; empty for random ones
};

Sweep make_sweep() {
  Sweep s;
  s.vectors = random_directions(kRandomCount, kSeed);
  s.names.resize(s.vectors.size());
  for (const SpecialDirection& d : special_directions()) {
    s.vectors.push_back(d.vector);
    s.names.push_back(d.name);
  }
  return s;
}

bool wraps_in_u(Mapping m) {
  return m == Mapping::Cylindrical || m == Mapping::CylindricalAtan || m == Mapping::Equirect;
}

// Within kSeamMargin of the boundary between two layers, where the layer is a tie.
bool near_layer_boundary(Mapping m, const glm::vec3& unit) {
  glm::vec3 a = glm::abs(unit);
  if (m == Mapping::Cube) {
    std::sort(&a[0], &a[0] + 3);
    return a[2] - a[1] <= kSeamMargin;
  }
  if (m == Mapping::DualParaboloid) return a.z <= kSeamMargin;
  return false;
}

glm::dvec3 back_direction(Mapping m, int layer, glm::vec2 uv) { return inverse(m, layer, glm::dvec2(uv)); }

std::string describe(const Sweep& sweep, size_t i) {
  const glm::vec3 v = sweep.vectors[i];
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%s (%.9g, %.9g, %.9g)",
                sweep.names[i].empty() ? "random" : sweep.names[i].c_str(), v.x, v.y, v.z);
  return buffer;
}

struct TwinReport {
  double max_uv_difference = 0;      // same layer, after the u wrap
  double max_direction_rad = 0;      // inverse at texel centres
  int wrapped = 0, layer_ties = 0, excluded = 0, failures = 0;
};

// Suites differ per file: gtest wants one fixture class per suite name.
class EnvmapGpuTwin : public EnvmapGpuTest {};

TEST_F(EnvmapGpuTwin, GlslAgreesWithCppOnMillionDirectionsAndSpecialCases) {
  const Sweep sweep = make_sweep();
  const size_t n = sweep.vectors.size();
  std::vector<glm::vec4> padded(n);
  for (size_t i = 0; i < n; ++i) padded[i] = glm::vec4(sweep.vectors[i], 0.0f);
  gpu::Buffer directions = input_buffer(padded, "directions");
  gpu::Buffer centres = device.create_buffer({.label = "texel centres", .size = n * sizeof(glm::vec4),
                                              .usage = gpu::BufferUsage::Storage | gpu::BufferUsage::CopyDst});
  gpu::Buffer forward_out = output_buffer(n, "forward"), inverse_out = output_buffer(n, "inverse");

  gpu::BindGroupLayout layout = device.create_bind_group_layout(
      {.label = "envmap twin",
       .entries = {storage_entry(0, true), storage_entry(1, true), storage_entry(2, false), storage_entry(3, false)}});
  gpu::BindGroup group = device.create_bind_group(
      {.label = "envmap twin", .layout = layout,
       .entries = {{0, gpu::BufferBinding{directions}}, {1, gpu::BufferBinding{centres}},
                   {2, gpu::BufferBinding{forward_out}}, {3, gpu::BufferBinding{inverse_out}}}});
  gpu::ComputePipeline pipeline = compute_pipeline("tests/envmap_twin.comp", layout, sizeof(TwinPush));

  std::printf("%-17s %12s %14s %7s %10s %8s\n", "mapping", "max |duv|", "max inverse", "wrapped", "layer ties",
              "excluded");
  for (Mapping m : kAllMappings) {
    // C++ forward, and the texel centre each direction falls into as the inverse's input.
    const LayerExtent extent = layer_extent(m, kCentreGridSize);
    std::vector<MapCoord> cpu(n);
    std::vector<glm::vec4> centre(n);
    for (size_t i = 0; i < n; ++i) {
      cpu[i] = forward(m, sweep.vectors[i]);
      const int x = std::min(int(cpu[i].uv.x * float(extent.width)), extent.width - 1);
      const int y = std::min(int(cpu[i].uv.y * float(extent.height)), extent.height - 1);
      centre[i] = {float(cpu[i].layer), (float(x) + 0.5f) / float(extent.width),
                   (float(y) + 0.5f) / float(extent.height), 0.0f};
    }
    queue.write_buffer(centres, 0, std::as_bytes(std::span(centre)));
    dispatch(pipeline, group, TwinPush{int32_t(m), uint32_t(n)}, n);
    const std::vector<glm::vec4> gpu_forward = read_as<glm::vec4>(forward_out);
    const std::vector<glm::vec4> gpu_inverse = read_as<glm::vec4>(inverse_out);
    ASSERT_EQ(gpu_forward.size(), n);

    TwinReport r;
    for (size_t i = 0; i < n; ++i) {
      const glm::vec3 unit = sanitize_direction(sweep.vectors[i]);
      const bool special = !sweep.names[i].empty();
      if (m == Mapping::CylindricalAtan && special && is_direction(sweep.vectors[i]) &&
          std::abs(unit.z) < std::numeric_limits<float>::min()) {
        ++r.excluded;
        continue;
      }
      const int gpu_layer = int(gpu_forward[i].x);
      const glm::vec2 gpu_uv(gpu_forward[i].y, gpu_forward[i].z);
      double du = std::abs(double(gpu_uv.x) - double(cpu[i].uv.x));
      const double dv = std::abs(double(gpu_uv.y) - double(cpu[i].uv.y));
      if (wraps_in_u(m) && 1.0 - du < du) {
        du = 1.0 - du;
        ++r.wrapped;
      }
      if (gpu_layer == cpu[i].layer && std::max(du, dv) <= kUvTolerance) {
        r.max_uv_difference = std::max(r.max_uv_difference, std::max(du, dv));
      } else if (gpu_layer != cpu[i].layer && near_layer_boundary(m, unit) &&
                 angle_between(back_direction(m, cpu[i].layer, cpu[i].uv), back_direction(m, gpu_layer, gpu_uv)) <=
                     kDirectionToleranceRad) {
        ++r.layer_ties;
      } else if (++r.failures <= 5) {
        ADD_FAILURE() << mapping_name(m) << ": " << describe(sweep, i) << " CPU layer " << cpu[i].layer << " uv ("
                      << cpu[i].uv.x << ", " << cpu[i].uv.y << "), GPU layer " << gpu_layer << " uv (" << gpu_uv.x
                      << ", " << gpu_uv.y << ")";
      }

      const glm::vec3 cpu_back = inverse(m, int(centre[i].x), glm::vec2(centre[i].y, centre[i].z));
      const double angle = angle_between(glm::dvec3(cpu_back), glm::dvec3(glm::vec3(gpu_inverse[i])));
      r.max_direction_rad = std::max(r.max_direction_rad, angle);
    }
    std::printf("%-17s %12.3g %10.3g rad %7d %10d %8d\n", std::string(mapping_name(m)).c_str(), r.max_uv_difference,
                r.max_direction_rad, r.wrapped, r.layer_ties, r.excluded);
    EXPECT_EQ(r.failures, 0) << mapping_name(m);
    EXPECT_LE(r.max_direction_rad, kDirectionToleranceRad) << mapping_name(m);
  }
}

}  // namespace
}  // namespace specula::envmap::testing
