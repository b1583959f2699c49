#pragma once
// Up to kCoherentRays rays, their footprints and their first hits in structure-of-arrays form:
// what a packet's lanes read as vectors. Embree traces and answers a packet in this form
// (RTCRayHit16), so a bake's tile goes from its texels to Embree and on to the resolve without
// one Ray, RayFootprint or std::optional<Hit> per lane; those are built only for the lanes the
// one-ray resolve takes. Lane i of every array is ray i. Arrays are left uninitialised on
// construction, since zeroing kilobytes per packet cost more than filling them: a packet sets
// all its lanes, those past its rays too (repeat_first_lane_from, and misses from
// TraceScene::intersect_coherent), because lane code reads whole vectors. Each array is one
// AVX-512 vector.
#include <glm/glm.hpp>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "raytrace/ray_footprint.h"
#include "raytrace/trace_scene.h"

namespace specula::raytrace {

inline constexpr size_t kPacketLanes = kCoherentRays;
static_assert(kPacketLanes <= 32, "lane masks are 32-bit");

// Lanes [0, count) of a packet as a mask.
inline uint32_t lanes_below(size_t count) { return count >= 32 ? ~0u : (1u << count) - 1u; }

struct RayLanes {
  alignas(64) float ox[kPacketLanes], oy[kPacketLanes], oz[kPacketLanes];
  alignas(64) float dx[kPacketLanes], dy[kPacketLanes], dz[kPacketLanes];

  Ray at(size_t i) const { return {.origin = {ox[i], oy[i], oz[i]}, .direction = {dx[i], dy[i], dz[i]}}; }
  void set(size_t i, const Ray& ray) {
    set_origin(i, ray.origin);
    set_direction(i, ray.direction);
  }
  void set_origin(size_t i, const glm::vec3& o) { ox[i] = o.x, oy[i] = o.y, oz[i] = o.z; }
  void set_direction(size_t i, const glm::vec3& d) { dx[i] = d.x, dy[i] = d.y, dz[i] = d.z; }
  // Every lane's origin `o` (a probe's rays all start at its centre).
  void set_origins(const glm::vec3& o) {
    for (size_t i = 0; i < kPacketLanes; ++i) set_origin(i, o);
  }
  // Lanes from `count` (at least 1) on as copies of lane 0, so that lane code reading whole
  // vectors reads set values.
  void repeat_first_lane_from(size_t count) {
    for (size_t i = count; i < kPacketLanes; ++i) set(i, at(0));
  }
};

// Each ray's footprint (ray_footprint.h): base, dx and dy of RayFootprint, lane by lane.
struct FootprintLanes {
  RayLanes base, right, below;  // RayFootprint's base, dx, dy
  uint32_t valid = 0;           // bit i: lane i has a footprint

  RayFootprint at(size_t i) const {
    return {.base = base.at(i), .dx = right.at(i), .dy = below.at(i), .valid = (valid >> i & 1u) != 0};
  }
  void set(size_t i, const RayFootprint& f) {
    base.set(i, f.base);
    right.set(i, f.dx);
    below.set(i, f.dy);
    valid = f.valid ? valid | 1u << i : valid & ~(1u << i);
  }
  // Lanes from `count` (at least 1) on as copies of lane 0's rays, without a footprint.
  void repeat_first_lane_from(size_t count) {
    base.repeat_first_lane_from(count);
    right.repeat_first_lane_from(count);
    below.repeat_first_lane_from(count);
    valid &= lanes_below(count);
  }
};

// The first hits of a packet's rays; a lane's fields hold a hit only where `hit` has its bit.
struct HitLanes {
  alignas(64) uint32_t instance[kPacketLanes], triangle[kPacketLanes];
  alignas(64) float u[kPacketLanes], v[kPacketLanes], t[kPacketLanes];
  uint32_t hit = 0;  // bit i: ray i hit something

  bool hits(size_t i) const { return (hit >> i & 1u) != 0; }
  std::optional<Hit> at(size_t i) const {
    if (!hits(i)) return std::nullopt;
    return Hit{.instance = instance[i], .triangle = triangle[i], .u = u[i], .v = v[i], .t = t[i]};
  }
  // Lanes from `count` on as misses.
  void miss_from(size_t count) {
    for (size_t i = count; i < kPacketLanes; ++i) set(i, std::nullopt);
  }
  void set(size_t i, const std::optional<Hit>& h) {
    if (!h) {
      hit &= ~(1u << i);
      instance[i] = triangle[i] = 0, u[i] = v[i] = t[i] = 0.0f;  // set: lane code reads whole vectors
      return;
    }
    hit |= 1u << i;
    instance[i] = h->instance, triangle[i] = h->triangle, u[i] = h->u, v[i] = h->v, t[i] = h->t;
  }
};

// Lane indices of the set bits of `mask`, lowest first: for (size_t i : each_lane(mask)).
class each_lane {
 public:
  explicit each_lane(uint32_t mask) : mask_(mask) {}
  struct iterator {
    uint32_t rest;
    size_t operator*() const { return size_t(std::countr_zero(rest)); }
    iterator& operator++() {
      rest &= rest - 1u;
      return *this;
    }
    bool operator!=(const iterator& other) const { return rest != other.rest; }
  };
  iterator begin() const { return {mask_}; }
  iterator end() const { return {0u}; }

 private:
  uint32_t mask_;
};

}  // namespace specula::raytrace
