// Device::create_bind_group_layout, create_bind_group and create_pipeline_layout, with WebGPU's
// checks of a bind group against its layout.
#include <fmt/format.h>

#include <set>

#include "gpu/device.h"
#include "gpu/error.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {
namespace {

const char* binding_type_name(const BindingType& t) {
  if (std::holds_alternative<BufferBindingLayout>(t)) return "buffer";
  if (std::holds_alternative<SamplerBindingLayout>(t)) return "sampler";
  if (std::holds_alternative<TextureBindingLayout>(t)) return "texture";
  return "storage texture";
}

const char* resource_name(const BindingResource& r) {
  if (std::holds_alternative<BufferBinding>(r)) return "buffer";
  if (std::holds_alternative<Sampler>(r)) return "sampler";
  return "texture view";
}

bool view_dimension_matches(TextureViewDimension layout, TextureViewDimension view) { return layout == view; }

}  // namespace

BindGroupLayout Device::create_bind_group_layout(const BindGroupLayoutDescriptor& desc) const {
  const auto& d = owner_->shared;
  std::set<uint32_t> seen;
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (const auto& e : desc.entries) {
    if (!seen.insert(e.binding).second)
      throw Error(ErrorKind::InvalidDescriptor, "BindGroupLayout", desc.label,
                  fmt::format("binding {} appears twice", e.binding));
    if (e.visibility == ShaderStage::None)
      throw Error(ErrorKind::InvalidDescriptor, "BindGroupLayout", desc.label,
                  fmt::format("binding {} is visible to no shader stage", e.binding));
    if (auto* st = std::get_if<StorageTextureBindingLayout>(&e.type)) {
      if (!adapter_.format_capabilities(st->format).storage)
        throw Error(ErrorKind::UnsupportedFormat, "BindGroupLayout", desc.label,
                    fmt::format("binding {}: format {} cannot be a storage texture", e.binding, format_info(st->format).name));
    }
    bindings.push_back({.binding = e.binding, .descriptorType = detail::to_vk_descriptor(e.type), .descriptorCount = 1,
                        .stageFlags = detail::to_vk(e.visibility)});
  }
  auto s = std::make_shared<BindGroupLayout::State>();
  s->device = d;
  s->desc = desc;
  VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                       .bindingCount = uint32_t(bindings.size()), .pBindings = bindings.data()};
  detail::check(vkCreateDescriptorSetLayout(d->device, &info, nullptr, &s->layout), "vkCreateDescriptorSetLayout",
                "BindGroupLayout", desc.label);
  return BindGroupLayout(std::move(s));
}

