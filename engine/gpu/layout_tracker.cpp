#include "gpu/layout_tracker.h"

namespace specula::gpu::detail {

VkImageAspectFlags aspect_mask(TextureFormat format) {
  const FormatInfo& f = format_info(format);
  if (f.depth) return VK_IMAGE_ASPECT_DEPTH_BIT | (f.stencil ? VK_IMAGE_ASPECT_STENCIL_BIT : 0);
  return VK_IMAGE_ASPECT_COLOR_BIT;
}

VkImageMemoryBarrier2 layout_barrier(VkImage image, VkImageAspectFlags aspect, uint32_t mip, uint32_t layer,
                                     VkImageLayout from, VkImageLayout to) {
  return VkImageMemoryBarrier2{
      .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
      .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
      .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
      .dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
      .dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
      .oldLayout = from,
      .newLayout = to,
      .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
      .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
      .image = image,
      .subresourceRange = {aspect, mip, 1, layer, 1}};
}

void LayoutTracker::require(const std::shared_ptr<Texture::State>& texture, SubresourceRange range,
                            VkImageLayout layout, std::vector<VkImageMemoryBarrier2>& barriers) {
  const uint32_t mips = texture->desc.mip_level_count;
  const size_t count = size_t(mips) * texture->layer_count();
  auto [it, inserted] = entries_.try_emplace(texture.get());
  Entry& e = it->second;
  if (inserted) {
    e.texture = texture;
    e.first.assign(count, VK_IMAGE_LAYOUT_MAX_ENUM);
    e.current.assign(count, VK_IMAGE_LAYOUT_MAX_ENUM);
  }
  const VkImageAspectFlags aspect = aspect_mask(texture->desc.format);
  for (uint32_t layer = range.base_layer; layer < range.base_layer + range.layer_count; ++layer) {
    for (uint32_t mip = range.base_mip; mip < range.base_mip + range.mip_count; ++mip) {
      const size_t i = size_t(layer) * mips + mip;
      if (e.first[i] == VK_IMAGE_LAYOUT_MAX_ENUM) {
        e.first[i] = layout;  // the prelude at submit time brings it here
      } else if (e.current[i] != layout) {
        barriers.push_back(layout_barrier(texture->image, aspect, mip, layer, e.current[i], layout));
      }
      e.current[i] = layout;
    }
  }
}

void LayoutTracker::resolve_at_submit(std::vector<VkImageMemoryBarrier2>& prelude) {
  for (auto& [key, e] : entries_) {
    Texture::State& t = *e.texture;
    const uint32_t mips = t.desc.mip_level_count;
    const VkImageAspectFlags aspect = aspect_mask(t.desc.format);
    for (size_t i = 0; i < e.first.size(); ++i) {
      if (e.first[i] == VK_IMAGE_LAYOUT_MAX_ENUM) continue;
      if (t.layouts[i] != e.first[i])
        prelude.push_back(layout_barrier(t.image, aspect, uint32_t(i % mips), uint32_t(i / mips), t.layouts[i],
                                         e.first[i]));
      t.layouts[i] = e.current[i];
    }
  }
}

}  // namespace specula::gpu::detail
