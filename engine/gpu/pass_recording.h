#pragma once
// Internal: what a render or compute pass records before it is replayed into Vulkan at end().
// Commands are plain values in one typed stream (no closures), with push-constant bytes and
// dynamic offsets in side arrays the commands index. A finished pass hands its recording back to
// the device's pool, cleared but with its capacity, so a frame loop that records the same passes
// every frame allocates nothing per command once warm (tests/render/record_allocation_test.cpp).
#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "gpu/bind_group.h"
#include "gpu/buffer.h"

namespace specula::gpu::detail {

struct DeviceShared;

namespace cmd {
struct BindPipeline {
  VkPipelineBindPoint bind_point;
  VkPipeline pipeline;
  const std::vector<VkPipeline>* per_view;  // emulated multiview: one pipeline per view, else null
};
struct BindDescriptorSet {
  VkPipelineBindPoint bind_point;
  VkPipelineLayout layout;
  uint32_t index;
  VkDescriptorSet set;
  uint32_t first_offset, offset_count;  // in PassRecording::dynamic_offsets
};
struct BindVertexBuffer {
  uint32_t slot;
  VkBuffer buffer;
  VkDeviceSize offset;
};
struct BindIndexBuffer {
  VkBuffer buffer;
  VkDeviceSize offset;
  VkIndexType type;
};
struct PushConstants {
  VkPipelineLayout layout;
  VkShaderStageFlags stages;
  uint32_t offset, size;
  uint32_t first_byte;  // in PassRecording::push_bytes
};
struct SetViewport {
  VkViewport viewport;
};
struct SetScissor {
  VkRect2D rect;
};
struct Draw {
  uint32_t vertex_count, instance_count, first_vertex, first_instance;
};
struct DrawIndexed {
  uint32_t index_count, instance_count, first_index;
  int32_t base_vertex;
  uint32_t first_instance;
};
struct DrawIndexedIndirect {
  VkBuffer buffer;
  VkDeviceSize offset;
  uint32_t draw_count;
  uint32_t stride;
};
struct Dispatch {
  uint32_t x, y, z;
};
}  // namespace cmd

using PassCommand = std::variant<cmd::BindPipeline, cmd::BindDescriptorSet, cmd::BindVertexBuffer, cmd::BindIndexBuffer,
                                 cmd::PushConstants, cmd::SetViewport, cmd::SetScissor, cmd::Draw, cmd::DrawIndexed,
                                 cmd::DrawIndexedIndirect, cmd::Dispatch>;

struct PassRecording {
  std::vector<PassCommand> commands;
  std::vector<std::byte> push_bytes;
  std::vector<uint32_t> dynamic_offsets;
  // What the commands use (pipelines and buffers once per bind, duplicates removed at end();
  // groups once each): kept alive by the encoder until the GPU is done, and the groups' textures
  // moved into the layouts they need.
  std::vector<std::shared_ptr<const void>> pipelines;
  std::vector<std::shared_ptr<BindGroupState>> groups;
  std::vector<std::shared_ptr<BufferState>> buffers;
  // Sorted addresses of the bind groups and textures bound so far: what makes a group or a texture
  // new to the pass (pass_counters.h counts distinct textures while the pass records).
  std::vector<const void*> groups_seen, textures_seen;

  void clear();
  // Records the commands into `cb`; `view` picks the per-view pipeline under emulated multiview.
  void replay(VkCommandBuffer cb, uint32_t view) const;
};

// Sorts `v` (smart or raw pointers) by address and drops repeats.
template <typename T>
void remove_repeats(std::vector<T>& v) {
  const auto address = [](const T& p) { return static_cast<const void*>(std::to_address(p)); };
  std::sort(v.begin(), v.end(), [&](const T& a, const T& b) { return std::less<>()(address(a), address(b)); });
  v.erase(std::unique(v.begin(), v.end(), [&](const T& a, const T& b) { return address(a) == address(b); }), v.end());
}

// Adds `p` to the sorted `seen`; false when it was there already.
inline bool first_sight(std::vector<const void*>& seen, const void* p) {
  const auto it = std::lower_bound(seen.begin(), seen.end(), p, std::less<>());
  if (it != seen.end() && *it == p) return false;
  seen.insert(it, p);
  return true;
}

// A cleared recording from the device's pool (a new one when the pool is empty), and its return.
std::unique_ptr<PassRecording> acquire_recording(DeviceShared& device);
void release_recording(DeviceShared& device, std::unique_ptr<PassRecording> recording);

}  // namespace specula::gpu::detail
