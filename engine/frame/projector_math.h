#pragma once
// Projective texturing (docs/projectors.md): the texture matrix of a projector
// and its evaluation at a world point, written once for the CPU (the ray tracer and the tests call
// these) and once in shaders/forward/projector.glsl; same formulas, same constants, same order.
//
//   T = bias * projection * view                 (bias maps [-1,1] to [0,1] in s and t)
//   (s, t, r, q) = T * (p, 1)                    (q: the homogeneous w; -z_view for perspective, 1 ortho)
//   uv = (s, t) / q                              (texture2DProj); |q| < kProjectorEpsilon uses
//                                                 sign(q) * kProjectorEpsilon, then uv clamps to
//                                                 [-1, 2] (outside [0,1] the border is black)
//   depth d = -z_view                            (distance in front of the projector along its axis)
//   none:    no test (a point behind gets the mirrored image: the anti-projection)
//   reject:  d < 0 gives no light
//   clamp:   q = max(q, kProjectorEpsilon) before the divide
//   frustum: outside near <= d <= far or uv outside [0,1]^2 gives no light; soft_edge > 0 fades
//            linearly over that fraction of the half extent inside the sides
// v is flipped (t = 1 - ...) so that the image's top row is up in the projector's frame.
#include <glm/glm.hpp>

#include <filesystem>
#include <vector>

#include "scene/projector.h"

namespace specula::frame {

inline constexpr float kProjectorEpsilon = 1e-4f;

struct ProjectorSample {
  glm::vec4 h{0.0f};     // (s, t, r, q) before the divide
  float depth = 0.0f;    // d = -z_view
  glm::vec2 uv{0.0f};    // texture coordinates after the divide, finite, in [-1, 2]^2 (top-left origin)
  float weight = 0.0f;   // 0: no light (the mode rejected the point), else the soft-edge factor in (0, 1]
};

glm::mat4 projector_view(const scene::Projector& p);
glm::mat4 projector_projection(const scene::Projector& p);  // OpenGL clip convention (z in [-1,1])
glm::mat4 projector_texture_matrix(const scene::Projector& p);  // bias * projection * view

// The anti-projection mode and soft edge are read from `p`; `texture_matrix` and `view` must be
// projector_texture_matrix(p) and projector_view(p).
ProjectorSample evaluate_projector(const scene::Projector& p, const glm::mat4& texture_matrix, const glm::mat4& view,
                                   const glm::vec3& world);
inline ProjectorSample evaluate_projector(const scene::Projector& p, const glm::vec3& world) {
  return evaluate_projector(p, projector_texture_matrix(p), projector_view(p), world);
}

// Unit direction from the surface point towards the light (perspective: to the projector's
// position; orthographic: against its direction).
glm::vec3 projector_light_direction(const scene::Projector& p, const glm::vec3& world);

// A projector's image in linear RGBA, top row first. 8-bit files (PNG, JPEG...) are sRGB-decoded,
// float files (EXR, HDR) taken as linear; the rasterizer uploads exactly these values
// (RGBA16Float), so both sides filter the same texels.
struct ProjectorTexture {
  int width = 0, height = 0;
  std::vector<glm::vec4> texels;
};
ProjectorTexture load_projector_texture(const std::filesystem::path& path);  // InputError when unreadable

// Bilinear at level 0 as Vulkan filters (taps at floor(u * w - 0.5) and the next, weights
// fract(u * w - 0.5)), with clamp-to-border: taps outside the image are transparent black.
glm::vec4 sample_projector_texture(const ProjectorTexture& texture, const glm::vec2& uv);

// One projector ready to light points on the CPU.
struct ProjectorLight {
  scene::Projector projector;
  glm::mat4 texture_matrix{1.0f};
  glm::mat4 view{1.0f};
  ProjectorTexture texture;
};
ProjectorLight make_projector_light(const scene::Projector& p);  // loads p.texture_path

// The projector as a textured light: texel.rgb * intensity * weight * max(n.l, 0), l towards the
// projector (no distance falloff: intensity is the irradiance of a white texel at normal incidence).
glm::vec3 projector_contribution(const ProjectorLight& light, const glm::vec3& position, const glm::vec3& normal);

}  // namespace specula::frame
