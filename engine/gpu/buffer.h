#pragma once
// GPU buffers. Buffers with MapRead/MapWrite usage live in host-visible memory and can be mapped;
// the others live in device-local memory and are filled through Queue::write_buffer or copies.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "gpu/handle.h"
#include "gpu/types.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; }

struct BufferDescriptor {
  std::string label = "buffer";
  uint64_t size = 0;
  BufferUsage usage = BufferUsage::None;
  bool mapped_at_creation = false;  // only with MapWrite or MapRead
};

struct BufferState {
  std::shared_ptr<detail::DeviceShared> device;
  BufferDescriptor desc;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  std::byte* mapped = nullptr;  // persistent mapping of host-visible buffers
  uint64_t last_use = 0;        // timeline value of the last submission that used it
  ~BufferState();
};

class Buffer : public Handle<BufferState> {
 public:
  using Handle::Handle;
  uint64_t size() const { return state_->desc.size; }
  BufferUsage usage() const { return state_->desc.usage; }
  const std::string& label() const { return state_->desc.label; }

  // Blocks until the GPU work submitted so far that uses the buffer is done, then returns its
  // contents. Needs MapRead. The span stays valid until unmap() or the buffer is destroyed.
  std::span<const std::byte> map_read();
  // Needs MapWrite. Writes are visible to work submitted after unmap().
  std::span<std::byte> map_write();
  void unmap() {}
};

}  // namespace specula::gpu
