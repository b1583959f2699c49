#pragma once
// A probe baked by ray tracing: for every texel of any mapping, the radiance arriving at the
// probe centre from the texel's directions, traced directly (no cube in between, so the result
// carries no resampling error of its own).
//   S = 1: one ray along the texel centre's direction, envmap::inverse(mapping, layer, centre uv).
//   S > 1: S x S rays, one per stratum of the texel's uv square with a hashed jitter inside it,
//          averaged: the mean over the texel's footprint (per uv area; the solid-angle weighting
//          inside one texel is left out, an O(1/N^2) difference).
// Rays run from probe.near to probe.far; beyond far the environment shows, as past a far plane.
// Directions: d_map = envmap::inverse(mapping, layer, uv), world ray = world_from_map * d_map
// (identity by default: the map frame is the world frame; hemispherical probes live in the
// camera's eye space, so their bake passes the camera's world-from-eye rotation).
// A probe does not see the surfaces that read it: draw items with DrawItem::probe == the baked
// probe are left out (Tracer::seen_by_probe); the rasterizer's probe pass is to share the rule.
#include <glm/glm.hpp>

#include <cstring>
#include <vector>

#include "envmap/env_map.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/ray_footprint.h"
#include "raytrace/ray_lanes.h"
#include "raytrace/texel_tiles.h"

namespace specula::raytrace {

struct BakeOptions {
  envmap::Mapping mapping = envmap::Mapping::Cube;
  int size = 128;         // N of envmap::layer_extent
  uint32_t spp = 1;       // S: S x S rays per texel
  int threads = 0;        // 0: all hardware threads
  bool progress = false;  // "bake NAME: N%" lines on stderr
  std::string label = "bake";
  glm::mat3 world_from_map{1.0f};  // rotation from the map frame to the world
  // S = 1: each tile's hits shaded as one packet (Tracer::radiance_packet). false: ray by ray
  // (Tracer::radiance_after per texel), which gives the same bytes, slower: the reference the
  // packet path is tested and measured against.
  bool shade_packets = true;
};

struct ProbePlacement {
  glm::vec3 centre{0.0f};
  float near = 0.05f;
  float far = 100.0f;
  int probe = -1;  // index into FrameData::probes of the probe baked (its readers are left out); -1: none
};

// What a bake traces before it meets any geometry: the world direction of every texel centre and,
// for S = 1 with `Sky::Cached`, the environment along it. It depends on the mapping, size, spp,
// world_from_map and the tracer's environment, not on the probe's position or the geometry, so a
// probe rebaked every frame, or probes sharing mapping and size, build it once (24 bytes per
// texel, 36 with the sky: the directions are kept twice, once by component for the packets). The sky is looked up for every texel, hit or not, so it pays only when
// it is reused: a single bake looks it up where a ray escapes instead (Sky::OnEscape).
class BakeRays {
 public:
  enum class Sky { Cached, OnEscape };
  // Built in parallel on options.threads.
  BakeRays(const Tracer& tracer, const BakeOptions& options, Sky sky = Sky::Cached);

  // Whether a bake with `options` by `tracer` may use these rays.
  bool fits(const Tracer& tracer, const BakeOptions& options) const;

