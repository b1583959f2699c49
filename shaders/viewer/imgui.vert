#version 460
// Dear ImGui's vertices (ImDrawVert: position in pixels, uv, RGBA8 colour) to clip space.
layout(push_constant) uniform Push { vec2 scale; vec2 translate; } u_push;
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
layout(location = 0) out vec2 v_uv;
layout(location = 1) out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_position * u_push.scale + u_push.translate, 0.0, 1.0);
}
