#version 460
#include "demo/frame.glsl"
layout(set = 1, binding = 0) uniform textureCube environment;
layout(set = 1, binding = 1) uniform sampler environment_sampler;
layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(v_world - frame.eye.xyz);  // eye -> surface
  vec3 r = reflect(v, n);                        // r = v - 2 (n.v) n
  // The cube map was rendered (and tone mapped) from the sphere's centre this frame.
  vec3 reflected = texture(samplerCube(environment, environment_sampler), r).rgb;
  color = vec4(reflected * object.tint.rgb, 1.0);
}
