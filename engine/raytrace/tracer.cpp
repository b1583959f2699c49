#include "raytrace/tracer.h"

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "frame/glossy_reflection.h"
#include "raytrace/lambert.h"
#include "raytrace/lane_slots.h"
#include "raytrace/packet_shading.h"
#include "raytrace/sample_hash.h"
#include "raytrace/surface_hit.h"
#include "raytrace/triangle_lanes.h"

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

// The hash stream of the glossy lobe samples at bounce `depth` (camera jitter uses stream 0, a
// bake's jitter its layer index: these lie far above both).
uint32_t glossy_stream(int depth) { return 0x676c0000u + uint32_t(depth); }

// Whether a surface of `draw` mixes a reflection into its radiance.
bool mixes_reflection(const frame::DrawItem& draw) { return draw.reflective && !(draw.reflective->reflectivity <= 0.0f); }


// Continues a ray just beyond a skipped hit.
float past(float t) { return std::nextafter(t, std::numeric_limits<float>::infinity()) * (1.0f + 1e-6f); }

}  // namespace

Tracer::Tracer(const TraceScene& scene, const TextureCache& textures, const EnvironmentRadiance& environment,
               std::span<const frame::LightData> lights, const glm::vec3& scene_ambient, const TraceSettings& settings,
               std::span<const frame::ProjectorLight> projectors)
    : scene_(scene),
      textures_(textures),
      environment_(environment),
      lights_(std::make_shared<const std::vector<ShadingLight>>(shading_lights(lights))),
      projectors_(projectors),
      scene_ambient_(scene_ambient),
      settings_(settings) {}

Tracer Tracer::seen_by_probe(int probe) const {
  Tracer out = *this;
  out.hidden_probe_ = probe;
  out.ray_mask_ = ray_mask_without(probe);
  return out;
}

// Always inlined: it is a per-texel wrapper, and a call layer here cost the bake 2-4%.
template <typename Escaped>
[[gnu::always_inline]] inline glm::vec3 Tracer::trace_from(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                             const std::optional<Hit>& first, int depth, TriangleCache* cache,
                             const SampleIndex& sample, const Escaped& escaped) const {
  VisibleHit visible;
  if (cache) {
    const TriangleSetup* triangle = first_visible(ray, t_near, t_far, footprint, first, cache, nullptr, visible);
    return shade(ray, visible, triangle, footprint, depth, cache, sample, escaped);
  }
  TriangleSetup scratch;  // only here: zeroing one costs as much as a cached hit's geometry
  const TriangleSetup* triangle = first_visible(ray, t_near, t_far, footprint, first, nullptr, &scratch, visible);
  return shade(ray, visible, triangle, footprint, depth, nullptr, sample, escaped);
}

glm::vec3 Tracer::radiance(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint, int depth,
                           TriangleCache* cache, const SampleIndex& sample) const {
  return trace_from(ray, t_near, t_far, footprint, scene_.intersect(ray.origin, ray.direction, t_near, t_far, ray_mask_),
                    depth, cache, sample, [&] { return environment_(ray.direction); });
}

glm::vec3 Tracer::radiance_after(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                                 const std::optional<Hit>& first, TriangleCache& cache, const SampleIndex& sample) const {
  return trace_from(ray, t_near, t_far, footprint, first, 0, &cache, sample, [&] { return environment_(ray.direction); });
}

glm::vec3 Tracer::radiance_after(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                                 const std::optional<Hit>& first, const glm::vec3& sky, TriangleCache& cache,
                                 const SampleIndex& sample) const {
  return trace_from(ray, t_near, t_far, footprint, first, 0, &cache, sample, [&] { return sky; });
}

std::optional<VisibleHit> Tracer::visible_hit(const Ray& ray, float t_near, float t_far,
                                              const RayFootprint& footprint) const {
  TriangleSetup scratch;
  VisibleHit visible;
  if (!first_visible(ray, t_near, t_far, footprint, scene_.intersect(ray.origin, ray.direction, t_near, t_far, ray_mask_),
                     nullptr, &scratch, visible))
    return std::nullopt;
  return visible;
}

