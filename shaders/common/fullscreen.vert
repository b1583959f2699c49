#version 460
#include "fullscreen.glsl"
layout(location = 0) out vec2 v_uv;
void main() {
  vec2 p = fullscreen_position(gl_VertexIndex);
  v_uv = p * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
