#include "raytrace/texture_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/image.h"

namespace specula::raytrace {
namespace {

// int(f) of a whole float f, or INT_MIN where f lies outside int's range or is NaN (a uv far
// outside the texture): what x86's conversion gives there, without the undefined behaviour of
// converting such a float. texture_lanes_kernel.h does the same across lanes.
int texel_coordinate(float f) {
#if defined(__SSE2__)
  return _mm_cvttss_si32(_mm_set_ss(f));  // x86's conversion, as its intrinsic defines it
#else
  return f >= -2147483648.0f && f < 2147483648.0f ? int(f) : std::numeric_limits<int>::min();
#endif
}

// Vulkan's wrapping of an integer texel coordinate (spec "Wrapping Operation").
int wrap(int i, int size, scene::Wrap mode) {
  if (unsigned(i) < unsigned(size)) return i;  // inside the image every mode leaves it alone: most taps
  switch (mode) {
    case scene::Wrap::Repeat: {
      // A power-of-two size (most textures) wraps with a mask, which is the modulo below in two's
      // complement, negative i included, without the division.
      if ((size & (size - 1)) == 0) return i & (size - 1);
      const int m = i % size;
      return m < 0 ? m + size : m;
    }
    case scene::Wrap::ClampToEdge:
      return std::clamp(i, 0, size - 1);
    case scene::Wrap::MirroredRepeat: {
      int t = i % (2 * size);
      if (t < 0) t += 2 * size;
      const int mirrored = t - size >= 0 ? t - size : -(1 + (t - size));
      return (size - 1) - mirrored;
    }
  }
  return 0;
}

// The wrapped coordinates of a bilinear pair of taps, i and i + 1: both inside, or each wrapped.
[[gnu::always_inline]] inline void wrap_pair(int i, int size, scene::Wrap mode, int& first, int& second) {
  if (unsigned(i) < unsigned(size - 1)) {
    first = i;
    second = i + 1;
    return;
  }
  first = wrap(i, size, mode);
  second = wrap(i + 1, size, mode);
}

// Inlined: a tap is a few instructions, and the call cost the bilinear filter about a fifth of its time.
[[gnu::always_inline]] inline const glm::vec4& texel(const LinearTexture& texture, const LinearTexture::Level& level, int x, int y) {
  x = wrap(x, level.width, texture.sampler.wrap_u);
  y = wrap(y, level.height, texture.sampler.wrap_v);
  return level.texels[size_t(y) * size_t(level.width) + size_t(x)];
}

// Inlined, uv by value: a vec4 returned by a call comes back through the stack in two halves, and
// reloading them stalled on the stores just made.
[[gnu::always_inline]] inline glm::vec4 sample_level(const LinearTexture& texture, int index, glm::vec2 uv, scene::Filter filter) {
  const LinearTexture::Level& level = texture.levels[size_t(index)];
  // Non-finite uvs (degenerate triangles) read texel (0, 0) rather than overflow the index.
  const bool finite = std::isfinite(uv.x) && std::isfinite(uv.y);
  const float u = finite ? uv.x * float(level.width) : 0.0f, v = finite ? uv.y * float(level.height) : 0.0f;
  if (filter == scene::Filter::Nearest)
    return texel(texture, level, texel_coordinate(std::floor(u)), texel_coordinate(std::floor(v)));
  const float su = u - 0.5f, sv = v - 0.5f;
  const float fu = std::floor(su), fv = std::floor(sv);
  const float a = su - fu, b = sv - fv;
  // Each column and row wrapped once for the four taps that share it.
  int x0, x1, y0, y1;
  wrap_pair(texel_coordinate(fu), level.width, texture.sampler.wrap_u, x0, x1);
  wrap_pair(texel_coordinate(fv), level.height, texture.sampler.wrap_v, y0, y1);
  const glm::vec4* row0 = level.texels.data() + size_t(y0) * size_t(level.width);
  const glm::vec4* row1 = level.texels.data() + size_t(y1) * size_t(level.width);
  const glm::vec4 top = glm::mix(row0[x0], row0[x1], a);
  const glm::vec4 bottom = glm::mix(row1[x0], row1[x1], a);
  return glm::mix(top, bottom, b);
}

// log2(max(|a|, |b|)) as 0.5 log2(max(|a|^2, |b|^2)): the same lambda without two square roots.
float rho_squared(const LinearTexture& texture, const glm::vec2& duv_dx, const glm::vec2& duv_dy) {
  const glm::vec2 size(float(texture.levels[0].width), float(texture.levels[0].height));
  const glm::vec2 a = duv_dx * size, b = duv_dy * size;
  return std::max(glm::dot(a, a), glm::dot(b, b));
}

}  // namespace

LinearTexture decode_texture(const scene::ImportedImage& image, const scene::Sampler& sampler) {
  LinearTexture out;
  out.sampler = sampler;
  const bool srgb = image.color_space == scene::ColorSpace::Srgb;
  const auto& table = srgb_byte_to_linear_table();
  for (const scene::MipLevel& mip : image.mips) {
    LinearTexture::Level level;
    level.width = mip.width;
    level.height = mip.height;
    const size_t count = size_t(mip.width) * size_t(mip.height);
    level.texels.resize(count);
    for (size_t i = 0; i < count; ++i) {
      glm::vec4 c;
      if (image.format == scene::PixelFormat::Rgba8) {
        const uint8_t* p = mip.rgba8.data() + 4 * i;
        for (int k = 0; k < 3; ++k) c[k] = srgb ? table[p[k]] : float(p[k]) / 255.0f;
        c.a = float(p[3]) / 255.0f;
      } else {
        const float* p = mip.rgba32f.data() + 4 * i;
        for (int k = 0; k < 3; ++k) c[k] = srgb ? srgb_to_linear(p[k]) : p[k];
        c.a = p[3];
      }
      level.texels[i] = c;
    }
    out.levels.push_back(std::move(level));
  }
  if (!sampler.use_mipmaps && out.levels.size() > 1) out.levels.resize(1);
  return out;
}

float texture_lod(const LinearTexture& texture, const glm::vec2& duv_dx, const glm::vec2& duv_dy) {
  const float rho2 = rho_squared(texture, duv_dx, duv_dy);
  if (!(rho2 > 0.0f)) return -std::numeric_limits<float>::infinity();
  return 0.5f * std::log2(rho2);
}

glm::vec4 sample_texture(const LinearTexture& texture, glm::vec2 uv, float lod) {
  const scene::Sampler& s = texture.sampler;
  if (!(lod > 0.0f)) return sample_level(texture, 0, uv, s.mag_filter);
  const int last = int(texture.levels.size()) - 1;
  if (last == 0) return sample_level(texture, 0, uv, s.min_filter);
  const float lambda = std::min(lod, float(last));
  if (s.mip_filter == scene::Filter::Nearest) {
    const int level = std::clamp(int(std::ceil(lambda + 0.5f)) - 1, 0, last);
    return sample_level(texture, level, uv, s.min_filter);
  }
  const int low = int(std::floor(lambda));
  const int high = std::min(low + 1, last);
  const float t = lambda - float(low);
  const glm::vec4 a = sample_level(texture, low, uv, s.min_filter);
  if (t == 0.0f || high == low) return a;
  return glm::mix(a, sample_level(texture, high, uv, s.min_filter), t);
}

glm::vec4 sample_texture(const LinearTexture& texture, glm::vec2 uv, const glm::vec2& duv_dx, const glm::vec2& duv_dy) {
  // rho^2 <= 1 makes lambda <= 0 (log2 rises and is exact at 1), which only says "magnify": the
  // same texel as texture_lod's lambda gives, without the log2 (a fifth of a magnified read).
  const float rho2 = rho_squared(texture, duv_dx, duv_dy);
  if (!(rho2 > 1.0f)) return sample_texture(texture, uv, 0.0f);
  return sample_texture(texture, uv, 0.5f * std::log2(rho2));
}

}  // namespace specula::raytrace
