#include "raytrace/triangle_lanes.h"

#include <array>
#include <cmath>

#include "raytrace/lanes.h"
#include "raytrace/texture_sampler.h"

namespace specula::raytrace {
namespace {

using namespace lanes;

constexpr size_t kMaxLanes = kCoherentRays;
static_assert(kMaxLanes % kWidth == 0);

// One float per lane, padded to whole groups of four, for values computed in lanes and read back
// one lane at a time.
struct PerLane {
  alignas(16) float v[kMaxLanes];
  Lanes at(size_t first) const { return load(v + first); }
};

// Lanes first..first+3 of a per-lane value, built in registers: four scalar stores read back as
// one vector would wait on store forwarding. Lanes past `count` repeat lane 0, so that they
// compute on defined values; their results are never stored.
template <typename Value>
[[gnu::always_inline]] inline Lanes gather(size_t first, size_t count, const Value& value) {
  const auto at = [&](size_t k) { return first + k < count ? value(first + k) : value(0); };
  return Lanes{at(0), at(1), at(2), at(3)};
}

// A footprint's three rays (base, dx, dy) on the triangle's plane, per lane: plane_barycentrics'
// operations in its order (footprint_plane_barycentrics does them one lane per ray).
struct FootprintLanes {
  PerLane b1[3], b2[3];
  bool valid[kMaxLanes];
  bool any_valid = false;
};

// surface_hit.cpp's interpolate of one component: (1 - b1 - b2) c0 + b1 c1 + b2 c2, summed left to right.
Lanes interpolate(float c0, float c1, float c2, Lanes w0, Lanes b1, Lanes b2) {
  return (w0 * splat(c0) + b1 * splat(c1)) + b2 * splat(c2);
}

template <typename Corner>
Lanes interpolate(const std::array<Corner, 3>& corner, int component, Lanes w0, Lanes b1, Lanes b2) {
  return interpolate(corner[0][component], corner[1][component], corner[2][component], w0, b1, b2);
}

void footprint_lanes(const TrianglePlane& plane, const TriangleLanes& lanes, size_t padded, FootprintLanes& out) {
  const V3 normal = splat3(plane.normal), p0 = splat3(plane.p0), g1 = splat3(plane.g1), g2 = splat3(plane.g2);
  const Lanes min_denominator = splat(1e-8f * plane.normal_length);
  LaneMask ok[kMaxLanes / kWidth];
  const size_t count = lanes.count;
  for (size_t k = 0; k < 3; ++k) {
    const auto ray = [&](size_t i) -> const Ray& {
      const RayFootprint& f = *lanes.footprints[i];
      return k == 0 ? f.base : k == 1 ? f.dx : f.dy;
    };
    for (size_t first = 0; first < padded; first += kWidth) {
      const V3 origin{gather(first, count, [&](size_t i) { return ray(i).origin.x; }),
                      gather(first, count, [&](size_t i) { return ray(i).origin.y; }),
                      gather(first, count, [&](size_t i) { return ray(i).origin.z; })};
      const V3 direction{gather(first, count, [&](size_t i) { return ray(i).direction.x; }),
                         gather(first, count, [&](size_t i) { return ray(i).direction.y; }),
                         gather(first, count, [&](size_t i) { return ray(i).direction.z; })};
      const Lanes denominator = dot(normal, direction);
      const Lanes numerator = dot(normal, p0 - origin);
      const LaneMask steep = abs_of(denominator) > min_denominator;
      const Lanes t = numerator / denominator;
      const V3 offset = (origin + direction * t) - p0;
      const Lanes b1 = dot(offset, g1), b2 = dot(offset, g2);
      store(out.b1[k].v + first, b1);
      store(out.b2[k].v + first, b2);
      const LaneMask lane_ok = steep & finite(b1) & finite(b2);
      ok[first / kWidth] = k == 0 ? lane_ok : ok[first / kWidth] & lane_ok;
    }
  }
  out.any_valid = false;
  for (size_t i = 0; i < count; ++i) {
    out.valid[i] = lanes.footprints[i]->valid && ok[i / kWidth][i % kWidth] != 0;
    out.any_valid = out.any_valid || out.valid[i];
  }
}

// sample_at (surface_hit.cpp) for every lane: the uv and the footprint's rho^2 across lanes, then
// each lane's LOD and taps.
void sample_lanes(const LinearTexture& texture, const std::array<glm::vec2, 3>& corner_uv, bool has_uv, const PerLane& b1,
                  const PerLane& b2, const FootprintLanes& footprint, size_t count, size_t padded, glm::vec4* out) {
  if (!has_uv) {
    const glm::vec4 texel = sample_texture(texture, glm::vec2(0.0f), 0.0f);
    for (size_t i = 0; i < count; ++i) out[i] = texel;
    return;
  }
  const Lanes width = splat(float(texture.levels[0].width)), height = splat(float(texture.levels[0].height));
  PerLane u, v, rho2;
  for (size_t first = 0; first < padded; first += kWidth) {
    const Lanes l1 = b1.at(first), l2 = b2.at(first);
    const Lanes w0 = (splat(1.0f) - l1) - l2;
    store(u.v + first, interpolate(corner_uv, 0, w0, l1, l2));
    store(v.v + first, interpolate(corner_uv, 1, w0, l1, l2));
    if (!footprint.any_valid) continue;
    Lanes fu[3], fv[3];
    for (size_t k = 0; k < 3; ++k) {
      const Lanes f1 = footprint.b1[k].at(first), f2 = footprint.b2[k].at(first);
      const Lanes fw0 = (splat(1.0f) - f1) - f2;
      fu[k] = interpolate(corner_uv, 0, fw0, f1, f2);
      fv[k] = interpolate(corner_uv, 1, fw0, f1, f2);
    }
    // texture_sampler.cpp's rho_squared of (d uv / dx, d uv / dy) = (uv_dx - uv_base, uv_dy - uv_base)
    const Lanes ax = (fu[1] - fu[0]) * width, ay = (fv[1] - fv[0]) * height;
    const Lanes bx = (fu[2] - fu[0]) * width, by = (fv[2] - fv[0]) * height;
    store(rho2.v + first, max_of(ax * ax + ay * ay, bx * bx + by * by));
  }
  for (size_t i = 0; i < count; ++i) {
    // As sample_texture's derivative form: rho^2 <= 1 magnifies at level 0 without the log2.
    const float lod = footprint.valid[i] && rho2.v[i] > 1.0f ? 0.5f * std::log2(rho2.v[i]) : 0.0f;
    out[i] = sample_texture(texture, glm::vec2(u.v[i], v.v[i]), lod);
  }
}

}  // namespace

bool material_resolvable_in_lanes(const scene::Material& material, const InstanceTextures& textures) {
  return material.alpha_mode != scene::AlphaMode::Mask && textures.normal == nullptr;
}

bool triangle_resolvable_in_lanes(const TriangleSetup& triangle) {
  return !triangle.plane.degenerate && triangle.front_normal != glm::vec3(0.0f);
}

void resolve_triangle_lanes(const TriangleLanes& lanes, SurfacePacket& packet, size_t first_out) {
  const TriangleSetup& t = *lanes.triangle;
  const scene::Material& m = *lanes.material;
  const InstanceTextures& textures = *lanes.textures;
  const size_t count = lanes.count;
  const size_t padded = (count + kWidth - 1) / kWidth * kWidth;
  PerLane b1, b2;  // the hits' barycentrics, which every texture read interpolates with
  for (size_t first = 0; first < padded; first += kWidth) {
    store(b1.v + first, gather(first, count, [&](size_t i) { return lanes.hits[i]->u; }));
    store(b2.v + first, gather(first, count, [&](size_t i) { return lanes.hits[i]->v; }));
  }

  // surface_geometry: the position on the plane and the shading normal, turned to the viewer.
  PerLane px, py, pz, nx, ny, nz;
  const V3 p0 = splat3(t.plane.p0), e1 = splat3(t.plane.e1), e2 = splat3(t.plane.e2);
  const V3 geometric = splat3(t.front_normal);
  for (size_t first = 0; first < padded; first += kWidth) {
    const Lanes l1 = b1.at(first), l2 = b2.at(first);
    const V3 position = (p0 + e1 * l1) + e2 * l2;
    V3 normal = geometric;
    if (t.has_normals) {
      const Lanes w0 = (splat(1.0f) - l1) - l2;
      const V3 n{interpolate(t.normals, 0, w0, l1, l2), interpolate(t.normals, 1, w0, l1, l2),
                 interpolate(t.normals, 2, w0, l1, l2)};
      const Lanes length = sqrt_lanes(dot(n, n));
      normal = select3(length > splat(1e-20f), V3{n.x / length, n.y / length, n.z / length}, geometric);
    }
    const LaneMask back = gather(first, count, [&](size_t i) { return lanes.front_face[i] ? 1.0f : -1.0f; }) < splat(0.0f);
    normal = select3(back, V3{-normal.x, -normal.y, -normal.z}, normal);
    store(px.v + first, position.x), store(py.v + first, position.y), store(pz.v + first, position.z);
    store(nx.v + first, normal.x), store(ny.v + first, normal.y), store(nz.v + first, normal.z);
  }

  // sample_material, in its order: factor, texture, COLOR_0.
  FootprintLanes footprint;
  footprint.any_valid = false;
  for (size_t i = 0; i < count; ++i) footprint.valid[i] = false;
  if (textures.base_color || textures.emissive || textures.metallic_roughness || textures.occlusion)
    footprint_lanes(t.plane, lanes, padded, footprint);
  glm::vec4 base[kMaxLanes];
  for (size_t i = 0; i < count; ++i) base[i] = m.base_color_factor;
  glm::vec4 texel[kMaxLanes];
  if (textures.base_color) {
    sample_lanes(*textures.base_color, t.base_color_uv, t.has_base_color_uv, b1, b2, footprint, count, padded, texel);
    for (size_t i = 0; i < count; ++i) base[i] *= texel[i];
  }
  if (t.has_colors)
    for (size_t first = 0; first < padded; first += kWidth) {
      const Lanes l1 = b1.at(first), l2 = b2.at(first);
      const Lanes w0 = (splat(1.0f) - l1) - l2;
      PerLane channel[4];
      for (int c = 0; c < 4; ++c) store(channel[c].v + first, interpolate(t.colors, c, w0, l1, l2));
      for (size_t i = first; i < first + kWidth && i < count; ++i)
        base[i] *= glm::vec4(channel[0].v[i], channel[1].v[i], channel[2].v[i], channel[3].v[i]);
    }
  glm::vec3 emissive[kMaxLanes];
  for (size_t i = 0; i < count; ++i) emissive[i] = m.emissive_factor;
  if (textures.emissive) {
    sample_lanes(*textures.emissive, t.emissive_uv, t.has_emissive_uv, b1, b2, footprint, count, padded, texel);
    for (size_t i = 0; i < count; ++i) emissive[i] *= glm::vec3(texel[i]);
  }
  float metallic[kMaxLanes], roughness[kMaxLanes], occlusion[kMaxLanes];
  for (size_t i = 0; i < count; ++i) metallic[i] = m.metallic_factor, roughness[i] = m.roughness_factor, occlusion[i] = 1.0f;
  if (textures.metallic_roughness) {
    sample_lanes(*textures.metallic_roughness, t.metallic_roughness_uv, t.has_metallic_roughness_uv, b1, b2, footprint, count,
                 padded, texel);
    for (size_t i = 0; i < count; ++i) roughness[i] *= texel[i].g, metallic[i] *= texel[i].b;
  }
  if (textures.occlusion) {
    sample_lanes(*textures.occlusion, t.occlusion_uv, t.has_occlusion_uv, b1, b2, footprint, count, padded, texel);
    for (size_t i = 0; i < count; ++i) occlusion[i] += m.occlusion_strength * (texel[i].r - 1.0f);
  }

  // Tracer::surface_sample into the packet: the viewer along the ray, the base colour's RGB.
  for (size_t i = 0; i < count; ++i) {
    const size_t lane = first_out + i;
    packet.px[lane] = px.v[i], packet.py[lane] = py.v[i], packet.pz[lane] = pz.v[i];
    packet.nx[lane] = nx.v[i], packet.ny[lane] = ny.v[i], packet.nz[lane] = nz.v[i];
    const glm::vec3& direction = lanes.rays[i]->direction;
    packet.vx[lane] = -direction.x, packet.vy[lane] = -direction.y, packet.vz[lane] = -direction.z;
    packet.br[lane] = base[i].r, packet.bg[lane] = base[i].g, packet.bb[lane] = base[i].b;
    packet.er[lane] = emissive[i].r, packet.eg[lane] = emissive[i].g, packet.eb[lane] = emissive[i].b;
    packet.metallic[lane] = metallic[i], packet.roughness[lane] = roughness[i], packet.occlusion[lane] = occlusion[i];
  }
}

}  // namespace specula::raytrace
