#version 460
// GLSL half of EnvmapGpuTwin.GlslAgreesWithCpp... (tests/envmap/glsl_twin_gpu_test.cpp): runs
// envmap.glsl's forward on every direction and its inverse on every texel centre, for one mapping
// per dispatch. The C++ side runs engine/envmap's forward<float> / inverse on the same inputs.
#include "envmap.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) readonly buffer Directions { vec4 directions[]; };  // xyz, any vector
layout(set = 0, binding = 1) readonly buffer Centres { vec4 centres[]; };        // (layer, u, v, -)
layout(set = 0, binding = 2) writeonly buffer Forward { vec4 forward_out[]; };   // (layer, u, v, 0)
layout(set = 0, binding = 3) writeonly buffer Inverse { vec4 inverse_out[]; };   // (direction, 0)
layout(push_constant) uniform Push {
  int mapping;  // ENVMAP_*
  uint count;
} pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  EnvCoord c = envmap_forward(pc.mapping, directions[i].xyz);
  forward_out[i] = vec4(float(c.layer), c.uv, 0.0);
  vec4 centre = centres[i];
  inverse_out[i] = vec4(envmap_inverse(pc.mapping, int(centre.x), centre.yz), 0.0);
}
