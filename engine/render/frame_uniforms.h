#pragma once
// The std140 uniform blocks of the forward renderer, the C++ mirror of shaders/forward/frame.glsl
// (bind group 0) and the Material block of shaders/forward/lit.frag (bind group 1).
#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>

#include "render/frame_data.h"

namespace specula::render {

// A fixed-size array keeps the frame block one uniform buffer; the bundled scenes use two or
// three lights, and more than 16 unshadowed Lambert lights would need clustering anyway.
inline constexpr uint32_t kMaxLights = 16;

struct LightUniform {
  glm::vec4 position_type{0.0f};    // xyz position; w: 0 directional, 1 point, 2 spot
  glm::vec4 direction_range{0.0f};  // xyz unit travel direction; w range (0: infinite)
  glm::vec4 radiance{0.0f};         // rgb colour * intensity
  glm::vec4 cone{0.0f};             // x cos(outer), y cos(inner)
};

struct FrameUniforms {
  glm::mat4 view_proj{1.0f};
  glm::mat4 inverse_view_proj{1.0f};
  glm::mat4 map_from_world{1.0f};
  glm::vec4 camera_position{0.0f};
  glm::vec4 ambient{0.0f};
  glm::vec4 environment{0.0f};  // x intensity, y present, z mapping
  glm::ivec4 light_count{0};
  std::array<LightUniform, kMaxLights> lights{};
};
static_assert(sizeof(LightUniform) == 64 && sizeof(FrameUniforms) == 3 * 64 + 4 * 16 + kMaxLights * 64,
              "std140 layout: vec4 and mat4 members only, no padding");

struct MaterialUniforms {
  glm::vec4 base_color{1.0f};
  glm::vec4 emissive_reflectivity{0.0f};
  glm::vec4 uv_transform_s{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec4 uv_transform_t{0.0f, 1.0f, 0.0f, 0.0f};
  glm::vec4 flags{0.0f, 0.0f, -1.0f, 0.0f};  // x has texture, y double-sided, z mask cutoff (< 0: none)
};

// Throws InputError (naming `where`) when the frame has more than kMaxLights lights.
FrameUniforms pack_frame_uniforms(const FrameData& frame, const std::string& where);
MaterialUniforms pack_material_uniforms(const scene::Material& material, const std::optional<scene::Reflective>& reflective,
                                        bool has_texture);

}  // namespace specula::render
