#include "raytrace/trace_scene.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include "raytrace/ray_lanes.h"

namespace specula::raytrace {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

bool same_primitive(const frame::DrawItem& a, const frame::DrawItem& b) {
  return a.asset == b.asset && a.mesh == b.mesh && a.primitive == b.primitive;
}

void set_transform(RTCGeometry instance, const glm::mat4& world) {
  rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, glm::value_ptr(world));
  rtcCommitGeometry(instance);
}

constexpr int kMaskedProbes = 31;  // bits 1..31; bit 0 is everything else

// The widest packet Embree traces natively here (16, 8 or 4; 1: no packets, e.g. an Embree built
// without them). Wider calls than that are split by Embree itself, so asking for more buys nothing.
int native_packet_width(RTCDevice device) {
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) return 4;
  return 1;
}

// Embree's hit record (single ray or lane i of a packet) as a Hit.
Hit to_hit(unsigned instance, unsigned triangle, float u, float v, float t) {
  return Hit{.instance = instance, .triangle = triangle, .u = u, .v = v, .t = t};
}

// Rays [0, count) of `rays` in packets of N (RTCRayHitN, rtcIntersectN), the last one partial
// (its idle lanes masked off by `valid`, given a defined ray all the same).
template <int N, typename RayHitN, typename IntersectN>
void intersect_packets(RTCScene scene, IntersectN intersect, const RayLanes& rays, size_t count, float t_near,
                       float t_far, uint32_t mask, HitLanes& hits) {
  uint32_t hit = 0;
  for (size_t first = 0; first < count; first += size_t(N)) {
    const size_t lanes = std::min(count - first, size_t(N));
    RayHitN rh;
    alignas(64) int valid[N];
    for (size_t i = 0; i < size_t(N); ++i) {
      const size_t l = first + i;
      const bool active = i < lanes;
      valid[i] = active ? -1 : 0;
      rh.ray.org_x[i] = active ? rays.ox[l] : 0.0f;
      rh.ray.org_y[i] = active ? rays.oy[l] : 0.0f;
      rh.ray.org_z[i] = active ? rays.oz[l] : 0.0f;
      rh.ray.dir_x[i] = active ? rays.dx[l] : 0.0f;
      rh.ray.dir_y[i] = active ? rays.dy[l] : 0.0f;
      rh.ray.dir_z[i] = active ? rays.dz[l] : 1.0f;
      rh.ray.tnear[i] = t_near;
      rh.ray.tfar[i] = t_far;
      rh.ray.time[i] = 0.0f;
      rh.ray.mask[i] = mask;
      rh.ray.id[i] = uint32_t(i);
      rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring texels: packet traversal pays
    intersect(valid, scene, &context, &rh);
    for (size_t i = 0; i < lanes; ++i) {
      const size_t l = first + i;
      // A miss leaves Embree's hit fields unwritten; its lane gets zeros.
      const bool found = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
      hits.instance[l] = found ? rh.hit.instID[0][i] : 0u;
      hits.triangle[l] = found ? rh.hit.primID[i] : 0u;
      hits.u[l] = found ? rh.hit.u[i] : 0.0f;
      hits.v[l] = found ? rh.hit.v[i] : 0.0f;
      hits.t[l] = found ? rh.ray.tfar[i] : 0.0f;
      hit |= uint32_t(found) << l;
    }
  }
  hits.hit = hit;
  hits.miss_from(count);
}

}  // namespace

uint32_t instance_mask(int probe) { return probe >= 0 && probe < kMaskedProbes ? 2u << probe : 1u; }

uint32_t ray_mask_without(int probe) { return probe >= 0 && probe < kMaskedProbes ? ~(2u << probe) : kMaskAll; }

TraceInstance make_trace_instance(const frame::DrawItem& draw) {
  TraceInstance out;
  out.draw = draw;
  const glm::mat3 linear(draw.world);
  const float det = glm::determinant(linear);
  // A singular matrix (scale 0) flattens the object: its normals are meaningless, keep them finite.
  out.normal_matrix = std::abs(det) > std::numeric_limits<float>::min() ? glm::transpose(glm::inverse(linear)) : glm::mat3(1.0f);
  out.culling = frame::face_culling(draw);
  out.front_face_sign = out.culling.mirrored ? -1.0f : 1.0f;
  out.traced = draw.asset != nullptr && draw.geometry().triangle_count() > 0;
  return out;
}

TraceScene::TraceScene(const frame::FrameData& frame, const TraceSceneOptions& options) : options_(options) {
  const int widest = std::min(native_packet_width(device_.get()), options.max_packet_width);
  packet_width_ = widest >= 16 ? 16 : widest >= 8 ? 8 : widest >= 4 ? 4 : 1;
  build(frame);
}

TraceScene::~TraceScene() { release(); }

void TraceScene::release() {
  for (RTCGeometry g : instance_geometries_)
    if (g != nullptr) rtcReleaseGeometry(g);
  instance_geometries_.clear();
  if (top_ != nullptr) rtcReleaseScene(top_);
  top_ = nullptr;
  for (auto& [key, scene] : bottom_levels_) rtcReleaseScene(scene);
  bottom_levels_.clear();
  instances_.clear();
  triangle_count_ = 0;
}

