#pragma once
// An independent check of a packing, written from PackOptions' documented meaning only (none of
// engine/atlas's own geometry): every texture's tile (the texture, its size rounded up to 4 with
// block alignment, plus the gutter on every side, itself rounded up to 4 with block alignment)
// lies inside its page and overlaps no other tile; pages respect max_side, power-of-two and the
// block grid when asked; every page holds a tile.
#include <span>
#include <string>

#include "atlas/pack_types.h"

namespace specula::atlas::testing {

// Empty when the packing is valid, else the first problem found.
std::string check_packing(std::span<const Size> sizes, const PackOptions& options, const Packing& packing);

// Sum of texture texels over page texels, of a one-page packing.
double page_occupancy(std::span<const Size> sizes, const Packing& packing);

}  // namespace specula::atlas::testing
