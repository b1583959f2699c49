#include "render/environment_texture.h"

#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "render/half_texels.h"

namespace specula::render {
namespace {

using namespace specula::gpu;

EnvironmentTexture upload(const Device& device, Queue& queue, const Image& image, const std::string& label, bool wrap_s) {
  const std::vector<uint16_t> halfs = rgba16f_texels(image);
  Texture t = device.create_texture({.label = label, .size = {uint32_t(image.width), uint32_t(image.height)},
                                     .format = TextureFormat::RGBA16Float,
                                     .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
  queue.write_texture({.texture = t}, std::as_bytes(std::span(halfs)), {}, {uint32_t(image.width), uint32_t(image.height), 1});
  Sampler s = device.create_sampler({.label = label + " sampler",
                                     .address_mode_u = wrap_s ? AddressMode::Repeat : AddressMode::ClampToEdge,
                                     .mag_filter = FilterMode::Linear, .min_filter = FilterMode::Linear});
  return {t.create_view(), s};
}

}  // namespace

EnvironmentTexture load_environment_texture(const Device& device, Queue& queue, const std::filesystem::path& path,
                                            envmap::Mapping mapping) {
  if (envmap::layer_count(mapping) != 1)
    throw InputError(path.string(), "the forward renderer reads single-image environments (equirect, cylindrical, "
                                    "spherical, hemispherical, octahedral); cube and dual-paraboloid come with probes");
  Image image = load_image(path);
  // Grey images: replicate the one channel (handled in upload); 2-channel images are not colour.
  if (image.channels == 2) throw InputError(path.string(), "an environment image needs 1, 3 or 4 channels");
  const bool wraps = envmap::is_panorama(mapping);
  return upload(device, queue, image, "environment " + path.filename().string(), wraps);
}

EnvironmentTexture black_environment(const Device& device, Queue& queue) {
  Image black(1, 1, 4);
  black.pixels[3] = 1.0f;
  return upload(device, queue, black, "no environment", false);
}

}  // namespace specula::render
