#pragma once
// Offline packing with MaxRects (maxrects_bin.h): the textures sorted longest side first, each
// put where it fits best on the pages so far, a new page of the largest side when none holds it.
// The last page is then shrunk to the smallest square that still holds its textures.
//
//   Packing p = pack_maxrects(sizes, {.max_side = 8192, .gutter = 4});
#include <optional>
#include <span>

#include "atlas/pack_types.h"

namespace specula::atlas {

// Every size packed, on as many pages as needed. Throws PackError for a size no page can hold.
Packing pack_maxrects(std::span<const Size> sizes, const PackOptions& options);

// Every size on one square page of `side` texels, or nullopt when they do not all fit.
std::optional<Packing> pack_maxrects_on_page(std::span<const Size> sizes, const PackOptions& options, uint32_t side);

}  // namespace specula::atlas
