#pragma once
// An environment probe (docs/probes.md): a reflection map rendered from the entity's position,
// with an update policy and optional parallax and influence boxes. Parsed and validated here;
// the forward renderer updates them (render/probe_passes.cpp, docs/probes.md).
#include <glm/vec3.hpp>

#include <optional>

#include "envmap/mapping.h"

namespace specula::scene {

// An axis-aligned box in world space (metres); min < max on every axis.
struct Box {
  glm::vec3 min{-1.0f};
  glm::vec3 max{1.0f};

  friend bool operator==(const Box&, const Box&) = default;
};

enum class ProbeUpdate {
  EveryFrame,  // all faces every frame
  Once,        // rendered on the first frame, then kept
  TimeSliced,  // faces_per_frame faces each frame, round robin
  OnChange,    // only when something the probe can see has changed (ECS change ticks)
};

struct ProbeUpdatePolicy {
  ProbeUpdate kind = ProbeUpdate::Once;
  int faces_per_frame = 1;  // TimeSliced only, 1..6 (a cube has six faces); 1 otherwise

  friend bool operator==(const ProbeUpdatePolicy&, const ProbeUpdatePolicy&) = default;
};

// Positioned by the entity's Transform (its origin; rotation and scale do not apply).
struct EnvironmentProbe {
  envmap::Mapping mapping = envmap::Mapping::Cube;
  int size = 256;                    // texels: the layer size N of envmap::layer_extent
  float near = 0.05f;                // metres, > 0
  float far = 100.0f;                // metres, > near
  ProbeUpdatePolicy update;
  std::optional<Box> parallax_box;   // the walls that box-parallax correction intersects
  std::optional<Box> influence_box;  // where surfaces use this probe (kept; not used yet: mirrors
                                     // name their probe)

  friend bool operator==(const EnvironmentProbe&, const EnvironmentProbe&) = default;
};

}  // namespace specula::scene
