#version 460
// The distant environment along each pixel's view ray, tone mapped like the surfaces
// (LINEAR_OUTPUT: linear radiance, for probe passes). PARABOLOID: the ray of a dual-paraboloid
// map's texel instead of a view matrix.
#include "forward/frame.glsl"
layout(location = 0) in vec2 v_ndc;
layout(location = 1) flat in ivec2 v_view;
layout(location = 0) out vec4 color;
void main() {
#ifdef PARABOLOID
  vec3 d = envmap_dual_paraboloid_inverse(v_view.y, 0.5 * v_ndc + 0.5);
#else
  vec4 far_point = frame.inverse_view_proj[v_view.x] * vec4(v_ndc, 1.0, 1.0);
  vec3 d = normalize(far_point.xyz / far_point.w - frame.camera_position.xyz);
#endif
  vec3 radiance = environment_radiance(d);
#ifdef LINEAR_OUTPUT
  color = vec4(radiance, 1.0);
#else
  color = vec4(tone_map(radiance), 1.0);
#endif
}
