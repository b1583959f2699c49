#pragma once
// NVIDIA Texture Tools 2 (libnvtt-dev) as a peer of our encoders. nvtt 2.0 compresses whole images
// through nvtt::Compressor (no per-block entry point), single-threaded on the CPU, so this peer
// takes an image and returns its blocks in the order compress_image stores them.
#include <cstdint>
#include <string>
#include <vector>

#include "compress/bc_format.h"
#include "compress/rgba8_image.h"

namespace specula::compress::nvtt_peer {

// nvtt's quality levels that a peer run of `format` uses: "fastest", and for BC4/BC5 also
// "normal" and "highest". For BC1/BC3, nvtt 2.0.8's "normal" and "highest" (its cluster fit) are
// left out: their blocks depend on uninitialised stack memory in libnvtt's copy of
// squish::ColourFit::Compress (valgrind --track-origins=yes; two runs on one image differ).
// Under AddressSanitizer none: it refuses to load the RTLD_DEEPBIND module nvtt lives in.
std::vector<std::string> quality_names(Format format);

// Encodes `image` as `format` (BC1: colour only, alpha treated as opaque). The image is first
// padded to whole blocks by repeating its edge texels, so nvtt sees the blocks every other encoder
// sees. Throws std::runtime_error if nvtt reports an error.
std::vector<uint8_t> compress(const Rgba8Image& image, Format format, const std::string& quality);

}  // namespace specula::compress::nvtt_peer
