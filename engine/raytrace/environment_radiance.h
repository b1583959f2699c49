#pragma once
// What a ray that leaves the scene sees: the frame's environment image in its mapping (envmap
// sample: bilinear with the mapping's addressing, like the rasterizer's sampler), rotated
// world-from-map and scaled by its intensity; black when the frame has no environment.
//
// Returns exactly envmap::sample's value (tested), faster: each layer is copied once into a flat
// RGB float array with a one-texel border that holds the texel each out-of-layer bilinear tap
// reads (wrap, mirror, the neighbouring cube face: envmap's addressing), so a lookup is the
// mapping's forward formula and four unconditional reads.
#include <glm/glm.hpp>

#include <optional>
#include <vector>

#include "envmap/env_map.h"
#include "frame/frame_data.h"

namespace specula::raytrace {

class EnvironmentRadiance {
 public:
  EnvironmentRadiance() = default;  // black
  // Loads the image (InputError naming it when it cannot be read).
  explicit EnvironmentRadiance(const std::optional<frame::EnvironmentData>& environment);
  // An environment already in memory: world_to_map is taken from the map.
  EnvironmentRadiance(envmap::EnvMap map, float intensity);

  glm::vec3 operator()(const glm::vec3& world_direction) const;
  bool present() const { return map_.has_value(); }

 private:
  void pad_layers();

  std::optional<envmap::EnvMap> map_;
  float intensity_ = 1.0f;
  std::vector<std::vector<float>> padded_;  // per layer (width + 2) x (height + 2) RGB, border included
};

}  // namespace specula::raytrace
