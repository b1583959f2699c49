#pragma once
// Texture sampling exactly as Vulkan specifies it for the sampler the rasterizer creates from a
// glTF sampler (docs/baking.md, "Texture sampling"):
//   * texels are decoded to linear light before filtering (VK_FORMAT_*_SRGB behaviour);
//   * LOD: rho_x = |(du/dx * width, dv/dx * height)|, rho_y likewise, lambda = log2(max(rho_x, rho_y))
//     where the derivatives are per pixel (the rasterizer's implicit dFdx/dFdy, see ray_footprint.h);
//   * lambda <= 0 magnifies with the mag filter at level 0, otherwise the min filter is used on
//     levels floor(lambda) and floor(lambda)+1 blended by fract(lambda) (mipmapMode LINEAR) or on
//     the nearest level (mipmapMode NEAREST: ceil(lambda + 0.5) - 1); lambda clamps to the chain;
//   * bilinear taps at floor(u * w - 0.5) and the next texel, weights fract(u * w - 0.5);
//     nearest at floor(u * w); wrap modes repeat, clamp-to-edge, mirrored-repeat per axis.
#include <glm/glm.hpp>

#include <vector>

#include "scene/gltf_scene.h"
#include "scene/material.h"

namespace specula::raytrace {

struct LinearTexture {
  struct Level {
    int width = 0, height = 0;
    std::vector<glm::vec4> texels;  // linear RGBA, top row first
  };
  std::vector<Level> levels;        // the imported mip chain as it is (uploaded as-is by the rasterizer)
  scene::Sampler sampler;
};

// Decodes every mip level of `image` (sRGB colour channels to linear; alpha is always linear).
LinearTexture decode_texture(const scene::ImportedImage& image, const scene::Sampler& sampler);

// Vulkan's lambda for per-pixel uv derivatives; -infinity for zero derivatives.
float texture_lod(const LinearTexture& texture, const glm::vec2& duv_dx, const glm::vec2& duv_dy);

// Filtered texel at `uv` (glTF convention: (0,0) is the top-left corner) and level of detail `lod`.
glm::vec4 sample_texture(const LinearTexture& texture, glm::vec2 uv, float lod);
// The same at the LOD of per-pixel uv derivatives: sample_texture(texture, uv, texture_lod(...)),
// in one call for the tracer's every texture tap.
glm::vec4 sample_texture(const LinearTexture& texture, glm::vec2 uv, const glm::vec2& duv_dx, const glm::vec2& duv_dy);

}  // namespace specula::raytrace
