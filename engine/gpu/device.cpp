#include "gpu/device.h"

#include <fmt/format.h>

#include <cstring>

#include "gpu/error.h"
#include "gpu/fault_injection.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {
namespace {

// Refuse absurd buffer sizes before asking the driver: 4 GiB is far beyond anything Specula needs
// and keeps sizes within what every Vulkan device can address in one allocation.
constexpr uint64_t kMaxBufferSize = 4ull << 30;

VkDeviceMemory allocate(const detail::DeviceShared& d, VkMemoryRequirements req, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred, std::string_view type, std::string_view label) {
  VkMemoryAllocateInfo info{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size,
                            .memoryTypeIndex = d.find_memory_type(req.memoryTypeBits, required, preferred)};
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkResult result = detail::injected_fault(detail::FaultSite::Allocation);
  if (result == VK_SUCCESS) result = vkAllocateMemory(d.device, &info, nullptr, &memory);
  detail::check(result, "vkAllocateMemory", type, label);
  return memory;
}

}  // namespace

Device::Device(std::shared_ptr<detail::DeviceOwner> owner, Adapter adapter)
    : owner_(std::move(owner)), adapter_(std::move(adapter)) {
  const VkPhysicalDeviceLimits& l = owner_->shared->properties.limits;
  features_.multi_draw_indirect = shared()->features.multiDrawIndirect;
  features_.draw_indirect_first_instance = shared()->features.drawIndirectFirstInstance;
  features_.descriptor_indexing = shared()->descriptor_indexing;
  features_.descriptor_indexing_core = shared()->features12.descriptorIndexing;
  features_.runtime_descriptor_array = shared()->features12.runtimeDescriptorArray;
  features_.sampled_image_array_non_uniform_indexing = shared()->features12.shaderSampledImageArrayNonUniformIndexing;
  features_.sampled_image_array_dynamic_indexing = shared()->features.shaderSampledImageArrayDynamicIndexing;
  limits_.max_texture_dimension_2d = l.maxImageDimension2D;
  limits_.max_texture_array_layers = l.maxImageArrayLayers;
  limits_.max_bind_groups = std::min<uint32_t>(l.maxBoundDescriptorSets, 4);
  limits_.max_push_constant_size = l.maxPushConstantsSize;
  limits_.min_uniform_buffer_offset_alignment = l.minUniformBufferOffsetAlignment;
  limits_.min_storage_buffer_offset_alignment = l.minStorageBufferOffsetAlignment;
  limits_.max_per_stage_sampled_images = l.maxPerStageDescriptorSampledImages;
  VkPhysicalDeviceMultiviewProperties mv{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTIVIEW_PROPERTIES};
  VkPhysicalDeviceProperties2 p2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &mv};
  vkGetPhysicalDeviceProperties2(owner_->shared->physical, &p2);
  limits_.max_multiview_view_count = mv.maxMultiviewViewCount;
}

const std::shared_ptr<detail::DeviceShared>& Device::shared() const { return owner_->shared; }

void Device::poll(bool wait) const { owner_->shared->poll(wait); }

