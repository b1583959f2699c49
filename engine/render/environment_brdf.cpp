#include "render/environment_brdf.h"

#include <span>

#include "core/image.h"
#include "frame/glossy_reflection.h"
#include "render/half_texels.h"
#include "render/probe_conversion.h"

namespace specula::render {

std::vector<float> environment_brdf_values(int side, int samples) {
  std::vector<float> out(size_t(side) * size_t(side));
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      out[size_t(j) * size_t(side) + size_t(i)] =
          frame::directional_albedo(float(i) / float(side - 1), float(j) / float(side - 1), samples);
  return out;
}

gpu::Texture create_environment_brdf_table(const gpu::Device& device, gpu::Queue& queue) {
  const int side = kEnvironmentBrdfSide;
  // About a million lobe samples: made once per process, however many renderers (and tests) start.
  static const std::vector<float> values = environment_brdf_values(side);
  Image image(side, side, 3);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      float* p = image.at(i, j);
      p[0] = p[1] = p[2] = values[size_t(j) * size_t(side) + size_t(i)];
    }
  gpu::Texture table = device.create_texture({.label = "environment brdf", .size = {uint32_t(side), uint32_t(side), 1},
                                              .format = kProbeFormat,
                                              .usage = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::CopyDst});
  const std::vector<uint16_t> texels = rgba16f_texels(image);
  queue.write_texture({.texture = table}, std::as_bytes(std::span(texels)), {}, {uint32_t(side), uint32_t(side), 1});
  return table;
}

}  // namespace specula::render
