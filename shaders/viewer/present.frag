#version 460
#extension GL_EXT_samplerless_texture_functions : require
// Copies the forward renderer's colour target into a swapchain image, texel for texel (both are
// the window's size). The target is sRGB: reading it decodes to linear. An sRGB swapchain image
// encodes again on write; a UNORM one needs the curve here (ENCODE_SRGB).
layout(set = 0, binding = 0) uniform texture2D u_color;
layout(location = 0) out vec4 out_color;

vec3 encode_srgb(vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
  vec4 c = texelFetch(u_color, ivec2(gl_FragCoord.xy), 0);
#ifdef ENCODE_SRGB
  c.rgb = encode_srgb(c.rgb);
#endif
  out_color = c;
}
