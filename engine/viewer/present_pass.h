#pragma once
// Copies the forward renderer's colour target into a swapchain image of the same size, texel
// for texel (shaders/viewer/present.frag), so a screenshot of the window equals `specula render`.
#include "gpu/device.h"

namespace specula::viewer {

class PresentPass {
 public:
  PresentPass(const gpu::Device& device, gpu::TextureFormat target);
  void draw(gpu::CommandEncoder& encoder, const gpu::Texture& color, const gpu::TextureView& target);

 private:
  const gpu::Device& device_;
  gpu::BindGroupLayout layout_;
  gpu::RenderPipeline pipeline_;
};

}  // namespace specula::viewer
