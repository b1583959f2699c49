#version 460
// prefilter.comp: a probe map's mip level k prefiltered for the GGX lobe of roughness r_k
// (engine/render/probe_filter.h, docs/probes.md "Glossy reflections"), for every mapping: the
// texel centre's direction N (envmap.glsl's inverse) is the lobe axis (split sum: n = v = r), and
// the level holds  sum over samples of L(l) n.l / sum of n.l,  h drawn from D(h) (n.h) (Hammersley
// points), L read from the unfiltered map's box pyramid at the level whose texels have the
// sample's solid angle (Křivánek and Colbert 2008: lod = 0.5 log2(omega_s / omega_p) + 1).
#extension GL_EXT_samplerless_texture_functions : require
#include "envmap.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform textureCube source_cube;        // cube maps: the pyramid, seamless
layout(set = 0, binding = 1) uniform texture2DArray source_layers;   // other maps
layout(set = 0, binding = 2) uniform sampler source_sampler;         // the lookup's: wraps s for panoramas
layout(set = 0, binding = 3, rgba16f) writeonly uniform image2DArray destination;
layout(push_constant) uniform Push {
  int mapping;      // ENVMAP_*
  int samples;      // lobe samples per texel
  float roughness;  // r_k
} pc;

const float PI = 3.14159265358979;

bool is_disc_map(int mapping) {  // envmap::is_disc_map
  return mapping == ENVMAP_HEMISPHERICAL || mapping == ENVMAP_SPHERICAL || mapping == ENVMAP_DUAL_PARABOLOID;
}

vec2 hammersley(uint i, uint n) { return vec2((float(i) + 0.5) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10); }

// The solid angle of one level-0 texel of the source at map coordinate (layer, uv).
float texel_solid_angle(int layer, vec2 uv, vec2 step) {
  const vec3 du = envmap_inverse(pc.mapping, layer, uv + vec2(0.5 * step.x, 0.0)) -
                  envmap_inverse(pc.mapping, layer, uv - vec2(0.5 * step.x, 0.0));
  const vec3 dv = envmap_inverse(pc.mapping, layer, uv + vec2(0.0, 0.5 * step.y)) -
                  envmap_inverse(pc.mapping, layer, uv - vec2(0.0, 0.5 * step.y));
  return max(length(cross(du, dv)), 1e-12);
}

vec3 source_radiance(vec3 d, float lod_bias_solid_angle) {
  if (pc.mapping == ENVMAP_CUBE) {
    const float face = float(textureSize(source_cube, 0).x);
    const vec3 a = abs(d);
    const float m = max(a.x, max(a.y, a.z));
    const float omega_p = 4.0 / (face * face) * m * m * m;
    const float lod = 0.5 * log2(max(lod_bias_solid_angle / omega_p, 1e-20)) + 1.0;
    return textureLod(samplerCube(source_cube, source_sampler), d, lod).rgb;
  }
  const EnvCoord c = envmap_forward(pc.mapping, d);
  const vec2 step = 1.0 / vec2(textureSize(source_layers, 0).xy);
  const float lod = 0.5 * log2(max(lod_bias_solid_angle / texel_solid_angle(c.layer, c.uv, step), 1e-20)) + 1.0;
  return textureLod(sampler2DArray(source_layers, source_sampler), vec3(c.uv, float(c.layer)), lod).rgb;
}

void main() {
  const ivec3 texel = ivec3(gl_GlobalInvocationID);
  const ivec2 size = imageSize(destination).xy;
  if (texel.x >= size.x || texel.y >= size.y) return;
  const vec2 uv = (vec2(texel.xy) + 0.5) / vec2(size);
  const int layer = texel.z;
  // Disc maps: alpha 0 marks the gutter outside the disc, as in level 0 (convert_cube.comp).
  const vec2 from_centre = uv - 0.5;
  const float alpha = is_disc_map(pc.mapping) && dot(from_centre, from_centre) > 0.25 ? 0.0 : 1.0;
  const vec3 n = envmap_inverse(pc.mapping, layer, uv);
  // A tangent frame around n (Duff et al. 2017), as frame/glossy_reflection.h.
  const float sign_z = n.z >= 0.0 ? 1.0 : -1.0;
  const float a0 = -1.0 / (sign_z + n.z);
  const float b0 = n.x * n.y * a0;
  const vec3 t = vec3(1.0 + sign_z * n.x * n.x * a0, sign_z * b0, -sign_z * n.x);
  const vec3 b = vec3(b0, sign_z + n.y * n.y * a0, -n.y);
  const float alpha_ggx = pc.roughness * pc.roughness;
  const float a2 = alpha_ggx * alpha_ggx;
  const uint count = uint(pc.samples);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (uint i = 0; i < count; ++i) {
    const vec2 u = hammersley(i, count);
    const float cos2 = (1.0 - u.x) / (1.0 + (a2 - 1.0) * u.x);
    const float cos_h = sqrt(clamp(cos2, 0.0, 1.0));
    const float sin_h = sqrt(max(0.0, 1.0 - cos_h * cos_h));
    const float phi = 2.0 * PI * u.y;
    const vec3 h = normalize(t * (sin_h * cos(phi)) + b * (sin_h * sin(phi)) + n * cos_h);
    const vec3 l = normalize(2.0 * dot(n, h) * h - n);
    const float n_l = dot(n, l);
    if (n_l <= 0.0) continue;
    // pdf(l) = D(h) (n.h) / (4 v.h) with v = n: D / 4.
    const float denominator = cos_h * cos_h * (a2 - 1.0) + 1.0;
    const float d = a2 / (PI * denominator * denominator);
    const float omega_s = 1.0 / (float(count) * d * 0.25 + 1e-20);
    sum += source_radiance(l, omega_s) * n_l;
    weight += n_l;
  }
  imageStore(destination, texel, vec4(weight > 0.0 ? sum / weight : vec3(0.0), alpha));
}