Buffer Device::create_buffer(const BufferDescriptor& desc) const {
  const auto& d = owner_->shared;
  auto fail = [&](ErrorKind k, const std::string& rule) { throw Error(k, "Buffer", desc.label, rule); };
  if (desc.size == 0) fail(ErrorKind::InvalidDescriptor, "size must be greater than 0");
  if (desc.size > kMaxBufferSize) fail(ErrorKind::InvalidDescriptor, fmt::format("size {} exceeds the 4 GiB limit", desc.size));
  if (desc.usage == BufferUsage::None) fail(ErrorKind::InvalidDescriptor, "usage must not be empty");
  const bool map_read = has(desc.usage, BufferUsage::MapRead), map_write = has(desc.usage, BufferUsage::MapWrite);
  // WebGPU's rule: mappable buffers are staging buffers only.
  if (map_read && (desc.usage & ~(BufferUsage::MapRead | BufferUsage::CopyDst)) != BufferUsage::None)
    fail(ErrorKind::InvalidDescriptor, "MapRead may only be combined with CopyDst");
  if (map_write && (desc.usage & ~(BufferUsage::MapWrite | BufferUsage::CopySrc)) != BufferUsage::None)
    fail(ErrorKind::InvalidDescriptor, "MapWrite may only be combined with CopySrc");
  if (desc.mapped_at_creation && !map_read && !map_write)
    fail(ErrorKind::InvalidDescriptor, "mapped_at_creation needs MapRead or MapWrite usage");

  auto s = std::make_shared<Buffer::State>();
  s->device = d;
  s->desc = desc;
  VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, .size = desc.size,
                          .usage = detail::to_vk(desc.usage), .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
  detail::check(vkCreateBuffer(d->device, &info, nullptr, &s->buffer), "vkCreateBuffer", "Buffer", desc.label);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(d->device, s->buffer, &req);
  const bool host = map_read || map_write;
  s->memory = host ? allocate(*d, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                              map_read ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : 0, "Buffer", desc.label)
                   : allocate(*d, req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "Buffer", desc.label);
  detail::check(vkBindBufferMemory(d->device, s->buffer, s->memory, 0), "vkBindBufferMemory", "Buffer", desc.label);
  if (host) {
    void* p = nullptr;
    detail::check(vkMapMemory(d->device, s->memory, 0, VK_WHOLE_SIZE, 0, &p), "vkMapMemory", "Buffer", desc.label);
    s->mapped = static_cast<std::byte*>(p);
    if (desc.mapped_at_creation) std::memset(p, 0, desc.size);
  }
  return Buffer(std::move(s));
}