BindGroup Device::create_bind_group(const BindGroupDescriptor& desc) const {
  const auto& d = owner_->shared;
  auto fail = [&](ErrorKind k, const std::string& rule) { throw Error(k, "BindGroup", desc.label, rule); };
  if (!desc.layout) fail(ErrorKind::InvalidDescriptor, "layout is not set");
  const auto& layout = *desc.layout.state();
  if (desc.entries.size() != layout.desc.entries.size())
    fail(ErrorKind::BindGroupMismatch, fmt::format("has {} entries but layout '{}' has {}", desc.entries.size(),
                                                   layout.desc.label, layout.desc.entries.size()));
  auto s = std::make_shared<BindGroup::State>();
  s->device = d;
  s->label = desc.label;
  s->layout = desc.layout.state();
  s->entries = desc.entries;

  std::set<uint32_t> seen;
  std::vector<VkDescriptorBufferInfo> buffer_infos(desc.entries.size());
  std::vector<VkDescriptorImageInfo> image_infos(desc.entries.size());
  std::vector<VkWriteDescriptorSet> writes;
  std::vector<VkDescriptorPoolSize> sizes;
  for (size_t i = 0; i < desc.entries.size(); ++i) {
    const BindGroupEntry& entry = desc.entries[i];
    const BindGroupLayoutEntry* le = layout.find(entry.binding);
    if (!le) fail(ErrorKind::BindGroupMismatch, fmt::format("binding {} is not in layout '{}'", entry.binding, layout.desc.label));
    if (!seen.insert(entry.binding).second) fail(ErrorKind::BindGroupMismatch, fmt::format("binding {} given twice", entry.binding));
    const VkDescriptorType type = detail::to_vk_descriptor(le->type);
    VkWriteDescriptorSet w{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstBinding = entry.binding,
                           .descriptorCount = 1, .descriptorType = type};
    auto mismatch = [&] {
      fail(ErrorKind::BindGroupMismatch, fmt::format("binding {} expects a {} but got a {}", entry.binding,
                                                     binding_type_name(le->type), resource_name(entry.resource)));
    };
    if (auto* bl = std::get_if<BufferBindingLayout>(&le->type)) {
      auto* b = std::get_if<BufferBinding>(&entry.resource);
      if (!b) mismatch();
      if (!b->buffer) fail(ErrorKind::InvalidDescriptor, fmt::format("binding {}: buffer is not set", entry.binding));
      const bool uniform = bl->type == BufferBindingType::Uniform;
      const BufferUsage needed = uniform ? BufferUsage::Uniform : BufferUsage::Storage;
      if (!has(b->buffer.usage(), needed))
        fail(ErrorKind::MissingUsage, fmt::format("binding {}: buffer '{}' lacks usage {}", entry.binding,
                                                  b->buffer.label(), uniform ? "Uniform" : "Storage"));
      const uint64_t align = uniform ? limits_.min_uniform_buffer_offset_alignment : limits_.min_storage_buffer_offset_alignment;
      if (b->offset % align)
        fail(ErrorKind::InvalidDescriptor, fmt::format("binding {}: offset {} is not a multiple of {}", entry.binding, b->offset, align));
      if (b->offset >= b->buffer.size())
        fail(ErrorKind::OutOfBounds, fmt::format("binding {}: offset {} is past the end of buffer '{}'", entry.binding, b->offset, b->buffer.label()));
      const uint64_t size = b->size ? b->size : b->buffer.size() - b->offset;
      if (b->offset + size > b->buffer.size())
        fail(ErrorKind::OutOfBounds, fmt::format("binding {}: range {}+{} exceeds buffer '{}' of {} bytes", entry.binding,
                                                 b->offset, size, b->buffer.label(), b->buffer.size()));
      if (size < bl->min_binding_size)
        fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: {} bytes bound, layout needs at least {}", entry.binding,
                                                       size, bl->min_binding_size));
      if (bl->has_dynamic_offset) ++s->dynamic_offset_count;
      buffer_infos[i] = {b->buffer.state()->buffer, b->offset, size};
      w.pBufferInfo = &buffer_infos[i];
    } else if (auto* sl = std::get_if<SamplerBindingLayout>(&le->type)) {
      auto* smp = std::get_if<Sampler>(&entry.resource);
      if (!smp) mismatch();
      if (!*smp) fail(ErrorKind::InvalidDescriptor, fmt::format("binding {}: sampler is not set", entry.binding));
      const bool comparison = smp->state()->desc.compare != CompareFunction::Undefined;
      if ((sl->type == SamplerBindingType::Comparison) != comparison)
        fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: {} sampler '{}' where the layout wants {}", entry.binding,
                                                       comparison ? "a comparison" : "a non-comparison", smp->label(),
                                                       sl->type == SamplerBindingType::Comparison ? "a comparison sampler" : "a non-comparison sampler"));
      const SamplerDescriptor& sd = smp->state()->desc;
      const bool filtering = sd.mag_filter == FilterMode::Linear || sd.min_filter == FilterMode::Linear ||
                             sd.mipmap_filter == FilterMode::Linear;
      if (sl->type == SamplerBindingType::NonFiltering && filtering)
        fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: filtering sampler '{}' in a non-filtering slot", entry.binding, smp->label()));
      image_infos[i] = {.sampler = smp->state()->sampler};
      w.pImageInfo = &image_infos[i];
    } else {
      auto* view = std::get_if<TextureView>(&entry.resource);
      if (!view) mismatch();
      if (!*view) fail(ErrorKind::InvalidDescriptor, fmt::format("binding {}: texture view is not set", entry.binding));
      const auto& vs = *view->state();
      const TextureDescriptor& td = vs.texture->desc;
      const FormatInfo& f = format_info(vs.format);
      if (auto* tl = std::get_if<TextureBindingLayout>(&le->type)) {
        if (!has(td.usage, TextureUsage::TextureBinding))
          fail(ErrorKind::MissingUsage, fmt::format("binding {}: texture '{}' lacks usage TextureBinding", entry.binding, td.label));
        if (!view_dimension_matches(tl->view_dimension, vs.dimension))
          fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: view '{}' has the wrong dimension for the layout", entry.binding, vs.label));
        const bool filterable = adapter_.format_capabilities(vs.format).filterable;
        bool ok = true;
        switch (tl->sample_type) {
          case TextureSampleType::Float: ok = f.sample_type == SampleType::Float && filterable; break;
          case TextureSampleType::UnfilterableFloat: ok = f.sample_type == SampleType::Float; break;
          case TextureSampleType::Depth: ok = f.sample_type == SampleType::Depth; break;
          case TextureSampleType::Uint: ok = f.sample_type == SampleType::Uint; break;
          case TextureSampleType::Sint: ok = f.sample_type == SampleType::Sint; break;
        }
        if (!ok)
          fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: format {} of view '{}' does not match the layout's sample type",
                                                         entry.binding, f.name, vs.label));
        image_infos[i] = {.imageView = vs.view, .imageLayout = VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL};
        s->sampled_views.push_back(view->state());
      } else {
        auto* stl = std::get_if<StorageTextureBindingLayout>(&le->type);
        if (!has(td.usage, TextureUsage::StorageBinding))
          fail(ErrorKind::MissingUsage, fmt::format("binding {}: texture '{}' lacks usage StorageBinding", entry.binding, td.label));
        if (stl->format != vs.format)
          fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: view '{}' has format {}, layout wants {}", entry.binding,
                                                         vs.label, f.name, format_info(stl->format).name));
        if (!view_dimension_matches(stl->view_dimension, vs.dimension))
          fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: view '{}' has the wrong dimension for the layout", entry.binding, vs.label));
        if (vs.mip_count != 1)
          fail(ErrorKind::BindGroupMismatch, fmt::format("binding {}: a storage view must have one mip level", entry.binding));
        image_infos[i] = {.imageView = vs.view, .imageLayout = VK_IMAGE_LAYOUT_GENERAL};
        s->storage_views.push_back(view->state());
      }
      w.pImageInfo = &image_infos[i];
    }
    writes.push_back(w);
    auto it = std::find_if(sizes.begin(), sizes.end(), [&](auto& p) { return p.type == type; });
    if (it == sizes.end()) sizes.push_back({type, 1});
    else ++it->descriptorCount;
  }

  // One small pool per bind group: its lifetime is exactly the group's.
  VkDescriptorPoolCreateInfo pool_info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO, .maxSets = 1,
                                       .poolSizeCount = uint32_t(sizes.size()), .pPoolSizes = sizes.data()};
  VkDescriptorPoolSize dummy{VK_DESCRIPTOR_TYPE_SAMPLER, 1};
  if (sizes.empty()) {
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &dummy;
  }
  detail::check(vkCreateDescriptorPool(d->device, &pool_info, nullptr, &s->pool), "vkCreateDescriptorPool", "BindGroup",
                desc.label);
  VkDescriptorSetAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, .descriptorPool = s->pool,
                                    .descriptorSetCount = 1, .pSetLayouts = &layout.layout};
  detail::check(vkAllocateDescriptorSets(d->device, &alloc, &s->set), "vkAllocateDescriptorSets", "BindGroup", desc.label);
  for (auto& w : writes) w.dstSet = s->set;
  vkUpdateDescriptorSets(d->device, uint32_t(writes.size()), writes.data(), 0, nullptr);
  return BindGroup(std::move(s));
}

