#pragma once
// glTF metallic-roughness materials, samplers and textures as plain data. Factors use the glTF
// defaults so a default-constructed Material is the glTF default material.
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <string>

namespace specula::scene {

inline constexpr int kNoTexture = -1;

// KHR_texture_transform: uv' = translation(offset) * rotation(rotation) * scale(scale) * uv.
struct TextureTransform {
  glm::vec2 offset{0.0f, 0.0f};
  float rotation = 0.0f;  // radians, counter-clockwise in uv space
  glm::vec2 scale{1.0f, 1.0f};
  int tex_coord_override = -1;  // the extension's texCoord, or -1 when it does not override

  // The 3x3 matrix the extension defines (column-major, applied to (u, v, 1)).
  glm::mat3 matrix() const;
  bool is_identity() const { return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f); }
};

struct TextureRef {
  int texture = kNoTexture;  // index into ImportedScene::textures
  int tex_coord = 0;         // which uv set (0 or 1), after any KHR_texture_transform override
  TextureTransform transform;

  bool present() const { return texture != kNoTexture; }
};

enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};  // linear RGBA
  TextureRef base_color_texture;      // sRGB-encoded RGBA
  float metallic_factor = 1.0f;
  float roughness_factor = 1.0f;
  TextureRef metallic_roughness_texture;  // linear: roughness in G, metallic in B
  TextureRef normal_texture;
  float normal_scale = 1.0f;
  TextureRef occlusion_texture;     // linear: occlusion in R; it darkens the ambient term only
  float occlusion_strength = 1.0f;  // occlusion = 1 + strength * (R - 1)
  glm::vec3 emissive_factor{0.0f};  // linear RGB, already multiplied by emissive_strength
  float emissive_strength = 1.0f;   // KHR_materials_emissive_strength (kept for reference)
  TextureRef emissive_texture;      // sRGB-encoded RGB
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;  // used only with AlphaMode::Mask
  bool double_sided = false;
};

// Wrap and filter values of a glTF sampler, with the glTF defaults for absent fields (glTF leaves
// filters to the implementation; we pick linear with linear mips, the common choice).
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter { Nearest, Linear };

struct Sampler {
  Wrap wrap_u = Wrap::Repeat;
  Wrap wrap_v = Wrap::Repeat;
  Filter mag_filter = Filter::Linear;
  Filter min_filter = Filter::Linear;
  Filter mip_filter = Filter::Linear;
  bool use_mipmaps = true;  // false for glTF minFilter NEAREST or LINEAR (no mip level selection)
};

// A glTF texture: an image plus how it is sampled.
struct Texture {
  int image = -1;  // index into ImportedScene::images
  Sampler sampler;
};

}  // namespace specula::scene
