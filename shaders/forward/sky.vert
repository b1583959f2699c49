#version 460
// The background: a full-screen triangle on the far plane (depth 1), drawn after the opaque
// draws with depth test LessEqual, so it fills only pixels no surface covered.
#include "common/fullscreen.glsl"
#include "forward/object.glsl"
layout(location = 0) out vec2 v_ndc;
layout(location = 1) flat out ivec2 v_view;  // x: frame view, y: paraboloid layer
void main() {
  vec2 p = fullscreen_position(gl_VertexIndex);
  v_ndc = p;
  v_view = ivec2(forward_view_index(), object.view.y);
  gl_Position = vec4(p, 1.0, 1.0);
}
