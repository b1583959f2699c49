// Reflective surfaces read their probe here (bind group 2, render/probe_lookup.h): the probe's
// mapping through envmap.glsl, optional box-parallax correction, and the distant environment when
// the surface has no probe. Its uniforms are packed by render/probe_lookup.h.
#ifndef SPECULA_PROBE_LOOKUP_GLSL
#define SPECULA_PROBE_LOOKUP_GLSL
layout(set = 2, binding = 0) uniform ProbeLookup {
  vec4 centre;          // xyz: the probe's position (world)
  vec4 box_min;         // xyz: its parallax box (world)
  vec4 box_max;
  ivec4 mode;           // x: 1 a probe, 0 the distant environment; y: mapping; z: 1 parallax box present;
                        // w: the map's mip levels, level k prefiltered for roughness k / (w - 1)
  mat4 map_from_world;  // the map's frame (hemispherical: the camera's eye frame when it was made)
} probe;
layout(set = 2, binding = 1) uniform textureCube probe_cube;        // cube probes
layout(set = 2, binding = 2) uniform texture2DArray probe_layers;   // every other mapping
layout(set = 2, binding = 3) uniform sampler probe_sampler;
layout(set = 2, binding = 5) uniform textureCube probe_cube_mirror;  // cube probes: level 0 and its box mips
layout(set = 2, binding = 4) uniform texture2D environment_brdf;  // E(n.v, roughness) in red (render/environment_brdf.h)
const float ENVIRONMENT_BRDF_SIDE = 32.0;                         // kEnvironmentBrdfSide

// Where the ray p + t d (t > 0) leaves the box, from inside: the far side's nearest plane.
vec3 box_exit_point(vec3 p, vec3 d, vec3 box_min, vec3 box_max) {
  vec3 inv = 1.0 / d;  // infinities for zero components make their planes never the nearest
  vec3 t_far = max((box_min - p) * inv, (box_max - p) * inv);
  float t = min(min(t_far.x, t_far.y), t_far.z);
  return p + max(t, 0.0) * d;
}

// Radiance reflected towards the eye at surface point p with unit normal n. r: the reflection of
// the true view ray. Hemispherical maps assume a viewer at infinity (docs/mappings.md): their
// lookup reflects the camera's forward direction instead of the per-pixel view ray. Roughness 0
// reads level 0 as a mirror always did; above it, the level prefiltered for that roughness
// (render/probe_filter.h), between levels linearly.
vec3 probe_radiance(vec3 p, vec3 n, vec3 r, bool parallax, float roughness) {
  if (probe.mode.x == 0) return environment_radiance(r);
  int mapping = probe.mode.y;
  vec3 d = mapping == ENVMAP_HEMISPHERICAL ? reflect(normalize(frame.view_forward.xyz), n) : r;
  if (parallax && probe.mode.z != 0) d = box_exit_point(p, d, probe.box_min.xyz, probe.box_max.xyz) - probe.centre.xyz;
  vec3 m = mat3(probe.map_from_world) * d;
  const float level = roughness * float(max(probe.mode.w - 1, 0));
  // Cube: seamless filtering; a mirror's lookup keeps the implicit LOD over level 0's box mips
  // (the prefilter's pyramid). The one-image maps' mirrors use level 0, because their seams
  // (equirect's s = 0, octahedral folds) make screen-space derivatives jump.
  if (mapping == ENVMAP_CUBE) {
    if (roughness <= 0.0) return texture(samplerCube(probe_cube_mirror, probe_sampler), m).rgb;
    return textureLod(samplerCube(probe_cube, probe_sampler), m, level).rgb;
  }
  EnvCoord c = envmap_forward(mapping, m);
  return textureLod(sampler2DArray(probe_layers, probe_sampler), vec3(c.uv, float(c.layer)), level).rgb;
}

// The reflection term (frame/glossy_reflection.h) by the split sum: the prefiltered radiance times
// E(n.v, roughness). v: eye -> surface. At roughness 0 exactly the mirror's lookup.
vec3 probe_reflection(vec3 p, vec3 n, vec3 v, bool parallax, float roughness) {
  const vec3 prefiltered = probe_radiance(p, n, reflect(v, n), parallax, roughness);
  if (roughness <= 0.0) return prefiltered;
  const vec2 at = (vec2(clamp(dot(n, -v), 0.0, 1.0), clamp(roughness, 0.0, 1.0)) * (ENVIRONMENT_BRDF_SIDE - 1.0) + 0.5) /
                  ENVIRONMENT_BRDF_SIDE;
  return prefiltered * textureLod(sampler2D(environment_brdf, probe_sampler), at, 0.0).r;
}
#endif  // SPECULA_PROBE_LOOKUP_GLSL