Texture Device::create_texture(const TextureDescriptor& desc) const {
  const auto& d = owner_->shared;
  auto fail = [&](ErrorKind k, const std::string& rule) { throw Error(k, "Texture", desc.label, rule); };
  const FormatInfo& f = format_info(desc.format);
  if (desc.format == TextureFormat::Undefined) fail(ErrorKind::InvalidDescriptor, "format must be set");
  if (desc.usage == TextureUsage::None) fail(ErrorKind::InvalidDescriptor, "usage must not be empty");
  if (desc.size.width == 0 || desc.size.height == 0 || desc.size.depth_or_array_layers == 0)
    fail(ErrorKind::InvalidDescriptor, "every size component must be at least 1");
  if (desc.size.width > limits_.max_texture_dimension_2d || desc.size.height > limits_.max_texture_dimension_2d)
    fail(ErrorKind::InvalidDescriptor, fmt::format("size {}x{} exceeds max_texture_dimension_2d {}", desc.size.width,
                                                   desc.size.height, limits_.max_texture_dimension_2d));
  if (desc.dimension != TextureDimension::D3 && desc.size.depth_or_array_layers > limits_.max_texture_array_layers)
    fail(ErrorKind::InvalidDescriptor, "too many array layers");
  const uint32_t max_side = std::max(desc.size.width, desc.size.height);
  uint32_t max_mips = 1;
  while ((max_side >> max_mips) > 0) ++max_mips;
  if (desc.mip_level_count == 0 || desc.mip_level_count > max_mips)
    fail(ErrorKind::InvalidDescriptor, fmt::format("mip_level_count {} is not in [1, {}]", desc.mip_level_count, max_mips));
  if (desc.sample_count != 1) {
    // A multisampled texture is only drawn into and resolved (WebGPU also lets shaders read it; nothing here does).
    const VkSampleCountFlags supported = f.depth ? d->properties.limits.framebufferDepthSampleCounts
                                                 : d->properties.limits.framebufferColorSampleCounts;
    if (!detail::sample_count_in(supported, desc.sample_count))
      fail(ErrorKind::InvalidDescriptor, fmt::format("sample_count {} is not supported for {} attachments on '{}'",
                                                     desc.sample_count, f.depth ? "depth" : "colour", adapter_.info().name));
    if (desc.usage != TextureUsage::RenderAttachment)
      fail(ErrorKind::InvalidDescriptor, "a multisampled texture must have usage RenderAttachment alone");
    if (desc.dimension != TextureDimension::D2 || desc.mip_level_count != 1 || desc.size.depth_or_array_layers != 1)
      fail(ErrorKind::InvalidDescriptor, "a multisampled texture must be 2D with one mip level and one layer");
  }
  // A block-compressed texture may have any size, as Vulkan allows: its edge blocks (and the blocks
  // of mip levels under 4x4) are partial, and a copy that reaches the edge covers them
  // (command_encoder.cpp). WebGPU requires whole blocks; this layer follows Vulkan here.
  const FormatCapabilities caps = adapter_.format_capabilities(desc.format);
  auto need = [&](TextureUsage u, bool ok, const char* what) {
    if (has(desc.usage, u) && !ok)
      fail(ErrorKind::UnsupportedFormat, fmt::format("format {} cannot be used as {} on '{}'", f.name, what,
                                                     adapter_.info().name));
  };
  need(TextureUsage::TextureBinding, caps.sampled, "a sampled texture");
  need(TextureUsage::RenderAttachment, caps.attachment, "a render attachment");
  need(TextureUsage::StorageBinding, caps.storage, "a storage texture");
  if (!caps.any()) fail(ErrorKind::UnsupportedFormat, fmt::format("format {} is not supported on '{}'", f.name, adapter_.info().name));

  auto s = std::make_shared<Texture::State>();
  s->device = d;
  s->desc = desc;
  const bool is_3d = desc.dimension == TextureDimension::D3;
  // Cube views need CUBE_COMPATIBLE at creation; WebGPU has no such flag, so set it whenever a
  // cube view would be legal.
  const bool cube_ok = !is_3d && desc.size.width == desc.size.height && desc.size.depth_or_array_layers % 6 == 0;
  VkImageCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
      .flags = VkImageCreateFlags(cube_ok ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0),
      .imageType = is_3d ? VK_IMAGE_TYPE_3D : desc.dimension == TextureDimension::D1 ? VK_IMAGE_TYPE_1D : VK_IMAGE_TYPE_2D,
      .format = f.vk,
      .extent = {desc.size.width, desc.size.height, is_3d ? desc.size.depth_or_array_layers : 1},
      .mipLevels = desc.mip_level_count,
      .arrayLayers = is_3d ? 1 : desc.size.depth_or_array_layers,
      .samples = VkSampleCountFlagBits(desc.sample_count),
      .tiling = VK_IMAGE_TILING_OPTIMAL,
      .usage = detail::to_vk(desc.usage, f.depth),
      .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
      .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
  detail::check(vkCreateImage(d->device, &info, nullptr, &s->image), "vkCreateImage", "Texture", desc.label);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(d->device, s->image, &req);
  s->memory = allocate(*d, req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "Texture", desc.label);
  detail::check(vkBindImageMemory(d->device, s->image, s->memory, 0), "vkBindImageMemory", "Texture", desc.label);
  s->layouts.assign(size_t(desc.mip_level_count) * s->layer_count(), VK_IMAGE_LAYOUT_UNDEFINED);
  return Texture(std::move(s));
}

