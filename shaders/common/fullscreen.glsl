// A triangle that covers the whole viewport, from gl_VertexIndex 0..2 and no vertex buffer.
// uv runs 0..1 across the viewport with v = 0 at the top (Vulkan framebuffer convention).
vec2 fullscreen_position(int vertex_index) {
  vec2 uv = vec2((vertex_index << 1) & 2, vertex_index & 2);
  return uv * 2.0 - 1.0;
}
