// Dynamic probes on the GPU (engine/render/probe_conversion.h, probe_mips.h, probe_readback.h).
// An analytic environment is uploaded to a probe cube at its texel centres (directions from
// engine/envmap's cube inverse), the cube's mips are built, and the cube is converted to every
// mapping at three sizes. Each texel is compared with (1) the analytic function along the texel
// centre's direction and (2) engine/envmap's CPU resample of the same cube, against a bound derived
// per texel from the filters involved (see "Error model"), and (3) the documented LOD rule replayed
// on the CPU (envmap's seamless bilinear filter on the GPU's own mip levels, blended at λ), which
// must agree to half-float rounding away from cube corners. Any disagreement between the face
// order/orientation engine/envmap uploads with and the one Vulkan's samplerCube reads shows up as
// errors of the environment's amplitude, far past the bounds (CubeFaceMismatchIsCaught proves it).
// Mutations of convert_cube.comp that these tests were seen to catch: λ = 0 (aliasing,
// DownsizingPrefiltersInsteadOfAliasing), λ doubled, Ω_c a quarter of its value (λ + 1), λ + ½
// (the replayed rule), texel centres a quarter texel off (every mapping, and the 90° turn).
#include <gtest/gtest.h>

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "envmap/direction.h"
#include "envmap/env_map.h"
#include "envmap/map_directions.h"
#include "envmap/resample.h"
#include "gpu/error.h"
#include "gpu/gpu_test_fixture.h"
#include "render/probe_conversion.h"
#include "render/probe_mips.h"
#include "render/probe_readback.h"

