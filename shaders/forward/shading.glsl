// shading.glsl: the GLSL twin of engine/frame/shading_model.h, the one shading model of Specula.
// Same formulas, same constants, same order of operations; change both or neither (the ray
// tracer implements the CPU side and a parity test compares the two images).
//
//   radiance = emissive + base * (ambient + sum over lights of max(n.l, 0) * E_light)
//   directional: E = intensity (lux) * colour
//   point:       E = intensity (cd) * colour / d^2 * window(d)
//   spot:        point * smoothstep(cos(outer), cos(inner), cos(angle to axis))
//   window(d) = clamp(1 - (d / range)^4, 0, 1)^2 when a range is set, else 1
//   ambient = the scene's settings.ambient (frame.glsl's frame.ambient), default 0
// Display: exposure 1, Reinhard on luminance (c / (1 + L)); the sRGB render target applies the
// sRGB transfer curve when it stores the colour.
#ifndef SPECULA_FORWARD_SHADING_GLSL
#define SPECULA_FORWARD_SHADING_GLSL

const int LIGHT_DIRECTIONAL = 0;
const int LIGHT_POINT = 1;
const int LIGHT_SPOT = 2;

// One punctual light in world space (packed by engine/render/frame_uniforms.cpp).
struct ShadingLight {
  vec4 position_type;    // xyz: position (point, spot); w: LIGHT_*
  vec4 direction_range;  // xyz: unit direction the light travels (directional, spot); w: range, 0 = infinite
  vec4 radiance;         // rgb: colour * intensity
  vec4 cone;             // x: cos(outer half-angle), y: cos(inner half-angle) (spot only)
};

float range_window(float distance, float range) {
  if (range <= 0.0) return 1.0;
  float r = distance / range;
  float w = clamp(1.0 - r * r * r * r, 0.0, 1.0);
  return w * w;
}

float spot_factor(float cos_angle, float cos_outer, float cos_inner) {
  if (cos_inner <= cos_outer) return cos_angle >= cos_outer ? 1.0 : 0.0;
  float t = clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

vec3 tone_map(vec3 c) {
  float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
  return c / (1.0 + l);
}

// max(n.l, 0) * E of one light at surface point p with unit normal n.
vec3 light_contribution(ShadingLight light, vec3 p, vec3 n) {
  int type = int(light.position_type.w);
  if (type == LIGHT_DIRECTIONAL) {
    vec3 l = -light.direction_range.xyz;
    return max(dot(n, l), 0.0) * light.radiance.rgb;
  }
  vec3 to_light = light.position_type.xyz - p;
  float d = length(to_light);
  vec3 l = to_light / d;
  vec3 e = light.radiance.rgb / (d * d) * range_window(d, light.direction_range.w);
  if (type == LIGHT_SPOT) e *= spot_factor(dot(-l, light.direction_range.xyz), light.cone.x, light.cone.y);
  return max(dot(n, l), 0.0) * e;
}

#endif  // SPECULA_FORWARD_SHADING_GLSL
