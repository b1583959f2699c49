// Bind-group, push-constant and end-of-pass logic shared by render and compute passes.
#include <fmt/format.h>

#include <map>

#include "gpu/error.h"
#include "gpu/render_pass.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu::detail {

void PassState::check_open(const char* pass_type) const {
  if (ended) throw Error(ErrorKind::InvalidState, pass_type, label, "used after end()");
}

void PassState::set_bind_group(const char* pass_type, uint32_t index, const BindGroup& group,
                               std::span<const uint32_t> dynamic_offsets) {
  check_open(pass_type);
  if (!group) throw Error(ErrorKind::InvalidDescriptor, pass_type, label, fmt::format("set_bind_group({}): group is not set", index));
  if (index >= kMaxBindGroups)
    throw Error(ErrorKind::OutOfBounds, pass_type, label, fmt::format("set_bind_group: index {} >= {}", index, kMaxBindGroups));
  const auto& g = group.state();
  if (dynamic_offsets.size() != g->dynamic_offset_count)
    throw Error(ErrorKind::InvalidDescriptor, pass_type, label,
                fmt::format("set_bind_group({}): '{}' needs {} dynamic offsets, got {}", index, g->label,
                            g->dynamic_offset_count, dynamic_offsets.size()));
  std::vector<uint32_t> offsets(dynamic_offsets.begin(), dynamic_offsets.end());
  if (groups[index] == g && group_offsets[index] == offsets) {
    ++counters.redundant_bind_group_binds;
    return;
  }
  groups[index] = g;
  group_offsets[index] = std::move(offsets);
  dirty[index] = true;
  ++counters.bind_group_binds;
  for (const auto& v : g->sampled_views) {
    if (textures_seen.insert(v->texture.get()).second) ++counters.textures_bound;
    sampled_views.push_back(v);
  }
  for (const auto& v : g->storage_views) {
    if (textures_seen.insert(v->texture.get()).second) ++counters.textures_bound;
    storage_views.push_back(v);
  }
  encoder->retained.push_back(g);
}

void PassState::on_pipeline_layout(const std::shared_ptr<PipelineLayout::State>& new_layout) {
  if (layout && layout->layout != new_layout->layout)
    for (uint32_t i = 0; i < kMaxBindGroups; ++i) dirty[i] = groups[i] != nullptr;
  layout = new_layout;
}

void PassState::flush_bind_groups(const char* pass_type, const char* command, VkPipelineBindPoint bind_point) {
  const auto& needed = layout->desc.bind_group_layouts;
  for (uint32_t i = 0; i < needed.size(); ++i) {
    if (!groups[i])
      throw Error(ErrorKind::MissingBindGroup, pass_type, label,
                  fmt::format("{} needs a bind group at index {} (layout '{}') and none is set", command, i,
                              needed[i].label()));
    if (!groups[i]->layout->compatible_with(*needed[i].state()))
      throw Error(ErrorKind::IncompatibleBindGroup, pass_type, label,
                  fmt::format("{}: bind group '{}' at index {} does not match layout '{}' of the pipeline", command,
                              groups[i]->label, i, needed[i].label()));
  }
  for (uint32_t i = 0; i < needed.size(); ++i) {
    if (!dirty[i]) continue;
    dirty[i] = false;
    const VkPipelineLayout pl = layout->layout;
    const VkDescriptorSet set = groups[i]->set;
    const std::vector<uint32_t> offsets = group_offsets[i];
    commands.push_back([=](VkCommandBuffer cb, uint32_t) {
      vkCmdBindDescriptorSets(cb, bind_point, pl, i, 1, &set, uint32_t(offsets.size()), offsets.data());
    });
  }
}

