// Sampling a material's texture from its atlas tile (docs/atlases.md); fragment stage only.
#ifndef SPECULA_FORWARD_ATLAS_SAMPLING_GLSL
#define SPECULA_FORWARD_ATLAS_SAMPLING_GLSL
#include "forward/batch.glsl"

// A material's tile as the fragment sees it: flat inputs from the vertex stage, never loads from
// the material buffer, so that helper invocations (the quad neighbours implicit derivatives come
// from) hold it too; lavapipe does not load storage buffers in helper invocations.
struct AtlasTile {
  vec4 rect;    // BatchMaterial::tile
  ivec4 wrap;   // BatchMaterial::wrap
  bool blend_levels;
  bool mipmapped;    // false: the sampler reads level 0 only (glTF minFilter NEAREST or LINEAR)
  vec4 mean;         // BatchMaterial::mean: not a derivative's input, so a load in this stage is fine
  float last_level;  // the texture's own last level (1 x 1)
};

// The sampler's wrap, done here inside the tile: a texture coordinate folded into [0, 1].
float atlas_wrap(float u, int rule) {
  if (rule == 1) return fract(u);
  if (rule == 2) {
    float m = mod(u, 2.0);
    return m <= 1.0 ? m : 2.0 - m;
  }
  return clamp(u, 0.0, 1.0);
}

// Where texel coordinate `folded` (in [0, 1] of the texture) lies on level `level` of the page.
// A level-L tile is the texture's own level L, max(1, size >> L) texels from the tile's origin;
// for sizes that are not a multiple of 2^L that is not size / 2^L, so each level gets its own
// scale, as a separate texture's level would.
vec2 atlas_level_uv(AtlasTile tile, vec2 folded, int level, float page_side) {
  ivec2 texels = max(tile.wrap.zw >> level, ivec2(1)) << level;
  return tile.rect.xy + folded * vec2(texels) / page_side;
}

// The material's texture at uv (its transform applied), from its tile. The level of detail is the hardware's, asked of
// the unwrapped coordinate (textureQueryLod), so the fold at a repeat seam does not select a
// coarse level; the page has only the levels its gutter keeps exact, which clamps it. Each level
// is sampled at its own coordinates (atlas_level_uv) and the two around the level of detail are
// blended as the sampler's mip filter would (nearest: the nearer one). A lod just above a whole
// level keeps the sampler's minification filter where the hardware would use it.
vec4 sample_atlas(AtlasTile tile, vec2 uv) {
  // Each combined image sampler is made in the statement that uses it: SPIR-V wants it used in
  // the block that makes it, so no branch may come between (arguments are computed first).
  vec2 unwrapped = tile.rect.xy + uv * tile.rect.zw;
  vec2 query = textureQueryLod(sampler2D(atlas_page, atlas_sampler), unwrapped);
  float side = float(textureSize(sampler2D(atlas_page, atlas_sampler), 0).x);
  bool magnify = query.y <= 0.0;
  bool blend = tile.blend_levels;
  float lod = magnify ? 0.0 : query.x;
  int level = int(floor(blend ? lod : lod + 0.5));
  float t = blend ? lod - float(level) : 0.0;
  vec2 folded = vec2(atlas_wrap(uv.x, tile.wrap.x), atlas_wrap(uv.y, tile.wrap.y));
  const float kMinify = 1.0 / 1024.0;
  vec2 uv_a = atlas_level_uv(tile, folded, level, side), uv_b = atlas_level_uv(tile, folded, level + 1, side);
  float lod_a = magnify ? 0.0 : float(level) + kMinify, lod_b = float(level + 1);
  vec4 a = textureLod(sampler2D(atlas_page, atlas_sampler), uv_a, lod_a);
  vec4 b = a;
  if (t > 0.0) b = textureLod(sampler2D(atlas_page, atlas_sampler), uv_b, lod_b);  // magnified or nearest: one level
  // Past the page's last level the texture's own chain goes on to 1 x 1. Those levels would read
  // other tiles, so they are approximated: the page's last level blended toward the texture's
  // mean (its 1 x 1 level), instead of staying sharp (aliasing). Each level past it halves the
  // detail a level keeps of a broadband texture, so the mean's weight is 1 - 2^-(levels past),
  // and 1 at the texture's own last level.
  float page_last = float(textureQueryLevels(sampler2D(atlas_page, atlas_sampler)) - 1);
  float past = tile.mipmapped ? max(query.y - page_last, 0.0) : 0.0;
  float beyond = past <= 0.0 ? 0.0 : (query.y >= tile.last_level ? 1.0 : 1.0 - exp2(-past));
  return mix(mix(a, b, t), tile.mean, beyond);
}

#endif  // SPECULA_FORWARD_ATLAS_SAMPLING_GLSL
