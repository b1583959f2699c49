#include "raytrace/bake_probe.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <span>
#include <stdexcept>

#include "envmap/map_directions.h"
#include "raytrace/parallel.h"
#include "raytrace/progress.h"
#include "raytrace/ray_lanes.h"
#include "raytrace/rgb_pixel.h"
#include "raytrace/sample_hash.h"
#include "raytrace/texel_tiles.h"

namespace specula::raytrace {
namespace {

// Rows per parallel task: a 128-wide row of shaded texels is ~5-50 us of work, so TBB's own
// splitting (auto_partitioner) balances without overhead; building the rays is cheaper per row
// and gets bigger tasks.
constexpr int kBuildRowGrain = 8;

}  // namespace

BakeRays::BakeRays(const Tracer& tracer, const BakeOptions& options, Sky sky)
    : mapping_(options.mapping),
      size_(options.size),
      spp_(std::max(options.spp, 1u)),
      world_from_map_(options.world_from_map),
      rotated_(options.world_from_map != glm::mat3(1.0f)),
      environment_(&tracer.environment()) {
  const envmap::LayerExtent extent = envmap::layer_extent(mapping_, size_);
  layers_ = envmap::layer_count(mapping_);
  width_ = extent.width;
  height_ = extent.height;
  const size_t texels = size_t(layers_) * size_t(height_) * size_t(width_);
  centres_.resize(texels);
  centre_x_.resize(texels);
  centre_y_.resize(texels);
  centre_z_.resize(texels);
  const bool cache_sky = spp_ == 1 && sky == Sky::Cached;
  if (cache_sky) sky_.resize(texels);
  run_on_threads(options.threads, [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, layers_ * height_, kBuildRowGrain), [&](const tbb::blocked_range<int>& rows) {
      for (int row = rows.begin(); row < rows.end(); ++row) {
        const int layer = row / height_, y = row % height_;
        for (int x = 0; x < width_; ++x) {
          const size_t i = size_t(row) * size_t(width_) + size_t(x);
          centres_[i] = direction(layer, (x + 0.5) / width_, (y + 0.5) / height_);
          centre_x_[i] = centres_[i].x, centre_y_[i] = centres_[i].y, centre_z_[i] = centres_[i].z;
          if (cache_sky) sky_[i] = (*environment_)(centres_[i]);
        }
      }
    });
  });
}

glm::vec3 BakeRays::direction(int layer, double u, double v) const {
  const glm::vec3 d = envmap::inverse<float>(mapping_, layer, glm::vec2(float(u), float(v)));
  return rotated_ ? world_from_map_ * d : d;
}

bool BakeRays::fits(const Tracer& tracer, const BakeOptions& options) const {
  return options.mapping == mapping_ && options.size == size_ && std::max(options.spp, 1u) == spp_ &&
         options.world_from_map == world_from_map_ && (sky_.empty() || &tracer.environment() == environment_);
}

glm::mat3 map_frame(const frame::FrameData& frame, envmap::Mapping mapping) {
  // The view's rotation takes world to eye; its transpose (a rotation's inverse) takes eye to world.
  return mapping == envmap::Mapping::Hemispherical ? glm::transpose(glm::mat3(frame.camera.view)) : glm::mat3(1.0f);
}

ProbePlacement placement_of(const frame::FrameData& frame, size_t index) {
  const frame::ProbeData& probe = frame.probes.at(index);
  return {.centre = probe.position, .near = probe.probe.near, .far = probe.probe.far, .probe = int(index)};
}

envmap::EnvMap bake_probe(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options) {
  return bake_probe(tracer, placement, options, BakeRays(tracer, options, BakeRays::Sky::OnEscape));
}

envmap::EnvMap bake_probe(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options,
                          const BakeRays& rays) {
  envmap::EnvMap map;
  bake_probe_into(tracer, placement, options, rays, map);
  return map;
}

