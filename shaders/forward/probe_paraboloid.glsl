// The vertex warp of a direct dual-paraboloid probe pass: a world point is placed where the
// probe's dual-paraboloid map (envmap.glsl, layer 0 z >= 0, layer 1 z < 0) shows its direction,
// at depth (distance - near) / (far - near). Only vertices are warped: a triangle's edges stay
// straight in the map although the true images of its edges are curves, which is the
// tessellation error this method has (docs/probes.md measures it against the bake).
#ifndef SPECULA_PROBE_PARABOLOID_GLSL
#define SPECULA_PROBE_PARABOLOID_GLSL
vec4 paraboloid_clip_position(vec3 world, int layer, out float clip_distance) {
  vec3 d = world - frame.camera_position.xyz;
  float len = max(length(d), 1e-6);
  vec3 n = d / len;
  float z = layer == 0 ? n.z : -n.z;
  // Divided here, with w = 1: a triangle that crosses the rim is clipped (at z = 0) along the
  // straight st-space edge to its far vertex, which overshoots the rim, and the texels outside the
  // disc are unused. Clipping homogeneously (w = 1 + z) instead puts the cut on the rim and
  // leaves the curved part of the true image uncovered: measured 4-5 dB worse against the bake
  // (docs/probes.md). The floor keeps a vertex at the back pole finite.
  vec2 st = n.xy / max(1.0 + z, 1e-4);
  // The other hemisphere is clipped away: z < 0 is behind this paraboloid.
  clip_distance = z;
  float depth = (len - frame.probe_range.x) / (frame.probe_range.y - frame.probe_range.x);
  // uv = (0.5 + 0.5 st.x, 0.5 - 0.5 st.y) and Vulkan's NDC y points down the rows.
  return vec4(st.x, -st.y, depth, 1.0);
}
#endif  // SPECULA_PROBE_PARABOLOID_GLSL
