#include "raytrace/ray_footprint.h"

#include <cmath>
#include <limits>

namespace specula::raytrace {

TrianglePlane make_triangle_plane(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
  TrianglePlane plane;
  plane.p0 = p0;
  plane.e1 = p1 - p0;
  plane.e2 = p2 - p0;
  plane.normal = glm::cross(plane.e1, plane.e2);
  const float n2 = glm::dot(plane.normal, plane.normal);
  plane.normal_length = glm::length(plane.normal);
  // Zero-area (or underflowing) triangles have no plane to extrapolate on.
  if (!(n2 > std::numeric_limits<float>::min()) || !std::isfinite(n2)) return plane;
  plane.g1 = glm::cross(plane.e2, plane.normal) / n2;
  plane.g2 = glm::cross(plane.normal, plane.e1) / n2;
  plane.degenerate = false;
  return plane;
}

std::optional<glm::vec2> plane_barycentrics(const TrianglePlane& plane, const Ray& ray) {
  if (plane.degenerate) return std::nullopt;
  const float denominator = glm::dot(plane.normal, ray.direction);
  const float numerator = glm::dot(plane.normal, plane.p0 - ray.origin);
  // Grazing rays put the neighbour at infinity: treat as no footprint rather than a huge one.
  if (!(std::abs(denominator) > 1e-8f * plane.normal_length)) return std::nullopt;
  const float t = numerator / denominator;
  const glm::vec3 offset = ray.origin + t * ray.direction - plane.p0;
  const glm::vec2 b(glm::dot(offset, plane.g1), glm::dot(offset, plane.g2));
  if (!std::isfinite(b.x) || !std::isfinite(b.y)) return std::nullopt;
  return b;
}

}  // namespace specula::raytrace
