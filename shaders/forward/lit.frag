#version 460
// Forward pass fragment shader: glTF metallic-roughness lights and ambient (shading.glsl), the shading
// normal through the normal texture (normal_mapped) for lights and reflection alike, base colour = factor ×
// base-colour texture × COLOR_0, emission = factor × emissive texture (glTF), and for reflective materials (REFLECTIVE defined) the probe's reflection (or the
// distant environment) mixed in by reflectivity: the reflection term of frame/glossy_reflection.h,
// split-sum (probe_lookup.glsl), at the material's roughness (factor x metallic-roughness texture's G). Outputs tone-mapped linear colour; the sRGB
// target encodes it. LINEAR_OUTPUT (probe passes): linear radiance, tone mapped when looked up.
// BATCHED: the material from set 1's table and the texture from its atlas tile (batch.glsl); such
// passes never see an emissive, metallic-roughness, occlusion or normal texture (batch_buffers.cpp refuses them).
#include "forward/frame.glsl"
#ifdef REFLECTIVE
#include "forward/probe_lookup.glsl"
#endif
#ifdef BATCHED
#include "forward/atlas_sampling.glsl"
layout(location = 3) flat in uint v_material;
layout(location = 4) flat in vec4 v_tile_rect;
layout(location = 5) flat in ivec4 v_tile_wrap;
layout(location = 6) flat in int v_tile_blend;
#else
layout(set = 1, binding = 0) uniform Material {
  vec4 base_color;             // linear factor
  vec4 emissive_reflectivity;  // rgb: emissive; a: reflectivity (0 unless reflective)
  vec4 uv_transform_s;         // KHR_texture_transform rows: u' = dot(s.xyz, (u, v, 1))
  vec4 uv_transform_t;         //                             v' = dot(t.xyz, (u, v, 1)); w: uv set (texCoord)
  vec4 flags;                  // x: has base texture; y: double-sided; z: alpha mask cutoff (< 0: opaque);
                               // w: box-parallax correction of the reflection
  vec4 emissive_uv_transform_s;  // the emissive texture's rows as above; w: has emissive texture
  vec4 emissive_uv_transform_t;  // w: its uv set
  vec4 pbr;                      // x: metallic factor, y: roughness factor, z: normal scale, w: occlusion strength
  vec4 metallic_roughness_uv_transform_s;  // as above; w: has metallic-roughness texture (linear: G roughness, B metallic)
  vec4 metallic_roughness_uv_transform_t;  // w: its uv set
  vec4 occlusion_uv_transform_s;  // as above; w: has occlusion texture (linear: R)
  vec4 occlusion_uv_transform_t;  // w: its uv set
  vec4 normal_uv_transform_s;     // as above; w: has normal texture (linear RGB, scale in pbr.z)
  vec4 normal_uv_transform_t;     // w: its uv set
} material;
layout(set = 1, binding = 1) uniform texture2D base_color_texture;
layout(set = 1, binding = 2) uniform sampler base_color_sampler;
layout(set = 1, binding = 3) uniform texture2D emissive_texture;
layout(set = 1, binding = 4) uniform sampler emissive_sampler;
layout(set = 1, binding = 5) uniform texture2D metallic_roughness_texture;
layout(set = 1, binding = 6) uniform sampler metallic_roughness_sampler;
layout(set = 1, binding = 7) uniform texture2D occlusion_texture;
layout(set = 1, binding = 8) uniform sampler occlusion_sampler;
layout(set = 1, binding = 9) uniform texture2D normal_texture;
layout(set = 1, binding = 10) uniform sampler normal_sampler;
#endif
// Shader variants (engine/render/shader_variant.h): a pipeline made for one material feature set
// and one frame's light and projector counts folds these in, so what a material lacks is compiled
// out (llvmpipe pays for an untaken uniform branch: it runs it masked) and the light loops unroll.
// The defaults (-1) read the uniforms, as an unspecialized pipeline does; the results are the same.
layout(constant_id = 0) const int MATERIAL_FEATURES = -1;  // FEATURE_* bits; -1: the material's uniforms say
layout(constant_id = 1) const int LIGHT_COUNT = -1;        // -1: frame.light_count.x
layout(constant_id = 2) const int PROJECTOR_COUNT = -1;    // -1: frame.projector_count.x
const int FEATURE_BASE_TEXTURE = 1;
const int FEATURE_EMISSIVE_TEXTURE = 2;
const int FEATURE_METALLIC_ROUGHNESS_TEXTURE = 4;
const int FEATURE_OCCLUSION_TEXTURE = 8;
const int FEATURE_NORMAL_TEXTURE = 16;
const int FEATURE_ALPHA_MASK = 32;
const int FEATURE_DOUBLE_SIDED = 64;
// Whether the material has `feature`: the variant's bit, or what its uniforms say (`dynamic`).
bool has_feature(int feature, bool dynamic) { return MATERIAL_FEATURES < 0 ? dynamic : (MATERIAL_FEATURES & feature) != 0; }

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 7) in vec4 v_color;
layout(location = 8) in vec2 v_uv1;
layout(location = 9) in vec4 v_tangent;

