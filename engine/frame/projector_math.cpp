#include "frame/projector_math.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <string>
#include <cmath>

#include "core/error.h"
#include "core/image.h"

namespace specula::frame {

glm::mat4 projector_view(const scene::Projector& p) {
  return glm::lookAtRH(p.position, p.position + glm::normalize(p.direction), p.up);
}

glm::mat4 projector_projection(const scene::Projector& p) {
  if (p.projection == scene::ProjectionKind::Orthographic) {
    const float h = 0.5f * p.orthographic_size, w = h * p.aspect;
    return glm::orthoRH_NO(-w, w, -h, h, p.near, p.far);
  }
  return glm::perspectiveRH_NO(glm::radians(p.fov_y_degrees), p.aspect, p.near, p.far);
}

glm::mat4 projector_texture_matrix(const scene::Projector& p) {
  // s = 0.5 x + 0.5 w, t = -0.5 y + 0.5 w (image top row up), r = 0.5 z + 0.5 w, q = w.
  glm::mat4 bias(0.0f);
  bias[0][0] = 0.5f;
  bias[1][1] = -0.5f;
  bias[2][2] = 0.5f;
  bias[3] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  return bias * projector_projection(p) * projector_view(p);
}

ProjectorSample evaluate_projector(const scene::Projector& p, const glm::mat4& texture_matrix, const glm::mat4& view,
                                   const glm::vec3& world) {
  ProjectorSample out;
  out.h = texture_matrix * glm::vec4(world, 1.0f);
  out.depth = -(view * glm::vec4(world, 1.0f)).z;
  float q = out.h.w;
  if (p.anti_projection == scene::AntiProjection::Clamp) q = std::max(q, kProjectorEpsilon);
  if (std::abs(q) < kProjectorEpsilon) q = q < 0.0f ? -kProjectorEpsilon : kProjectorEpsilon;
  out.uv = glm::clamp(glm::vec2(out.h.x, out.h.y) / q, glm::vec2(-1.0f), glm::vec2(2.0f));
  if (!std::isfinite(out.uv.x) || !std::isfinite(out.uv.y)) out.uv = glm::vec2(-1.0f);
  out.weight = 1.0f;
  switch (p.anti_projection) {
    case scene::AntiProjection::None:
    case scene::AntiProjection::Clamp: break;
    case scene::AntiProjection::Reject:
      if (out.depth < 0.0f) out.weight = 0.0f;
      break;
    case scene::AntiProjection::Frustum: {
      if (!(out.depth >= p.near && out.depth <= p.far)) {
        out.weight = 0.0f;
        break;
      }
      // Distance to the nearest side in half extents: 1 at the centre, 0 on the border.
      const glm::vec2 a = glm::abs(out.uv * 2.0f - 1.0f);
      const float inside = 1.0f - std::max(a.x, a.y);
      if (!(inside >= 0.0f)) out.weight = 0.0f;
      else if (p.soft_edge > 0.0f) out.weight = std::min(inside / p.soft_edge, 1.0f);
      break;
    }
  }
  return out;
}

glm::vec3 projector_light_direction(const scene::Projector& p, const glm::vec3& world) {
  if (p.projection == scene::ProjectionKind::Orthographic) return -glm::normalize(p.direction);
  const glm::vec3 to = p.position - world;
  const float d = glm::length(to);
  return d > 0.0f ? to / d : -glm::normalize(p.direction);
}

namespace {
float srgb_decode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
}  // namespace

ProjectorTexture load_projector_texture(const std::filesystem::path& path) {
  const Image image = load_image(path);
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  const bool linear = ext == ".exr" || ext == ".hdr";
  if (image.channels == 2) throw InputError(path.string(), "a projector image needs 1, 3 or 4 channels");
  ProjectorTexture t;
  t.width = image.width;
  t.height = image.height;
  t.texels.resize(size_t(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, y);
      glm::vec4 v;
      for (int c = 0; c < 4; ++c) v[c] = c < image.channels ? p[c] : (c == 3 ? 1.0f : p[0]);
      if (!linear)
        for (int c = 0; c < 3; ++c) v[c] = srgb_decode(v[c]);
      t.texels[size_t(y) * image.width + x] = v;
    }
  return t;
}

glm::vec4 sample_projector_texture(const ProjectorTexture& t, const glm::vec2& uv) {
  if (t.width <= 0 || t.height <= 0) return glm::vec4(0.0f);
  const float fx = uv.x * float(t.width) - 0.5f, fy = uv.y * float(t.height) - 0.5f;
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float ax = fx - x0f, ay = fy - y0f;
  const int x0 = int(x0f), y0 = int(y0f);
  auto texel = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= t.width || y >= t.height) return glm::vec4(0.0f);
    return t.texels[size_t(y) * t.width + x];
  };
  return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax), glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax), ay);
}

ProjectorLight make_projector_light(const scene::Projector& p) {
  return {p, projector_texture_matrix(p), projector_view(p), load_projector_texture(p.texture_path)};
}

glm::vec3 projector_contribution(const ProjectorLight& light, const glm::vec3& position, const glm::vec3& normal) {
  const ProjectorSample s = evaluate_projector(light.projector, light.texture_matrix, light.view, position);
  if (!(s.weight > 0.0f)) return glm::vec3(0.0f);
  const float n_dot_l = glm::dot(normal, projector_light_direction(light.projector, position));
  if (!(n_dot_l > 0.0f)) return glm::vec3(0.0f);
  const glm::vec3 texel = glm::vec3(sample_projector_texture(light.texture, s.uv));
  return texel * (light.projector.intensity * s.weight * n_dot_l);
}

}  // namespace specula::frame