RTCScene TraceScene::bottom_level(const frame::DrawItem& draw) {
  const PrimitiveKey key{draw.asset.get(), draw.mesh, draw.primitive};
  if (auto it = bottom_levels_.find(key); it != bottom_levels_.end()) return it->second;
  const scene::Primitive& p = draw.geometry();
  RTCDevice device = device_.get();
  RTCGeometry mesh = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               sizeof(glm::vec3), p.positions.size()));
  auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(uint32_t), p.triangle_count()));
  check_embree(device, "rtcSetNewGeometryBuffer");
  std::memcpy(vertices, p.positions.data(), p.positions.size() * sizeof(glm::vec3));
  std::memcpy(indices, p.indices.data(), p.triangle_count() * 3 * sizeof(uint32_t));
  rtcCommitGeometry(mesh);
  RTCScene scene = rtcNewScene(device);
  rtcAttachGeometry(scene, mesh);
  rtcReleaseGeometry(mesh);
  rtcCommitScene(scene);
  check_embree(device, "building a primitive's BVH");
  bottom_levels_.emplace(key, scene);
  return scene;
}

void TraceScene::build(const frame::FrameData& frame) {
  RTCDevice device = device_.get();
  top_ = rtcNewScene(device);
  if (options_.dynamic) {
    rtcSetSceneFlags(top_, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(top_, RTC_BUILD_QUALITY_LOW);
  }
  instances_.reserve(frame.draws.size());
  instance_geometries_.assign(frame.draws.size(), nullptr);
  for (uint32_t i = 0; i < frame.draws.size(); ++i) {
    instances_.push_back(make_trace_instance(frame.draws[i]));
    if (!instances_[i].traced) continue;
    RTCGeometry instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, bottom_level(frame.draws[i]));
    rtcSetGeometryTimeStepCount(instance, 1);
    rtcSetGeometryMask(instance, instance_mask(frame.draws[i].probe));
    set_transform(instance, frame.draws[i].world);
    rtcAttachGeometryByID(top_, instance, i);  // instance id == draw index
    instance_geometries_[i] = instance;
    triangle_count_ += frame.draws[i].geometry().triangle_count();
  }
  rtcCommitScene(top_);
  check_embree(device, "building the top-level BVH");
}

UpdateCost TraceScene::rebuild(const frame::FrameData& frame) {
  const auto start = std::chrono::steady_clock::now();
  release();
  build(frame);
  return {.milliseconds = milliseconds_since(start), .moved_instances = uint32_t(instances_.size()), .rebuilt = true};
}

UpdateCost TraceScene::update(const frame::FrameData& frame) {
  bool same_layout = frame.draws.size() == instances_.size();
  for (size_t i = 0; same_layout && i < instances_.size(); ++i)
    same_layout = same_primitive(frame.draws[i], instances_[i].draw);
  if (!same_layout) return rebuild(frame);

  const auto start = std::chrono::steady_clock::now();
  UpdateCost cost;
  bool recommit = false;
  for (uint32_t i = 0; i < instances_.size(); ++i) {
    const bool moved = frame.draws[i].world != instances_[i].draw.world;
    const bool remasked = frame.draws[i].probe != instances_[i].draw.probe;
    instances_[i] = make_trace_instance(frame.draws[i]);  // materials may change without moving
    if (instance_geometries_[i] == nullptr) continue;
    if (remasked) {
      rtcSetGeometryMask(instance_geometries_[i], instance_mask(frame.draws[i].probe));
      rtcCommitGeometry(instance_geometries_[i]);
      recommit = true;
    }
    if (!moved) continue;
    set_transform(instance_geometries_[i], frame.draws[i].world);
    ++cost.moved_instances;
  }
  if (cost.moved_instances > 0 || recommit) rtcCommitScene(top_);
  check_embree(device_.get(), "updating instance transforms");
  cost.milliseconds = milliseconds_since(start);
  return cost;
}

std::optional<Hit> TraceScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float t_near,
                                         float t_far, uint32_t mask) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x;
  rh.ray.org_y = origin.y;
  rh.ray.org_z = origin.z;
  rh.ray.tnear = t_near;
  rh.ray.dir_x = direction.x;
  rh.ray.dir_y = direction.y;
  rh.ray.dir_z = direction.z;
  rh.ray.time = 0.0f;
  rh.ray.tfar = t_far;
  rh.ray.mask = mask;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(top_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return to_hit(rh.hit.instID[0], rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar);
}

void TraceScene::intersect_coherent(const RayLanes& rays, size_t count, float t_near, float t_far, uint32_t mask,
                                    HitLanes& hits) const {
  if (count > kCoherentRays) throw std::invalid_argument("TraceScene::intersect_coherent: more rays than kCoherentRays");
  switch (packet_width_) {
    case 16:
      return intersect_packets<16, RTCRayHit16>(top_, rtcIntersect16, rays, count, t_near, t_far, mask, hits);
    case 8:
      return intersect_packets<8, RTCRayHit8>(top_, rtcIntersect8, rays, count, t_near, t_far, mask, hits);
    case 4:
      return intersect_packets<4, RTCRayHit4>(top_, rtcIntersect4, rays, count, t_near, t_far, mask, hits);
    default:
      for (size_t i = 0; i < count; ++i) hits.set(i, intersect(rays.at(i).origin, rays.at(i).direction, t_near, t_far, mask));
      hits.miss_from(count);
  }
}

}  // namespace specula::raytrace
