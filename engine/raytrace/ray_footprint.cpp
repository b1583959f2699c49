#include "raytrace/ray_footprint.h"

#include <cmath>
#include <limits>

#include "raytrace/lanes.h"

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

bool footprint_plane_barycentrics(const TrianglePlane& plane, const RayFootprint& footprint, std::array<glm::vec2, 3>& out) {
  using namespace lanes;
  if (plane.degenerate) return false;
  // Lanes 0-2: base, dx, dy; lane 3 repeats base. Each lane performs plane_barycentrics' operations
  // in its order.
  const Ray& a = footprint.base;
  const Ray& b = footprint.dx;
  const Ray& c = footprint.dy;
  const V3 origin{Lanes{a.origin.x, b.origin.x, c.origin.x, a.origin.x}, Lanes{a.origin.y, b.origin.y, c.origin.y, a.origin.y},
                  Lanes{a.origin.z, b.origin.z, c.origin.z, a.origin.z}};
  const V3 direction{Lanes{a.direction.x, b.direction.x, c.direction.x, a.direction.x},
                     Lanes{a.direction.y, b.direction.y, c.direction.y, a.direction.y},
                     Lanes{a.direction.z, b.direction.z, c.direction.z, a.direction.z}};
  const V3 normal = splat3(plane.normal), p0 = splat3(plane.p0);
  const Lanes denominator = dot(normal, direction);
  const Lanes numerator = dot(normal, p0 - origin);
  const LaneMask steep = abs_of(denominator) > splat(1e-8f * plane.normal_length);
  const Lanes t = numerator / denominator;
  const V3 offset = (origin + direction * t) - p0;
  const Lanes b1 = dot(offset, splat3(plane.g1)), b2 = dot(offset, splat3(plane.g2));
  const LaneMask ok = steep & finite(b1) & finite(b2);
  if (!(ok[0] && ok[1] && ok[2])) return false;
  for (int k = 0; k < 3; ++k) out[size_t(k)] = glm::vec2(b1[k], b2[k]);
  return true;
}

}  // namespace specula::raytrace
