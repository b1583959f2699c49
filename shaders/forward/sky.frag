#version 460
// The distant environment along each pixel's view ray, tone mapped like the surfaces.
#include "forward/frame.glsl"
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 color;
void main() {
  vec4 far_point = frame.inverse_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 d = normalize(far_point.xyz / far_point.w - frame.camera_position.xyz);
  color = vec4(tone_map(environment_radiance(d)), 1.0);
}
