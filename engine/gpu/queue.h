#pragma once
// The device's queue: submits command buffers and performs writes and read-backs. Writes are
// ordered before every command buffer submitted after them (WebGPU semantics).
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/texture.h"

namespace specula::gpu {

struct TextureDataLayout {
  uint64_t offset = 0;
  uint32_t bytes_per_row = 0;   // 0: tightly packed (whole blocks for compressed formats)
  uint32_t rows_per_image = 0;  // texel rows per layer; 0: tightly packed
};

namespace detail {
// Binary semaphores one submission waits for (before its first command buffer) and signals
// (after its last): how a swapchain's acquire and present are ordered around a frame.
struct BinarySemaphores {
  VkSemaphore wait = VK_NULL_HANDLE;
  VkSemaphore signal = VK_NULL_HANDLE;
};
void submit(const Device& device, std::span<const CommandBuffer> command_buffers, const BinarySemaphores& sync);
}  // namespace detail

class Queue {
 public:
  // The queue keeps its device, whose staging buffers and encoders its writes and read-backs use.
  explicit Queue(Device device) : device_(std::move(device)) {}

  void submit(std::span<const CommandBuffer> command_buffers);
  void submit(const CommandBuffer& command_buffer) { submit(std::span(&command_buffer, 1)); }

  void write_buffer(const Buffer& buffer, uint64_t offset, std::span<const std::byte> data);
  // Block-compressed formats take whole 4x4 blocks; bytes_per_row then counts block rows' bytes.
  void write_texture(const ImageCopyTexture& dst, std::span<const std::byte> data, const TextureDataLayout& layout,
                     Extent3d size);

  // Runs `callback` once all work submitted so far is done, from Device::poll or the next
  // submit (immediately when nothing is in flight).
  void on_submitted_work_done(std::function<void()> callback);

  // Blocking read-back for tools and tests: one mip level of `layer_count` layers starting at
  // `base_layer`, tightly packed (rows of bytes_per_row(format, width)).
  std::vector<std::byte> read_texture(const Texture& texture, uint32_t mip_level = 0, uint32_t base_layer = 0,
                                      uint32_t layer_count = 1);
  std::vector<std::byte> read_buffer(const Buffer& buffer, uint64_t offset = 0, uint64_t size = 0);

  const Device& device() const { return device_; }

 private:
  Device device_;
};

}  // namespace specula::gpu
