#pragma once
// Float images as the RGBA16Float texels the renderer uploads (environments, traced probes).
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace specula::render {

// Row-major RGBA halfs, top row first. One channel fills RGB; a missing alpha is 1.
std::vector<uint16_t> rgba16f_texels(const Image& image);

}  // namespace specula::render