Sampler Device::create_sampler(const SamplerDescriptor& desc) const {
  const auto& d = owner_->shared;
  if (desc.lod_min_clamp < 0 || desc.lod_max_clamp < desc.lod_min_clamp)
    throw Error(ErrorKind::InvalidDescriptor, "Sampler", desc.label, "need 0 <= lod_min_clamp <= lod_max_clamp");
  if (desc.anisotropy_clamp < 1)
    throw Error(ErrorKind::InvalidDescriptor, "Sampler", desc.label, "anisotropy_clamp must be at least 1");
  auto s = std::make_shared<Sampler::State>();
  s->device = d;
  s->desc = desc;
  const bool aniso = desc.anisotropy_clamp > 1 && d->features.samplerAnisotropy;
  VkBorderColor border = desc.border_color == BorderColor::OpaqueWhite  ? VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE
                         : desc.border_color == BorderColor::OpaqueBlack ? VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK
                                                                         : VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                           .magFilter = detail::to_vk(desc.mag_filter),
                           .minFilter = detail::to_vk(desc.min_filter),
                           .mipmapMode = detail::to_vk_mipmap(desc.mipmap_filter),
                           .addressModeU = detail::to_vk(desc.address_mode_u),
                           .addressModeV = detail::to_vk(desc.address_mode_v),
                           .addressModeW = detail::to_vk(desc.address_mode_w),
                           .anisotropyEnable = aniso,
                           .maxAnisotropy = aniso ? std::min<float>(desc.anisotropy_clamp, d->properties.limits.maxSamplerAnisotropy) : 1.0f,
                           .compareEnable = desc.compare != CompareFunction::Undefined,
                           .compareOp = detail::to_vk(desc.compare),
                           .minLod = desc.lod_min_clamp,
                           .maxLod = desc.lod_max_clamp,
                           .borderColor = border};
  detail::check(vkCreateSampler(d->device, &info, nullptr, &s->sampler), "vkCreateSampler", "Sampler", desc.label);
  return Sampler(std::move(s));
}

ShaderModule Device::create_shader_module(const ShaderModuleDescriptor& desc) const {
  const auto& d = owner_->shared;
  auto s = std::make_shared<ShaderModule::State>();
  s->device = d;
  s->label = desc.label.empty() ? desc.source.path.string() : desc.label;
  s->stage = desc.source.stage;
  const std::vector<uint32_t> spirv = compile_glsl(desc.source);
  VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                .codeSize = spirv.size() * 4, .pCode = spirv.data()};
  detail::check(vkCreateShaderModule(d->device, &info, nullptr, &s->module), "vkCreateShaderModule", "ShaderModule",
                s->label);
  return ShaderModule(std::move(s));
}

QuerySet Device::create_query_set(const QuerySetDescriptor& desc) const {
  const auto& d = owner_->shared;
  // A bound on query counts keeps read-back buffers small; 4096 is far above per-frame needs.
  constexpr uint32_t kMaxQueries = 4096;
  if (desc.count == 0 || desc.count > kMaxQueries)
    throw Error(ErrorKind::InvalidDescriptor, "QuerySet", desc.label, fmt::format("count must be in [1, {}]", kMaxQueries));
  if (!d->timestamps)
    throw Error(ErrorKind::InvalidDescriptor, "QuerySet", desc.label, "the device's queue has no timestamp support");
  auto s = std::make_shared<QuerySet::State>();
  s->device = d;
  s->desc = desc;
  VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO, .queryType = VK_QUERY_TYPE_TIMESTAMP,
                             .queryCount = desc.count};
  detail::check(vkCreateQueryPool(d->device, &info, nullptr, &s->pool), "vkCreateQueryPool", "QuerySet", desc.label);
  vkResetQueryPool(d->device, s->pool, 0, desc.count);
  return QuerySet(std::move(s));
}

CommandEncoder Device::create_command_encoder(const CommandEncoderDescriptor& desc) const {
  const auto& d = owner_->shared;
  auto s = std::make_shared<detail::EncoderState>();
  s->device = d;
  s->label = desc.label;
  VkCommandPoolCreateInfo pool_info{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                    .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT, .queueFamilyIndex = d->queue_family};
  detail::check(vkCreateCommandPool(d->device, &pool_info, nullptr, &s->pool), "vkCreateCommandPool", "CommandEncoder",
                desc.label);
  VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, .commandPool = s->pool,
                                    .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY, .commandBufferCount = 1};
  detail::check(vkAllocateCommandBuffers(d->device, &alloc, &s->cb), "vkAllocateCommandBuffers", "CommandEncoder",
                desc.label);
  VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                 .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  detail::check(vkBeginCommandBuffer(s->cb, &begin), "vkBeginCommandBuffer", "CommandEncoder", desc.label);
  return CommandEncoder(std::move(s));
}

}  // namespace specula::gpu