  int layers() const { return layers_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Texel (x, y) of `layer`: index (layer * height + y) * width + x.
  const std::vector<glm::vec3>& centres() const { return centres_; }
  const std::vector<glm::vec3>& sky() const { return sky_; }  // empty for S > 1 or Sky::OnEscape
  // World direction of map uv (u, v) in `layer` (what centres() holds at texel centres).
  glm::vec3 direction(int layer, double u, double v) const;
  // The footprint of texel (x, y) of `layer` seen from `origin`: its centre ray and those of its
  // right and lower neighbours' centres (left and upper on the last column and row: only the length
  // of the difference matters to the LOD; half a texel past the edge for a map one texel wide).
  RayFootprint footprint(const glm::vec3& origin, int layer, int x, int y) const;  // inline below: per texel
  // The centre directions of `tile`'s texels into the lanes of `out` in row order (a packet), the
  // origins left as they are: a probe's rays share one, set once per packet. Returns the tile's
  // texel count.
  size_t tile_rays(const TexelTile& tile, RayLanes& out) const;
  // The same for their footprints: each texel's centre direction and its neighbours'.
  size_t tile_footprints(const TexelTile& tile, FootprintLanes& out) const;

 private:
  // The centre directions of texel (x, y) and of its footprint's neighbours.
  void footprint_directions(int layer, int x, int y, glm::vec3& base, glm::vec3& right, glm::vec3& below) const;

  envmap::Mapping mapping_;
  int size_ = 0, layers_ = 0, width_ = 0, height_ = 0;
  uint32_t spp_ = 1;
  glm::mat3 world_from_map_{1.0f};
  bool rotated_ = false;
  const EnvironmentRadiance* environment_ = nullptr;
  std::vector<glm::vec3> centres_;
  // centres_ by component: a tile's rows go into a packet's lanes as whole vectors, not one
  // float at a time.
  std::vector<float> centre_x_, centre_y_, centre_z_;
  std::vector<glm::vec3> sky_;
};

inline void BakeRays::footprint_directions(int layer, int x, int y, glm::vec3& base, glm::vec3& right, glm::vec3& below) const {
  const int w = width_, h = height_;
  const glm::vec3* centre = centres_.data() + (size_t(layer) * size_t(h) + size_t(y)) * size_t(w);
  base = centre[x];
  right = w > 1 ? centre[x + 1 < w ? x + 1 : x - 1] : direction(layer, (x - 0.5) / w, (y + 0.5) / h);
  below = h > 1 ? centre[x + (y + 1 < h ? w : -w)] : direction(layer, (x + 0.5) / w, (y - 0.5) / h);
}

namespace bake_rays_detail {

// Floats [first, first + count) of `from` into lanes [lane, lane + count) of `to`; count is at most
// kTileColumns, and a whole tile row is one fixed-size copy.
inline void copy_lanes(const float* from, size_t first, size_t count, float* to, size_t lane) {
  if (count == size_t(kTileColumns))
    std::memcpy(to + lane, from + first, sizeof(float) * size_t(kTileColumns));
  else
    for (size_t i = 0; i < count; ++i) to[lane + i] = from[first + i];
}

}  // namespace bake_rays_detail

inline size_t BakeRays::tile_rays(const TexelTile& tile, RayLanes& out) const {
  const size_t columns = size_t(tile.x1 - tile.x0);
  size_t lane = 0;
  for (int y = tile.y0; y < tile.y1; ++y, lane += columns) {
    const size_t first = tile.index(tile.x0, y, width_, height_);
    bake_rays_detail::copy_lanes(centre_x_.data(), first, columns, out.dx, lane);
    bake_rays_detail::copy_lanes(centre_y_.data(), first, columns, out.dy, lane);
    bake_rays_detail::copy_lanes(centre_z_.data(), first, columns, out.dz, lane);
  }
  return lane;
}

inline size_t BakeRays::tile_footprints(const TexelTile& tile, FootprintLanes& out) const {
  using bake_rays_detail::copy_lanes;
  const int w = width_, h = height_;
  const size_t n = tile_rays(tile, out.base);
  if (w < 2 || h < 2) {  // a map one texel wide or high: neighbours half a texel past the edge
    glm::vec3 base, right, below;
    size_t lane = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x, ++lane) {
        footprint_directions(tile.layer, x, y, base, right, below);
        out.right.set_direction(lane, right);
        out.below.set_direction(lane, below);
      }
    return n;
  }
  // footprint_directions a row at a time: the right neighbours are the row shifted by one (the
  // last column's is its left neighbour), the lower ones the next row (the last row's the one above).
  const size_t columns = size_t(tile.x1 - tile.x0);
  const bool last_column = tile.x1 == w;
  constexpr size_t kAhead = 64 / sizeof(float);  // one cache line of a row
  const float* component[3] = {centre_x_.data(), centre_y_.data(), centre_z_.data()};
  float* right[3] = {out.right.dx, out.right.dy, out.right.dz};
  float* below[3] = {out.below.dx, out.below.dy, out.below.dz};
  size_t lane = 0;
  for (int y = tile.y0; y < tile.y1; ++y, lane += columns) {
    const size_t first = tile.index(tile.x0, y, w, h);
    const size_t first_below = y + 1 < h ? first + size_t(w) : first - size_t(w);
    for (size_t c = 0; c < 3; ++c) {
      // The row below, a cache line ahead: below the band's last row it is the next band's first,
      // which nothing has read yet, and each of its misses stalled the packet.
      if (first_below + kAhead < centre_x_.size()) __builtin_prefetch(component[c] + first_below + kAhead);
      copy_lanes(component[c], first + 1, last_column ? columns - 1 : columns, right[c], lane);
      if (last_column) right[c][lane + columns - 1] = component[c][first + columns - 2];
      copy_lanes(component[c], first_below, columns, below[c], lane);
    }
  }
  return n;
}

inline RayFootprint BakeRays::footprint(const glm::vec3& origin, int layer, int x, int y) const {
  RayFootprint out;
  footprint_directions(layer, x, y, out.base.direction, out.dx.direction, out.dy.direction);
  out.base.origin = out.dx.origin = out.dy.origin = origin;
  out.valid = true;
  return out;
}

// Linear RGB radiance, 3 channels per layer.
envmap::EnvMap bake_probe(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options);
// With rays built earlier (throws std::invalid_argument when they do not fit the options).
envmap::EnvMap bake_probe(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                          const BakeRays& rays);
// Into an existing map (remade only when its mapping, size or channels differ): a probe rebaked
// every frame writes over last frame's texels instead of faulting in fresh pages each time.
void bake_probe_into(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                     const BakeRays& rays, envmap::EnvMap& map);

// The world_from_map of a bake of `mapping` in `frame`: the camera's world-from-eye rotation for
// hemispherical maps, which are eye-space maps (envmap::eye_direction), identity for the others.
glm::mat3 map_frame(const frame::FrameData& frame, envmap::Mapping mapping);

// The probe at `index` of frame.probes, with that index (so that its readers are left out).
ProbePlacement placement_of(const frame::FrameData& frame, size_t index);

}  // namespace specula::raytrace
