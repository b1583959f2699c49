#pragma once
// What `specula bench-atlas` measures: for each rectangle set, gutter and packer, the smallest
// square page that holds the whole set (page_search.h), the occupancy that gives (texture texels,
// gutters not counted, over the page's texels) and the time of one packing on that page. Our
// packers and stb_rect_pack run on the same tiles in the same run.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "atlas/pack_types.h"
#include "atlas/seeded_sets.h"

namespace specula::atlas {

using SinglePagePacker = std::function<std::optional<Packing>(std::span<const Size>, const PackOptions&, uint32_t side)>;

struct BenchPacker {
  std::string name;  // "maxrects", "skyline", "stb_rect_pack"
  SinglePagePacker pack_on_page;
};

// Ours first, the peer last.
std::vector<BenchPacker> bench_packers();

struct SquareFit {
  uint32_t side = 0;       // 0 when not even options.max_side holds the set
  double occupancy = 0.0;  // texture texels / side^2
};

// Texels of the textures themselves (no gutters, no rounding to blocks).
double texture_area(std::span<const Size> sizes);

SquareFit smallest_square_fit(const SinglePagePacker& packer, std::span<const Size> sizes, const PackOptions& options);

struct OccupancyRow {
  std::string set, packer;
  uint32_t gutter = 0;
  double occupancy = 0.0;
  uint32_t page_side = 0;
  double pack_ms = 0.0;             // one packing on page_side, the median of BenchConfig::timing_runs
  double points_above_stb = 0.0;    // 100 x (occupancy - stb_rect_pack's occupancy), same set and gutter
  double load_average = 0.0;        // 1-minute load average when the row was measured
};

struct BenchConfig {
  std::vector<uint32_t> gutters = {0, 4};
  bool block_align = false;
  bool power_of_two = false;
  uint32_t max_side = 16384;
  int timing_runs = 5;
};

// Rows set by set, gutter by gutter, packer by packer; `progress` hears each row as it is done.
std::vector<OccupancyRow> run_occupancy_bench(const std::vector<RectSet>& sets, const BenchConfig& config,
                                              const std::function<void(const OccupancyRow&)>& progress = {});

}  // namespace specula::atlas
