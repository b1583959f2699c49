// resolve_triangle_lanes (raytrace/triangle_lanes.h), in every kernel the CPU runs, against the
// one-ray resolve it stands for, surface_geometry then sample_material, bit for bit, on synthetic
// triangles and hits that the bundled scenes do not reach: back faces (a double-sided material's),
// corner normals that cancel (the geometric normal's fallback), no uv set, uvs that overflow,
// footprints invalid or grazing the plane (no LOD), hits outside the triangle, vertex colours,
// every texture slot the lanes read under every kind of sampler, every lane count, culled back
// faces left to the caller and the other lanes of the packet left alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "raytrace/packet_kernels.h"
#include "raytrace/sample_hash.h"
#include "raytrace/texture_sampler.h"
#include "raytrace/triangle_lanes.h"

namespace specula::raytrace {
namespace {

struct Random {
  uint32_t counter = 0;
  float operator()(float lo, float hi) {
    const Uniform2 u = sample_uniform2(0x7a1eu, counter++, 0);
    return lo + (hi - lo) * u.x;
  }
  bool chance(float p) { return (*this)(0, 1) < p; }
  glm::vec3 vec3(float lo, float hi) { return {(*this)(lo, hi), (*this)(lo, hi), (*this)(lo, hi)}; }
  glm::vec3 unit() { return glm::normalize(vec3(-1, 1) + 1e-3f); }
  glm::vec2 uv() { return {(*this)(-2, 3), (*this)(-2, 3)}; }
};

// A width x height RGBA8 image with its mip chain (halved down to 1 x 1), every byte random.
LinearTexture random_texture(Random& random, scene::ColorSpace space, int width, int height, const scene::Sampler& sampler) {
  scene::ImportedImage image;
  image.color_space = space;
  for (int w = width, h = height;; w = std::max(w / 2, 1), h = std::max(h / 2, 1)) {
    scene::MipLevel level;
    level.width = w;
    level.height = h;
    for (int i = 0; i < 4 * w * h; ++i) level.rgba8.push_back(uint8_t(random(0, 255.99f)));
    image.mips.push_back(std::move(level));
    if (w == 1 && h == 1) break;
  }
  return decode_texture(image, sampler);
}

// Textures under every sampler the lanes meet: trilinear repeats and clamps, on power-of-two
// sizes and a clamp on one that is not, and a single level (the first kTexturesInLanes, sampled
// in lanes), then what the lanes leave to sample_texture: a repeat on a size that is not a power
// of two, a mirrored repeat, nearest filters.
constexpr size_t kTexturesInLanes = 5;
std::vector<LinearTexture> random_textures(Random& random, scene::ColorSpace space) {
  using scene::Filter, scene::Wrap;
  const auto sampler = [](Wrap u, Wrap v, Filter mag, Filter min, Filter mip, bool mipmaps) {
    scene::Sampler s;
    s.wrap_u = u, s.wrap_v = v, s.mag_filter = mag, s.min_filter = min, s.mip_filter = mip, s.use_mipmaps = mipmaps;
    return s;
  };
  const Filter L = Filter::Linear, N = Filter::Nearest;
  std::vector<LinearTexture> out;
  out.push_back(random_texture(random, space, 16, 16, sampler(Wrap::Repeat, Wrap::Repeat, L, L, L, true)));
  out.push_back(random_texture(random, space, 16, 8, sampler(Wrap::ClampToEdge, Wrap::Repeat, L, L, L, true)));
  out.push_back(random_texture(random, space, 8, 32, sampler(Wrap::Repeat, Wrap::ClampToEdge, L, L, L, true)));
  out.push_back(random_texture(random, space, 16, 16, sampler(Wrap::ClampToEdge, Wrap::ClampToEdge, L, L, L, false)));
  out.push_back(random_texture(random, space, 12, 10, sampler(Wrap::ClampToEdge, Wrap::ClampToEdge, L, L, L, true)));
  out.push_back(random_texture(random, space, 12, 16, sampler(Wrap::Repeat, Wrap::Repeat, L, L, L, true)));
  out.push_back(random_texture(random, space, 16, 16, sampler(Wrap::MirroredRepeat, Wrap::Repeat, L, L, L, true)));
  out.push_back(random_texture(random, space, 16, 16, sampler(Wrap::Repeat, Wrap::Repeat, N, L, N, true)));
  return out;
}

TriangleSetup random_triangle(Random& random) {
  const glm::vec3 p0 = random.vec3(-1, 1);
  TriangleSetup t;
  t.instance = 0;
  t.triangle = 0;
  t.plane = make_triangle_plane(p0, p0 + random.vec3(-1, 1), p0 + random.vec3(-1, 1));
  t.front_normal = t.plane.normal / t.plane.normal_length * (random.chance(0.5f) ? 1.0f : -1.0f);
  t.has_normals = random.chance(0.8f);
  const bool cancelling = random.chance(0.1f);  // zero corner normals: the geometric normal shows
  for (glm::vec3& n : t.normals) n = cancelling ? glm::vec3(0.0f) : random.vec3(-1, 1);
  std::array<glm::vec2, 3>* uvs[] = {&t.base_color_uv, &t.emissive_uv, &t.metallic_roughness_uv, &t.occlusion_uv};
  bool* has[] = {&t.has_base_color_uv, &t.has_emissive_uv, &t.has_metallic_roughness_uv, &t.has_occlusion_uv};
  for (size_t k = 0; k < 4; ++k) {
    *has[k] = random.chance(0.85f);
    for (glm::vec2& uv : *uvs[k]) uv = random.uv();
    // Now and then a corner far out, so that the interpolated uv overflows (texel (0, 0) is read).
    if (random.chance(0.05f)) (*uvs[k])[size_t(random(0, 2.99f))][random.chance(0.5f) ? 0 : 1] = 3e38f;
  }
  t.has_colors = random.chance(0.4f);
  for (glm::vec4& c : t.colors) c = glm::vec4(random.vec3(0, 1), random(0, 1));
  return t;
}

// Every field of packet lane i, in surface_sample's order.
std::array<float, 18> lane_fields(const SurfacePacket& p, size_t i) {
  return {p.px[i], p.py[i], p.pz[i], p.nx[i], p.ny[i], p.nz[i], p.vx[i], p.vy[i], p.vz[i],
          p.br[i], p.bg[i], p.bb[i], p.er[i], p.eg[i], p.eb[i], p.metallic[i], p.roughness[i], p.occlusion[i]};
}

// Which of sample_texture's cases a base-colour read at lane `footprint` meets: magnified
// (lambda <= 0), blended between two levels, clamped to the last level, or minified on a texture
// of one level; computed as sample_material computes the LOD.
enum class LodCase { Magnified, Blended, LastLevel, OneLevel, None };
LodCase lod_case(const TriangleSetup& t, const LinearTexture& texture, const RayFootprint& footprint) {
  std::array<glm::vec2, 3> b;
  if (!t.has_base_color_uv || !footprint.valid || !footprint_plane_barycentrics(t.plane, footprint, b)) return LodCase::None;
  const auto uv = [&](const glm::vec2& at) {
    return (1.0f - at.x - at.y) * t.base_color_uv[0] + at.x * t.base_color_uv[1] + at.y * t.base_color_uv[2];
  };
  const float lod = texture_lod(texture, uv(b[1]) - uv(b[0]), uv(b[2]) - uv(b[0]));
  const float last = float(texture.levels.size() - 1);
  if (!(lod > 0.0f)) return LodCase::Magnified;
  if (last == 0.0f) return LodCase::OneLevel;
  if (lod >= last) return LodCase::LastLevel;
  return lod != std::floor(lod) ? LodCase::Blended : LodCase::None;
}

TEST(RaytraceTriangleLanes, ResolvedLanesEqualTheOneRayResolveOnRandomHits) {
  Random random;
  const std::vector<LinearTexture> colour = random_textures(random, scene::ColorSpace::Srgb),
                                  data = random_textures(random, scene::ColorSpace::Linear);
  const auto any_of = [&](const std::vector<LinearTexture>& pool) { return &pool[size_t(random(0, float(pool.size()) - 0.01f))]; };
  const std::span<const PacketKernels> kernels = packet_kernels();
  size_t compared = 0, differing = 0, back = 0, culled_lanes = 0, no_footprint = 0, footprinted = 0, fallback_normal = 0;
  std::array<size_t, 5> lod_cases{};
  for (int round = 0; round < 1200; ++round) {
    const TriangleSetup t = random_triangle(random);
    ASSERT_TRUE(triangle_resolvable_in_lanes(t));
    scene::Material m;
    m.base_color_factor = glm::vec4(random.vec3(0, 1), random(0, 1));
    m.emissive_factor = random.vec3(0, 2);
    m.metallic_factor = random(0, 1);
    m.roughness_factor = random(0, 1);
    m.occlusion_strength = random(0, 1);
    InstanceTextures textures;
    if (random.chance(0.8f)) textures.base_color = any_of(colour);
    if (random.chance(0.5f)) textures.emissive = any_of(colour);
    if (random.chance(0.5f)) textures.metallic_roughness = any_of(data);
    if (random.chance(0.5f)) textures.occlusion = any_of(data);
    ASSERT_TRUE(material_resolvable_in_lanes(m, textures));

    // The group's lanes: some of the packet's, not always from its start, the others hitting
    // elsewhere (their packet lanes must be left alone).
    const size_t count = 1 + size_t(round) % kCoherentRays;
    uint32_t group = 0;
    while (size_t(std::popcount(group)) < count) group |= 1u << uint32_t(random(0, float(kCoherentRays) - 0.01f));
    const bool cull_back = random.chance(0.3f);
    RayLanes rays;
    FootprintLanes footprints;
    HitLanes hits;
    Hit hit[kCoherentRays];
    RayFootprint footprint[kCoherentRays];
    const glm::vec3 origin = random.vec3(-3, 3);
    for (size_t i = 0; i < kCoherentRays; ++i) {
      if ((group >> i & 1u) == 0) {
        // Another triangle's lane, as wild as a packet's can be: the kernel must neither read a
        // texel nor write a field for it.
        const float wild[] = {std::numeric_limits<float>::quiet_NaN(), 3e38f, -7.0f, 1e6f};
        hit[i] = {.instance = 1, .triangle = 7, .u = wild[i % 4], .v = wild[(i + 1) % 4], .t = 2.0f};
        footprint[i] = {.base = {.origin = random.vec3(-1e4f, 1e4f), .direction = random.unit()},
                        .dx = {.origin = glm::vec3(wild[i % 4]), .direction = random.unit()},
                        .dy = {.origin = random.vec3(-3, 3), .direction = glm::vec3(wild[(i + 2) % 4])},
                        .valid = true};
        rays.set(i, footprint[i].base);
        footprints.set(i, footprint[i]);
        hits.set(i, hit[i]);
        continue;
      }
      hit[i] = {.instance = 0, .triangle = 0, .u = random(-0.2f, 1.0f), .v = random(-0.2f, 1.0f), .t = 1.0f};
      const glm::vec3 point = t.plane.p0 + hit[i].u * t.plane.e1 + hit[i].v * t.plane.e2;
      footprint[i].base = {.origin = origin, .direction = glm::normalize(point - origin)};
      // Neighbours a texel-sized turn away, or along the plane (no barycentrics: no LOD).
      const float spread = random(1e-4f, 3e-2f);
      const bool grazing = random.chance(0.1f);
      const glm::vec3 along = glm::normalize(t.plane.e1);
      const glm::vec3 d = footprint[i].base.direction;
      footprint[i].dx = {.origin = origin, .direction = grazing ? along : glm::normalize(d + spread * random.unit())};
      footprint[i].dy = {.origin = origin, .direction = glm::normalize(d + spread * random.unit())};
      footprint[i].valid = !random.chance(0.15f);
      rays.set(i, footprint[i].base);
      footprints.set(i, footprint[i]);
      hits.set(i, hit[i]);
    }
    SurfacePacket packet;
    const float untouched = -1234.5f;  // what the lanes outside the group hold before and after
    const glm::vec3 u3(untouched);
    for (size_t i = 0; i < kCoherentRays; ++i)
      packet.set(i, {.position = u3, .normal = u3, .to_viewer = u3, .base_color = u3, .metallic = untouched,
                     .roughness = untouched, .occlusion = untouched, .emissive = u3});
    // Every kernel the CPU runs (the bake runs only the widest), and the dispatch.
    const PacketKernels& kernel = kernels[size_t(round) % kernels.size()];
    const TriangleLanes lanes{.triangle = &t, .material = &m, .textures = &textures, .rays = &rays,
                              .footprints = &footprints, .hits = &hits, .lanes = group, .cull_back = cull_back};
    const uint32_t resolved = round % 5 == 0 ? resolve_triangle_lanes(lanes, packet) : kernel.resolve(lanes, packet);
    for (size_t i = 0; i < kCoherentRays; ++i) {
      const bool in_group = (group >> i & 1u) != 0;
      const bool front = glm::dot(t.front_normal, rays.at(i).direction) <= 0.0f;  // surface_geometry's test
      const bool culled = cull_back && !front;
      EXPECT_EQ((resolved >> i & 1u) != 0, in_group && !culled) << "round " << round << " lane " << i;
      culled_lanes += in_group && culled;
      if (!in_group || culled) {
        for (const float value : lane_fields(packet, i))
          EXPECT_EQ(value, untouched) << "round " << round << " lane " << i << " was written";
        continue;
      }
      ++compared;
      back += !front;
      std::array<glm::vec2, 3> b;
      const bool has_lod = footprint[i].valid && footprint_plane_barycentrics(t.plane, footprint[i], b);
      (has_lod ? footprinted : no_footprint) += 1;
      // Reads of the textures sampled in lanes (the first five of each pool).
      if (textures.base_color && textures.base_color < colour.data() + kTexturesInLanes)
        ++lod_cases[size_t(lod_case(t, *textures.base_color, footprint[i]))];
      SurfaceHit s;
      const Ray ray = rays.at(i);
      surface_geometry(t, hit[i], ray, s);
      sample_material(s, t, m, textures, hit[i], footprint[i]);
      if (s.shading_normal == (s.front_face ? t.front_normal : -t.front_normal) && t.has_normals) ++fallback_normal;
      const float expected[] = {s.position.x, s.position.y, s.position.z, s.shading_normal.x, s.shading_normal.y,
                                s.shading_normal.z, -ray.direction.x, -ray.direction.y, -ray.direction.z,
                                s.base_color.r, s.base_color.g, s.base_color.b, s.emissive.r, s.emissive.g, s.emissive.b,
                                s.metallic, s.roughness, s.occlusion};
      const std::array<float, 18> got = lane_fields(packet, i);
      if (std::memcmp(expected, got.data(), sizeof(expected)) != 0) {
        ++differing;
        ADD_FAILURE() << "round " << round << " lane " << i << " of " << count << " differs (" << kernel.name << ")";
        if (differing > 5) return;
      }
    }
  }
  EXPECT_EQ(differing, 0u) << "of " << compared;
  // The cases the scenes miss were reached.
  EXPECT_GT(back, compared / 5) << "back faces";
  EXPECT_GT(culled_lanes, compared / 10) << "culled back faces";
  EXPECT_GT(no_footprint, compared / 10) << "lanes without a LOD";
  EXPECT_GT(footprinted, compared / 2) << "lanes with one";
  EXPECT_GT(fallback_normal, 10u) << "corner normals that cancel";
  const char* case_names[] = {"magnified", "blended between levels", "clamped to the last level", "minified, one level"};
  for (size_t c = 0; c < 4; ++c) EXPECT_GT(lod_cases[c], 20u) << "texture reads in lanes: " << case_names[c];
}

}  // namespace
}  // namespace specula::raytrace
