// Bind-group, push-constant and end-of-pass logic shared by render and compute passes.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "gpu/error.h"
#include "gpu/render_pass.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu::detail {

PassState::PassState(EncoderState* e, std::string l)
    : encoder(e), label(std::move(l)), recording(acquire_recording(*e->device)) {}

PassState::~PassState() {
  if (recording) release_recording(*encoder->device, std::move(recording));
}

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
  if (dynamic_offsets.size() > kMaxDynamicOffsets)
    throw Error(ErrorKind::OutOfBounds, pass_type, label,
                fmt::format("set_bind_group({}): '{}' takes {} dynamic offsets, at most {} are supported", index,
                            g->label, dynamic_offsets.size(), kMaxDynamicOffsets));
  auto& offsets = group_offsets[index];
  if (groups[index] == g && std::equal(dynamic_offsets.begin(), dynamic_offsets.end(), offsets.begin())) {
    ++counters.redundant_bind_group_binds;
    return;
  }
  groups[index] = g;
  std::copy(dynamic_offsets.begin(), dynamic_offsets.end(), offsets.begin());
  group_offset_counts[index] = uint32_t(dynamic_offsets.size());
  dirty[index] = true;
  ++counters.bind_group_binds;
  if (!first_sight(recording->groups_seen, g.get())) return;
  recording->groups.push_back(g);
  for (const auto* views : {&g->sampled_views, &g->storage_views})
    for (const auto& v : *views)
      if (first_sight(recording->textures_seen, v->texture.get())) ++counters.textures_bound;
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
    std::vector<uint32_t>& offsets = recording->dynamic_offsets;
    const uint32_t first = uint32_t(offsets.size());
    offsets.insert(offsets.end(), group_offsets[i].begin(), group_offsets[i].begin() + group_offset_counts[i]);
    recording->commands.emplace_back(cmd::BindDescriptorSet{.bind_point = bind_point, .layout = layout->layout, .index = i,
                                                            .set = groups[i]->set, .first_offset = first,
                                                            .offset_count = group_offset_counts[i]});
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
  std::vector<std::byte>& bytes = recording->push_bytes;
  const uint32_t first = uint32_t(bytes.size());
  bytes.insert(bytes.end(), data.begin(), data.end());
  recording->commands.emplace_back(cmd::PushConstants{.layout = layout->layout, .stages = to_vk(stages), .offset = offset,
                                                      .size = uint32_t(data.size()), .first_byte = first});
}

void PassState::record(std::vector<std::pair<const TextureView::State*, VkImageLayout>> attachments,
                       const std::function<void(VkCommandBuffer, uint32_t)>& begin,
                       const std::function<void(VkCommandBuffer)>& end_fn, bool compute) {
  PassRecording& r = *recording;
  remove_repeats(r.pipelines);
  remove_repeats(r.buffers);
  // Every subresource the pass touches, with the one layout it needs for the whole pass.
  std::vector<std::pair<const TextureView::State*, VkImageLayout>> uses = std::move(attachments);
  for (const auto& g : r.groups) {
    for (const auto& v : g->sampled_views) uses.emplace_back(v.get(), VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL);
    for (const auto& v : g->storage_views) uses.emplace_back(v.get(), VK_IMAGE_LAYOUT_GENERAL);
  }
  std::map<std::pair<const Texture::State*, uint32_t>, VkImageLayout> needed;  // (texture, subresource index)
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
    r.replay(cb, view);
    end_fn(cb);
  }
  if (queries) vkCmdWriteTimestamp2(cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, encoder->timestamp_pool, queries->second);
  encoder->reports.push_back({.label = label, .compute = compute, .counters = counters});
  encoder->report_queries.push_back(queries ? *queries : std::pair<uint32_t, uint32_t>{0, 0});
  encoder->retained.insert(encoder->retained.end(), r.pipelines.begin(), r.pipelines.end());
  encoder->retained.insert(encoder->retained.end(), r.groups.begin(), r.groups.end());
  encoder->buffers_used.insert(encoder->buffers_used.end(), r.buffers.begin(), r.buffers.end());
  release_recording(*encoder->device, std::move(recording));
}

}  // namespace specula::gpu::detail
