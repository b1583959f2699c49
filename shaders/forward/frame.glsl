// Per-frame data of the forward renderer (engine/render/frame_uniforms.h), bind group 0.
#ifndef SPECULA_FORWARD_FRAME_GLSL
#define SPECULA_FORWARD_FRAME_GLSL
#include "forward/shading.glsl"

const int MAX_LIGHTS = 16;  // frame_uniforms.h kMaxLights

layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  mat4 inverse_view_proj;  // clip -> world, for the sky's view rays
  mat4 map_from_world;     // inverse of the environment's world-from-map rotation
  vec4 camera_position;    // xyz
  vec4 ambient;            // rgb: kAmbient + the scene's settings.ambient
  vec4 environment;        // x: intensity, y: 1 when the scene has an environment, z: its mapping
  ivec4 light_count;       // x
  ShadingLight lights[MAX_LIGHTS];
} frame;
layout(set = 0, binding = 1) uniform texture2D environment_map;
layout(set = 0, binding = 2) uniform sampler environment_sampler;

#include "envmap.glsl"

// Radiance of the distant environment seen along world direction d (black without one). Level 0
// only: a lat-long image's seam would otherwise pick a tiny mip where the derivative of s jumps.
vec3 environment_radiance(vec3 d) {
  if (frame.environment.y == 0.0) return vec3(0.0);
  vec3 m = mat3(frame.map_from_world) * d;
  EnvCoord c = envmap_forward(int(frame.environment.z), m);
  return textureLod(sampler2D(environment_map, environment_sampler), c.uv, 0.0).rgb * frame.environment.x;
}

#endif  // SPECULA_FORWARD_FRAME_GLSL
