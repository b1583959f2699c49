// Per-frame data of the forward renderer (engine/render/frame_uniforms.h), bind group 0.
#ifndef SPECULA_FORWARD_FRAME_GLSL
#define SPECULA_FORWARD_FRAME_GLSL
#include "forward/shading.glsl"
#include "forward/projector.glsl"

const int MAX_LIGHTS = 16;  // frame_uniforms.h kMaxLights
const int MAX_VIEWS = 6;    // frame_uniforms.h kMaxViews

layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj[MAX_VIEWS];          // view 0: the camera; probe passes: one per cube face
  mat4 inverse_view_proj[MAX_VIEWS];  // clip -> world, for the sky's view rays
  mat4 map_from_world;     // inverse of the environment's world-from-map rotation
  vec4 camera_position;    // xyz: the eye (the camera, or the probe centre in probe passes)
  vec4 view_forward;       // xyz: the camera's forward, hemispherical's viewer at infinity
  vec4 probe_range;        // probe passes: x near, y far
  vec4 ambient;            // rgb: the scene's settings.ambient
  vec4 environment;        // x: intensity, y: 1 when the scene has an environment, z: its mapping
  ivec4 light_count;       // x
  ShadingLight lights[MAX_LIGHTS];
  ivec4 projector_count;   // x
  ShadingProjector projectors[MAX_PROJECTORS];
} frame;
layout(set = 0, binding = 1) uniform texture2D environment_map;
layout(set = 0, binding = 2) uniform sampler environment_sampler;
// One texture per projector slot, bound once per frame; linear RGBA16F, clamp-to-border (black).
layout(set = 0, binding = 3) uniform texture2D projector_texture_0;
layout(set = 0, binding = 4) uniform texture2D projector_texture_1;
layout(set = 0, binding = 5) uniform texture2D projector_texture_2;
layout(set = 0, binding = 6) uniform texture2D projector_texture_3;
layout(set = 0, binding = 7) uniform sampler projector_sampler;

#include "envmap.glsl"

// Radiance of the distant environment seen along world direction d (black without one). Level 0
// only: a lat-long image's seam would otherwise pick a tiny mip where the derivative of s jumps.
vec3 environment_radiance(vec3 d) {
  if (frame.environment.y == 0.0) return vec3(0.0);
  vec3 m = mat3(frame.map_from_world) * d;
  EnvCoord c = envmap_forward(int(frame.environment.z), m);
  return textureLod(sampler2D(environment_map, environment_sampler), c.uv, 0.0).rgb * frame.environment.x;
}

vec3 sample_projector(int i, vec2 uv) {
  if (i == 0) return textureLod(sampler2D(projector_texture_0, projector_sampler), uv, 0.0).rgb;
  if (i == 1) return textureLod(sampler2D(projector_texture_1, projector_sampler), uv, 0.0).rgb;
  if (i == 2) return textureLod(sampler2D(projector_texture_2, projector_sampler), uv, 0.0).rgb;
  return textureLod(sampler2D(projector_texture_3, projector_sampler), uv, 0.0).rgb;
}

// texel * intensity * weight * max(n.l, 0) of projector i (projector_math.h projector_contribution).
vec3 projector_contribution(int i, vec3 p, vec3 n) {
  ShadingProjector pr = frame.projectors[i];
  vec3 uvw = projector_uv_weight(pr, p);
  if (!(uvw.z > 0.0)) return vec3(0.0);
  float n_dot_l = dot(n, projector_light_direction(pr, p));
  if (!(n_dot_l > 0.0)) return vec3(0.0);
  return sample_projector(i, uvw.xy) * (pr.params.w * uvw.z * n_dot_l);
}

#endif  // SPECULA_FORWARD_FRAME_GLSL
