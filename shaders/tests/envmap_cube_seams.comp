#version 460
// GPU half of EnvmapGpuCubeSeams.* (tests/envmap/cube_seams_gpu_test.cpp): the same cube texture
// sampled (a) as a samplerCube, which Vulkan always filters seamlessly, and (b) as six independent
// 2D layers with clamp-to-edge, face and uv picked by envmap.glsl: the pre-GL_ARB_seamless_cube_map
// behaviour, where a bilinear footprint never reaches across a face edge.
#include "envmap.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform textureCube cube;
layout(set = 0, binding = 1) uniform texture2DArray faces;
layout(set = 0, binding = 2) uniform sampler linear_clamp;
layout(set = 0, binding = 3) readonly buffer Directions { vec4 directions[]; };
layout(set = 0, binding = 4) writeonly buffer Seamless { vec4 seamless[]; };
layout(set = 0, binding = 5) writeonly buffer Clamped { vec4 clamped[]; };
layout(push_constant) uniform Push { uint count; } pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  vec3 d = directions[i].xyz;
  seamless[i] = textureLod(samplerCube(cube, linear_clamp), d, 0.0);
  EnvCoord c = envmap_forward(ENVMAP_CUBE, d);
  clamped[i] = textureLod(sampler2DArray(faces, linear_clamp), vec3(c.uv, float(c.layer)), 0.0);
}