namespace specula::render {
namespace {

using envmap::Mapping;
using envmap::angle_between;
using Vec = glm::dvec3;

// ---------------------------------------------------------------------------------------------
// The analytic environment: one plane wave per channel, f_c(d) = 0.5 + A sin(k a_c·d + φ_c). The
// axes have components of three distinct magnitudes, so no symmetry of the cube (signed axis
// permutation) maps one onto itself: a swapped, mirrored or transposed face changes the function.
constexpr double kAmplitude = 0.3;
constexpr double kWaveNumber = 6.0;  // rad⁻¹: wavelength 60°, resolved by every target size below
const std::array<Vec, 3> kAxes = {glm::normalize(Vec(1, 2, 3)), glm::normalize(Vec(-3, 1, 2)),
                                  glm::normalize(Vec(2, -3, 1))};
constexpr std::array<double, 3> kPhases = {0.3, 1.1, 2.0};

Vec plane_waves(const Vec& d, double wave_number) {
  Vec f;
  for (int c = 0; c < 3; ++c) f[c] = 0.5 + kAmplitude * std::sin(wave_number * glm::dot(kAxes[c], d) + kPhases[c]);
  return f;
}

Vec analytic(const Vec& d) { return plane_waves(d, kWaveNumber); }

// ---------------------------------------------------------------------------------------------
// Error model. Derivative bounds of f on the unit sphere, any channel:
//   G  = A k         the tangential gradient;
//   Ks = A k²        the second derivative along a unit-speed great circle γ: (f∘γ)'' =
//                    −A k² (a·γ')² sin ψ − A k (a·γ) cos ψ, and (a·γ')² + (a·γ)² <= 1;
//   Kt = A (k² + 2k) the same along a straight line of a cube face, per unit local angle: the
//                    gnomonic projection's non-uniform speed s(u) = atan u adds |∇f|·|s''|/s'² <= 2Ak.
constexpr double kG = kAmplitude * kWaveNumber;
constexpr double kKs = kAmplitude * kWaveNumber * kWaveNumber;
constexpr double kKt = kAmplitude * (kWaveNumber * kWaveNumber + 2 * kWaveNumber);
// (1) GPU against f. The cube holds f at level-0 texel centres (spacing h); a level-L texel is the
// mean of n×n of them (n = 2^L) and is read bilinearly (spacing H = n h). The filter reproduces
// functions linear in face uv, so its error is at most ½·M2·Kt, M2 the kernel's second moment
// about the sample point: per axis (n²−1)h²/12 of the box plus t(1−t)H² <= H²/4 of the bilinear
// weights, 2H²/3 for both axes: error <= Kt·H²/3. For a square texel h² = Ω_c, and the LOD rule
// λ = ½ log2(Ω̂_t/Ω_c) asks for H² = Ω̂_t (Ω̂_t the rule's central-difference estimate, which near a
// disc rim exceeds the texel's area inside the disc; λ < 0 reads level 0: H² = Ω_c). Cube texels
// are up to √3:1 oblong (h_u² + h_v² <= 2.31 Ω_c instead of 2 Ω_c: ×1.155), and blending levels
// ⌊λ⌋ and ⌈λ⌉ costs up to max_t (1+3t)/4^t = 1.263 over the level with H² = Ω̂_t. Per texel:
//   B_gpu = 1.263 · 1.155 / 3 · Kt · max(Ω_t, Ω̂_t, Ω_c) + seam term + q.
constexpr double kGpuFilterFactor = 1.263 * 1.155 / 3.0;
// q: RGBA16Float rounding of values below 1: the uploaded cube texels to nearest (½ ulp = 2^-12),
// the stored result as the driver converts (Vulkan allows round-toward-zero: 1 ulp = 2^-11), and
// the filter arithmetic, 2^-10 in all.
constexpr double kHalfFloatSlack = 0x1p-10;
// Across a face edge seamless filtering is only first-order accurate, which the linear-reproduction
// argument above misses. A tap on the far face a distance δ (face units) past the edge sits at
// along-edge coordinate v on its own face but at v·(1+δ) in the near face's extended grid: sheared
// by |v|·δ <= |v|·τ/2 (τ the texel of level ⌈λ⌉, the coarser one read) with bilinear weight <= ½,
// an error <= ¼·G·τ·|v| where the sample lies in an edge texel (face units overstate angles). In a
// corner texel both edges shear, and Vulkan stands the average of the three texels meeting there
// in for the missing fourth (weight <= ¼, at most τ away): ¾·G·τ in all.
constexpr double kSeamFactor = 0.25;
// (2) GPU against the CPU resample: |gpu − cpu| <= B_gpu + B_cpu, where the CPU result is the
// solid-angle weighted mean of S×S jittered samples (one per stratum) of the bilinear level-0 cube:
//   B_cpu = G (|x̄| + ρ) + ½ Ks (max |x_s| + ρ)² + 1.155/4 · Kt · Ω_c + ½ ulp,
// x_s the log-map offsets of the stratum centres from the texel centre (x̄ their weighted mean),
// ρ the largest stratum radius (how far a jittered sample can stray from its stratum centre),
// the third term level-0 bilinear interpolation (M2 <= H²/2).
constexpr int kCpuSamples = 4;
constexpr double kCpuBilinearFactor = 1.155 / 4.0;

constexpr int kCubeSize = 128;
constexpr std::array<int, 3> kTargetSizes = {32, 64, 96};

// Tangent vector at `from` pointing to `to`, of length the angle between them.
Vec log_map(const Vec& from, const Vec& to) {
  const Vec t = to - from * glm::dot(from, to);
  const double n = glm::length(t);
  return n > 0 ? t * (angle_between(from, to) / n) : Vec(0);
}

// Exact area of the spherical triangle abc (Van Oosterom & Strackee).
double triangle_area(const Vec& a, const Vec& b, const Vec& c) {
  return 2.0 * std::atan2(std::abs(glm::dot(a, glm::cross(b, c))), 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
}

// Solid angle of a level-0 cube texel along the world direction d (face N²: (2/N)² / (1+s²+t²)^{3/2}).
double cube_texel_solid_angle(const Vec& d) {
  const Vec a = glm::abs(glm::normalize(d));
  const double m = std::max(a.x, std::max(a.y, a.z));
  return 4.0 / (double(kCubeSize) * kCubeSize) * m * m * m;
}

// What the error model needs of one target texel, from engine/envmap's inverse in double on an
// S×S grid of strata (the CPU resampler's strata), each split into two exact spherical triangles.
struct TexelGeometry {
  Vec centre;                    // map frame
  Vec world_centre;              // world_from_map · centre
  double solid_angle = 0;        // Ω_t
  double lod_solid_angle = 0;    // Ω̂_t: what the LOD rule estimates (central differences of a texel)
  double mean_offset = 0;        // |x̄|
  double max_offset = 0;         // max |x_s| + ρ over strata with area
  double stratum_radius = 0;     // ρ
  double cube_solid_angle = 0;   // max Ω_c over the centre and the strata (world frame)
};

TexelGeometry texel_geometry(Mapping mapping, int layer, int x, int y, int width, int height, const glm::dmat3& world_from_map) {
  const int s = kCpuSamples;
  auto at = [&](double i, double j) {
    return envmap::inverse(mapping, layer, glm::dvec2((x + i / s) / width, (y + j / s) / height));
  };
  TexelGeometry g;
  g.centre = at(0.5 * s, 0.5 * s);
  g.world_centre = world_from_map * g.centre;
  const Vec du = at(s, 0.5 * s) - at(0, 0.5 * s), dv = at(0.5 * s, s) - at(0.5 * s, 0);
  g.lod_solid_angle = glm::length(glm::cross(du, dv));
  g.cube_solid_angle = cube_texel_solid_angle(g.world_centre);
  std::vector<Vec> corners(size_t(s + 1) * (s + 1));
  for (int j = 0; j <= s; ++j)
    for (int i = 0; i <= s; ++i) corners[size_t(j) * (s + 1) + i] = at(i, j);
  Vec weighted(0);
  double max_offset = 0;
  for (int j = 0; j < s; ++j)
    for (int i = 0; i < s; ++i) {
      const Vec& c00 = corners[size_t(j) * (s + 1) + i];
      const Vec& c10 = corners[size_t(j) * (s + 1) + i + 1];
      const Vec& c01 = corners[size_t(j + 1) * (s + 1) + i];
      const Vec& c11 = corners[size_t(j + 1) * (s + 1) + i + 1];
      const Vec centre = at(i + 0.5, j + 0.5);
      const double area = triangle_area(c00, c10, c11) + triangle_area(c00, c11, c01);
      double radius = 0;
      for (const Vec* c : {&c00, &c10, &c01, &c11}) radius = std::max(radius, angle_between(centre, *c));
      g.stratum_radius = std::max(g.stratum_radius, radius);
      g.cube_solid_angle = std::max(g.cube_solid_angle, cube_texel_solid_angle(world_from_map * centre));
      if (area <= 0) continue;  // outside a disc: every corner is the rim point, the CPU weight is 0
      const Vec offset = log_map(g.centre, centre);
      weighted += area * offset;
      g.solid_angle += area;
      max_offset = std::max(max_offset, glm::length(offset));
    }
  if (g.solid_angle > 0) g.mean_offset = glm::length(weighted) / g.solid_angle;
  g.max_offset = max_offset + g.stratum_radius;
  return g;
}

// The seam terms of the model where the world direction `d` falls in an edge or corner texel of the
// coarser level read.
double cube_seam_term(const Vec& d, double target_solid_angle) {
  const Vec a = glm::abs(glm::normalize(d));
  const double m = std::max(a.x, std::max(a.y, a.z));
  const double across = std::min(a.x, std::min(a.y, a.z)) / m;  // the smaller |face coordinate|
  const double along = (a.x + a.y + a.z - m) / m - across;       // the larger one
  const double lod = 0.5 * std::log2(target_solid_angle / cube_texel_solid_angle(d));
  // 0.1 of slack: the shader estimates Ω̂_t in float.
  const int level = std::clamp(int(std::ceil(lod + 0.1)), 0, int(full_mip_count(kCubeSize, kCubeSize)) - 1);
  const double texel = 2.0 * double(1 << level) / kCubeSize;  // τ in face coordinates [-1, 1]
  if (across > 1.0 - texel) return 3.0 * kSeamFactor * kG * texel;
  if (along > 1.0 - texel) return kSeamFactor * kG * texel * across;
  return 0.0;
}

double gpu_bound(const TexelGeometry& g) {
  // The filter width is the one the LOD rule asks for (Ω̂_t), the area the texel covers, or the
  // cube's texel, whichever is largest.
  const double area = std::max(g.solid_angle, g.lod_solid_angle);
  return kGpuFilterFactor * kKt * std::max(area, g.cube_solid_angle) + cube_seam_term(g.world_centre, area) +
         kHalfFloatSlack;
}

double cpu_bound(const TexelGeometry& g) {
  return kG * (g.mean_offset + g.stratum_radius) + 0.5 * kKs * g.max_offset * g.max_offset +
         kCpuBilinearFactor * kKt * g.cube_solid_angle + kHalfFloatSlack;
}

bool outside_disc(Mapping mapping, const glm::dvec2& uv) {
  return envmap::is_disc_map(mapping) && glm::dot(uv - 0.5, uv - 0.5) > 0.25;
}

// Per comparison: max and RMS of the error (over texels and channels) and of the bound (per texel),
// and how many texels exceed their own bound.
struct ErrorStats {
  double max_error = 0, sum_sq_error = 0, max_bound = 0, sum_sq_bound = 0, worst_ratio = 0;
  size_t texels = 0, violations = 0;

  void add(const Vec& error, double bound) {
    const double e = std::max(error.x, std::max(error.y, error.z));
    max_error = std::max(max_error, e);
    sum_sq_error += glm::dot(error, error) / 3.0;
    max_bound = std::max(max_bound, bound);
    sum_sq_bound += bound * bound;
    worst_ratio = std::max(worst_ratio, e / bound);
    ++texels;
    if (e > bound) ++violations;
  }
  double rmse() const { return std::sqrt(sum_sq_error / double(std::max<size_t>(texels, 1))); }
  double rms_bound() const { return std::sqrt(sum_sq_bound / double(std::max<size_t>(texels, 1))); }
};

Vec texel_rgb(const envmap::EnvMap& map, int layer, int x, int y) {
  const float* p = map.layers[size_t(layer)].at(x, y);
  return {p[0], p[1], p[2]};
}

// The LOD rule replayed on the CPU: λ = ½ log2(Ω̂_t/Ω_c) in double, clamped to the chain, and
// envmap's seamless bilinear `sample` of levels ⌊λ⌋ and ⌈λ⌉ of the GPU's own mips, blended. Returns
// the largest channel difference from the GPU's value, or −1 where a level read has its corner texel
// in the footprint: there Vulkan averages three texels for the missing one and `sample` does not.
double rule_difference(const std::vector<envmap::EnvMap>& levels, const Vec& world, double lod_solid_angle, const Vec& gpu) {
  const int last = int(levels.size()) - 1;
  const double lod = std::clamp(0.5 * std::log2(lod_solid_angle / cube_texel_solid_angle(world)), 0.0, double(last));
  const int below = int(std::floor(lod)), above = std::min(below + 1, last);
  const Vec a = glm::abs(glm::normalize(world));
  const double across = std::min(a.x, std::min(a.y, a.z)) / std::max(a.x, std::max(a.y, a.z));
  if (across > 1.0 - 2.0 * double(1 << above) / kCubeSize) return -1;
  const double t = lod - below;
  const Vec rule = (1 - t) * Vec(glm::vec3(envmap::sample(levels[size_t(below)], glm::vec3(world)))) +
                   t * Vec(glm::vec3(envmap::sample(levels[size_t(above)], glm::vec3(world))));
  const Vec d = glm::abs(rule - gpu);
  return std::max(d.x, std::max(d.y, d.z));
}

// How a test may corrupt the cube it uploads, to prove that orientation errors are caught.
enum class CubeDefect { None, TransposedPlusZ, SwappedPlusMinusY };

struct PatternCube {
  gpu::Texture texture;
  envmap::EnvMap map;  // level 0 exactly as uploaded (half-float values), for the CPU resample
};

class ProbeConversionTest : public gpu::testing::GpuTest {
 protected:
  gpu::Texture uploadable_probe(Mapping mapping, int size, const std::string& label) {
    gpu::TextureDescriptor desc = probe_texture_descriptor(mapping, size, label);
    desc.usage = desc.usage | gpu::TextureUsage::CopyDst;
    return device.create_texture(desc);
  }

  void submit(const std::function<void(gpu::CommandEncoder&)>& record) {
    gpu::CommandEncoder encoder = device.create_command_encoder({.label = "probe test"});
    record(encoder);
    queue.submit(encoder.finish());
  }

  // The analytic environment at level-0 texel centres of a probe cube (directions from engine/envmap's
  // cube inverse), mips built on the GPU.
  PatternCube pattern_cube(int size, CubeDefect defect = CubeDefect::None,
                           const std::function<Vec(const Vec&)>& environment = analytic) {
    PatternCube cube{uploadable_probe(Mapping::Cube, size, "pattern cube"), envmap::make_envmap(Mapping::Cube, size, 3)};
    std::vector<uint16_t> halfs(size_t(6) * size * size * 4);
    for (int face = 0; face < 6; ++face)
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          glm::dvec2 uv((x + 0.5) / size, (y + 0.5) / size);
          int source_face = face;
          if (defect == CubeDefect::TransposedPlusZ && face == 4) uv = {uv.y, uv.x};
          if (defect == CubeDefect::SwappedPlusMinusY && (face == 2 || face == 3)) source_face = 5 - face;
          const Vec f = environment(envmap::inverse(Mapping::Cube, source_face, uv));
          uint16_t* texel = &halfs[((size_t(face) * size + y) * size + x) * 4];
          for (int c = 0; c < 3; ++c) {
            texel[c] = glm::packHalf1x16(float(f[c]));
            cube.map.layers[size_t(face)].at(x, y)[c] = glm::unpackHalf1x16(texel[c]);
          }
          texel[3] = glm::packHalf1x16(1.0f);
        }
    queue.write_texture({.texture = cube.texture}, std::as_bytes(std::span(halfs)), {},
                        {uint32_t(size), uint32_t(size), 6});
    ProbeMipBuilder mips(device);
    submit([&](gpu::CommandEncoder& e) { mips.build(e, cube.texture); });
    return cube;
  }

  envmap::EnvMap convert(ProbeConverter& converter, const PatternCube& cube, Mapping mapping, int size,
                         const glm::mat3& world_from_map) {
    gpu::Texture target = create_probe_texture(device, mapping, size, std::string(envmap::mapping_name(mapping)) + " probe");
    submit([&](gpu::CommandEncoder& e) { converter.convert(e, cube.texture, target, mapping, world_from_map); });
    return read_probe_map(queue, target, mapping, size);
  }

  struct Comparison {
    ErrorStats analytic, cpu;
    double max_rule_difference = 0;  // GPU against the LOD rule applied on the CPU to the GPU's mips
    size_t outside_disc = 0;
    double max_gutter_error = 0;  // outside a disc: against the function past the rim (gutter)
  };

  // The three comparisons for every texel of a converted map (the error model assumes a cube of
  // kCubeSize).
  Comparison compare(const PatternCube& cube, const envmap::EnvMap& gpu_map, Mapping mapping, int size,
                     const glm::mat3& world_from_map, bool with_cpu = true) {
    envmap::EnvMap cpu_map;
    if (with_cpu)
      cpu_map = envmap::resample(cube.map, mapping, size,
                                 {.samples = kCpuSamples, .world_to_map = glm::transpose(world_from_map)});
    const glm::dmat3 rotation(world_from_map);
    std::vector<envmap::EnvMap> levels;
    for (uint32_t level = 0; level < cube.texture.mip_level_count(); ++level)
      levels.push_back(read_probe_map(queue, cube.texture, Mapping::Cube, cube.map.width(), level));
    Comparison result;
    const int w = gpu_map.width(), h = gpu_map.height();
    for (int layer = 0; layer < int(gpu_map.layers.size()); ++layer)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const Vec gpu = texel_rgb(gpu_map, layer, x, y);
          const glm::dvec2 uv{(x + 0.5) / w, (y + 0.5) / h};
          if (outside_disc(mapping, uv)) {
            ++result.outside_disc;
            // The gutter: dual-paraboloid continues its formula past the rim; the sphere maps
            // repeat the rim point (their back pole).
            const glm::dvec2 g = mapping == Mapping::DualParaboloid ? uv : 0.5 + (uv - 0.5) * (0.5 / glm::length(uv - 0.5));
            const glm::dvec3 d = rotation * glm::normalize(envmap::inverse<double>(mapping, layer, g));
            for (int c = 0; c < 3; ++c)
              result.max_gutter_error = std::max(result.max_gutter_error, std::abs(gpu[c] - analytic(d)[c]));
            continue;
          }
          const TexelGeometry g = texel_geometry(mapping, layer, x, y, w, h, rotation);
          result.analytic.add(glm::abs(gpu - analytic(rotation * g.centre)), gpu_bound(g));
          const double rule = rule_difference(levels, rotation * g.centre, g.lod_solid_angle, gpu);
          if (rule >= 0) result.max_rule_difference = std::max(result.max_rule_difference, rule);
          if (with_cpu) result.cpu.add(glm::abs(gpu - texel_rgb(cpu_map, layer, x, y)), gpu_bound(g) + cpu_bound(g));
        }
    return result;
  }
};

// A camera's world-from-eye rotation (yaw 30° about +y, then pitch −20° about x): hemispherical
// maps are built for one view.
glm::mat3 camera_world_from_eye() {
  const double yaw = glm::radians(30.0), pitch = glm::radians(-20.0);
  const glm::dmat3 turn(std::cos(yaw), 0, -std::sin(yaw), 0, 1, 0, std::sin(yaw), 0, std::cos(yaw));
  const glm::dmat3 tilt(1, 0, 0, 0, std::cos(pitch), std::sin(pitch), 0, -std::sin(pitch), std::cos(pitch));
  return glm::mat3(turn * tilt);
}

glm::mat3 world_from_map_for(Mapping mapping) {
  return mapping == Mapping::Hemispherical ? camera_world_from_eye() : glm::mat3(1.0f);
}

class ProbeConversionToMapping : public ProbeConversionTest, public ::testing::WithParamInterface<Mapping> {};

TEST_P(ProbeConversionToMapping, MatchesTheAnalyticEnvironmentAndTheCpuResample) {
  const Mapping mapping = GetParam();
  const PatternCube cube = pattern_cube(kCubeSize);
  ProbeConverter converter(device);
  const glm::mat3 world_from_map = world_from_map_for(mapping);
  std::printf("%-16s %4s | vs analytic: %8s %8s %8s %8s %6s | vs CPU resample: %8s %8s %8s %8s %6s\n", "mapping", "size",
              "max", "bound", "rmse", "rms bnd", "ratio", "max", "bound", "rmse", "rms bnd", "ratio");
  for (int size : kTargetSizes) {
    SCOPED_TRACE(std::string(envmap::mapping_name(mapping)) + " size " + std::to_string(size));
    const envmap::EnvMap gpu_map = convert(converter, cube, mapping, size, world_from_map);
    ASSERT_EQ(gpu_map.layers.size(), size_t(envmap::layer_count(mapping)));
    const Comparison c = compare(cube, gpu_map, mapping, size, world_from_map);
    const ErrorStats &a = c.analytic, &r = c.cpu;
    std::printf("%-16s %4d | %25.4g %8.4g %8.4g %8.4g %6.3f | %20.4g %8.4g %8.4g %8.4g %6.3f\n",
                std::string(envmap::mapping_name(mapping)).c_str(), size, a.max_error, a.max_bound, a.rmse(),
                a.rms_bound(), a.worst_ratio, r.max_error, r.max_bound, r.rmse(), r.rms_bound(), r.worst_ratio);
    std::printf("%-16s %4d | the LOD rule replayed on the CPU: max difference %.3g\n",
                std::string(envmap::mapping_name(mapping)).c_str(), size, c.max_rule_difference);
    EXPECT_LE(c.max_rule_difference, kHalfFloatSlack);
    EXPECT_EQ(a.violations, 0u) << "texels past their analytic bound (worst error/bound " << a.worst_ratio << ")";
    EXPECT_EQ(r.violations, 0u) << "texels past their CPU-resample bound (worst error/bound " << r.worst_ratio << ")";
    EXPECT_LE(a.max_error, a.max_bound);
    EXPECT_LE(a.rmse(), a.rms_bound());
    EXPECT_LE(r.max_error, r.max_bound);
    EXPECT_LE(r.rmse(), r.rms_bound());
    // Disc maps use π/4 of their texels; the rest is a gutter holding what lies past the rim
    // (read at level 0: within the bilinear error of the 128² cube, G · 2/128 ≈ 0.03).
    if (envmap::is_disc_map(mapping)) {
      EXPECT_GT(c.outside_disc, 0u);
      EXPECT_LE(c.max_gutter_error, 0.05) << "gutter texels";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ProbeConversion, ProbeConversionToMapping, ::testing::ValuesIn(envmap::kAllMappings),
                         [](const ::testing::TestParamInfo<Mapping>& param) {
                           std::string name(envmap::mapping_name(param.param));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// The comparison above is what would catch a cube convention mismatch: with a face transposed or
// two faces swapped, the errors exceed the bounds many times over.
TEST_F(ProbeConversionTest, CubeFaceMismatchIsCaught) {
  ProbeConverter converter(device);
  for (const auto& [defect, name] : {std::pair{CubeDefect::TransposedPlusZ, "+z face transposed"},
                                     std::pair{CubeDefect::SwappedPlusMinusY, "+y and -y swapped"}}) {
    const PatternCube cube = pattern_cube(kCubeSize, defect);
    const envmap::EnvMap map = convert(converter, cube, Mapping::Equirect, 64, glm::mat3(1.0f));
    const Comparison c = compare(cube, map, Mapping::Equirect, 64, glm::mat3(1.0f), false);
    std::printf("%s: %zu of %zu texels past the bound, worst error/bound %.1f\n", name,
                c.analytic.violations, c.analytic.texels, c.analytic.worst_ratio);
    EXPECT_GT(c.analytic.violations, c.analytic.texels / 50);  // a face is 1/6 of the sphere
    EXPECT_GT(c.analytic.worst_ratio, 5.0);
  }
}

// world_from_map = a 90° turn about +y: the map's −z (the equirect centre column) then looks along
// world R·(0,0,−1) = −x, which the unturned map shows at s = ¼. In general each texel of the turned
// map equals the unturned map's texel whose centre is forward(R · inverse(texel)), a texel centre
// again for these two mappings; the values agree to half-float rounding (same world direction, same
// LOD), and differ from the unturned map at the same texel.
TEST_F(ProbeConversionTest, NinetyDegreeTurnMovesTheContentAsTheRotationSays) {
  const PatternCube cube = pattern_cube(32);
  ProbeConverter converter(device);
  const glm::mat3 turn(glm::vec3(0, 0, -1), glm::vec3(0, 1, 0), glm::vec3(1, 0, 0));  // columns: x → −z, z → x
  ASSERT_NEAR(glm::length(turn * glm::vec3(0, 0, -1) - glm::vec3(-1, 0, 0)), 0.0f, 1e-7f);
  for (Mapping mapping : {Mapping::Equirect, Mapping::Cube}) {
    SCOPED_TRACE(std::string(envmap::mapping_name(mapping)));
    const int size = 32;
    const envmap::EnvMap still = convert(converter, cube, mapping, size, glm::mat3(1.0f));
    const envmap::EnvMap turned = convert(converter, cube, mapping, size, turn);
    const int w = still.width(), h = still.height();
    double max_moved = 0, max_unmoved = 0, max_off_centre = 0;
    for (int layer = 0; layer < int(still.layers.size()); ++layer)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const glm::vec3 d = envmap::inverse(mapping, layer, glm::vec2((x + 0.5f) / w, (y + 0.5f) / h));
          const envmap::MapCoord there = envmap::forward(mapping, turn * d);
          const glm::vec2 texel = there.uv * glm::vec2(w, h) - 0.5f;
          const glm::ivec2 nearest(std::lround(texel.x), std::lround(texel.y));
          max_off_centre = std::max(max_off_centre, double(glm::length(texel - glm::vec2(nearest))));
          const Vec a = texel_rgb(turned, layer, x, y);
          const Vec b = texel_rgb(still, there.layer, std::clamp(nearest.x, 0, w - 1), std::clamp(nearest.y, 0, h - 1));
          const Vec c = texel_rgb(still, layer, x, y);
          for (int k = 0; k < 3; ++k) {
            max_moved = std::max(max_moved, std::abs(a[k] - b[k]));
            max_unmoved = std::max(max_unmoved, std::abs(a[k] - c[k]));
          }
        }
    std::printf("%s: turned vs moved %.3g, vs unmoved %.3g (texel centre offset %.2g)\n",
                std::string(envmap::mapping_name(mapping)).c_str(), max_moved, max_unmoved, max_off_centre);
    EXPECT_LT(max_off_centre, 1e-3);
    EXPECT_LE(max_moved, kHalfFloatSlack);
    EXPECT_GT(max_unmoved, 0.1);
    if (mapping == Mapping::Equirect) {  // the explicit case: centre column of the turned map = column w/4
      for (int y = 0; y < h; ++y)
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(turned.layers[0].at(w / 2, y)[k], still.layers[0].at(w / 4, y)[k], kHalfFloatSlack) << "row " << y;
    }
  }
}

// The LOD rule prefilters: the plane waves at wave number 60 (wavelength 6°, 6.7 texels of the
// 128² cube) converted to 16-texel maps (11° texels, far past Nyquist) are compared with the CPU
// resample's texel averages (8×8 strata), the ideal of a prefiltered map. Point samples at texel
// centres (what reading level 0, λ = 0, amounts to) alias: the converted map must be much closer to
// the averages than they are.
TEST_F(ProbeConversionTest, DownsizingPrefiltersInsteadOfAliasing) {
  auto pattern = [](const Vec& d) { return plane_waves(d, 60.0); };
  const PatternCube cube = pattern_cube(kCubeSize, CubeDefect::None, pattern);
  ProbeConverter converter(device);
  for (Mapping mapping : {Mapping::Equirect, Mapping::Octahedral, Mapping::DualParaboloid}) {
    SCOPED_TRACE(std::string(envmap::mapping_name(mapping)));
    const int size = 16;
    const envmap::EnvMap gpu_map = convert(converter, cube, mapping, size, glm::mat3(1.0f));
    const envmap::EnvMap averages = envmap::resample(cube.map, mapping, size, {.samples = 8});
    double gpu_sq = 0, point_sq = 0;
    size_t count = 0;
    const int w = gpu_map.width(), h = gpu_map.height();
    for (int layer = 0; layer < int(gpu_map.layers.size()); ++layer)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const glm::dvec2 uv((x + 0.5) / w, (y + 0.5) / h);
          if (outside_disc(mapping, uv)) continue;
          const Vec average = texel_rgb(averages, layer, x, y);
          const Vec gpu = texel_rgb(gpu_map, layer, x, y) - average;
          const Vec point = pattern(envmap::inverse(mapping, layer, uv)) - average;
          gpu_sq += glm::dot(gpu, gpu);
          point_sq += glm::dot(point, point);
          ++count;
        }
    const double gpu_rmse = std::sqrt(gpu_sq / (3.0 * count)), point_rmse = std::sqrt(point_sq / (3.0 * count));
    std::printf("%s %d: RMSE against texel averages: converted %.4f, point samples %.4f\n",
                std::string(envmap::mapping_name(mapping)).c_str(), size, gpu_rmse, point_rmse);
    EXPECT_LT(gpu_rmse, 0.5 * point_rmse);
  }
}

// ---------------------------------------------------------------------------------------------
// Mips, read-back and sizes.

// Distinct HDR values per texel and channel (SplitMix64), so that a wrong index cannot match.
float hashed_radiance(uint64_t index) {
  uint64_t z = index * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return 4.0f * float((z ^ (z >> 31)) >> 40) / float(1 << 24);
}

// Level `level` of every layer, hashed, as RGBA halfs (layer-major, tightly packed).
std::vector<uint16_t> hashed_level(const gpu::Texture& t, uint32_t level, uint64_t seed) {
  const uint32_t w = std::max(1u, t.width() >> level), h = std::max(1u, t.height() >> level);
  std::vector<uint16_t> halfs(size_t(w) * h * t.layer_count() * 4);
  for (size_t i = 0; i < halfs.size(); ++i) halfs[i] = glm::packHalf1x16(hashed_radiance(seed * 1000003 + i));
  return halfs;
}

TEST_F(ProbeConversionTest, MipsAreTwoByTwoBoxAveragesWithinHalfFloatRounding) {
  ProbeMipBuilder builder(device);
  // A power-of-two cube, and a panorama whose chain meets odd sizes (24×12 → … → 3×1 → 1×1).
  for (const auto& [mapping, size] : {std::pair{Mapping::Cube, 16}, std::pair{Mapping::Equirect, 12}}) {
    SCOPED_TRACE(std::string(envmap::mapping_name(mapping)));
    gpu::Texture t = uploadable_probe(mapping, size, "mip test");
    const std::vector<uint16_t> base = hashed_level(t, 0, 7);
    queue.write_texture({.texture = t}, std::as_bytes(std::span(base)), {}, {t.width(), t.height(), t.layer_count()});
    submit([&](gpu::CommandEncoder& e) { builder.build(e, t); });
    envmap::EnvMap above = read_probe_map(queue, t, mapping, size, 0);
    double worst = 0;
    for (uint32_t level = 1; level < t.mip_level_count(); ++level) {
      const envmap::EnvMap got = read_probe_map(queue, t, mapping, size, level);
      ASSERT_EQ(got.width(), int(std::max(1u, t.width() >> level)));
      ASSERT_EQ(got.height(), int(std::max(1u, t.height() >> level)));
      for (size_t layer = 0; layer < got.layers.size(); ++layer)
        for (int y = 0; y < got.height(); ++y)
          for (int x = 0; x < got.width(); ++x)
            for (int c = 0; c < 3; ++c) {
              double box = 0;
              for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx)
                  box += above.layers[layer].at(std::min(2 * x + dx, above.width() - 1), std::min(2 * y + dy, above.height() - 1))[c];
              box /= 4.0;
              // The average of four halfs in float, converted once to half: 1 ulp, 2^-10 relative
              // (Vulkan lets the driver round toward zero; lavapipe does).
              const double error = std::abs(got.layers[layer].at(x, y)[c] - box);
              worst = std::max(worst, error / std::max(box, 0x1p-14));
              ASSERT_LE(error, 0x1p-10 * std::max(box, 0x1p-14)) << "level " << level << " layer " << layer << " texel " << x << "," << y;
            }
      above = got;
    }
    std::printf("%s: %u levels, worst relative error %.3g (bound 2^-10 = %.3g)\n",
                std::string(envmap::mapping_name(mapping)).c_str(), t.mip_level_count(), worst, 0x1p-10);
  }
}

TEST_F(ProbeConversionTest, ReadProbeMapReturnsTheTexelsOfEveryLayerAndLevel) {
  gpu::Texture t = uploadable_probe(Mapping::DualParaboloid, 8, "paraboloid probe");
  for (uint32_t level : {0u, 1u}) {
    const std::vector<uint16_t> halfs = hashed_level(t, level, 11 + level);
    const uint32_t w = t.width() >> level, h = t.height() >> level;
    queue.write_texture({.texture = t, .mip_level = level}, std::as_bytes(std::span(halfs)), {}, {w, h, 2});
    const envmap::EnvMap map = read_probe_map(queue, t, Mapping::DualParaboloid, 8, level);
    ASSERT_EQ(map.layers.size(), 2u);
    EXPECT_EQ(map.mapping, Mapping::DualParaboloid);
    ASSERT_EQ(map.width(), int(w));
    ASSERT_EQ(map.height(), int(h));
    EXPECT_EQ(map.channels(), 3);
    for (int layer = 0; layer < 2; ++layer)
      for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c)
            ASSERT_EQ(map.layers[size_t(layer)].at(int(x), int(y))[c],
                      glm::unpackHalf1x16(halfs[((size_t(layer) * h + y) * w + x) * 4 + c]))
                << "level " << level << " layer " << layer << " texel " << x << "," << y;
  }
}

// Misuse fails before any Vulkan call, with the texture's label in the message.
TEST_F(ProbeConversionTest, MisuseNamesTheTexture) {
  gpu::Texture octahedral = create_probe_texture(device, Mapping::Octahedral, 16, "octahedral probe");
  auto expect_error_naming = [](const std::function<void()>& f, const std::string& label) {
    try {
      f();
      ADD_FAILURE() << "no error for '" << label << "'";
    } catch (const gpu::Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + label + "'"), std::string::npos) << e.what();
    }
  };
  expect_error_naming([&] { read_probe_map(queue, octahedral, Mapping::Cube, 16); }, "octahedral probe");
  expect_error_naming([&] { read_probe_map(queue, octahedral, Mapping::Octahedral, 8); }, "octahedral probe");
  expect_error_naming([&] { read_probe_map(queue, octahedral, Mapping::Octahedral, 16, 5); }, "octahedral probe");
  ProbeConverter converter(device);
  gpu::Texture cube = create_probe_texture(device, Mapping::Cube, 16, "probe cube");
  gpu::CommandEncoder encoder = device.create_command_encoder({.label = "misuse"});
  expect_error_naming([&] { converter.convert(encoder, octahedral, cube, Mapping::Cube, glm::mat3(1.0f)); }, "octahedral probe");
  expect_error_naming([&] { converter.convert(encoder, cube, octahedral, Mapping::Equirect, glm::mat3(1.0f)); }, "octahedral probe");
  expect_error_naming([&] { converter.convert(encoder, cube, cube, Mapping::Cube, glm::mat3(1.0f)); }, "probe cube");
  expect_error_naming([&] { probe_texture_descriptor(Mapping::Cube, 0, "empty probe"); }, "empty probe");
}

