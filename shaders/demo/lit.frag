#version 460
#include "demo/frame.glsl"
layout(set = 1, binding = 0) uniform texture2D albedo;
layout(set = 1, binding = 1) uniform sampler albedo_sampler;
layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 base = texture(sampler2D(albedo, albedo_sampler), v_uv).rgb * object.tint.rgb;
  float lambert = max(dot(n, -frame.light_dir.xyz), 0.0);
  vec3 lit = base * (frame.light_color.rgb * lambert + frame.light_color.a);
  color = vec4(tone_map(lit), 1.0);
}
