#pragma once
// Textures and their views. The layer tracks each subresource's image layout itself (see
// layout_tracker.h); users never write barriers.
#include <vulkan/vulkan.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "gpu/format.h"
#include "gpu/handle.h"
#include "gpu/types.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; }

struct TextureDescriptor {
  std::string label = "texture";
  Extent3d size;
  uint32_t mip_level_count = 1;
  uint32_t sample_count = 1;
  TextureDimension dimension = TextureDimension::D2;
  TextureFormat format = TextureFormat::RGBA8Unorm;
  TextureUsage usage = TextureUsage::None;
};

struct TextureViewDescriptor {
  std::string label;                    // empty: "<texture label> view"
  TextureFormat format = TextureFormat::Undefined;  // Undefined: the texture's format
  // Undefined: D2 for one layer, D2Array for several (D3 for 3D textures); Cube and CubeArray
  // must be asked for.
  TextureViewDimension dimension = TextureViewDimension::Undefined;
  TextureAspect aspect = TextureAspect::All;
  uint32_t base_mip_level = 0;
  uint32_t mip_level_count = 0;  // 0: all remaining
  uint32_t base_array_layer = 0;
  uint32_t array_layer_count = 0;  // 0: all remaining
};

class TextureView;

struct TextureState {
  std::shared_ptr<detail::DeviceShared> device;
  TextureDescriptor desc;
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  // Layout of each subresource (layer * mip_level_count + mip) as of the last submission.
  std::vector<VkImageLayout> layouts;
  bool owns_image = true;  // false for a swapchain's images, which the swapchain destroys
  uint32_t layer_count() const {
    return desc.dimension == TextureDimension::D3 ? 1 : desc.size.depth_or_array_layers;
  }
  ~TextureState();
};

class Texture : public Handle<TextureState> {
 public:
  using Handle::Handle;
  TextureView create_view(const TextureViewDescriptor& desc = {}) const;

  const TextureDescriptor& descriptor() const { return state_->desc; }
  TextureFormat format() const { return state_->desc.format; }
  Extent3d size() const { return state_->desc.size; }
  uint32_t width() const { return state_->desc.size.width; }
  uint32_t height() const { return state_->desc.size.height; }
  uint32_t mip_level_count() const { return state_->desc.mip_level_count; }
  uint32_t layer_count() const { return state_->layer_count(); }
  const std::string& label() const { return state_->desc.label; }
};

struct TextureViewState {
  std::shared_ptr<Texture::State> texture;
  std::string label;
  TextureFormat format;
  TextureViewDimension dimension;
  TextureAspect aspect;
  uint32_t base_mip = 0, mip_count = 1, base_layer = 0, layer_count = 1;
  VkImageView view = VK_NULL_HANDLE;
  uint32_t width() const { return std::max(1u, texture->desc.size.width >> base_mip); }
  uint32_t height() const { return std::max(1u, texture->desc.size.height >> base_mip); }
  ~TextureViewState();
};

class TextureView : public Handle<TextureViewState> {
 public:
  using Handle::Handle;
  Texture texture() const { return Texture(state_->texture); }
  TextureFormat format() const { return state_->format; }
  TextureViewDimension dimension() const { return state_->dimension; }
  const std::string& label() const { return state_->label; }
};

}  // namespace specula::gpu
