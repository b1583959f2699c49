#version 460
// downsample.comp: one mip level of a probe texture from the level above (engine/render/probe_mips.h):
// the 2x2 box average, per layer, of linear radiance. Texels past the source's last row or column
// (odd sizes, the 1-texel side of a panorama's last levels) are clamped to it.
#extension GL_EXT_samplerless_texture_functions : require

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform texture2DArray source;                       // level L-1, every layer
layout(set = 0, binding = 1, rgba16f) writeonly uniform image2DArray destination;  // level L, every layer

void main() {
  const ivec3 texel = ivec3(gl_GlobalInvocationID);
  const ivec2 size = imageSize(destination).xy;
  if (texel.x >= size.x || texel.y >= size.y) return;
  const ivec2 last = textureSize(source, 0).xy - 1;
  vec4 sum = vec4(0.0);
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx)
      sum += texelFetch(source, ivec3(min(2 * texel.xy + ivec2(dx, dy), last), texel.z), 0);
  imageStore(destination, texel, 0.25 * sum);
}
