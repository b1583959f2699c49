#include "gpu/pass_recording.h"

#include "gpu/vulkan_context.h"

namespace specula::gpu::detail {
namespace {

// One Vulkan call per command kind.
struct Replay {
  const PassRecording& r;
  VkCommandBuffer cb;
  uint32_t view;

  void operator()(const cmd::BindPipeline& c) const {
    vkCmdBindPipeline(cb, c.bind_point, c.per_view ? (*c.per_view)[view] : c.pipeline);
  }
  void operator()(const cmd::BindDescriptorSet& c) const {
    vkCmdBindDescriptorSets(cb, c.bind_point, c.layout, c.index, 1, &c.set, c.offset_count,
                            r.dynamic_offsets.data() + c.first_offset);
  }
  void operator()(const cmd::BindVertexBuffer& c) const { vkCmdBindVertexBuffers(cb, c.slot, 1, &c.buffer, &c.offset); }
  void operator()(const cmd::BindIndexBuffer& c) const { vkCmdBindIndexBuffer(cb, c.buffer, c.offset, c.type); }
  void operator()(const cmd::PushConstants& c) const {
    vkCmdPushConstants(cb, c.layout, c.stages, c.offset, c.size, r.push_bytes.data() + c.first_byte);
  }
  void operator()(const cmd::SetViewport& c) const { vkCmdSetViewport(cb, 0, 1, &c.viewport); }
  void operator()(const cmd::SetScissor& c) const { vkCmdSetScissor(cb, 0, 1, &c.rect); }
  void operator()(const cmd::Draw& c) const {
    vkCmdDraw(cb, c.vertex_count, c.instance_count, c.first_vertex, c.first_instance);
  }
  void operator()(const cmd::DrawIndexed& c) const {
    vkCmdDrawIndexed(cb, c.index_count, c.instance_count, c.first_index, c.base_vertex, c.first_instance);
  }
  void operator()(const cmd::DrawIndexedIndirect& c) const {
    vkCmdDrawIndexedIndirect(cb, c.buffer, c.offset, c.draw_count, c.stride);
  }
  void operator()(const cmd::Dispatch& c) const { vkCmdDispatch(cb, c.x, c.y, c.z); }
};

}  // namespace

void PassRecording::clear() {
  commands.clear();
  push_bytes.clear();
  dynamic_offsets.clear();
  pipelines.clear();
  groups.clear();
  buffers.clear();
  groups_seen.clear();
  textures_seen.clear();
}

void PassRecording::replay(VkCommandBuffer cb, uint32_t view) const {
  const Replay replay{*this, cb, view};
  for (const PassCommand& c : commands) std::visit(replay, c);
}

std::unique_ptr<PassRecording> acquire_recording(DeviceShared& device) {
  std::lock_guard lock(device.recordings_mutex);
  if (device.free_recordings.empty()) return std::make_unique<PassRecording>();
  std::unique_ptr<PassRecording> r = std::move(device.free_recordings.back());
  device.free_recordings.pop_back();
  return r;
}

void release_recording(DeviceShared& device, std::unique_ptr<PassRecording> recording) {
  recording->clear();
  std::lock_guard lock(device.recordings_mutex);
  device.free_recordings.push_back(std::move(recording));
}

}  // namespace specula::gpu::detail
