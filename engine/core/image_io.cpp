#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"

namespace specula {

const std::array<float, 256>& srgb_byte_to_linear_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[size_t(i)] = srgb_to_linear(float(i) / 255.0f);
    return t;
  }();
  return table;
}

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

int count_subimages(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string(), "cannot open image: " + OIIO::geterror());
  int n = 0;
  while (in->seek_subimage(n, 0)) ++n;
  return n;
}

Image load_image(const std::filesystem::path& path, int subimage) {
  if (!std::filesystem::exists(path)) throw InputError(path.string(), "file does not exist");
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string(), "cannot open image: " + OIIO::geterror());
  if (!in->seek_subimage(subimage, 0))
    throw InputError(path.string(), fmt::format("has no subimage {}", subimage));
  const OIIO::ImageSpec& spec = in->spec();
  // Refuse absurd sizes before allocating: 32k x 32k is beyond any texture a Vulkan device takes.
  constexpr int kMaxImageSide = 32768;
  if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxImageSide || spec.height > kMaxImageSide ||
      spec.nchannels <= 0 || spec.nchannels > 64)
    throw InputError(path.string(), fmt::format("unsupported image size {}x{}x{}", spec.width, spec.height,
                                                spec.nchannels));
  Image img(spec.width, spec.height, spec.nchannels);
  if (!in->read_image(subimage, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
    throw InputError(path.string(), "cannot read pixels: " + in->geterror());
  // 8-bit files hold sRGB-encoded values unless they say otherwise; work in linear.
  const bool is_8bit = spec.format == OIIO::TypeDesc::UINT8;
  const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
  if (is_8bit && cs != "linear" && cs != "Linear") {
    const int colour = std::min(spec.nchannels, 3);
    for (size_t i = 0; i < img.pixels.size(); ++i)
      if (int(i % spec.nchannels) < colour) img.pixels[i] = srgb_to_linear(img.pixels[i]);
  }
  return img;
}

namespace {

bool is_float_format(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".exr" || ext == ".hdr";
}

// OpenEXR's writer stamps the wall-clock time into every header (capDate) unless the spec carries
// a DateTime. Our outputs are functions of their inputs (bakes and traces are deterministic at any
// thread count, and shards are compared with whole bakes byte for byte), so the stamp is fixed.
constexpr const char* kFixedDateTime = "2000:01:01 00:00:00";

void write_one(const std::filesystem::path& temp, const std::filesystem::path& target, const Image& image,
               Encoding encoding) {
  const bool hdr = is_float_format(target);
  auto out = OIIO::ImageOutput::create(target.string());
  if (!out) throw InputError(target.string(), "no image writer for this extension");
  OIIO::ImageSpec spec(image.width, image.height, image.channels,
                       hdr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  if (hdr) spec.set_format(OIIO::TypeDesc::FLOAT);
  spec.attribute("DateTime", kFixedDateTime);
  std::vector<float> data = image.pixels;
  if (!hdr && encoding == Encoding::Srgb) {
    const int colour = std::min(image.channels, 3);
    for (size_t i = 0; i < data.size(); ++i)
      if (int(i % image.channels) < colour) data[i] = linear_to_srgb(data[i]);
  }
  if (!out->open(temp.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, data.data()) || !out->close())
    throw InputError(target.string(), "cannot write image: " + out->geterror());
}

}  // namespace

void save_image(const std::filesystem::path& path, const Image& image, Encoding encoding) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_atomically(path, [&](const std::filesystem::path& temp) { write_one(temp, path, image, encoding); });
}

void save_subimages(const std::filesystem::path& path, std::span<const Image> images) {
  if (images.empty()) throw InputError(path.string(), "no images to write");
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_atomically(path, [&](const std::filesystem::path& temp) {
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out || !out->supports("multiimage"))
      throw InputError(path.string(), "this format cannot hold several subimages (use .exr)");
    std::vector<OIIO::ImageSpec> specs;
    for (const Image& im : images) {
      specs.emplace_back(im.width, im.height, im.channels, OIIO::TypeDesc::FLOAT);
      specs.back().attribute("DateTime", kFixedDateTime);
    }
    if (!out->open(temp.string(), int(specs.size()), specs.data()))
      throw InputError(path.string(), "cannot write image: " + out->geterror());
    for (size_t i = 0; i < images.size(); ++i) {
      if (i > 0 && !out->open(temp.string(), specs[i], OIIO::ImageOutput::AppendSubimage))
        throw InputError(path.string(), "cannot append subimage: " + out->geterror());
      if (!out->write_image(OIIO::TypeDesc::FLOAT, images[i].pixels.data()))
        throw InputError(path.string(), "cannot write image: " + out->geterror());
    }
    out->close();
  });
}

Image image_from_rgba8(const std::byte* data, int width, int height) {
  Image img(width, height, 4);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(std::to_integer<uint8_t>(data[i])) / 255.0f;
  return img;
}

}  // namespace specula