// Sizes of probe textures, counted independently of the code under test: halve each side (never
// below 1) until both are 1, and add up texels × 8 bytes × layers.
TEST_F(ProbeConversionTest, TextureBytesAreTheSumOverLevelsAndLayers) {
  for (Mapping mapping : envmap::kAllMappings)
    for (int size : {1, 5, 16, 100, 256}) {
      SCOPED_TRACE(std::string(envmap::mapping_name(mapping)) + " size " + std::to_string(size));
      const bool panorama = mapping == Mapping::Equirect || mapping == Mapping::Cylindrical || mapping == Mapping::CylindricalAtan;
      const uint64_t layers = mapping == Mapping::Cube ? 6 : mapping == Mapping::DualParaboloid ? 2 : 1;
      uint64_t w = panorama ? 2 * size : size, h = size, levels = 0, bytes = 0;
      for (;;) {
        bytes += w * h * 8 * layers;
        ++levels;
        if (w == 1 && h == 1) break;
        w = std::max<uint64_t>(1, w / 2);
        h = std::max<uint64_t>(1, h / 2);
      }
      EXPECT_EQ(probe_texture_bytes(mapping, size), bytes);
      const gpu::TextureDescriptor d = probe_texture_descriptor(mapping, size, "probe");
      EXPECT_EQ(d.mip_level_count, levels);
      EXPECT_EQ(d.size.depth_or_array_layers, layers);
      EXPECT_EQ(d.size.width, uint32_t(panorama ? 2 * size : size));
      EXPECT_EQ(d.size.height, uint32_t(size));
    }
  // The descriptor is what the device makes: one texture per mapping.
  for (Mapping mapping : envmap::kAllMappings) {
    const gpu::Texture t = create_probe_texture(device, mapping, 16, "probe");
    EXPECT_EQ(t.mip_level_count(), probe_texture_descriptor(mapping, 16, "probe").mip_level_count);
    EXPECT_EQ(t.format(), gpu::TextureFormat::RGBA16Float);
    EXPECT_TRUE(has(t.descriptor().usage, gpu::TextureUsage::TextureBinding | gpu::TextureUsage::RenderAttachment |
                                              gpu::TextureUsage::StorageBinding | gpu::TextureUsage::CopySrc));
  }
}

}  // namespace
}  // namespace specula::render
