#include "compress/peer_encoders.h"

#include <squish.h>

#include <cstring>

#include "compress/nvtt_peer.h"
#include "compress/stb_dxt_peer.h"

namespace specula::compress {

namespace {

constexpr int squish_format_flag(Format f) {
  switch (f) {
    case Format::Bc1: return squish::kDxt1;
    case Format::Bc3: return squish::kDxt5;
    case Format::Bc4: return squish::kBc4;
    case Format::Bc5: return squish::kBc5;
    case Format::Bc7: return 0;  // not encoded by libsquish
  }
  return 0;
}

BlockEncoder squish_encoder(Format format, int fit) {
  const int flags = squish_format_flag(format) | fit;
  if (format == Format::Bc1)  // squish makes texels with alpha < 128 transparent: the race is opaque colour
    return each_block(format, [flags](const uint8_t rgba[64], uint8_t* out) {
      uint8_t opaque[64];
      std::memcpy(opaque, rgba, 64);
      for (int i = 0; i < 16; ++i) opaque[4 * i + 3] = 255;
      squish::Compress(opaque, out, flags);
    });
  return each_block(format, [flags](const uint8_t rgba[64], uint8_t* out) { squish::Compress(rgba, out, flags); });
}

BlockEncoder stb_encoder(Format format, bool high_quality) {
  switch (format) {
    case Format::Bc1:
      return each_block(format, [high_quality](const uint8_t rgba[64], uint8_t* out) { stb_dxt_peer::bc1(out, rgba, high_quality); });
    case Format::Bc3:
      return each_block(format, [high_quality](const uint8_t rgba[64], uint8_t* out) { stb_dxt_peer::bc3(out, rgba, high_quality); });
    case Format::Bc4:
      return each_block(format, [](const uint8_t rgba[64], uint8_t* out) { stb_dxt_peer::bc4(out, rgba); });
    case Format::Bc5:
      return each_block(format, [](const uint8_t rgba[64], uint8_t* out) { stb_dxt_peer::bc5(out, rgba); });
    case Format::Bc7: return {};  // not encoded by stb_dxt
  }
  return {};
}

}  // namespace

std::vector<PeerEncoder> peer_encoders(Format format) {
  std::vector<PeerEncoder> peers;
  if (format == Format::Bc7) return peers;  // libsquish, stb_dxt and nvtt 2.0.8 encode no BC7
  if (format == Format::Bc1 || format == Format::Bc3) {
    peers.push_back({"libsquish", "range_fit", format, squish_encoder(format, squish::kColourRangeFit)});
    peers.push_back({"libsquish", "cluster_fit", format, squish_encoder(format, squish::kColourClusterFit)});
    peers.push_back({"stb_dxt", "normal", format, stb_encoder(format, false)});
    peers.push_back({"stb_dxt", "highqual", format, stb_encoder(format, true)});
  } else {  // BC4/BC5: one mode each (squish's colour fits do not apply)
    peers.push_back({"libsquish", "default", format, squish_encoder(format, 0)});
    peers.push_back({"stb_dxt", "default", format, stb_encoder(format, false)});
  }
  for (const std::string& quality : nvtt_peer::quality_names(format))
    peers.push_back({"nvtt", quality, format, {},
                     [format, quality](const Rgba8Image& image) { return nvtt_peer::compress(image, format, quality); }});
  return peers;
}

void squish_decode_block(Format format, const uint8_t* block, uint8_t rgba[64]) {
  squish::Decompress(rgba, block, squish_format_flag(format));
}

}  // namespace specula::compress
