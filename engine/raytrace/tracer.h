#pragma once
// Radiance along a ray: the closest hit shaded by the shading model (lambert.h) with its inputs
// from surface_hit.h; reflective materials mix in the reflection term (frame/glossy_reflection.h:
// the true mirror reflection at roughness 0, else one GGX-lobe sample), traced recursively up to
// max_depth bounces; rays that leave the scene read the environment.
//
// Faces the rasterizer would not draw are passed through: back faces of single-sided materials
// (glTF back-face culling) and alpha-mask texels below the cutoff. Blend is drawn as opaque.
#include <glm/glm.hpp>

#include <memory>
#include <span>
#include <vector>

#include "frame/projector_math.h"
#include "raytrace/environment_radiance.h"
#include "raytrace/lambert.h"
#include "raytrace/lane_slots.h"
#include "raytrace/ray_footprint.h"
#include "raytrace/ray_lanes.h"
#include "raytrace/surface_hit.h"
#include "raytrace/texture_cache.h"
#include "raytrace/trace_scene.h"

namespace specula::raytrace {

struct TraceSettings {
  // Mirror bounces traced per path; a mirror hit with no bounce left reads the environment in
  // the mirrored direction instead (what a probe-less mirror shows). 0: mirrors only show it.
  int max_depth = 4;
};

// Skipped surfaces per ray before it counts as escaped: enough for any sane stack of culled faces,
// and a bound that keeps a ray between two coincident culled faces from looping.
inline constexpr int kMaxPassThrough = 64;

// Which sample of which pixel or texel a camera or probe ray is: a glossy bounce draws its lobe
// sample from a hash of these and the depth (sample_hash.h), so `--spp` samples differ and the
// bytes do not depend on threads.
struct SampleIndex {
  uint64_t item = 0;
  uint32_t sample = 0;
};

// Up to kCoherentRays rays whose first intersections are known (a bake's texel tile, or the mirror
// bounces of a packet), lane by lane (ray_lanes.h), for Tracer::radiance_packet. Lanes [0, count)
// of every member hold the rays; the lanes of rays, footprints and first past them are set too
// (ray_lanes.h), those of samples and sky need not be.
struct PacketRays {
  size_t count = 0;
  RayLanes rays;                // unit directions; not read when rays_are_bases
  bool rays_are_bases = false;  // each ray is its footprint's base ray (a bake's texels)
  FootprintLanes footprints;
  HitLanes first;               // scene().intersect(ray, t_near, t_far, ray_mask()) of each
  LaneSlots<SampleIndex> samples;
  // Where the environment along each ray is kept, when has_sky (a bake's cached sky); otherwise
  // looked up. Pointers, so that only the lanes that escape read it: in a room, none does.
  const glm::vec3* sky[kPacketLanes];
  bool has_sky = false;
  float t_near = 0.0f, t_far = 0.0f;

  const RayLanes& ray_lanes() const { return rays_are_bases ? footprints.base : rays; }
};

// The surface a ray sees: its hit and the surface's shading inputs.
struct VisibleHit {
  Hit hit;
  SurfaceHit surface;
};

class Tracer {
 public:
  Tracer(const TraceScene& scene, const TextureCache& textures, const EnvironmentRadiance& environment,
         std::span<const frame::LightData> lights, const glm::vec3& scene_ambient, const TraceSettings& settings,
         std::span<const frame::ProjectorLight> projectors = {});

  // Linear radiance arriving at ray.origin from ray.direction (unit); hits outside
  // [t_near, t_far] are ignored (beyond t_far the environment shows, as behind a far plane).
  // `cache`, when given, keeps the triangles hit for the next call: callers tracing neighbouring
  // rays on one thread pass one (surface_hit.h); the result is the same without it.
  glm::vec3 radiance(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint, int depth = 0,
                     TriangleCache* cache = nullptr, const SampleIndex& sample = {}) const;
  // The same for a ray whose first intersection is already known: `first` is what
  // scene().intersect(ray.origin, ray.direction, t_near, t_far, ray_mask()) gives (a bake traces
  // its texels in packets, TraceScene::intersect_coherent).
  glm::vec3 radiance_after(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                           const std::optional<Hit>& first, TriangleCache& cache, const SampleIndex& sample = {}) const;
  // ... and with the environment along ray.direction already known (a bake caches it per texel):
  // a ray that escapes, at once or past culled faces, returns `sky` instead of looking it up.
  glm::vec3 radiance_after(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                           const std::optional<Hit>& first, const glm::vec3& sky, TriangleCache& cache,
                           const SampleIndex& sample = {}) const;

