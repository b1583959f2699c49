#include "raytrace/tracer.h"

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


// Fewer lanes on one triangle than this are resolved one by one: a group's own setup (gathering
// the lanes, padding them to four) outweighs the lanes it saves on a lone lane (probe-field's
// bake, whose small boxes leave many lanes alone on a triangle, ran slower with groups of one).
constexpr size_t kMinLanesOnATriangle = 2;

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
  const size_t n = rays.footprints.size();
  if (n > kCoherentRays || (!rays.rays.empty() && rays.rays.size() != n) || rays.first.size() != n ||
      rays.samples.size() != n || (!rays.sky.empty() && rays.sky.size() != n) || out.size() < n)
    throw std::invalid_argument("Tracer::radiance_packet: more rays than kCoherentRays, or spans of different sizes");
  const auto ray_of = [&](size_t i) -> const Ray& { return rays.rays.empty() ? rays.footprints[i].base : rays.rays[i]; };
  // Each lane's surface is resolved (lanes on one triangle together), then the shading inputs of
  // all of them are shaded together. Only the lanes that see a surface are shaded, packed
  // together (lane_of: their rays): a packet that mostly sees the sky shades no lanes for it.
  SurfacePacket packet;
  size_t lane_of[kCoherentRays];
  bool escaped[kCoherentRays], reflective[kCoherentRays];
  LaneSlots<Reflection> reflections;
  LaneSlots<glm::vec3> projected_light;
  bool any_reflective = false;
  size_t lit = 0;
  // Lanes that hit one triangle whose surface resolve_triangle_lanes computes as first_visible
  // would (not hidden, no cut-out, normal map, mirror or projector) are resolved together; the
  // rest, and lanes on a triangle no other lane hits, one by one below.
  size_t one_by_one[kCoherentRays], singles = 0;
  struct Group {
    uint32_t instance, triangle;
    size_t lanes[kCoherentRays];
    size_t count;
    bool resolvable;  // the instance's surface is one resolve_triangle_lanes computes
  };
  Group groups[kCoherentRays];
  size_t group_count = 0;
  for (size_t i = 0; i < n; ++i) {
    reflective[i] = false;
    // A ray with no first hit escapes (first_visible's answer) without the call: in an open
    // scene most lanes are sky.
    escaped[i] = !rays.first[i];
    if (escaped[i]) continue;
    const Hit& hit = *rays.first[i];
    size_t g = 0;
    while (g < group_count && (groups[g].instance != hit.instance || groups[g].triangle != hit.triangle)) ++g;
    if (g == group_count) {
      // Whether the lanes can take the group path is the instance's to say, once per group.
      const TraceInstance& instance = scene_.instance(hit.instance);
      groups[g].instance = hit.instance;
      groups[g].triangle = hit.triangle;
      groups[g].count = 0;
      groups[g].resolvable = projectors_.empty() && !instance.draw.reads_probe(hidden_probe_) &&
                             !mixes_reflection(instance.draw) &&
                             material_resolvable_in_lanes(instance.draw.material, textures_.of(hit.instance));
      ++group_count;
    }
    groups[g].lanes[groups[g].count++] = i;
  }
  for (size_t g = 0; g < group_count; ++g) {
    const Group& group = groups[g];
    const TriangleSetup* triangle = group.resolvable && group.count >= kMinLanesOnATriangle
                                        ? &cache.get(scene_, group.instance, group.triangle)
                                        : nullptr;
    if (!triangle || !triangle_resolvable_in_lanes(*triangle)) {
      for (size_t k = 0; k < group.count; ++k) one_by_one[singles++] = group.lanes[k];
      continue;
    }
    const TraceInstance& instance = scene_.instance(group.instance);
    TriangleLanes lanes;  // lane arrays left unset: an aggregate initialiser would zero them per group
    lanes.triangle = triangle;
    lanes.material = &instance.draw.material;
    lanes.textures = &textures_.of(group.instance);
    for (size_t k = 0; k < group.count; ++k) {
      const size_t i = group.lanes[k];
      const Ray& ray = ray_of(i);
      // surface_geometry's facing; a culled face passes the ray on, which first_visible follows.
      const bool front = glm::dot(triangle->front_normal, ray.direction) <= 0.0f;
      if (!front && instance.culling.cull_back) {
        one_by_one[singles++] = i;
        continue;
      }
      const size_t lane = lanes.count++;
      lanes.hits[lane] = &*rays.first[i];
      lanes.rays[lane] = &ray;
      lanes.footprints[lane] = &rays.footprints[i];
      lanes.front_face[lane] = front;
      lane_of[lit + lane] = i;
    }
    if (lanes.count == 0) continue;  // every lane saw a culled face
    resolve_triangle_lanes(lanes, packet, lit);
    lit += lanes.count;
  }
  VisibleHit visible;
  for (size_t s = 0; s < singles; ++s) {
    const size_t i = one_by_one[s];
    const Ray& ray = ray_of(i);
    const TriangleSetup* triangle =
        first_visible(ray, rays.t_near, rays.t_far, rays.footprints[i], rays.first[i], &cache, nullptr, visible);
    escaped[i] = triangle == nullptr;
    if (escaped[i]) continue;
    packet.set(lit, surface_sample(ray, visible.surface));
    lane_of[lit++] = i;
    if (!projectors_.empty()) projected_light.emplace(i, projected(visible.surface));
    if (mixes_reflection(scene_.instance(visible.hit.instance).draw)) {
      // Taken now: a later lane may evict `triangle` from the cache.
      reflections.emplace(i, reflection(ray, visible, *triangle, rays.footprints[i], depth, rays.samples[i]));
      reflective[i] = any_reflective = true;
    }
  }
  if (lit > 0) {
    packet.count = lit;
    packet.pad();
    glm::vec3 shaded[kCoherentRays];
    shade_surface_packet(packet, *lights_, scene_ambient_, std::span(shaded, lit));
    for (size_t j = 0; j < lit; ++j) out[lane_of[j]] = shaded[j];
  }
  if (!projectors_.empty())
    for (size_t i = 0; i < n; ++i)
      if (!escaped[i]) out[i] += projected_light[i];

  // The lanes' mirror bounces, gathered into one packet of their own.
  glm::vec3 incoming[kCoherentRays];
  if (any_reflective) {
    LaneSlots<Ray> bounce_rays;
    LaneSlots<RayFootprint> bounce_footprints;
    LaneSlots<std::optional<Hit>> bounce_first;
    LaneSlots<SampleIndex> bounce_samples;
    size_t bounce_lane[kCoherentRays];
    size_t bounces = 0;
    for (size_t i = 0; i < n; ++i) {
      if (!reflective[i]) continue;
      const Reflection& r = reflections[i];
      if (r.weight <= 0.0f) continue;
      if (!r.traced) {
        incoming[i] = environment_(r.ray.direction);
        continue;
      }
      bounce_rays.emplace(bounces, r.ray);
      bounce_footprints.emplace(bounces, r.footprint);
      bounce_first.emplace(bounces,
                           scene_.intersect(r.ray.origin, r.ray.direction, 0.0f, std::numeric_limits<float>::infinity(), ray_mask_));
      bounce_samples.emplace(bounces, rays.samples[i]);
      bounce_lane[bounces++] = i;
    }
    if (bounces > 0) {
      glm::vec3 bounce_radiance[kCoherentRays];
      radiance_packet({.rays = bounce_rays.first(bounces), .footprints = bounce_footprints.first(bounces),
                       .first = bounce_first.first(bounces), .samples = bounce_samples.first(bounces),
                       .t_near = 0.0f, .t_far = std::numeric_limits<float>::infinity()},
                      depth + 1, cache, bounce_radiance);
      for (size_t b = 0; b < bounces; ++b) incoming[bounce_lane[b]] = bounce_radiance[b];
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (escaped[i]) {
      out[i] = rays.sky.empty() ? environment_(ray_of(i).direction) : *rays.sky[i];
      continue;
    }
    if (!reflective[i]) continue;
    const Reflection& r = reflections[i];
    out[i] = with_reflection(out[i], r, r.weight <= 0.0f ? glm::vec3(0.0f) : incoming[i]);
  }
}

}  // namespace specula::raytrace
