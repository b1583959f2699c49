#pragma once
// A CPU image of 32-bit floats, row-major, top row first, channels interleaved. Linear values for
// HDR data; tools decide the encoding when they save (EXR keeps floats, PNG/JPEG get 8 bits).
#include <array>
#include <cstddef>
#include <filesystem>
#include <span>
#include <vector>

namespace specula {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<float> pixels;  // width * height * channels

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, 0.0f) {}

  float* at(int x, int y) { return pixels.data() + (size_t(y) * width + x) * channels; }
  const float* at(int x, int y) const { return pixels.data() + (size_t(y) * width + x) * channels; }
  bool empty() const { return pixels.empty(); }
};

// Reads any format OpenImageIO reads. Throws InputError naming the file on failure.
// `subimage` selects one image of a multi-image file (e.g. one face of a 6-subimage EXR).
Image load_image(const std::filesystem::path& path, int subimage = 0);
int count_subimages(const std::filesystem::path& path);

enum class Encoding { Linear, Srgb };

// Writes atomically (temp + rename). EXR/HDR store floats as they are; 8-bit formats clamp to
// [0,1] and apply `encoding` (Srgb: the sRGB transfer curve, as for displayed pictures).
void save_image(const std::filesystem::path& path, const Image& image, Encoding encoding = Encoding::Linear);
// Writes several same-sized images as subimages of one file (EXR), atomically.
void save_subimages(const std::filesystem::path& path, std::span<const Image> images);

// Converts 8-bit RGBA bytes (as read back from an RGBA8 texture) to a float image.
Image image_from_rgba8(const std::byte* data, int width, int height);

float srgb_to_linear(float c);
float linear_to_srgb(float c);
// srgb_to_linear(b / 255) for every byte b: decoding 8-bit sRGB texels without a pow per texel.
const std::array<float, 256>& srgb_byte_to_linear_table();

}  // namespace specula
