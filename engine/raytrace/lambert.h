#pragma once
// The shading model of frame/shading_model.h evaluated at one surface point, for the CPU:
//   radiance = emissive + base * ambient * occlusion + sum over lights of E_light * brdf_response(n, v, l)
// (ambient: the scene's settings.ambient, FrameData::ambient; brdf_response: glTF's appendix-B
// metallic-roughness BRDF times pi * max(n.l, 0))
// with E_light as that header defines it (directional lux; point and spot candela / d^2 with the
// glTF range window; spot smoothstep between the cone cosines). No shadows: the model has none.
#include <glm/glm.hpp>

#include <span>
#include <vector>

#include "frame/frame_data.h"

namespace specula::raytrace {

struct SurfaceSample {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit, on the side the viewer is
  glm::vec3 to_viewer{0.0f, 0.0f, 1.0f};  // unit, from the point towards the eye
  glm::vec3 base_color{1.0f};          // linear
  float metallic = 0.0f, roughness = 1.0f;
  float occlusion = 1.0f;              // of the ambient term (glTF: indirect light only)
  glm::vec3 emissive{0.0f};            // linear radiance
};

// A point light closer than this (metres) is evaluated at this distance, so that a light on a
// surface gives a large finite value instead of infinity.
inline constexpr float kMinLightDistance = 1e-4f;

// A light with what every shaded point would otherwise derive again (intensity x colour, the
// cone's cosines) worked out once.
struct ShadingLight {
  scene::LightType type = scene::LightType::Point;
  glm::vec3 radiant{0.0f};                 // intensity * colour
  glm::vec3 position{0.0f};                // point, spot
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit, where the light travels (directional, spot)
  float range = 0.0f;                      // 0: unlimited
  float inverse_range = 0.0f;              // 1 / range (0 for unlimited): a multiply per point, not a divide
  float cos_outer = 0.0f, cos_inner = 1.0f;
};

ShadingLight shading_light(const frame::LightData& light);
std::vector<ShadingLight> shading_lights(std::span<const frame::LightData> lights);

// E_light * brdf_response(n, v, l) of one light.
glm::vec3 light_contribution(const ShadingLight& light, const SurfaceSample& surface);

glm::vec3 shade_surface(const SurfaceSample& surface, std::span<const ShadingLight> lights, const glm::vec3& scene_ambient);

}  // namespace specula::raytrace