void bake_probe_into(const Tracer& full_tracer, const ProbePlacement& placement, const BakeOptions& options,
                     const BakeRays& rays, envmap::EnvMap& map) {
  if (!rays.fits(full_tracer, options))
    throw std::invalid_argument("bake_probe: the BakeRays were built for another mapping, size, spp, rotation or environment");
  const Tracer tracer = full_tracer.seen_by_probe(placement.probe);
  if (map.mapping != options.mapping || int(map.layers.size()) != rays.layers() || map.width() != rays.width() ||
      map.height() != rays.height() || map.channels() != 3)
    map = envmap::make_envmap(options.mapping, options.size, 3);
  map.world_to_map = glm::transpose(options.world_from_map);  // the map says which way it faces
  const int layers = rays.layers(), w = rays.width(), h = rays.height();
  const uint32_t strata = std::max(options.spp, 1u);
  const glm::vec3 origin = placement.centre;
  Progress progress(options.label, uint64_t(layers) * uint64_t(h), options.progress);
  const TexelBands bands(layers, w, h);
  run_on_threads(options.threads, [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, bands.count()), [&](const tbb::blocked_range<int>& range) {
      TriangleCache cache;  // neighbouring texels mostly hit the triangle the last one hit
      // One packet for the task's tiles, its origins set once: every ray of the bake starts at
      // the probe, and each tile sets the rest (directions, footprints, hits, samples).
      PacketRays packet;
      packet.rays_are_bases = true;
      packet.footprints.base.set_origins(origin);
      packet.footprints.right.set_origins(origin);
      packet.footprints.below.set_origins(origin);
      packet.has_sky = !rays.sky().empty();
      packet.t_near = placement.near;
      packet.t_far = placement.far;
      for (int band = range.begin(); band < range.end(); ++band) {
        const TexelTile rows = bands.rows(band);
        const int layer = rows.layer;
        if (strata > 1) {
          for (int y = rows.y0; y < rows.y1; ++y) {
            float* out = map.layers[size_t(layer)].at(0, y);
            for (int x = 0; x < w; ++x) {
              const RayFootprint footprint = rays.footprint(origin, layer, x, y);
              glm::vec3 sum(0.0f);
              for (uint32_t j = 0; j < strata; ++j)
                for (uint32_t i = 0; i < strata; ++i) {
                  const uint64_t texel = (uint64_t(layer) * uint64_t(h) + uint64_t(y)) * uint64_t(w) + uint64_t(x);
                  const Uniform2 jitter = sample_uniform2(uint32_t(layer), uint64_t(y) * uint64_t(w) + uint64_t(x), j * strata + i);
                  const double u = (x + (i + jitter.x) / strata) / w, v = (y + (j + jitter.y) / strata) / h;
                  sum += tracer.radiance({origin, rays.direction(layer, u, v)}, placement.near, placement.far, footprint, 0,
                                         &cache, {.item = texel, .sample = j * strata + i});
                }
              store_rgb(out + 3 * x, sum / float(strata * strata));
            }
          }
        } else {
          // One ray per texel, a tile per packet.
          bands.for_each_tile(band, [&](const TexelTile& tile) {
            FootprintLanes& footprints = packet.footprints;
            const size_t count = rays.tile_footprints(tile, footprints);
            if (count < kCoherentRays) footprints.repeat_first_lane_from(count);  // a partial tile
            size_t n = 0;
            for (int y = tile.y0; y < tile.y1; ++y) {
              const size_t row = tile.index(0, y, w, h);
              // The tiles ahead's texels, to be written: a bake writes its map from memory.
              if (tile.x0 + 16 < w) __builtin_prefetch(map.layers[size_t(layer)].at(tile.x0 + 16, y), 1);
              for (int x = tile.x0; x < tile.x1; ++x, ++n) {
                packet.samples.emplace(n, {.item = row + size_t(x)});
                // The cached sky's address, not its value: only lanes that escape read it.
                if (packet.has_sky) packet.sky[n] = rays.sky().data() + row + size_t(x);
              }
            }
            packet.count = count;
            footprints.valid = lanes_below(count);
            tracer.scene().intersect_coherent(footprints.base, count, placement.near, placement.far, tracer.ray_mask(),
                                              packet.first);
            if (options.shade_packets && packet.has_sky && (packet.first.hit & lanes_below(count)) == 0) {
              // Every ray escapes at once (radiance_packet's answer, without the call): each row of
              // the cached sky is copied whole, a packet of sky costing the bake little more than
              // its traversal. The map's texels are 3 floats, as the sky's glm::vec3.
              static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
              for (int y = tile.y0; y < tile.y1; ++y)
                std::memcpy(map.layers[size_t(layer)].at(tile.x0, y), rays.sky().data() + tile.index(tile.x0, y, w, h),
                            sizeof(glm::vec3) * size_t(tile.x1 - tile.x0));
              return;
            }
            // The sky of the lanes that escape, read once the surfaces are shaded: fetched meanwhile.
            if (packet.has_sky)
              for (const size_t i : each_lane(~packet.first.hit & lanes_below(count))) __builtin_prefetch(packet.sky[i]);
            glm::vec3 values[kCoherentRays];
            if (options.shade_packets) {
              tracer.radiance_packet(packet, 0, cache, values);
            } else {
              for (n = 0; n < count; ++n) {
                const RayFootprint footprint = footprints.at(n);
                const std::optional<Hit> hit = packet.first.at(n);
                values[n] = packet.has_sky ? tracer.radiance_after(footprint.base, placement.near, placement.far, footprint,
                                                                   hit, *packet.sky[n], cache, packet.samples[n])
                                           : tracer.radiance_after(footprint.base, placement.near, placement.far, footprint,
                                                                   hit, cache, packet.samples[n]);
              }
            }
            n = 0;
            for (int y = tile.y0; y < tile.y1; ++y) {
              float* out = map.layers[size_t(layer)].at(0, y);
              for (int x = tile.x0; x < tile.x1; ++x, ++n) store_rgb(out + 3 * x, values[n]);
            }
          });
        }
        progress.advance(uint64_t(rows.y1 - rows.y0));
      }
    });
  });
  progress.finish();
}

}  // namespace specula::raytrace