const TriangleSetup* Tracer::first_visible(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                                           std::optional<Hit> hit, TriangleCache* cache, TriangleSetup* scratch,
                                           VisibleHit& out) const {
  for (int skipped = 0; skipped < kMaxPassThrough; ++skipped) {
    if (skipped > 0) hit = scene_.intersect(ray.origin, ray.direction, t_near, t_far, ray_mask_);
    if (!hit) return nullptr;
    const TraceInstance& instance = scene_.instance(hit->instance);
    const scene::Material& material = instance.draw.material;
    // Culling and hiding are decided before the texture is sampled: a skipped hit costs no texels.
    const bool hidden = instance.draw.reads_probe(hidden_probe_);
    if (!hidden) {
      const TriangleSetup* triangle = nullptr;
      if (cache) {
        triangle = &cache->get(scene_, hit->instance, hit->triangle);
      } else {
        *scratch = triangle_setup(instance, hit->instance, hit->triangle);
        triangle = scratch;
      }
      out.hit = *hit;
      surface_geometry(*triangle, *hit, ray, out.surface);
      SurfaceHit& surface = out.surface;
      if (surface.front_face || !instance.culling.cull_back) {
        sample_material(surface, *triangle, material, textures_.of(hit->instance), *hit, footprint);
        const bool cut_out = material.alpha_mode == scene::AlphaMode::Mask && surface.base_color.a < material.alpha_cutoff;
        if (!cut_out) return triangle;
      }
    }
    t_near = past(hit->t);
  }
  return nullptr;
}

SurfaceSample Tracer::surface_sample(const Ray& ray, const SurfaceHit& surface) {
  return {.position = surface.position, .normal = surface.shading_normal, .to_viewer = -ray.direction,
          .base_color = glm::vec3(surface.base_color), .metallic = surface.metallic, .roughness = surface.roughness,
          .occlusion = surface.occlusion, .emissive = surface.emissive};
}

glm::vec3 Tracer::projected(const SurfaceHit& surface) const {
  glm::vec3 projected(0.0f);
  for (const frame::ProjectorLight& p : projectors_)
    projected += frame::projector_contribution(p, surface.position, surface.shading_normal);
  return glm::vec3(surface.base_color) * projected;
}

Tracer::Reflection Tracer::reflection(const Ray& ray, const VisibleHit& visible, const TriangleSetup& triangle,
                                      const RayFootprint& footprint, int depth, const SampleIndex& sample) const {
  const TraceInstance& instance = scene_.instance(visible.hit.instance);
  Reflection out;
  if (!mixes_reflection(instance.draw)) return out;
  out.reflective = true;
  out.reflectivity = instance.draw.reflective->reflectivity;
  const SurfaceHit& surface = visible.surface;
  const glm::vec3 origin =
      offset_origin(surface.position, surface.front_face ? surface.geometric_normal : -surface.geometric_normal);
  const glm::vec3 mirror_direction = glm::normalize(glm::reflect(ray.direction, surface.shading_normal));
  const float roughness = surface.roughness;  // factor x the metallic-roughness texture's G, as the BRDF's
  // Roughness 0: the mirror direction, weight 1. Otherwise one sample of the GGX lobe, its weight
  // carrying G and the change from half-vector to light-direction density.
  out.ray = {.origin = origin, .direction = mirror_direction};
  out.weight = 1.0f;
  if (roughness > 0.0f) {
    const Uniform2 u = sample_uniform2(glossy_stream(depth), sample.item, sample.sample);
    const frame::GlossySample lobe =
        frame::sample_glossy_reflection(surface.shading_normal, -ray.direction, roughness, u.x, u.y);
    out.ray.direction = lobe.direction;
    out.weight = lobe.weight;
  }
  out.traced = !(out.weight <= 0.0f) && depth < settings_.max_depth;
  // A glossy ray keeps the mirror ray's footprint: the lobe's spread is no texture footprint.
  if (out.traced) out.footprint = reflect_footprint(triangle, surface, footprint);
  return out;
}

