#pragma once
// Texture LOD without ray-tracing hardware derivatives: a ray carries the two neighbouring rays the
// rasterizer's derivatives difference against (docs/baking.md, "Texture LOD"). At a hit, all three
// are intersected with the plane of the hit triangle, exactly as a GPU evaluates the helper
// invocations of a 2x2 quad on the same triangle's extrapolated interpolants; the differences of
// their uvs are dFdx and dFdy. Through a mirror each neighbour is reflected about the interpolated
// normal at its own plane point, so curved mirrors widen the footprint as they should.
#include <glm/glm.hpp>

#include <array>
#include <optional>

namespace specula::raytrace {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

struct RayFootprint {
  Ray base;   // camera: the top-left pixel of the 2x2 quad; probe: the texel centre
  Ray dx;     // one pixel (texel) to the right of base
  Ray dy;     // one pixel (texel) below base
  bool valid = false;  // false: no footprint (LOD 0, the sharpest level)
};

// The plane of a world-space triangle with the dual basis that turns a point into barycentrics:
// point = p0 + b1 e1 + b2 e2  <=>  b1 = dot(point - p0, g1), b2 = dot(point - p0, g2).
struct TrianglePlane {
  glm::vec3 p0{0.0f}, e1{0.0f}, e2{0.0f};
  glm::vec3 normal{0.0f};  // cross(e1, e2), not normalised
  float normal_length = 0.0f;  // |normal|: twice the area
  glm::vec3 g1{0.0f}, g2{0.0f};
  bool degenerate = true;
};

TrianglePlane make_triangle_plane(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

// (b1, b2) of the ray's intersection with the plane, or nullopt when the ray is parallel to the
// plane or the triangle is degenerate. The intersection may lie behind the origin (helper
// invocations extrapolate too).
std::optional<glm::vec2> plane_barycentrics(const TrianglePlane& plane, const Ray& ray);

// plane_barycentrics of a footprint's three rays (base, dx, dy in out[0..2]), to the bit, as one
// ray per SIMD lane: every hit of a bake needs all three, which one at a time would be the largest
// single cost of its texture footprint. False when any of them has none (out is then unspecified).
bool footprint_plane_barycentrics(const TrianglePlane& plane, const RayFootprint& footprint, std::array<glm::vec2, 3>& out);

}  // namespace specula::raytrace
