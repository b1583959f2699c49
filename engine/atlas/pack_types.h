#pragma once
// What every packer in engine/atlas takes and returns: texture sizes in, pages and positions out.
//
//   atlas::PackOptions options{.max_side = 4096, .gutter = 4, .block_align = true};
//   atlas::Packing packing = atlas::pack_maxrects(sizes, options);   // maxrects.h
//   packing.placements[i]  // page and texel position of sizes[i]'s top-left texel
//
// A rectangle's tile is the texture plus `gutter` texels on every side; tiles never overlap and
// lie wholly inside their page, so a gutter is never cut off by the page edge.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace specula::atlas {

struct Size {
  uint32_t width = 0;
  uint32_t height = 0;
  friend bool operator==(const Size&, const Size&) = default;
};

struct PackOptions {
  // Largest page side in texels (the device's maximum 2D texture size is the caller's to give).
  uint32_t max_side = 4096;
  // Free texels kept around each texture on every side, for filtering and mip levels that read
  // past the texture's edge.
  uint32_t gutter = 0;
  // Positions and sizes on the 4x4 block grid, for block-compressed pages: a texture's position is
  // a multiple of 4, its size is rounded up to one and the gutter too, so no block is shared by two
  // tiles and a compressed texture can be copied in block by block.
  bool block_align = false;
  // Page sides are powers of two.
  bool power_of_two = false;
};

struct Placement {
  uint32_t page = 0;
  uint32_t x = 0;  // texel column of the texture's first texel (the gutter lies before it)
  uint32_t y = 0;  // texel row of the texture's first texel
  friend bool operator==(const Placement&, const Placement&) = default;
};

struct Page {
  uint32_t width = 0;
  uint32_t height = 0;
};

struct Packing {
  std::vector<Page> pages;
  std::vector<Placement> placements;  // one per input size, in input order
};

// Input no packing can satisfy: a texture without texels, one whose tile is larger than a page,
// options that leave no page at all. The message names the rectangle by its index.
class PackError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace specula::atlas
