// resolve_triangle_lanes (triangle_lanes.h) as a packet kernel, between packet_kernel_begin.h and
// packet_kernel_end.h: what surface_geometry and sample_material compute for one ray, kWidth
// lanes per instruction, in the scalar code's order (glm's dot sums x, y, then z; a vector over
// a scalar divides each component). Only each lane's log2 and its texture taps stay one lane at
// a time (texture_lanes_kernel.h).
//
// No include guard: one inclusion per translation unit, by packet_kernels_*.cpp.
namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE {
namespace {

V3 load3(const float* x, const float* y, const float* z, size_t first) { return {load(x + first), load(y + first), load(z + first)}; }

// Lanes `write` of packet field `field` from `value`, the others read back and left as they are
// (another group's, or lanes that hold nothing yet and are set before they are shaded: the select
// passes them through unused). A whole-vector store: a masked one stalled the shading's loads of
// the same vector (no store forwarding), and tracking which lanes hold a value cost the bake 2%.
void store_lanes(float* field, size_t first, LaneMask write, Lanes value) {
  store(field + first, select(write, value, load(field + first)));
}

// surface_hit.cpp's interpolate of one component: (1 - b1 - b2) c0 + b1 c1 + b2 c2, summed left to right.
Lanes interpolate(float c0, float c1, float c2, Lanes w0, Lanes b1, Lanes b2) {
  return (w0 * splat(c0) + b1 * splat(c1)) + b2 * splat(c2);
}

template <typename Corner>
Lanes interpolate(const std::array<Corner, 3>& corner, int component, Lanes w0, Lanes b1, Lanes b2) {
  return interpolate(corner[0][component], corner[1][component], corner[2][component], w0, b1, b2);
}

// A block's footprint rays (base, dx, dy) on the triangle's plane: plane_barycentrics' operations
// in its order (footprint_plane_barycentrics does them one lane per ray).
struct FootprintBlock {
  Lanes b1[3], b2[3];
  LaneMask valid;  // the lane has a footprint and all three rays meet the plane
};

FootprintBlock footprint_block(const TrianglePlane& plane, const FootprintLanes& footprints, size_t first) {
  const V3 normal = splat3(plane.normal), p0 = splat3(plane.p0), g1 = splat3(plane.g1), g2 = splat3(plane.g2);
  const Lanes min_denominator = splat(1e-8f * plane.normal_length);
  FootprintBlock out;
  out.valid = lanes_of(footprints.valid, first);
  const RayLanes* rays[3] = {&footprints.base, &footprints.right, &footprints.below};
  for (size_t k = 0; k < 3; ++k) {
    const RayLanes& r = *rays[k];
    const V3 origin = load3(r.ox, r.oy, r.oz, first), direction = load3(r.dx, r.dy, r.dz, first);
    const Lanes denominator = dot(normal, direction);
    const Lanes numerator = dot(normal, p0 - origin);
    const LaneMask steep = abs_of(denominator) > min_denominator;
    const Lanes t = numerator / denominator;
    const V3 offset = (origin + direction * t) - p0;
    out.b1[k] = dot(offset, g1);
    out.b2[k] = dot(offset, g2);
    out.valid &= steep & finite(out.b1[k]) & finite(out.b2[k]);
  }
  return out;
}

struct TexelBlock {
  Lanes r, g, b, a;
};

// sample_at (surface_hit.cpp) for the block's lanes `lanes`: the uv and the footprint's rho^2
// across lanes, then each lane's LOD and taps. Other lanes read zero, or the one texel read
// without a uv set.
TexelBlock sample_block(const LinearTexture& texture, const std::array<glm::vec2, 3>& corner_uv, bool has_uv, Lanes b1,
                        Lanes b2, const FootprintBlock& footprint, uint32_t lanes, size_t first) {
  if (!has_uv) {
    const glm::vec4 texel = sample_texture(texture, glm::vec2(0.0f), 0.0f);
    return {splat(texel.r), splat(texel.g), splat(texel.b), splat(texel.a)};
  }
  const Lanes w0 = (splat(1.0f) - b1) - b2;
  const Lanes u = interpolate(corner_uv, 0, w0, b1, b2), v = interpolate(corner_uv, 1, w0, b1, b2);
  Lanes rho2 = splat(0.0f);
  if (mask_of(footprint.valid, 0) != 0) {
    Lanes fu[3], fv[3];
    for (size_t k = 0; k < 3; ++k) {
      const Lanes f1 = footprint.b1[k], f2 = footprint.b2[k];
      const Lanes fw0 = (splat(1.0f) - f1) - f2;
      fu[k] = interpolate(corner_uv, 0, fw0, f1, f2);
      fv[k] = interpolate(corner_uv, 1, fw0, f1, f2);
    }
    // texture_sampler.cpp's rho_squared of (d uv / dx, d uv / dy) = (uv_dx - uv_base, uv_dy - uv_base)
    const Lanes width = splat(float(texture.levels[0].width)), height = splat(float(texture.levels[0].height));
    const Lanes ax = (fu[1] - fu[0]) * width, ay = (fv[1] - fv[0]) * height;
    const Lanes bx = (fu[2] - fu[0]) * width, by = (fv[2] - fv[0]) * height;
    rho2 = max_of(ax * ax + ay * ay, bx * bx + by * by);
  }
  const uint32_t block = lanes >> first & lanes_below(kWidth);
  // As sample_texture's derivative form: rho^2 <= 1 magnifies at level 0 without the log2.
  alignas(sizeof(Lanes)) float lod_of[kWidth] = {};
  for (const size_t i : each_lane(block & mask_of(footprint.valid & (rho2 > splat(1.0f)), 0)))
    lod_of[i] = 0.5f * std::log2(rho2[i]);
  const Lanes lod = load(lod_of);
  glm::vec4 texel[kWidth];
  if (texture_in_lanes(texture)) {
    texture_lanes(texture, u, v, lod, block, texel);
  } else {
    for (const size_t i : each_lane(block)) texel[i] = sample_texture(texture, glm::vec2(u[i], v[i]), lod[i]);
  }
  alignas(sizeof(Lanes)) float r[kWidth] = {}, g[kWidth] = {}, b[kWidth] = {}, a[kWidth] = {};
  for (const size_t i : each_lane(block)) r[i] = texel[i].r, g[i] = texel[i].g, b[i] = texel[i].b, a[i] = texel[i].a;
  return {load(r), load(g), load(b), load(a)};
}

}  // namespace

uint32_t resolve_lanes(const TriangleLanes& lanes, SurfacePacket& packet) {
  const TriangleSetup& t = *lanes.triangle;
  const scene::Material& m = *lanes.material;
  const InstanceTextures& textures = *lanes.textures;
  const bool any_texture = textures.base_color || textures.emissive || textures.metallic_roughness || textures.occlusion;
  const V3 p0 = splat3(t.plane.p0), e1 = splat3(t.plane.e1), e2 = splat3(t.plane.e2);
  const V3 geometric = splat3(t.front_normal);
  uint32_t resolved = 0;
  for (size_t first = 0; first < kPacketLanes; first += kWidth) {
    if ((lanes.lanes >> first & lanes_below(kWidth)) == 0) continue;
    const Lanes b1 = load(lanes.hits->u + first), b2 = load(lanes.hits->v + first);
    const V3 direction = load3(lanes.rays->dx, lanes.rays->dy, lanes.rays->dz, first);
    // surface_geometry's facing; a culled back face is the caller's to pass on.
    const LaneMask front = dot(geometric, direction) <= splat(0.0f);
    const LaneMask write = lanes_of(lanes.lanes, first) & (lanes.cull_back ? front : ~LaneMask{});
    const uint32_t block = mask_of(write, first);
    if (block == 0) continue;
    resolved |= block;

    // surface_geometry: the position on the plane and the shading normal, turned to the viewer.
    const V3 position = (p0 + e1 * b1) + e2 * b2;
    const Lanes w0 = (splat(1.0f) - b1) - b2;
    V3 normal = geometric;
    if (t.has_normals) {
      const V3 n{interpolate(t.normals, 0, w0, b1, b2), interpolate(t.normals, 1, w0, b1, b2),
                 interpolate(t.normals, 2, w0, b1, b2)};
      const Lanes length = sqrt_lanes(dot(n, n));
      normal = select3(length > splat(1e-20f), V3{n.x / length, n.y / length, n.z / length}, geometric);
    }
    normal = select3(front, normal, V3{-normal.x, -normal.y, -normal.z});

    // sample_material, in its order: factor, texture, COLOR_0.
    FootprintBlock footprint;  // not value-initialised: zeroing it per pass took a rep stos
    if (any_texture) footprint = footprint_block(t.plane, *lanes.footprints, first);
    V3 base = splat3(glm::vec3(m.base_color_factor));
    if (textures.base_color) {
      const TexelBlock texel =
          sample_block(*textures.base_color, t.base_color_uv, t.has_base_color_uv, b1, b2, footprint, block, first);
      base = base * V3{texel.r, texel.g, texel.b};
    }
    if (t.has_colors)
      base = base * V3{interpolate(t.colors, 0, w0, b1, b2), interpolate(t.colors, 1, w0, b1, b2),
                       interpolate(t.colors, 2, w0, b1, b2)};
    V3 emissive = splat3(m.emissive_factor);
    if (textures.emissive) {
      const TexelBlock texel = sample_block(*textures.emissive, t.emissive_uv, t.has_emissive_uv, b1, b2, footprint, block, first);
      emissive = emissive * V3{texel.r, texel.g, texel.b};
    }
    Lanes metallic = splat(m.metallic_factor), roughness = splat(m.roughness_factor), occlusion = splat(1.0f);
    if (textures.metallic_roughness) {
      const TexelBlock texel = sample_block(*textures.metallic_roughness, t.metallic_roughness_uv,
                                            t.has_metallic_roughness_uv, b1, b2, footprint, block, first);
      roughness = roughness * texel.g;
      metallic = metallic * texel.b;
    }
    if (textures.occlusion) {
      const TexelBlock texel = sample_block(*textures.occlusion, t.occlusion_uv, t.has_occlusion_uv, b1, b2, footprint, block, first);
      occlusion = occlusion + splat(m.occlusion_strength) * (texel.r - splat(1.0f));
    }

    // Tracer::surface_sample into the packet: the viewer along the ray, the base colour's RGB.
    const auto put = [&](float* field, Lanes value) { store_lanes(field, first, write, value); };
    put(packet.px, position.x), put(packet.py, position.y), put(packet.pz, position.z);
    put(packet.nx, normal.x), put(packet.ny, normal.y), put(packet.nz, normal.z);
    put(packet.vx, -direction.x), put(packet.vy, -direction.y), put(packet.vz, -direction.z);
    put(packet.br, base.x), put(packet.bg, base.y), put(packet.bb, base.z);
    put(packet.er, emissive.x), put(packet.eg, emissive.y), put(packet.eb, emissive.z);
    put(packet.metallic, metallic), put(packet.roughness, roughness), put(packet.occlusion, occlusion);
  }
  return resolved;
}

}  // namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE
