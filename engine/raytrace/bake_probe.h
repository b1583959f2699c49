#pragma once
// A probe baked by ray tracing: for every texel of any mapping, the radiance arriving at the
// probe centre from the texel's directions, traced directly (no cube in between, so the result
// carries no resampling error of its own).
//   S = 1: one ray along the texel centre's direction, envmap::inverse(mapping, layer, centre uv).
//   S > 1: S x S rays, one per stratum of the texel's uv square with a hashed jitter inside it,
//          averaged: the mean over the texel's footprint (per uv area; the solid-angle weighting
//          inside one texel is left out, an O(1/N^2) difference).
// Rays run from probe.near to probe.far; beyond far the environment shows, as past a far plane.
// The map frame is the world frame (world_to_map = identity) for every mapping.
#include <glm/glm.hpp>

#include "envmap/env_map.h"
#include "raytrace/frame_tracer.h"

namespace specula::raytrace {

struct BakeOptions {
  envmap::Mapping mapping = envmap::Mapping::Cube;
  int size = 128;         // N of envmap::layer_extent
  uint32_t spp = 1;       // S: S x S rays per texel
  int threads = 0;        // 0: all hardware threads
  bool progress = false;  // "bake NAME: N%" lines on stderr
  std::string label = "bake";
};

struct ProbePlacement {
  glm::vec3 centre{0.0f};
  float near = 0.05f;
  float far = 100.0f;
};

// Linear RGB radiance, 3 channels per layer.
envmap::EnvMap bake_probe(const Tracer& tracer, const ProbePlacement& placement, const BakeOptions& options);

ProbePlacement placement_of(const render::ProbeData& probe);

}  // namespace specula::raytrace
