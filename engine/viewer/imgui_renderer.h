#pragma once
// Draws Dear ImGui's draw lists through engine/gpu (not ImGui's own Vulkan backend): one
// pipeline (alpha blending, scissor per command), vertex and index buffers that grow as needed,
// the font atlas and any registered texture as bind groups.
//
//   viewer::ImGuiRenderer ui(device, queue, swapchain.format());
//   ImGui::Render();
//   ui.draw(encoder, swapchain_image_view, ImGui::GetDrawData());   // loads, then draws on top
#include <imgui.h>

#include <cstdint>
#include <vector>

#include "gpu/device.h"
#include "gpu/queue.h"

namespace specula::viewer {

class ImGuiRenderer {
 public:
  // Builds the font atlas of the current ImGui context; `target` is the format drawn into.
  ImGuiRenderer(const gpu::Device& device, gpu::Queue& queue, gpu::TextureFormat target);

  // A texture ImGui::Image can show: the id stays valid until clear_textures().
  ImTextureID add_texture(const gpu::TextureView& view);
  void clear_textures();

  // One render pass that keeps `target`'s contents and draws the lists over them.
  void draw(gpu::CommandEncoder& encoder, const gpu::TextureView& target, const ImDrawData* data);

 private:
  void upload(const ImDrawData* data);

  const gpu::Device& device_;
  gpu::Queue& queue_;
  gpu::BindGroupLayout layout_;
  gpu::RenderPipeline pipeline_;
  gpu::Sampler sampler_;
  gpu::Texture font_;
  std::vector<gpu::BindGroup> textures_;  // id i + 1 is textures_[i]; id 1 is the font
  gpu::Buffer vertices_, indices_;
  std::vector<ImDrawVert> vertex_data_;
  std::vector<ImDrawIdx> index_data_;
};

}  // namespace specula::viewer
