#pragma once
// Internal: WebGPU-style enums to their Vulkan equivalents.
#include <vulkan/vulkan.h>

#include "gpu/bind_group.h"
#include "gpu/pipeline.h"
#include "gpu/types.h"

namespace specula::gpu::detail {

VkBufferUsageFlags to_vk(BufferUsage usage);
VkImageUsageFlags to_vk(TextureUsage usage, bool depth);
VkShaderStageFlags to_vk(ShaderStage stages);
VkSamplerAddressMode to_vk(AddressMode mode);
VkFilter to_vk(FilterMode mode);
VkSamplerMipmapMode to_vk_mipmap(FilterMode mode);
VkCompareOp to_vk(CompareFunction f);
VkPrimitiveTopology to_vk(PrimitiveTopology t);
VkCullModeFlags to_vk(CullMode m);
VkFormat to_vk(VertexFormat f);
VkBlendFactor to_vk(BlendFactor f);
VkBlendOp to_vk(BlendOperation op);
VkImageViewType to_vk(TextureViewDimension d);
VkDescriptorType to_vk_descriptor(const BindingType& type);

}  // namespace specula::gpu::detail
