// sample_texture (texture_sampler.cpp) for a packet kernel's lanes, between packet_kernel_begin.h
// and packet_kernel_end.h: each lane's mip levels, blend weight, bilinear weights and wrapped texel
// coordinates are computed across lanes with sample_texture's operations in its order; each
// lane's taps (four texels a level) and their blends, glm::mix on glm::vec4 as there, stay one
// lane at a time. Textures whose sampling it does not compute in lanes (a nearest filter, a
// mirrored repeat, a repeat on a size that is not a power of two) are left to sample_texture.
//
// No include guard: one inclusion per translation unit, by packet_kernels_*.cpp.
namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE {
namespace {

using IntLanes = LaneMask;  // one int32 per lane

// Whether texture_lanes computes `texture`'s samples: linear filters (magnified, minified and
// between mips) and each axis clamped to its edge, or repeated on a power-of-two size, at every
// level (where wrap's repeat is a mask).
bool texture_in_lanes(const LinearTexture& texture) {
  const scene::Sampler& s = texture.sampler;
  if (texture.levels.empty() || s.mag_filter != scene::Filter::Linear || s.min_filter != scene::Filter::Linear ||
      s.mip_filter != scene::Filter::Linear)
    return false;
  const auto wraps_in_lanes = [](scene::Wrap mode, int size) {
    return size > 0 && (mode == scene::Wrap::ClampToEdge || (mode == scene::Wrap::Repeat && (size & (size - 1)) == 0));
  };
  for (const LinearTexture::Level& level : texture.levels)
    if (!wraps_in_lanes(s.wrap_u, level.width) || !wraps_in_lanes(s.wrap_v, level.height)) return false;
  return true;
}

// texture_sampler.cpp's texel_coordinate per lane: int(f) of a whole f, INT_MIN outside int's
// range or for NaN. x86's truncating conversion gives exactly that, as its intrinsics define;
// elsewhere such a lane is given 0 to convert (its C conversion would be undefined).
[[gnu::always_inline]] inline IntLanes texel_coordinates(Lanes f) {
#if SPECULA_PACKET_KERNEL_WIDTH == 16 && defined(__x86_64__)
  // The masked form for the reason sqrt_lanes gives.
  return IntLanes(_mm512_mask_cvttps_epi32(_mm512_setzero_si512(), __mmask16(0xffff), __m512(f)));
#elif SPECULA_PACKET_KERNEL_WIDTH == 8 && defined(__x86_64__)
  return IntLanes(_mm256_cvttps_epi32(__m256(f)));
#elif SPECULA_PACKET_KERNEL_WIDTH == 4 && defined(__SSE2__)
  return IntLanes(_mm_cvttps_epi32(__m128(f)));
#else
  const LaneMask in_range = (f >= splat(-2147483648.0f)) & (f < splat(2147483648.0f));
  const IntLanes whole = __builtin_convertvector(select(in_range, f, splat(0.0f)), IntLanes);
  return in_range ? whole : IntLanes{} + std::numeric_limits<int32_t>::min();
#endif
}

// wrap_pair: columns (or rows) i and i + 1 of a bilinear footprint, wrapped by `mode` (one of
// those texture_in_lanes admits) on `size`.
void wrap_pair_lanes(IntLanes i, IntLanes size, scene::Wrap mode, IntLanes& first, IntLanes& second) {
  const IntLanes last = size - 1, next = i + 1;
  if (mode == scene::Wrap::Repeat) {  // a power of two: the modulo is a mask, negative i included
    first = i & last;
    second = next & last;
    return;
  }
  // std::clamp(i, 0, size - 1)
  const IntLanes zero{};
  first = i < zero ? zero : (last < i ? last : i);
  second = next < zero ? zero : (last < next ? last : next);
}

// sample_level's linear filter at each lane's level: the four taps' coordinates and the weights.
struct BilinearLanes {
  IntLanes x0, x1, y0, y1;
  Lanes a, b;
};

BilinearLanes bilinear_lanes(const LinearTexture& texture, IntLanes level, Lanes u, Lanes v, uint32_t lanes) {
  // Level 0's size in every lane, each lane's own where it is read: a packet's lanes are often few.
  IntLanes width = IntLanes{} + texture.levels[0].width, height = IntLanes{} + texture.levels[0].height;
  for (const size_t i : each_lane(lanes)) {
    const LinearTexture::Level& l = texture.levels[size_t(level[i])];
    width[i] = l.width;
    height[i] = l.height;
  }
  // Non-finite uvs (degenerate triangles) read texel (0, 0) rather than overflow the index.
  const LaneMask ok = finite(u) & finite(v);
  const Lanes su = select(ok, u * __builtin_convertvector(width, Lanes), splat(0.0f)) - splat(0.5f);
  const Lanes sv = select(ok, v * __builtin_convertvector(height, Lanes), splat(0.0f)) - splat(0.5f);
  const Lanes fu = floor_lanes(su), fv = floor_lanes(sv);
  BilinearLanes out;
  out.a = su - fu;
  out.b = sv - fv;
  wrap_pair_lanes(texel_coordinates(fu), width, texture.sampler.wrap_u, out.x0, out.x1);
  wrap_pair_lanes(texel_coordinates(fv), height, texture.sampler.wrap_v, out.y0, out.y1);
  return out;
}

// Lane i's four taps at `level`, blended as sample_level blends them.
glm::vec4 bilinear_tap(const LinearTexture::Level& level, const BilinearLanes& at, size_t i) {
  const glm::vec4* row0 = level.texels.data() + size_t(at.y0[i]) * size_t(level.width);
  const glm::vec4* row1 = level.texels.data() + size_t(at.y1[i]) * size_t(level.width);
  const glm::vec4 top = glm::mix(row0[at.x0[i]], row0[at.x1[i]], at.a[i]);
  const glm::vec4 bottom = glm::mix(row1[at.x0[i]], row1[at.x1[i]], at.a[i]);
  return glm::mix(top, bottom, at.b[i]);
}

// sample_texture(texture, (u, v), lod) of lanes `lanes` (bit i: lane i), written to out[i];
// texture_in_lanes(texture) must hold.
void texture_lanes(const LinearTexture& texture, Lanes u, Lanes v, Lanes lod, uint32_t lanes, glm::vec4* out) {
  // Magnified (lod <= 0) or a single level: level 0's bilinear alone. Else levels floor(lambda)
  // and the next, blended by the fraction, for lambda = min(lod, last).
  const int last = int(texture.levels.size()) - 1;
  IntLanes low{}, high{};
  Lanes t = splat(0.0f);
  LaneMask blend{};
  if (last > 0) {
    const LaneMask minified = lod > splat(0.0f);
    const Lanes last_level = splat(float(last));
    const Lanes lambda = select(minified, select(last_level < lod, last_level, lod), splat(0.0f));
    low = __builtin_convertvector(lambda, IntLanes);  // lambda >= 0: truncation is floor
    const IntLanes next = low + 1, last_lanes = IntLanes{} + last;
    high = last_lanes < next ? last_lanes : next;
    t = lambda - __builtin_convertvector(low, Lanes);
    blend = minified & (t != splat(0.0f)) & (high != low);
  }
  const BilinearLanes at_low = bilinear_lanes(texture, low, u, v, lanes);
  const bool any_blend = (mask_of(blend, 0) & lanes) != 0;
  BilinearLanes at_high{};
  if (any_blend) at_high = bilinear_lanes(texture, high, u, v, lanes);
  for (const size_t i : each_lane(lanes)) {
    const glm::vec4 texel = bilinear_tap(texture.levels[size_t(low[i])], at_low, i);
    out[i] = blend[i] != 0 ? glm::mix(texel, bilinear_tap(texture.levels[size_t(high[i])], at_high, i), t[i]) : texel;
  }
}

}  // namespace
}  // namespace specula::raytrace::packet_kernel::SPECULA_PACKET_KERNEL_NAMESPACE
