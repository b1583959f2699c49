#include "atlas/occupancy_bench.h"

#include <algorithm>
#include <chrono>

#include "atlas/maxrects.h"
#include "atlas/page_search.h"
#include "atlas/skyline.h"
#include "atlas/stb_rect_pack_peer.h"
#include "core/measurement.h"

namespace specula::atlas {

namespace {

double median_pack_ms(const SinglePagePacker& packer, std::span<const Size> sizes, const PackOptions& options,
                      uint32_t side, int runs) {
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const auto packing = packer(sizes, options, side);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (!packing) break;  // cannot happen on the side the search found; nothing to time then
  }
  return median(ms);
}

}  // namespace

std::vector<BenchPacker> bench_packers() {
  return {{"maxrects", pack_maxrects_on_page}, {"skyline", pack_skyline_on_page}, {"stb_rect_pack", pack_stb_on_page}};
}

double texture_area(std::span<const Size> sizes) {
  double area = 0.0;
  for (const Size& s : sizes) area += double(s.width) * double(s.height);
  return area;
}

SquareFit smallest_square_fit(const SinglePagePacker& packer, std::span<const Size> sizes, const PackOptions& options) {
  const TileGrid grid(options);
  grid.check(sizes);
  const uint32_t side = smallest_square_side(grid, square_side_lower_bound(grid, sizes),
                                             [&](uint32_t s) { return packer(sizes, options, s).has_value(); });
  return {side, side == 0 ? 0.0 : texture_area(sizes) / (double(side) * side)};
}

std::vector<OccupancyRow> run_occupancy_bench(const std::vector<RectSet>& sets, const BenchConfig& config,
                                              const std::function<void(const OccupancyRow&)>& progress) {
  const std::vector<BenchPacker> packers = bench_packers();
  std::vector<OccupancyRow> rows;
  for (const RectSet& set : sets)
    for (uint32_t gutter : config.gutters) {
      const PackOptions options{.max_side = config.max_side, .gutter = gutter, .block_align = config.block_align,
                                .power_of_two = config.power_of_two};
      const size_t first = rows.size();
      for (const BenchPacker& packer : packers) {
        const SquareFit fit = smallest_square_fit(packer.pack_on_page, set.sizes, options);
        OccupancyRow row{.set = set.name, .packer = packer.name, .gutter = gutter, .occupancy = fit.occupancy,
                         .page_side = fit.side};
        if (fit.side != 0) row.pack_ms = median_pack_ms(packer.pack_on_page, set.sizes, options, fit.side, config.timing_runs);
        row.load_average = load_average_1min();
        rows.push_back(row);
      }
      const double peer = rows.back().occupancy;  // the peer is the last packer
      for (size_t r = first; r < rows.size(); ++r) {
        rows[r].points_above_stb = 100.0 * (rows[r].occupancy - peer);
        if (progress) progress(rows[r]);
      }
    }
  return rows;
}

}  // namespace specula::atlas