  // radiance_after for every ray of `rays` at bounce `depth`, shaded as one packet: each ray's
  // surface is resolved alone (first_visible: culling, cut-outs, the material), then the lights
  // are evaluated across the rays together (packet_shading.h), and the mirror bounces of the
  // reflective ones are gathered into a packet of their own, shaded likewise at depth + 1.
  // out[i] is, to the bit, what radiance_after gives ray i (tests/raytrace/packet_bake_test.cpp).
  void radiance_packet(const PacketRays& rays, int depth, TriangleCache& cache, std::span<glm::vec3> out) const;

  // The first hit the rasterizer would draw (culled back faces and alpha cut-outs passed through);
  // nullopt when the ray escapes.
  std::optional<VisibleHit> visible_hit(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint) const;

  // This tracer as probe `probe` (index into FrameData::probes) sees the scene: without the draw
  // items that read it (DrawItem::probe == probe), mirror bounces included. A probe's surfaces
  // would otherwise see themselves from inside (a mirror sphere centred on its probe). -1: all.
  Tracer seen_by_probe(int probe) const;

  const TraceScene& scene() const { return scene_; }
  const EnvironmentRadiance& environment() const { return environment_; }
  // The ray mask of TraceScene::intersect that this tracer's rays carry.
  uint32_t ray_mask() const { return ray_mask_; }

 private:
  const TraceScene& scene_;
  const TextureCache& textures_;
  const EnvironmentRadiance& environment_;
  std::shared_ptr<const std::vector<ShadingLight>> lights_;  // shared by the copies seen_by_probe makes
  std::span<const frame::ProjectorLight> projectors_;  // textured lights (projector_math.h), exact per hit
  glm::vec3 scene_ambient_{0.0f};
  TraceSettings settings_;
  int hidden_probe_ = -1;          // seen_by_probe: draw items reading it are passed through
  uint32_t ray_mask_ = kMaskAll;   // ... and most of them never reported (trace_scene.h)

  // The first surface the rasterizer would draw, starting from the ray's first intersection `hit`,
  // written to `out`; returns its triangle's setup (from `cache`, or made in `scratch` where there
  // is no cache), or nullptr when the ray escapes. `out` is the caller's so that nothing is copied
  // per ray (an empty std::optional of it returned instead was zeroed whole every time).
  const TriangleSetup* first_visible(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                                     std::optional<Hit> hit, TriangleCache* cache, TriangleSetup* scratch,
                                     VisibleHit& out) const;
  // What a reflective surface mixes in: the reflected ray (the mirror ray at roughness 0, else one
  // GGX-lobe sample, frame/glossy_reflection.h) with its weight, and the mirror ray's footprint
  // when the ray is traced further (weight > 0 and a bounce left; otherwise the environment along
  // it shows). Made while `triangle` is still valid: a bounce may evict it from the cache.
  struct Reflection {
    bool reflective = false;   // false: the shaded radiance alone
    float reflectivity = 0.0f;
    float weight = 0.0f;       // <= 0: the sample fell below the surface, only (1 - reflectivity) of the radiance
    bool traced = false;
    Ray ray;
    RayFootprint footprint;
  };
  Reflection reflection(const Ray& ray, const VisibleHit& visible, const TriangleSetup& triangle,
                        const RayFootprint& footprint, int depth, const SampleIndex& sample) const;
  // `shaded` with the reflection mixed in; `incoming` is the radiance along reflection.ray.
  static glm::vec3 with_reflection(const glm::vec3& shaded, const Reflection& reflection, const glm::vec3& incoming);
  // The shading model's inputs at a surface seen along `ray`.
  static SurfaceSample surface_sample(const Ray& ray, const SurfaceHit& surface);
  // The projectors' light on a surface (a diffuse light on the base colour).
  glm::vec3 projected(const SurfaceHit& surface) const;

  // Shades the first visible surface from the ray's first intersection `first`, or `escaped()`.
  template <typename Escaped>
  glm::vec3 trace_from(const Ray& ray, float t_near, float t_far, const RayFootprint& footprint,
                       const std::optional<Hit>& first, int depth, TriangleCache* cache, const SampleIndex& sample,
                       const Escaped& escaped) const;
  // Shades `visible` on `triangle`, or returns escaped() when triangle is nullptr.
  template <typename Escaped>
  glm::vec3 shade(const Ray& ray, const VisibleHit& visible, const TriangleSetup* triangle, const RayFootprint& footprint,
                  int depth, TriangleCache* cache, const SampleIndex& sample, const Escaped& escaped) const;
};

}  // namespace specula::raytrace