glm::vec3 Tracer::with_reflection(const glm::vec3& shaded, const Reflection& reflection, const glm::vec3& incoming) {
  if (!reflection.reflective) return shaded;
  if (reflection.weight <= 0.0f) return (1.0f - reflection.reflectivity) * shaded;
  return glm::mix(shaded, reflection.weight * incoming, reflection.reflectivity);
}

// `escaped()` is the environment along ray.direction: a ray that shows the sky shows it in this
// very direction (skipping a face changes t_near only).
template <typename Escaped>
glm::vec3 Tracer::shade(const Ray& ray, const VisibleHit& visible, const TriangleSetup* triangle,
                        const RayFootprint& footprint, int depth, TriangleCache* cache, const SampleIndex& sample,
                        const Escaped& escaped) const {
  if (!triangle) return escaped();
  glm::vec3 shaded = shade_surface(surface_sample(ray, visible.surface), *lights_, scene_ambient_);
  if (!projectors_.empty()) shaded += projected(visible.surface);
  if (!mixes_reflection(scene_.instance(visible.hit.instance).draw)) return shaded;  // most hits: no call below
  // Everything read from `triangle` is taken before the bounce, which may evict it from the cache.
  const Reflection r = reflection(ray, visible, *triangle, footprint, depth, sample);
  if (!r.reflective || r.weight <= 0.0f) return with_reflection(shaded, r, glm::vec3(0.0f));
  const glm::vec3 incoming = r.traced ? radiance(r.ray, 0.0f, std::numeric_limits<float>::infinity(), r.footprint,
                                                 depth + 1, cache, sample)
                                      : environment_(r.ray.direction);
  return with_reflection(shaded, r, incoming);
}

