#include "packing_checker.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace specula::atlas::testing {

namespace {

struct Box {
  int64_t x0, y0, x1, y1;  // half-open
  size_t index;
};

int64_t round_up(int64_t v, int64_t m) { return (v + m - 1) / m * m; }

bool is_power_of_two(uint32_t v) { return v != 0 && (v & (v - 1)) == 0; }

std::string name(size_t i) { return "rectangle " + std::to_string(i); }

}  // namespace

std::string check_packing(std::span<const Size> sizes, const PackOptions& options, const Packing& packing) {
  if (packing.placements.size() != sizes.size())
    return std::to_string(packing.placements.size()) + " placements for " + std::to_string(sizes.size()) + " sizes";
  for (size_t p = 0; p < packing.pages.size(); ++p) {
    const Page& page = packing.pages[p];
    const std::string at = "page " + std::to_string(p);
    if (page.width == 0 || page.height == 0 || page.width > options.max_side || page.height > options.max_side)
      return at + " is " + std::to_string(page.width) + "x" + std::to_string(page.height);
    if (options.power_of_two && (!is_power_of_two(page.width) || !is_power_of_two(page.height)))
      return at + " is not a power of two";
    if (options.block_align && (page.width % 4 != 0 || page.height % 4 != 0)) return at + " is not on the block grid";
  }
  const int64_t block = options.block_align ? 4 : 1;
  const int64_t gutter = round_up(options.gutter, block);
  std::vector<std::vector<Box>> boxes(packing.pages.size());
  for (size_t i = 0; i < sizes.size(); ++i) {
    const Placement& pl = packing.placements[i];
    if (pl.page >= packing.pages.size()) return name(i) + " is on page " + std::to_string(pl.page) + " of none";
    if (options.block_align && (pl.x % 4 != 0 || pl.y % 4 != 0)) return name(i) + " is not on the block grid";
    const Box b{int64_t(pl.x) - gutter, int64_t(pl.y) - gutter, int64_t(pl.x) + round_up(sizes[i].width, block) + gutter,
                int64_t(pl.y) + round_up(sizes[i].height, block) + gutter, i};
    const Page& page = packing.pages[pl.page];
    if (b.x0 < 0 || b.y0 < 0 || b.x1 > page.width || b.y1 > page.height)
      return name(i) + " at " + std::to_string(pl.x) + "," + std::to_string(pl.y) + " with its gutter leaves page " +
             std::to_string(pl.page);
    boxes[pl.page].push_back(b);
  }
  for (size_t p = 0; p < boxes.size(); ++p) {
    auto& page = boxes[p];
    if (page.empty()) return "page " + std::to_string(p) + " holds nothing";
    std::sort(page.begin(), page.end(), [](const Box& a, const Box& b) { return a.x0 < b.x0; });
    for (size_t a = 0; a < page.size(); ++a)  // sweep: only boxes starting left of a's right edge can overlap it
      for (size_t b = a + 1; b < page.size() && page[b].x0 < page[a].x1; ++b)
        if (page[b].y0 < page[a].y1 && page[a].y0 < page[b].y1)
          return name(page[a].index) + " and " + name(page[b].index) + " overlap (gutters included)";
  }
  return {};
}

double page_occupancy(std::span<const Size> sizes, const Packing& packing) {
  double area = 0;
  for (const Size& s : sizes) area += double(s.width) * s.height;
  return area / (double(packing.pages.at(0).width) * packing.pages.at(0).height);
}

}  // namespace specula::atlas::testing
