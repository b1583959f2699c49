#pragma once
// A projected texture (docs/projectors.md): a pose, a frustum and what to do behind the projector.
#include <glm/vec3.hpp>

#include <filesystem>
#include <string>

namespace specula::scene {

enum class ProjectionKind { Perspective, Orthographic };

// The fixes for the anti-projection, the copy of the image that a point behind the projector
// would otherwise receive.
enum class AntiProjection {
  None,     // no fix: shows the artefact
  Reject,   // drop points with q < 0 (behind the projector)
  Clamp,    // clamp q to a small positive epsilon
  Frustum,  // clip to the whole frustum (near, far and sides)
};

// The projector's own pose, in world space; it does not use the entity's Transform.
struct Projector {
  glm::vec3 position{0.0f};               // metres
  glm::vec3 direction{0.0f, 0.0f, -1.0f}; // where it points; non-zero, need not be unit length
  glm::vec3 up{0.0f, 1.0f, 0.0f};         // non-zero, not parallel to direction
  ProjectionKind projection = ProjectionKind::Perspective;
  float fov_y_degrees = 45.0f;            // Perspective: full vertical angle, in (0, 180)
  float orthographic_size = 1.0f;         // Orthographic: full height of the frustum, metres, > 0
  float aspect = 1.0f;                    // width / height, > 0
  float near = 0.1f;                      // metres, > 0
  float far = 100.0f;                     // metres, > near
  std::string texture;                    // name of an image asset of the scene
  std::filesystem::path texture_path;     // that asset's file, resolved against the scene file
  float intensity = 1.0f;                 // linear multiplier of the texture, >= 0
  AntiProjection anti_projection = AntiProjection::Reject;
  float soft_edge = 0.0f;                 // fade width at the frustum border, as a fraction of
                                          // the half extent, in [0, 1]

  friend bool operator==(const Projector&, const Projector&) = default;
};

}  // namespace specula::scene
