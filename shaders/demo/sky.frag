#version 460
#include "demo/frame.glsl"
layout(location = 0) in vec3 v_world;
layout(location = 0) out vec4 color;
void main() { color = vec4(tone_map(sky_radiance(normalize(v_world - frame.eye.xyz))), 1.0); }
