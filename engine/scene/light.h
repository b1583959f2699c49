#pragma once
// A punctual light (directional, point or spot) with the units of KHR_lights_punctual. Shading is
// Lambert diffuse plus the scene's ambient term; no shadows yet.
#include <glm/vec3.hpp>

#include <optional>

namespace specula::scene {

enum class LightType { Directional, Point, Spot };

// Directional and spot lights shine down the entity's local -Z; point and spot lights sit at the
// entity's origin.
struct Light {
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};              // linear RGB, each channel >= 0
  float intensity = 1.0f;             // >= 0; lux (lm/m²) for directional, candela for point/spot
  std::optional<float> range;         // metres, > 0; nullopt: infinite (inverse-square only)
  float inner_cone_degrees = 0.0f;    // spot only: full intensity inside this half-angle
  float outer_cone_degrees = 45.0f;   // spot only: zero outside; inner < outer <= 90

  friend bool operator==(const Light&, const Light&) = default;
};

}  // namespace specula::scene
