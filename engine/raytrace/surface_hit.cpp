#include "raytrace/surface_hit.h"

#include <array>

namespace specula::raytrace {
namespace {

struct Corners {
  std::array<uint32_t, 3> index{};
};

Corners corners(const scene::Primitive& p, uint32_t triangle) {
  const uint32_t* i = p.indices.data() + 3 * size_t(triangle);
  return {{i[0], i[1], i[2]}};
}

template <typename T>
T interpolate(const std::vector<T>& attribute, const Corners& c, const glm::vec2& b) {
  return (1.0f - b.x - b.y) * attribute[c.index[0]] + b.x * attribute[c.index[1]] + b.y * attribute[c.index[2]];
}

// The uv a texture reference reads at barycentrics b: its uv set, then KHR_texture_transform.
glm::vec2 texture_uv(const scene::Primitive& p, const Corners& c, const scene::TextureRef& ref, const glm::vec2& b) {
  const std::vector<glm::vec2>& set = ref.tex_coord == 1 ? p.uv1 : p.uv0;
  if (set.empty()) return glm::vec2(0.0f);
  const glm::vec2 uv = interpolate(set, c, b);
  if (ref.transform.is_identity()) return uv;
  return glm::vec2(ref.transform.matrix() * glm::vec3(uv, 1.0f));
}

// Per-pixel uv derivatives of a texture reference from the footprint's plane barycentrics.
struct UvDerivatives {
  glm::vec2 dx{0.0f}, dy{0.0f};
  bool valid = false;
};

struct FootprintBarycentrics {
  glm::vec2 base{0.0f}, dx{0.0f}, dy{0.0f};
  bool valid = false;
};

FootprintBarycentrics footprint_barycentrics(const TrianglePlane& plane, const RayFootprint& footprint) {
  if (!footprint.valid) return {};
  const auto b = plane_barycentrics(plane, footprint.base);
  const auto bx = plane_barycentrics(plane, footprint.dx);
  const auto by = plane_barycentrics(plane, footprint.dy);
  if (!b || !bx || !by) return {};
  return {*b, *bx, *by, true};
}

glm::vec4 sample_ref(const LinearTexture& texture, const scene::Primitive& p, const Corners& c,
                     const scene::TextureRef& ref, const glm::vec2& b, const FootprintBarycentrics& fb) {
  const glm::vec2 uv = texture_uv(p, c, ref, b);
  float lod = 0.0f;  // no footprint: the sharpest level
  if (fb.valid) {
    const glm::vec2 base = texture_uv(p, c, ref, fb.base);
    lod = texture_lod(texture, texture_uv(p, c, ref, fb.dx) - base, texture_uv(p, c, ref, fb.dy) - base);
  }
  return sample_texture(texture, uv, lod);
}

glm::vec3 shading_normal_at(const TraceInstance& instance, const scene::Primitive& p, const Corners& c,
                            const glm::vec2& b, const glm::vec3& fallback) {
  if (p.normals.empty()) return fallback;
  const glm::vec3 n = instance.normal_matrix * interpolate(p.normals, c, b);
  const float length = glm::length(n);
  return length > 1e-20f ? n / length : fallback;
}

}  // namespace

SurfaceHit surface_geometry(const TraceInstance& instance, const Hit& hit, const Ray& ray) {
  const scene::Primitive& p = instance.draw.geometry();
  const Corners c = corners(p, hit.triangle);
  const glm::mat4& world = instance.draw.world;
  const glm::vec3 p0 = glm::vec3(world * glm::vec4(p.positions[c.index[0]], 1.0f));
  const glm::vec3 p1 = glm::vec3(world * glm::vec4(p.positions[c.index[1]], 1.0f));
  const glm::vec3 p2 = glm::vec3(world * glm::vec4(p.positions[c.index[2]], 1.0f));
  const glm::vec2 b(hit.u, hit.v);

  SurfaceHit s;
  s.plane = make_triangle_plane(p0, p1, p2);
  s.position = (1.0f - b.x - b.y) * p0 + b.x * p1 + b.y * p2;
  const float area2 = glm::length(s.plane.normal);
  s.geometric_normal = area2 > 0.0f ? instance.front_face_sign * s.plane.normal / area2 : -ray.direction;
  s.front_face = glm::dot(s.geometric_normal, ray.direction) <= 0.0f;
  s.shading_normal = shading_normal_at(instance, p, c, b, s.geometric_normal);
  if (!s.front_face) s.shading_normal = -s.shading_normal;  // gl_FrontFacing ? n : -n
  return s;
}

void sample_material(SurfaceHit& s, const TraceInstance& instance, const InstanceTextures& textures, const Hit& hit,
                     const RayFootprint& footprint) {
  const scene::Primitive& p = instance.draw.geometry();
  const scene::Material& m = instance.draw.material;
  s.base_color = m.base_color_factor;
  if (textures.base_color)
    s.base_color *= sample_ref(*textures.base_color, p, corners(p, hit.triangle), m.base_color_texture,
                               glm::vec2(hit.u, hit.v), footprint_barycentrics(s.plane, footprint));
  // COLOR_0 and the emissive texture are not part of the shading model (shaders/forward/lit.frag
  // reads neither); reading them here would break parity.
  s.emissive = m.emissive_factor;
}

SurfaceHit evaluate_surface(const TraceInstance& instance, const InstanceTextures& textures, const Hit& hit,
                            const Ray& ray, const RayFootprint& footprint) {
  SurfaceHit s = surface_geometry(instance, hit, ray);
  sample_material(s, instance, textures, hit, footprint);
  return s;
}

RayFootprint reflect_footprint(const TraceInstance& instance, const Hit& hit, const SurfaceHit& surface,
                               const RayFootprint& footprint) {
  if (!footprint.valid) return {};
  const scene::Primitive& p = instance.draw.geometry();
  const Corners c = corners(p, hit.triangle);
  const float side = surface.front_face ? 1.0f : -1.0f;
  RayFootprint out;
  for (auto [in, result] : {std::pair{&footprint.base, &out.base}, {&footprint.dx, &out.dx}, {&footprint.dy, &out.dy}}) {
    const auto b = plane_barycentrics(surface.plane, *in);
    if (!b) return {};
    const glm::vec3 point = surface.plane.p0 + b->x * surface.plane.e1 + b->y * surface.plane.e2;
    const glm::vec3 n = side * shading_normal_at(instance, p, c, *b, surface.geometric_normal);
    *result = {.origin = point, .direction = glm::reflect(in->direction, n)};
  }
  out.valid = true;
  return out;
}

}  // namespace specula::raytrace
