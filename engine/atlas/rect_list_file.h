#pragma once
// Rectangle list files for `specula bench-atlas --rects`: one "width height" per line (decimal,
// separated by spaces or tabs); blank lines and lines starting with '#' are skipped.
#include <filesystem>
#include <vector>

#include "atlas/pack_types.h"

namespace specula::atlas {

// Throws InputError naming "file:line" for an unreadable file, a malformed line, or a side of 0
// or above `max_side`.
std::vector<Size> read_rect_list(const std::filesystem::path& file, uint32_t max_side);

}  // namespace specula::atlas
