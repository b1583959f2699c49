#include "compress/image_codec.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "compress/bc1_lanes.h"
#include "compress/bc4_encoder.h"
#include "compress/bc7_encoder.h"
#include "compress/block_decoder.h"

namespace specula::compress {

namespace {

void channel(const uint8_t rgba[64], int c, uint8_t values[16]) {
  for (int i = 0; i < 16; ++i) values[i] = rgba[4 * i + c];
}

void decode_block(Format format, const uint8_t* block, uint8_t rgba[64]) {
  switch (format) {
    case Format::Bc1: return decode_bc1_block(block, rgba);
    case Format::Bc3: return decode_bc3_block(block, rgba);
    case Format::Bc5: return decode_bc5_block(block, rgba);
    case Format::Bc7: return decode_bc7_block(block, rgba);
    case Format::Bc4: {
      uint8_t red[16];
      decode_bc4_block(block, red);
      for (int i = 0; i < 16; ++i) rgba[4 * i] = red[i], rgba[4 * i + 1] = rgba[4 * i + 2] = 0, rgba[4 * i + 3] = 255;
      return;
    }
  }
}

}  // namespace

BlockEncoder block_encoder(Format format, const CompressOptions& options) {
  const Quality q = options.quality;
  switch (format) {
    case Format::Bc1: {
      const Bc1Options bc1{.quality = q, .punch_through_alpha = options.punch_through_alpha};
      return [bc1](const uint8_t* rgba, size_t count, uint8_t* out) { encode_bc1_blocks(rgba, count, bc1, out); };
    }
    case Format::Bc3: {
      const Bc1Options colour{.quality = q, .four_colour_only = true};
      // The colour blocks of the whole run at once (their lanes), then their alpha blocks.
      return [colour, q](const uint8_t* rgba, size_t count, uint8_t* out) {
        std::vector<uint8_t> colour_blocks(8 * count);
        encode_bc1_blocks(rgba, count, colour, colour_blocks.data());
        for (size_t i = 0; i < count; ++i) {
          uint8_t* block = out + 16 * i;
          uint8_t alpha[16];
          channel(rgba + 64 * i, 3, alpha);
          encode_bc4_block(alpha, q, block);
          std::memcpy(block + 8, colour_blocks.data() + 8 * i, 8);
        }
      };
    }
    case Format::Bc4:
      return each_block(format, [q](const uint8_t rgba[64], uint8_t* out) {
        uint8_t red[16];
        channel(rgba, 0, red);
        encode_bc4_block(red, q, out);
      });
    case Format::Bc5:
      return each_block(format, [q](const uint8_t rgba[64], uint8_t* out) {
        uint8_t values[16];
        channel(rgba, 0, values);
        encode_bc4_block(values, q, out);
        channel(rgba, 1, values);
        encode_bc4_block(values, q, out + 8);
      });
    case Format::Bc7:
      return each_block(format, [q](const uint8_t rgba[64], uint8_t* out) { encode_bc7_block(rgba, q, out); });
  }
  throw std::logic_error("unknown block format");
}

std::vector<uint8_t> compress_image(const Rgba8Image& image, Format format, const BlockEncoder& encoder,
                                    const CompressOptions& options) {
  const int bw = blocks_along(image.width), bh = blocks_along(image.height);
  const size_t bytes = block_bytes(format);
  std::vector<uint8_t> blocks(size_t(bw) * size_t(bh) * bytes);
  std::atomic<int> rows_done{0};
  std::mutex progress_mutex;
  const auto encode_rows = [&](int first, int last) {
    std::vector<uint8_t> row(64 * size_t(bw));  // one block row's texels, block after block
    for (int by = first; by < last; ++by) {
      for (int bx = 0; bx < bw; ++bx) read_block(image, bx, by, row.data() + 64 * size_t(bx));
      encoder(row.data(), size_t(bw), blocks.data() + size_t(by) * size_t(bw) * bytes);
      const int done = ++rows_done;
      if (options.progress) {
        std::lock_guard lock(progress_mutex);
        options.progress(double(done) / bh);
      }
    }
  };
  if (options.threads == 1) {
    encode_rows(0, bh);
  } else {
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, bh, 1),
                        [&](const tbb::blocked_range<int>& rows) { encode_rows(rows.begin(), rows.end()); });
    });
  }
  return blocks;
}

Rgba8Image decompress_image(std::span<const uint8_t> blocks, int width, int height, Format format) {
  if (blocks.size() < compressed_size(format, width, height)) throw std::invalid_argument("too few blocks for the image size");
  Rgba8Image image(width, height);
  const int bw = blocks_along(width), bh = blocks_along(height);
  const size_t bytes = block_bytes(format);
  uint8_t rgba[64];
  for (int by = 0; by < bh; ++by)
    for (int bx = 0; bx < bw; ++bx) {
      decode_block(format, blocks.data() + (size_t(by) * size_t(bw) + size_t(bx)) * bytes, rgba);
      write_block(image, bx, by, rgba);
    }
  return image;
}

}  // namespace specula::compress
