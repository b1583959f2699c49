#pragma once
// Uploads a block-compressed (or any sampled) texture and reads every texel back as the GPU
// decodes it: texelFetch through a nearest sampler in a compute shader, RGBA floats row-major.
// The BC tests compare what comes back with an independent decoder.
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "gpu/gpu.h"

namespace specula::gpu::testing {

inline std::vector<float> fetch_texels(Device& device, Queue& queue, TextureFormat format, std::span<const uint8_t> data,
                                       uint32_t width, uint32_t height) {
  const std::string source = R"(#version 460
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform texture2D tex;
layout(set = 0, binding = 1) uniform sampler nearest;
layout(set = 0, binding = 2) writeonly buffer Out { vec4 texels[]; };
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= )" + std::to_string(width) + R"( || p.y >= )" + std::to_string(height) + R"() return;  // the last groups overhang
  texels[p.y * )" + std::to_string(width) + R"( + p.x] = texelFetch(sampler2D(tex, nearest), p, 0);
}
)";
  Texture tex = device.create_texture({.label = "fetched", .size = {width, height}, .format = format,
                                       .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
  queue.write_texture({.texture = tex}, std::as_bytes(data), {}, {width, height, 1});
  Buffer out = device.create_buffer({.label = "texels", .size = uint64_t(width) * height * 16,
                                     .usage = BufferUsage::Storage | BufferUsage::CopySrc});
  BindGroupLayout bgl = device.create_bind_group_layout(
      {.label = "fetch", .entries = {{0, ShaderStage::Compute, TextureBindingLayout{}},
                                     {1, ShaderStage::Compute, SamplerBindingLayout{}},
                                     {2, ShaderStage::Compute, BufferBindingLayout{.type = BufferBindingType::Storage}}}});
  BindGroup group = device.create_bind_group(
      {.label = "fetch", .layout = bgl,
       .entries = {{0, tex.create_view()}, {1, device.create_sampler({.label = "nearest"})}, {2, BufferBinding{out}}}});
  ComputePipeline pipeline = device.create_compute_pipeline(
      {.label = "fetch", .layout = device.create_pipeline_layout({.label = "fetch", .bind_group_layouts = {bgl}}),
       .module = device.create_shader_module({.source = {.stage = ShaderStage::Compute, .path = "fetch.comp", .code = source}})});
  CommandEncoder enc = device.create_command_encoder();
  {
    ComputePass pass = enc.begin_compute_pass();
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, group);
    pass.dispatch((width + 7) / 8, (height + 7) / 8);
  }
  queue.submit(enc.finish());
  const std::vector<std::byte> bytes = queue.read_buffer(out);
  std::vector<float> texels(bytes.size() / sizeof(float));
  std::memcpy(texels.data(), bytes.data(), texels.size() * sizeof(float));
  return texels;
}

}  // namespace specula::gpu::testing
