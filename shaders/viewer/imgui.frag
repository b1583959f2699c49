#version 460
// ImGui's colours are sRGB-encoded; the swapchain image encodes what it is given when it is an
// sRGB format (LINEAR_OUTPUT), so the colour is decoded first to land on ImGui's intended bytes.
layout(set = 0, binding = 0) uniform texture2D u_texture;
layout(set = 0, binding = 1) uniform sampler u_sampler;
layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec4 v_color;
layout(location = 0) out vec4 out_color;

vec3 decode_srgb(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

void main() {
  vec4 c = v_color * texture(sampler2D(u_texture, u_sampler), v_uv);
#ifdef LINEAR_OUTPUT
  c.rgb = decode_srgb(c.rgb);
#endif
  out_color = c;
}
