#include "raytrace/tracer.h"

#include <cmath>
#include <limits>

#include "raytrace/lambert.h"
#include "raytrace/surface_hit.h"

namespace specula::raytrace {
namespace {

// Secondary rays start this far off the surface, relative to the point's magnitude, so they do not
// hit the triangle they leave (float positions have ~1e-7 relative precision).
constexpr float kRayOffsetRelative = 1e-4f;
constexpr float kRayOffsetAbsolute = 1e-5f;

glm::vec3 offset_origin(const glm::vec3& p, const glm::vec3& n) {
  const float scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1.0f});
  return p + n * (kRayOffsetRelative * scale + kRayOffsetAbsolute);
}

// Continues a ray just beyond a skipped hit.
float past(float t) { return std::nextafter(t, std::numeric_limits<float>::infinity()) * (1.0f + 1e-6f); }

}  // namespace

Tracer::Tracer(const TraceScene& scene, const TextureCache& textures, const EnvironmentRadiance& environment,
               std::span<const render::LightData> lights, const glm::vec3& scene_ambient, const TraceSettings& settings,
               std::span<const render::ProjectorLight> projectors)
    : scene_(scene),
      textures_(textures),
      environment_(environment),
      lights_(lights),
      projectors_(projectors),
      scene_ambient_(scene_ambient),
      settings_(settings) {}

glm::vec3 Tracer::radiance(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint, int depth) const {
  for (int skipped = 0; skipped < kMaxPassThrough; ++skipped) {
    const auto hit = scene_.intersect(ray.origin, ray.direction, t_near, t_far);
    if (!hit) return environment_(ray.direction);
    const TraceInstance& instance = scene_.instance(hit->instance);
    const scene::Material& material = instance.draw.material;
    const SurfaceHit surface = evaluate_surface(instance, textures_.of(hit->instance), *hit, ray, footprint);
    const bool culled = !surface.front_face && !material.double_sided;
    const bool cut_out = material.alpha_mode == scene::AlphaMode::Mask && surface.base_color.a < material.alpha_cutoff;
    if (culled || cut_out) {
      t_near = past(hit->t);
      continue;
    }
    glm::vec3 shaded = shade_lambert({.position = surface.position, .normal = surface.shading_normal,
                                            .base_color = glm::vec3(surface.base_color), .emissive = surface.emissive},
                                           lights_, scene_ambient_);
    if (!projectors_.empty()) {
      glm::vec3 projected(0.0f);
      for (const render::ProjectorLight& p : projectors_)
        projected += render::projector_contribution(p, surface.position, surface.shading_normal);
      shaded += glm::vec3(surface.base_color) * projected;
    }
    if (!instance.draw.reflective || instance.draw.reflective->reflectivity <= 0.0f) return shaded;
    const Ray mirrored{.origin = offset_origin(surface.position, surface.front_face ? surface.geometric_normal
                                                                                    : -surface.geometric_normal),
                       .direction = glm::normalize(glm::reflect(ray.direction, surface.shading_normal))};
    const glm::vec3 reflection =
        depth >= settings_.max_depth
            ? environment_(mirrored.direction)
            : radiance(mirrored, 0.0f, std::numeric_limits<float>::infinity(),
                       reflect_footprint(instance, *hit, surface, footprint), depth + 1);
    return glm::mix(shaded, reflection, instance.draw.reflective->reflectivity);
  }
  return environment_(ray.direction);
}

}  // namespace specula::raytrace
