#pragma once
// Per-instance changes to the glTF materials of a MeshInstance, including making it a mirror
// that reads a reflection probe.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>

#include "ecs/entity.h"

namespace specula::scene {

// A reflective surface: the shaded colour is mixed with the reflection by `reflectivity`.
struct Reflective {
  float reflectivity = 1.0f;            // in [0, 1]: 0 is the plain material, 1 a perfect mirror
  ecs::Entity probe = ecs::kNullEntity; // an entity with an EnvironmentProbe; null: the scene's
                                        // distant Environment
  bool box_parallax = false;            // correct lookups with the probe's parallax box (the probe
                                        // must have one)

  friend bool operator==(const Reflective&, const Reflective&) = default;
};

// Every field that is set replaces the corresponding factor of all materials of the instance.
struct MaterialOverride {
  std::optional<glm::vec4> base_color;  // linear RGBA factor, each in [0, 1]
  std::optional<float> metallic;        // in [0, 1]
  std::optional<float> roughness;       // in [0, 1]
  std::optional<glm::vec3> emissive;    // linear RGB factor, each >= 0
  std::optional<Reflective> reflective;

  friend bool operator==(const MaterialOverride&, const MaterialOverride&) = default;
};

}  // namespace specula::scene