PipelineLayout Device::create_pipeline_layout(const PipelineLayoutDescriptor& desc) const {
  const auto& d = owner_->shared;
  if (desc.bind_group_layouts.size() > limits_.max_bind_groups)
    throw Error(ErrorKind::InvalidDescriptor, "PipelineLayout", desc.label,
                fmt::format("{} bind group layouts exceed max_bind_groups {}", desc.bind_group_layouts.size(), limits_.max_bind_groups));
  std::vector<VkDescriptorSetLayout> sets;
  for (const auto& l : desc.bind_group_layouts) {
    if (!l) throw Error(ErrorKind::InvalidDescriptor, "PipelineLayout", desc.label, "a bind group layout is not set");
    sets.push_back(l.state()->layout);
  }
  std::vector<VkPushConstantRange> ranges;
  for (const auto& r : desc.push_constant_ranges) {
    if (r.start % 4 || r.end % 4 || r.end <= r.start || r.end > limits_.max_push_constant_size)
      throw Error(ErrorKind::InvalidDescriptor, "PipelineLayout", desc.label,
                  fmt::format("push constant range [{}, {}) must be 4-byte aligned, non-empty and within {} bytes",
                              r.start, r.end, limits_.max_push_constant_size));
    ranges.push_back({detail::to_vk(r.stages), r.start, r.end - r.start});
  }
  auto s = std::make_shared<PipelineLayout::State>();
  s->device = d;
  s->desc = desc;
  VkPipelineLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                  .setLayoutCount = uint32_t(sets.size()), .pSetLayouts = sets.data(),
                                  .pushConstantRangeCount = uint32_t(ranges.size()), .pPushConstantRanges = ranges.data()};
  detail::check(vkCreatePipelineLayout(d->device, &info, nullptr, &s->layout), "vkCreatePipelineLayout", "PipelineLayout",
                desc.label);
  return PipelineLayout(std::move(s));
}

}  // namespace specula::gpu
