// Per-frame data of the procedural demo (engine/render/procedural_demo.cpp), set 0 binding 0.
// view_proj[i] is view i of a multiview pass (the six cube faces); the main pass uses view 0.
layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj[6];
  vec4 eye;            // xyz: camera (or probe) position in world space
  vec4 light_dir;      // xyz: direction the light travels, normalised
  vec4 light_color;    // rgb: irradiance of the directional light; a: ambient factor
} frame;

layout(push_constant) uniform Object {
  mat4 model;
  vec4 tint;           // rgb multiplies the surface colour; a: reflectivity for the mirror
} object;

// An analytic sky so the reflections have something to show: horizon haze, a blue zenith,
// a warm sun disc and a dark ground.
vec3 sky_radiance(vec3 d) {
  vec3 sun = -frame.light_dir.xyz;
  float up = d.y;
  vec3 zenith = vec3(0.18, 0.36, 0.80), horizon = vec3(0.78, 0.84, 0.92), ground = vec3(0.22, 0.20, 0.18);
  vec3 c = up > 0.0 ? mix(horizon, zenith, pow(up, 0.5)) : mix(horizon, ground, pow(-up, 0.35));
  c += vec3(4.0, 3.6, 3.0) * pow(max(dot(d, sun), 0.0), 800.0);
  return c;
}

// Tone map (exposure 1, Reinhard on luminance) before the sRGB target encodes the result.
vec3 tone_map(vec3 c) {
  float l = dot(c, vec3(0.2126, 0.7152, 0.0722));
  return c / (1.0 + l);
}