// A texture's uv: its set (glTF texCoord: TEXCOORD_0 or _1) through its KHR_texture_transform rows.
vec2 texture_uv(vec4 transform_s, vec4 transform_t) {
  vec3 uv_h = vec3(transform_t.w != 0.0 ? v_uv1 : v_uv, 1.0);
  return vec2(dot(transform_s.xyz, uv_h), dot(transform_t.xyz, uv_h));
}
layout(location = 0) out vec4 color;

void main() {
#ifdef BATCHED
  BatchMaterial material = batch_materials[v_material];
#endif
  vec3 n = normalize(v_normal);
#ifndef BATCHED
  // The normal map perturbs the front face's frame; a back face then turns the result (as the tracer).
  if (has_feature(FEATURE_NORMAL_TEXTURE, material.normal_uv_transform_s.w != 0.0)) {
    vec2 uv = texture_uv(material.normal_uv_transform_s, material.normal_uv_transform_t);
    n = normal_mapped(n, v_tangent, texture(sampler2D(normal_texture, normal_sampler), uv).rgb, material.pbr.z);
  }
#endif
  if (has_feature(FEATURE_DOUBLE_SIDED, material.flags.y != 0.0) && !gl_FrontFacing) n = -n;
  vec4 base = material.base_color;
  if (has_feature(FEATURE_BASE_TEXTURE, material.flags.x != 0.0)) {
#ifdef BATCHED
    AtlasTile tile = AtlasTile(v_tile_rect, v_tile_wrap, (v_tile_blend & 1) != 0, (v_tile_blend & 2) != 0, material.mean,
                               float(material.sampling.y));
    base *= sample_atlas(tile, v_uv);  // v_uv is transformed
#else
    base *= texture(sampler2D(base_color_texture, base_color_sampler), texture_uv(material.uv_transform_s, material.uv_transform_t));
#endif
  }
  base *= v_color;
  if (has_feature(FEATURE_ALPHA_MASK, material.flags.z >= 0.0) && base.a < material.flags.z) discard;
  vec3 emissive = material.emissive_reflectivity.rgb;
#ifndef BATCHED
  if (has_feature(FEATURE_EMISSIVE_TEXTURE, material.emissive_uv_transform_s.w != 0.0)) {
    vec2 uv = texture_uv(material.emissive_uv_transform_s, material.emissive_uv_transform_t);
    emissive *= texture(sampler2D(emissive_texture, emissive_sampler), uv).rgb;
  }
#endif
  BrdfSurface surface = BrdfSurface(base.rgb, material.pbr.x, material.pbr.y);
#ifndef BATCHED
  if (has_feature(FEATURE_METALLIC_ROUGHNESS_TEXTURE, material.metallic_roughness_uv_transform_s.w != 0.0)) {
    vec2 uv = texture_uv(material.metallic_roughness_uv_transform_s, material.metallic_roughness_uv_transform_t);
    vec4 texel = texture(sampler2D(metallic_roughness_texture, metallic_roughness_sampler), uv);
    surface.roughness *= texel.g;
    surface.metallic *= texel.b;
  }
#endif
  float occlusion = 1.0;  // of the ambient term only (glTF: indirect light)
#ifndef BATCHED
  if (has_feature(FEATURE_OCCLUSION_TEXTURE, material.occlusion_uv_transform_s.w != 0.0)) {
    vec2 uv = texture_uv(material.occlusion_uv_transform_s, material.occlusion_uv_transform_t);
    occlusion += material.pbr.w * (texture(sampler2D(occlusion_texture, occlusion_sampler), uv).r - 1.0);
  }
#endif
  vec3 to_viewer = normalize(frame.camera_position.xyz - v_world);
  vec3 direct = vec3(0.0);
  int light_count = LIGHT_COUNT < 0 ? frame.light_count.x : LIGHT_COUNT;
  for (int i = 0; i < light_count; ++i) direct += light_contribution(frame.lights[i], surface, v_world, n, to_viewer);
  vec3 projected = vec3(0.0);
  int projector_count = PROJECTOR_COUNT < 0 ? frame.projector_count.x : PROJECTOR_COUNT;
  for (int i = 0; i < projector_count; ++i) projected += projector_contribution(i, v_world, n);
  vec3 radiance = emissive + base.rgb * (frame.ambient.rgb * occlusion + projected) + direct;
#ifdef REFLECTIVE
  vec3 v = -to_viewer;  // eye -> surface
  // The reflection term's roughness is the BRDF's (factor x the metallic-roughness texture's G), as
  // the tracer's (frame/glossy_reflection.h).
  const float roughness = surface.roughness;
  radiance = mix(radiance, probe_reflection(v_world, n, v, material.flags.w != 0.0, roughness), material.emissive_reflectivity.a);
#endif
#ifdef LINEAR_OUTPUT
  color = vec4(radiance, 1.0);
#else
  color = vec4(tone_map(radiance), 1.0);
#endif
}
