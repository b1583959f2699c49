#pragma once
// FNV-1a, 64 bits: a content hash to notice edited inputs (evaluation manifests, calibration
// caches, a traced probe's scene), not a cryptographic one.
#include <cstdint>
#include <string_view>

namespace specula {

uint64_t content_hash(std::string_view bytes);

}  // namespace specula
