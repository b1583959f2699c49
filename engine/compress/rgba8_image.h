#pragma once
// An 8-bit RGBA image, row-major, top row first: what the block encoders read and the decoders
// write. Texels are stored values (sRGB-encoded colour stays encoded; nothing is linearised).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace specula::compress {

struct Rgba8Image {
  int width = 0;
  int height = 0;
  // Channels the source had (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA): the texels are always RGBA,
  // grey replicated to RGB and missing alpha 255. `specula compress --format auto` reads it.
  int source_channels = 4;
  std::vector<uint8_t> texels;  // width * height * 4

  Rgba8Image() = default;
  Rgba8Image(int w, int h) : width(w), height(h), texels(size_t(w) * size_t(h) * 4, 0) {}
  uint8_t* at(int x, int y) { return texels.data() + (size_t(y) * size_t(width) + size_t(x)) * 4; }
  const uint8_t* at(int x, int y) const { return texels.data() + (size_t(y) * size_t(width) + size_t(x)) * 4; }
};

// Reads any image OpenImageIO reads. 8-bit files keep their stored values. Other integer depths
// are rescaled to 8 bits. Floating-point files (HDR, EXR) are tone-mapped to display values, see
// tone_map_to_8bit. Throws InputError naming the file.
Rgba8Image load_rgba8(const std::filesystem::path& path);

// The tone-mapping operator for floating-point images (docs/compression.md): exposure that puts
// the image's mean luminance at 0.18, then Reinhard's x / (1 + x) per channel, then the sRGB
// transfer curve, rounded to 8 bits. Alpha, if any, is clamped to [0, 1] and not tone-mapped.
Rgba8Image tone_map_to_8bit(const std::vector<float>& pixels, int width, int height, int channels);

// The 4x4 block at block coordinates (bx, by); texels beyond the image edge replicate the
// nearest edge texel (so partial edge blocks fit only the real texels' colours).
void read_block(const Rgba8Image& image, int bx, int by, uint8_t rgba[64]);
// Writes the part of a decoded block that lies inside the image.
void write_block(Rgba8Image& image, int bx, int by, const uint8_t rgba[64]);

}  // namespace specula::compress
