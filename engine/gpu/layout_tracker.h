#pragma once
// Tracks the image layout of every texture subresource one command buffer touches. A command
// buffer may be recorded before earlier ones are submitted, so it cannot know a texture's layout
// when recording starts. It records, per subresource, the layout it first needs and the layout it
// leaves behind; at submit time (in submission order) a prelude moves each subresource from its
// real layout to the first one needed, and the texture's layout becomes the one left behind.
// (The same scheme as wgpu-core's trackers.)
#include <vulkan/vulkan.h>

#include <memory>
#include <unordered_map>
#include <vector>

#include "gpu/texture.h"

namespace specula::gpu::detail {

struct SubresourceRange {
  uint32_t base_mip = 0, mip_count = 1, base_layer = 0, layer_count = 1;
};

VkImageAspectFlags aspect_mask(TextureFormat format);
// A layout transition plus a full memory dependency between everything before and after.
VkImageMemoryBarrier2 layout_barrier(VkImage image, VkImageAspectFlags aspect, uint32_t mip, uint32_t layer,
                                     VkImageLayout from, VkImageLayout to);

class LayoutTracker {
 public:
  // From now on `range` must be in `layout`; appends the transitions needed inside this command buffer.
  void require(const std::shared_ptr<Texture::State>& texture, SubresourceRange range, VkImageLayout layout,
               std::vector<VkImageMemoryBarrier2>& barriers);
  // At submit: the transitions from the textures' real layouts, which then take the final ones.
  void resolve_at_submit(std::vector<VkImageMemoryBarrier2>& prelude);

 private:
  struct Entry {
    std::shared_ptr<Texture::State> texture;
    std::vector<VkImageLayout> first;    // VK_IMAGE_LAYOUT_MAX_ENUM: not used by this command buffer
    std::vector<VkImageLayout> current;
  };
  std::unordered_map<const Texture::State*, Entry> entries_;
};

}  // namespace specula::gpu::detail
