#version 460
#include "common/multiview.glsl"
#include "demo/frame.glsl"
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;
void main() {
  vec4 world = object.model * vec4(position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(object.model) * normal;  // models are rotated and uniformly scaled only
  v_uv = uv;
  gl_Position = frame.view_proj[SPECULA_VIEW_INDEX] * world;
}
