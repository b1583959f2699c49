#pragma once
// The smallest square page a packer fits a set of textures on, found by binary search over the
// page sides the options allow (multiples of the grid cell, or powers of two). The search assumes
// that a packer that fits a set on a side also fits it on every larger one: true of an ideal
// packer, nearly always true of the heuristics here; every side it returns was packed for real.
#include <cstdint>
#include <functional>
#include <span>

#include "atlas/tile_grid.h"

namespace specula::atlas {

// No square page smaller than this (in texels) can hold the tiles: the larger of the square root
// of their summed area and their longest side.
uint64_t square_side_lower_bound(const TileGrid& grid, std::span<const Size> sizes);

// The smallest allowed side in [lower_bound, grid.max_page_side()] for which `fits(side)` holds,
// or 0 when even the largest page does not fit.
uint32_t smallest_square_side(const TileGrid& grid, uint64_t lower_bound, const std::function<bool(uint32_t)>& fits);

}  // namespace specula::atlas
