#pragma once
// How a bake walks a map's texels as packets: bands of kTileRows rows of one layer, cut into tiles of
// kTileRows x kTileColumns texels (the last ones of a row or layer partial), each tile traced as one
// TraceScene::intersect_coherent packet. Square tiles keep a packet's rays close together in every
// direction, so they stay together down the BVH: measured on cornell-mirror's 6 x 128^2 cube
// (`specula bench-trace`), 56 Mrays/s in 4 x 4 tiles, 51 in rows of 16, 11.6 one ray at a time.
// `bench-trace` traces its raw packets with the same tiles.
#include <algorithm>
#include <span>

#include "raytrace/trace_scene.h"

namespace specula::raytrace {

inline constexpr int kTileRows = 4;
inline constexpr int kTileColumns = int(kCoherentRays) / kTileRows;

struct TexelTile {
  int layer = 0;
  int x0 = 0, x1 = 0;  // columns [x0, x1)
  int y0 = 0, y1 = 0;  // rows [y0, y1)
  // Index of texel (x, y) of this layer in layer-major order: (layer * height + y) * width + x.
  size_t index(int x, int y, int width, int height) const {
    return (size_t(layer) * size_t(height) + size_t(y)) * size_t(width) + size_t(x);
  }
};

class TexelBands {
 public:
  TexelBands(int layers, int width, int height)
      : width_(width), height_(height), per_layer_((height + kTileRows - 1) / kTileRows), count_(layers * per_layer_) {}

  int count() const { return count_; }  // bands over all layers: the parallel loop's range
  // The rows of band `band`, as a tile spanning the whole width.
  TexelTile rows(int band) const {
    const int y0 = (band % per_layer_) * kTileRows;
    return {.layer = band / per_layer_, .x0 = 0, .x1 = width_, .y0 = y0, .y1 = std::min(y0 + kTileRows, height_)};
  }
  // Calls f(tile) for the tiles of band `band`, left to right.
  template <typename F>
  void for_each_tile(int band, F&& f) const {
    TexelTile tile = rows(band);
    for (int x0 = 0; x0 < width_; x0 += kTileColumns) {
      tile.x0 = x0;
      tile.x1 = std::min(x0 + kTileColumns, width_);
      f(tile);
    }
  }

 private:
  int width_, height_, per_layer_, count_;
};

}  // namespace specula::raytrace