void PassState::set_push_constants(const char* pass_type, ShaderStage stages, uint32_t offset,
                                   std::span<const std::byte> data) {
  check_open(pass_type);
  if (!layout)
    throw Error(ErrorKind::MissingPipeline, pass_type, label, "set_push_constants before set_pipeline");
  if (offset % 4 || data.size() % 4 || data.empty())
    throw Error(ErrorKind::InvalidDescriptor, pass_type, label, "set_push_constants: offset and size must be non-zero multiples of 4");
  const uint32_t end = offset + uint32_t(data.size());
  bool covered = false;
  for (const auto& r : layout->desc.push_constant_ranges)
    if (has(r.stages, stages) && r.start <= offset && end <= r.end) covered = true;
  if (!covered)
    throw Error(ErrorKind::OutOfBounds, pass_type, label,
                fmt::format("set_push_constants: bytes [{}, {}) for these stages are not in a push constant range of layout '{}'",
                            offset, end, layout->desc.label));
  ++counters.push_constant_updates;
  const VkPipelineLayout pl = layout->layout;
  const VkShaderStageFlags vk_stages = to_vk(stages);
  std::vector<std::byte> bytes(data.begin(), data.end());
  commands.push_back([pl, vk_stages, offset, bytes = std::move(bytes)](VkCommandBuffer cb, uint32_t) {
    vkCmdPushConstants(cb, pl, vk_stages, offset, uint32_t(bytes.size()), bytes.data());
  });
}

void PassState::record(std::vector<std::pair<std::shared_ptr<TextureView::State>, VkImageLayout>> attachments,
                       const std::function<void(VkCommandBuffer, uint32_t)>& begin,
                       const std::function<void(VkCommandBuffer)>& end_fn, bool compute) {
  // Every subresource the pass touches, with the one layout it needs for the whole pass.
  std::map<std::pair<const Texture::State*, uint32_t>, VkImageLayout> needed;  // (texture, subresource index)
  std::vector<std::pair<std::shared_ptr<TextureView::State>, VkImageLayout>> uses = std::move(attachments);
  for (const auto& v : sampled_views) uses.emplace_back(v, VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL);
  for (const auto& v : storage_views) uses.emplace_back(v, VK_IMAGE_LAYOUT_GENERAL);
  for (const auto& [view, layout_needed] : uses) {
    const Texture::State& t = *view->texture;
    for (uint32_t l = view->base_layer; l < view->base_layer + view->layer_count; ++l)
      for (uint32_t m = view->base_mip; m < view->base_mip + view->mip_count; ++m) {
        auto [it, inserted] = needed.try_emplace({&t, l * t.desc.mip_level_count + m}, layout_needed);
        if (!inserted && it->second != layout_needed)
          throw Error(ErrorKind::InvalidState, compute ? "ComputePass" : "RenderPass", label,
                      fmt::format("texture '{}' (layer {}, mip {}) is used in two conflicting ways in one pass", t.desc.label, l, m));
      }
  }
  std::vector<VkImageMemoryBarrier2> barriers;
  for (const auto& [view, layout_needed] : uses)
    encoder->tracker.require(view->texture, {view->base_mip, view->mip_count, view->base_layer, view->layer_count},
                             layout_needed, barriers);
  encoder->barrier(barriers);

  const auto queries = encoder->reserve_pass_timestamps();
  VkCommandBuffer cb = encoder->cb;
  if (queries) vkCmdWriteTimestamp2(cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, encoder->timestamp_pool, queries->first);
  // Emulated multiview replays the whole pass once per view (multiview_emulation.h).
  const uint32_t views = emulated_view_mask ? emulated_view_mask : 1u;
  for (uint32_t view = 0; view < 32; ++view) {
    if (!(views & (1u << view))) continue;
    begin(cb, view);
    for (auto& c : commands) c(cb, view);
    end_fn(cb);
  }
  if (queries) vkCmdWriteTimestamp2(cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, encoder->timestamp_pool, queries->second);
  encoder->reports.push_back({.label = label, .compute = compute, .counters = counters});
  encoder->report_queries.push_back(queries ? *queries : std::pair<uint32_t, uint32_t>{0, 0});
  commands.clear();
}

}  // namespace specula::gpu::detail
