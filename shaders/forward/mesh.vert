#version 460
// Forward pass vertex shader: object -> world -> clip. Normals by the inverse transpose, so
// non-uniform scale (the room's walls, stretched boxes) keeps them perpendicular.
// PARABOLOID: a dual-paraboloid probe pass (probe_paraboloid.glsl) instead of a view matrix.
#include "forward/frame.glsl"
#include "forward/object.glsl"
#ifdef PARABOLOID
#include "forward/probe_paraboloid.glsl"
#endif
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;
void main() {
  vec4 world = object.model * vec4(position, 1.0);
  v_world = world.xyz;
  v_normal = transpose(inverse(mat3(object.model))) * normal;
  v_uv = uv;
#ifdef PARABOLOID
  gl_Position = paraboloid_clip_position(world.xyz, object.view.y, gl_ClipDistance[0]);
#else
  gl_Position = frame.view_proj[forward_view_index()] * world;
#endif
}
