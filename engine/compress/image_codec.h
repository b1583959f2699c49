#pragma once
// Whole images: compressing block rows in parallel (oneTBB; a thread count of 1 runs on the
// calling thread, for single-thread speed) and decoding them back. Blocks are stored row-major,
// left to right, top to bottom, as in DDS files and Vulkan's BC formats.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "compress/bc_format.h"
#include "compress/rgba8_image.h"

namespace specula::compress {

struct CompressOptions {
  Quality quality = Quality::Normal;
  // BC1 only: texels with alpha < 128 become transparent (three-colour blocks).
  bool punch_through_alpha = false;
  int threads = 0;  // 0: every hardware thread
  // Called with the fraction of block rows done, from one thread at a time.
  std::function<void(double)> progress;
};

// Reads `count` blocks of 16 RGBA texels (64 bytes each, row-major in the block) and writes
// `count` blocks of the format. compress_image hands it a block row at a time, so an encoder may
// work on many blocks at once (bc1_lanes.h).
using BlockEncoder = std::function<void(const uint8_t* rgba, size_t count, uint8_t* blocks)>;

// A BlockEncoder from `encode_one(const uint8_t rgba[64], uint8_t* block)`, called block by block.
template <class EncodeOne>
BlockEncoder each_block(Format format, EncodeOne encode_one) {
  return [bytes = block_bytes(format), encode_one](const uint8_t* rgba, size_t count, uint8_t* blocks) {
    for (size_t i = 0; i < count; ++i) encode_one(rgba + 64 * i, blocks + bytes * i);
  };
}

// Our encoder of `format` at the options' quality.
BlockEncoder block_encoder(Format format, const CompressOptions& options);

// Runs `encoder` over every block of the image (partial edge blocks replicate edge texels).
std::vector<uint8_t> compress_image(const Rgba8Image& image, Format format, const BlockEncoder& encoder,
                                    const CompressOptions& options);
inline std::vector<uint8_t> compress_image(const Rgba8Image& image, Format format, const CompressOptions& options) {
  return compress_image(image, format, block_encoder(format, options), options);
}

// Decodes blocks of `format` covering width x height texels. Channels a format does not store
// read as Vulkan samples them: BC4 G = B = 0, BC5 B = 0, alpha 255.
Rgba8Image decompress_image(std::span<const uint8_t> blocks, int width, int height, Format format);

}  // namespace specula::compress
