#pragma once
// Other encoders of the same formats, to measure ours against (specula bench-compress, and the
// tests' peer comparisons): libsquish (RangeFit, ClusterFit), stb_dxt (normal, HIGHQUAL) and
// nvtt 2 (fastest; for BC4/BC5 also normal and highest, nvtt_peer.h says why). All are Debian packages (third_party/NOTICE.md); this target links them, specula_compress does not.
#include <functional>
#include <string>
#include <vector>

#include "compress/bc_format.h"
#include "compress/image_codec.h"

namespace specula::compress {

struct PeerEncoder {
  std::string encoder;  // "libsquish", "stb_dxt"
  std::string quality;  // the peer's own name for its mode, e.g. "cluster_fit", "highqual"
  Format format;
  BlockEncoder encode;  // one block at a time, so every encoder runs under the same threading
  // Set instead of `encode` by a peer that only takes whole images (nvtt 2 has no per-block entry
  // point and runs on one thread): the image's blocks in compress_image's order.
  std::function<std::vector<uint8_t>(const Rgba8Image&)> encode_image;
};

// Every peer mode that encodes `format`. BC1 peers ignore alpha (opaque four-colour fits).
std::vector<PeerEncoder> peer_encoders(Format format);

// libsquish's own decoder of one BC1 or BC3 block (RGBA out). libsquish 1.15 encodes BC4/BC5
// but its decoder does not decode them.
void squish_decode_block(Format format, const uint8_t* block, uint8_t rgba[64]);

}  // namespace specula::compress
