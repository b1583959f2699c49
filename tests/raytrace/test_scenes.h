#pragma once
// Scenes built in code for the ray tracer's tests (FrameData by hand, geometry from
// frame/procedural_mesh.h), so that every expected value is analytic.
#include <glm/glm.hpp>

#include <memory>

#include "envmap/env_map.h"
#include "frame/frame_data.h"
#include "frame/procedural_mesh.h"
#include "raytrace/tracer.h"

namespace specula::raytrace::test {

// An asset with one mesh of one primitive; optionally a base-colour texture (RGBA8 sRGB with the
// given mip chain, repeat wrap, linear filters).
std::shared_ptr<scene::ImportedScene> asset_from_mesh(const frame::MeshData& mesh);

// A quad in the xz plane from -half to +half, facing +y, uvs 0..1 (u along +x, v along +z).
frame::MeshData make_quad(float half);

frame::DrawItem draw_of(std::shared_ptr<const scene::ImportedScene> asset, const glm::mat4& world,
                         const glm::vec3& base_color, const glm::vec3& emissive = glm::vec3(0.0f));

// A camera at `eye` looking at `target`, +y up, 60 degree vertical field of view.
frame::CameraData look_at_camera(const glm::vec3& eye, const glm::vec3& target, uint32_t width, uint32_t height,
                                  float fov_y_degrees = 60.0f);

// An environment map whose radiance is `radiance` in every direction.
envmap::EnvMap uniform_envmap(envmap::Mapping mapping, int size, const glm::vec3& radiance);
// An equirect map with smooth, direction-dependent radiance (r, g, b) = 0.5 + 0.5 * direction of the
// texel centre, so lookups in different directions give different answers.
envmap::EnvMap gradient_envmap(int size);

// Whether the ray from `origin` along `d` passes where two objects meet (a box's edge on the
// floor, a silhouette), as `tracer` sees them (its ray mask and hidden probe readers, culled faces
// passed through): rays turned 1 mrad off it, well inside a texel, do not all see one instance.
// Both surfaces there lie at the same distance, and which one Embree reports depends on the BVH's
// order and the packet width: two traces that disagree there are both right.
bool between_objects(const Tracer& tracer, const glm::vec3& origin, const glm::vec3& d, float t_near, float t_far);

}  // namespace specula::raytrace::test
