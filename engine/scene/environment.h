#pragma once
// The distant environment: an image at infinity in one of the env-map mappings (engine/envmap).
#include <glm/gtc/quaternion.hpp>

#include <filesystem>
#include <string>

#include "envmap/mapping.h"

namespace specula::scene {

// At most one entity of a scene has an Environment.
struct Environment {
  std::string image;                          // name of an image asset of the scene
  std::filesystem::path image_path;           // that asset's file, resolved against the scene file
  envmap::Mapping mapping = envmap::Mapping::Equirect;
  float intensity = 1.0f;                     // linear multiplier of the image's radiance, >= 0
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // world-from-map rotation, unit quaternion

  friend bool operator==(const Environment&, const Environment&) = default;
};

}  // namespace specula::scene
