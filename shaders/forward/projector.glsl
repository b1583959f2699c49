// projector.glsl: the GLSL twin of engine/frame/projector_math.h (projective texturing,
// docs/projectors.md). Same formulas, same constants, same order; change both or neither.
#ifndef SPECULA_FORWARD_PROJECTOR_GLSL
#define SPECULA_FORWARD_PROJECTOR_GLSL

const int MAX_PROJECTORS = 4;                // frame_uniforms.h kMaxProjectors
const float PROJECTOR_EPSILON = 1e-4;        // projector_math.h kProjectorEpsilon
const int ANTI_NONE = 0;
const int ANTI_REJECT = 1;
const int ANTI_CLAMP = 2;
const int ANTI_FRUSTUM = 3;

struct ShadingProjector {
  mat4 texture_matrix;   // bias * projection * view
  vec4 depth_row;        // depth = dot(depth_row, (p, 1))
  vec4 position_kind;    // xyz position; w: 0 perspective, 1 orthographic
  vec4 direction_mode;   // xyz unit direction; w: ANTI_*
  vec4 params;           // x near, y far, z soft edge, w intensity
};

// Texture coordinates (after the divide by q, like texture2DProj) and the mode's weight.
vec3 projector_uv_weight(ShadingProjector pr, vec3 p) {
  vec4 h = pr.texture_matrix * vec4(p, 1.0);
  float depth = dot(pr.depth_row, vec4(p, 1.0));
  int mode = int(pr.direction_mode.w);
  float q = h.w;
  if (mode == ANTI_CLAMP) q = max(q, PROJECTOR_EPSILON);
  if (abs(q) < PROJECTOR_EPSILON) q = q < 0.0 ? -PROJECTOR_EPSILON : PROJECTOR_EPSILON;
  vec2 uv = clamp(h.xy / q, vec2(-1.0), vec2(2.0));
  float weight = 1.0;
  if (mode == ANTI_REJECT && depth < 0.0) weight = 0.0;
  if (mode == ANTI_FRUSTUM) {
    if (!(depth >= pr.params.x && depth <= pr.params.y)) {
      weight = 0.0;
    } else {
      vec2 a = abs(uv * 2.0 - 1.0);
      float inside = 1.0 - max(a.x, a.y);
      if (!(inside >= 0.0)) weight = 0.0;
      else if (pr.params.z > 0.0) weight = min(inside / pr.params.z, 1.0);
    }
  }
  return vec3(uv, weight);
}

vec3 projector_light_direction(ShadingProjector pr, vec3 p) {
  if (pr.position_kind.w != 0.0) return -pr.direction_mode.xyz;
  vec3 to = pr.position_kind.xyz - p;
  float d = length(to);
  return d > 0.0 ? to / d : -pr.direction_mode.xyz;
}

#endif  // SPECULA_FORWARD_PROJECTOR_GLSL
