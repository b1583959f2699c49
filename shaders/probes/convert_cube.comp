#version 460
// convert_cube.comp: one mapping of a dynamic probe made from its cube (engine/render/probe_conversion.h).
// One invocation per texel of level 0 of every layer of the target: the texel centre's direction
// (envmap.glsl's inverse, rotated by world_from_map) reads the cube seamlessly at the LOD whose
// texels have the target texel's solid angle, so that smaller targets are prefiltered, not aliased.
#include "envmap.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform textureCube cube;  // all levels, box-filtered mips
layout(set = 0, binding = 1) uniform sampler trilinear;
layout(set = 0, binding = 2, rgba16f) writeonly uniform image2DArray target;  // level 0, every layer
layout(push_constant) uniform Push {
  vec4 world_from_map[3];  // columns; xyz used
  int mapping;             // ENVMAP_*
} pc;

bool is_disc_map(int mapping) {  // envmap::is_disc_map
  return mapping == ENVMAP_HEMISPHERICAL || mapping == ENVMAP_SPHERICAL || mapping == ENVMAP_DUAL_PARABOLOID;
}

void main() {
  const ivec3 texel = ivec3(gl_GlobalInvocationID);
  const ivec2 size = imageSize(target).xy;
  if (texel.x >= size.x || texel.y >= size.y) return;
  const vec2 step = 1.0 / vec2(size);
  const vec2 uv = (vec2(texel.xy) + 0.5) * step;
  const int layer = texel.z;
  const mat3 world_from_map = mat3(pc.world_from_map[0].xyz, pc.world_from_map[1].xyz, pc.world_from_map[2].xyz);
  // The disc maps use the texels whose centre is inside the disc (envmap stats' texel_use). The
  // rest are a gutter with alpha 0 (alpha says which texels are the map's own): a bilinear lookup
  // at the rim reads them, so they hold what lies just past the rim, not black: for
  // dual-paraboloid the map's formula continued past r = 1 (into the other half, where the two
  // halves meet at the equator); for the sphere maps the rim point, which is the back pole.
  const vec2 from_centre = uv - 0.5;
  if (is_disc_map(pc.mapping) && dot(from_centre, from_centre) > 0.25) {
    const vec2 gutter_uv = pc.mapping == ENVMAP_DUAL_PARABOLOID ? uv : 0.5 + from_centre * (0.5 / length(from_centre));
    const vec3 g = normalize(world_from_map * envmap_inverse(pc.mapping, layer, gutter_uv));
    imageStore(target, texel, vec4(textureLod(samplerCube(cube, trilinear), g, 0.0).rgb, 0.0));
    return;
  }
  const vec3 d = normalize(world_from_map * envmap_inverse(pc.mapping, layer, uv));

  // Target texel solid angle: |∂d/∂u × ∂d/∂v|·Δu·Δv by central differences half a texel either side
  // (the chords span one texel; rotation does not change areas, so the map frame will do).
  const vec3 du = envmap_inverse(pc.mapping, layer, uv + vec2(0.5 * step.x, 0.0)) -
                  envmap_inverse(pc.mapping, layer, uv - vec2(0.5 * step.x, 0.0));
  const vec3 dv = envmap_inverse(pc.mapping, layer, uv + vec2(0.0, 0.5 * step.y)) -
                  envmap_inverse(pc.mapping, layer, uv - vec2(0.0, 0.5 * step.y));
  const float target_solid_angle = length(cross(du, dv));
  // Level-0 cube texel solid angle along d: (2/N)² face area over (1 + s² + t²)^{3/2} = m³ for the
  // unit d, m its largest |component|.
  const float face = float(textureSize(samplerCube(cube, trilinear), 0).x);
  const vec3 a = abs(d);
  const float m = max(a.x, max(a.y, a.z));
  const float cube_solid_angle = 4.0 / (face * face) * m * m * m;
  // A level-λ texel covers 4^λ level-0 texels. Negative λ (target finer than the cube) clamps to
  // level 0 in the sampler; a degenerate target texel (a pole, the rim point) gets level 0 too.
  const float lod = 0.5 * log2(max(target_solid_angle / cube_solid_angle, 1e-20));
  const vec3 radiance = textureLod(samplerCube(cube, trilinear), d, lod).rgb;
  imageStore(target, texel, vec4(radiance, 1.0));
}