void Tracer::radiance_packet(const PacketRays& rays, int depth, TriangleCache& cache, std::span<glm::vec3> out) const {
  const size_t n = rays.count;
  if (n > kCoherentRays || out.size() < n)
    throw std::invalid_argument("Tracer::radiance_packet: more rays than kCoherentRays, or fewer outputs than rays");
  const RayLanes& ray_lanes = rays.ray_lanes();
  const HitLanes& first = rays.first;
  // Each lane's surface is resolved (lanes on one triangle together) into its own lane of
  // `packet`, then the lanes that see a surface (`lit`) are shaded together; a packet that sees
  // only the sky shades nothing.
  SurfacePacket packet;
  uint32_t lit = 0, reflective = 0;
  LaneSlots<Reflection> reflections;
  LaneSlots<glm::vec3> projected_light;
  // Lanes that hit one triangle whose surface resolve_triangle_lanes computes as first_visible
  // would (not hidden, no cut-out, normal map, mirror or projector) are resolved together; the
  // rest one by one below.
  uint32_t one_by_one = 0;
  uint32_t pending = first.hit & lanes_below(n);
  while (pending != 0) {
    const size_t lead = size_t(std::countr_zero(pending));
    const uint32_t instance_index = first.instance[lead], triangle_index = first.triangle[lead];
    uint32_t group = 0;
    for (size_t i = lead; i < n; ++i)
      group |= uint32_t(first.instance[i] == instance_index && first.triangle[i] == triangle_index) << i;
    group &= pending;
    pending &= ~group;
    const TraceInstance& instance = scene_.instance(instance_index);
    // A lane alone on its triangle too: a kernel pass over its lanes costs less than the one-ray
    // resolve (measured on probe-field, whose small boxes leave many lanes alone).
    const bool resolvable = projectors_.empty() &&
                            !instance.draw.reads_probe(hidden_probe_) && !mixes_reflection(instance.draw) &&
                            material_resolvable_in_lanes(instance.draw.material, textures_.of(instance_index));
    const TriangleSetup* triangle = resolvable ? &cache.get(scene_, instance_index, triangle_index) : nullptr;
    if (!triangle || !triangle_resolvable_in_lanes(*triangle)) {
      one_by_one |= group;
      continue;
    }
    const uint32_t resolved = resolve_triangle_lanes({.triangle = triangle, .material = &instance.draw.material,
                                                      .textures = &textures_.of(instance_index), .rays = &ray_lanes,
                                                      .footprints = &rays.footprints, .hits = &first, .lanes = group,
                                                      .cull_back = instance.culling.cull_back},
                                                     packet);
    lit |= resolved;
    one_by_one |= group & ~resolved;  // culled faces: first_visible passes the ray on
  }
  VisibleHit visible;
  for (const size_t i : each_lane(one_by_one)) {
    const Ray ray = ray_lanes.at(i);
    const RayFootprint footprint = rays.footprints.at(i);
    const TriangleSetup* triangle = first_visible(ray, rays.t_near, rays.t_far, footprint, first.at(i), &cache, nullptr, visible);
    if (!triangle) continue;
    packet.set(i, surface_sample(ray, visible.surface));
    lit |= 1u << i;
    if (!projectors_.empty()) projected_light.emplace(i, projected(visible.surface));
    if (mixes_reflection(scene_.instance(visible.hit.instance).draw)) {
      // Taken now: a later lane may evict `triangle` from the cache.
      reflections.emplace(i, reflection(ray, visible, *triangle, footprint, depth, rays.samples[i]));
      reflective |= 1u << i;
    }
  }
  if (lit != 0) {
    // Up to the last lit lane; the sky's lanes among them get a defined sample, never read back.
    packet.count = size_t(32 - std::countl_zero(lit));
    for (const size_t i : each_lane(lanes_below(packet.count) & ~lit)) packet.set(i, SurfaceSample{});
    packet.pad();
    glm::vec3 shaded[kCoherentRays];
    shade_surface_packet(packet, *lights_, scene_ambient_, std::span(shaded, packet.count));
    for (const size_t i : each_lane(lit)) out[i] = shaded[i];
  }
  if (!projectors_.empty())
    for (const size_t i : each_lane(lit)) out[i] += projected_light[i];

  // The lanes' mirror bounces, gathered into one packet of their own.
  glm::vec3 incoming[kCoherentRays];
  if (reflective != 0) {
    PacketRays bounce;
    size_t bounce_lane[kCoherentRays];
    for (const size_t i : each_lane(reflective)) {
      const Reflection& r = reflections[i];
      if (r.weight <= 0.0f) continue;
      if (!r.traced) {
        incoming[i] = environment_(r.ray.direction);
        continue;
      }
      const size_t b = bounce.count++;
      bounce.rays.set(b, r.ray);
      bounce.footprints.set(b, r.footprint);
      bounce.first.set(b, scene_.intersect(r.ray.origin, r.ray.direction, 0.0f, std::numeric_limits<float>::infinity(), ray_mask_));
      bounce.samples.emplace(b, rays.samples[i]);
      bounce_lane[b] = i;
    }
    if (bounce.count > 0) {
      bounce.rays.repeat_first_lane_from(bounce.count);
      bounce.footprints.repeat_first_lane_from(bounce.count);
      bounce.first.miss_from(bounce.count);
      bounce.t_near = 0.0f;
      bounce.t_far = std::numeric_limits<float>::infinity();
      glm::vec3 bounce_radiance[kCoherentRays];
      radiance_packet(bounce, depth + 1, cache, bounce_radiance);
      for (size_t b = 0; b < bounce.count; ++b) incoming[bounce_lane[b]] = bounce_radiance[b];
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if ((lit >> i & 1u) == 0) {
      out[i] = rays.has_sky ? *rays.sky[i] : environment_(glm::vec3(ray_lanes.dx[i], ray_lanes.dy[i], ray_lanes.dz[i]));
      continue;
    }
    if ((reflective >> i & 1u) == 0) continue;
    const Reflection& r = reflections[i];
    out[i] = with_reflection(out[i], r, r.weight <= 0.0f ? glm::vec3(0.0f) : incoming[i]);
  }
}

}  // namespace specula::raytrace
