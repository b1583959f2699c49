#include "raytrace/surface_hit.h"

#include "frame/shading_model.h"

namespace specula::raytrace {
namespace {

template <typename T>
T interpolate(const std::array<T, 3>& corner, const glm::vec2& b) {
  return (1.0f - b.x - b.y) * corner[0] + b.x * corner[1] + b.y * corner[2];
}

struct FootprintBarycentrics {
  glm::vec2 base{0.0f}, dx{0.0f}, dy{0.0f};
  bool valid = false;
};

FootprintBarycentrics footprint_barycentrics(const TrianglePlane& plane, const RayFootprint& footprint) {
  std::array<glm::vec2, 3> b;
  if (!footprint.valid || !footprint_plane_barycentrics(plane, footprint, b)) return {};
  return {b[0], b[1], b[2], true};
}

// A texture at barycentrics b through its corner uvs (none: uv 0), at the footprint's LOD.
// Inlined, as shading_normal_at: a vec3 or vec4 returned by a call comes back through the stack.
[[gnu::always_inline]] inline glm::vec4 sample_at(const LinearTexture& texture, const std::array<glm::vec2, 3>& corner_uv, bool has_uv,
                    const glm::vec2& b, const FootprintBarycentrics& fb) {
  if (!has_uv) return sample_texture(texture, glm::vec2(0.0f), 0.0f);
  const glm::vec2 uv = interpolate(corner_uv, b);
  if (!fb.valid) return sample_texture(texture, uv, 0.0f);  // no footprint: the sharpest level
  const glm::vec2 base = interpolate(corner_uv, fb.base);
  return sample_texture(texture, uv, interpolate(corner_uv, fb.dx) - base, interpolate(corner_uv, fb.dy) - base);
}

// The corner uvs a texture reads: its uv set, then KHR_texture_transform (affine, so transforming
// the corners and interpolating equals interpolating and transforming). False: no such uv set.
bool corner_uvs(const scene::Primitive& p, const uint32_t* index, const scene::TextureRef& ref, std::array<glm::vec2, 3>& out) {
  const std::vector<glm::vec2>& set = ref.tex_coord == 1 ? p.uv1 : p.uv0;
  if (set.empty()) return false;
  const bool identity = ref.transform.is_identity();
  const glm::mat3 transform = identity ? glm::mat3(1.0f) : ref.transform.matrix();
  for (size_t k = 0; k < 3; ++k) out[k] = identity ? set[index[k]] : glm::vec2(transform * glm::vec3(set[index[k]], 1.0f));
  return true;
}

// The unit interpolated normal at barycentrics b, or `fallback` where there is none.
[[gnu::always_inline]] inline glm::vec3 shading_normal_at(const TriangleSetup& t, const glm::vec2& b, const glm::vec3& fallback) {
  if (!t.has_normals) return fallback;
  const glm::vec3 n = interpolate(t.normals, b);
  const float length = glm::length(n);
  return length > 1e-20f ? n / length : fallback;
}

// triangle_setup written over `t`, every field it reads set (an array whose has_ flag is false may
// keep old values): the cache fills its entry in place, since building a setup and returning it
// copies the whole structure.
void fill_triangle_setup(const TraceInstance& instance, uint32_t instance_index, uint32_t triangle, TriangleSetup& t) {
  const scene::Primitive& p = instance.draw.geometry();
  const uint32_t* index = p.indices.data() + 3 * size_t(triangle);
  const glm::mat4& world = instance.draw.world;
  std::array<glm::vec3, 3> corner;
  for (size_t k = 0; k < 3; ++k) corner[k] = glm::vec3(world * glm::vec4(p.positions[index[k]], 1.0f));

  t.instance = instance_index;
  t.triangle = triangle;
  t.plane = make_triangle_plane(corner[0], corner[1], corner[2]);
  const float area2 = t.plane.normal_length;
  t.front_normal = area2 > 0.0f ? instance.front_face_sign * t.plane.normal / area2 : glm::vec3(0.0f);
  t.has_normals = !p.normals.empty();
  if (t.has_normals)
    for (size_t k = 0; k < 3; ++k) t.normals[k] = instance.normal_matrix * p.normals[index[k]];
  const scene::Material& material = instance.draw.material;
  t.has_base_color_uv = corner_uvs(p, index, material.base_color_texture, t.base_color_uv);
  t.has_emissive_uv = material.emissive_texture.present() && corner_uvs(p, index, material.emissive_texture, t.emissive_uv);
  t.has_metallic_roughness_uv = material.metallic_roughness_texture.present() &&
                                corner_uvs(p, index, material.metallic_roughness_texture, t.metallic_roughness_uv);
  t.has_occlusion_uv = material.occlusion_texture.present() && corner_uvs(p, index, material.occlusion_texture, t.occlusion_uv);
  t.has_normal_uv = false;
  t.has_tangents = false;
  if (material.normal_texture.present()) {
    t.has_normal_uv = corner_uvs(p, index, material.normal_texture, t.normal_uv);
    t.has_tangents = !p.tangents.empty();
    const glm::mat3 linear(world);
    const float mirror = glm::determinant(linear) < 0.0f ? -1.0f : 1.0f;
    if (t.has_tangents)
      for (size_t k = 0; k < 3; ++k) {
        const glm::vec4& tangent = p.tangents[index[k]];
        t.tangents[k] = glm::vec4(linear * glm::vec3(tangent), tangent.w * mirror);
      }
  }
  t.has_colors = !p.colors.empty();
  if (t.has_colors)
    for (size_t k = 0; k < 3; ++k) t.colors[k] = p.colors[index[k]];
}

}  // namespace

TriangleSetup triangle_setup(const TraceInstance& instance, uint32_t instance_index, uint32_t triangle) {
  TriangleSetup t;
  fill_triangle_setup(instance, instance_index, triangle, t);
  return t;
}

const TriangleSetup& TriangleCache::get(const TraceScene& scene, uint32_t instance, uint32_t triangle) {
  // Fibonacci hashing: the top bits of the product, so that instance and triangle both spread.
  const uint32_t hash = (triangle ^ (instance * 0x85EBCA6Bu)) * 0x9E3779B1u;
  TriangleSetup& entry = entries_[hash >> (32 - kEntryBits)];
  if (entry.instance != instance || entry.triangle != triangle)
    fill_triangle_setup(scene.instance(instance), instance, triangle, entry);
  return entry;
}

void surface_geometry(const TriangleSetup& t, const Hit& hit, const Ray& ray, SurfaceHit& s) {
  const glm::vec2 b(hit.u, hit.v);
  s.position = t.plane.p0 + b.x * t.plane.e1 + b.y * t.plane.e2;
  s.geometric_normal = t.front_normal != glm::vec3(0.0f) ? t.front_normal : -ray.direction;
  s.front_face = glm::dot(s.geometric_normal, ray.direction) <= 0.0f;
  s.shading_normal = shading_normal_at(t, b, s.geometric_normal);
  if (!s.front_face) s.shading_normal = -s.shading_normal;  // gl_FrontFacing ? n : -n
}

void sample_material(SurfaceHit& s, const TriangleSetup& t, const scene::Material& m, const InstanceTextures& textures,
                     const Hit& hit, const RayFootprint& footprint) {
  // In lit.frag's order: factor, texture, COLOR_0.
  const glm::vec2 b(hit.u, hit.v);
  const FootprintBarycentrics fb = textures.base_color || textures.emissive || textures.metallic_roughness || textures.occlusion ||
                                               textures.normal
                                       ? footprint_barycentrics(t.plane, footprint)
                                       : FootprintBarycentrics{};
  s.base_color = m.base_color_factor;
  if (textures.base_color) s.base_color *= sample_at(*textures.base_color, t.base_color_uv, t.has_base_color_uv, b, fb);
  if (t.has_colors) s.base_color *= interpolate(t.colors, b);
  s.emissive = m.emissive_factor;
  if (textures.emissive) s.emissive *= glm::vec3(sample_at(*textures.emissive, t.emissive_uv, t.has_emissive_uv, b, fb));
  s.metallic = m.metallic_factor;
  s.roughness = m.roughness_factor;
  if (textures.metallic_roughness) {
    const glm::vec4 texel = sample_at(*textures.metallic_roughness, t.metallic_roughness_uv, t.has_metallic_roughness_uv, b, fb);
    s.roughness *= texel.g;
    s.metallic *= texel.b;
  }
  s.occlusion = 1.0f;
  if (textures.occlusion)
    s.occlusion += m.occlusion_strength * (sample_at(*textures.occlusion, t.occlusion_uv, t.has_occlusion_uv, b, fb).r - 1.0f);
  if (textures.normal && t.has_tangents) {
    // As lit.frag: perturbed on the front face's frame, then turned to the viewer's side.
    const glm::vec3 texel(sample_at(*textures.normal, t.normal_uv, t.has_normal_uv, b, fb));
    const glm::vec3 front = s.front_face ? s.shading_normal : -s.shading_normal;
    const glm::vec3 mapped = frame::normal_mapped(front, interpolate(t.tangents, b), texel, m.normal_scale);
    s.shading_normal = s.front_face ? mapped : -mapped;
  }
}

RayFootprint reflect_footprint(const TriangleSetup& t, const SurfaceHit& surface, const RayFootprint& footprint) {
  if (!footprint.valid) return {};
  const float side = surface.front_face ? 1.0f : -1.0f;
  std::array<glm::vec2, 3> b;
  if (!footprint_plane_barycentrics(t.plane, footprint, b)) return {};
  RayFootprint out;
  const Ray* in[3] = {&footprint.base, &footprint.dx, &footprint.dy};
  Ray* result[3] = {&out.base, &out.dx, &out.dy};
  for (size_t k = 0; k < 3; ++k) {
    const glm::vec3 point = t.plane.p0 + b[k].x * t.plane.e1 + b[k].y * t.plane.e2;
    const glm::vec3 n = side * shading_normal_at(t, b[k], surface.geometric_normal);
    *result[k] = {.origin = point, .direction = glm::reflect(in[k]->direction, n)};
  }
  out.valid = true;
  return out;
}

}  // namespace specula::raytrace
