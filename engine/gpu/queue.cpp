#include "gpu/queue.h"

#include <fmt/format.h>

#include <array>
#include <atomic>
#include <cstring>

#include "gpu/device.h"
#include "gpu/error.h"
#include "gpu/fault_injection.h"
#include "gpu/upload_counters.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {
namespace {
std::atomic<uint64_t> texture_bytes_written_total{0};  // upload_counters.h
}  // namespace

void Queue::submit(std::span<const CommandBuffer> command_buffers) { detail::submit(device_, command_buffers, {}); }

namespace detail {
void submit(const Device& device, std::span<const CommandBuffer> command_buffers, const BinarySemaphores& sync) {
  const auto& d = device.shared();
  for (const CommandBuffer& cb : command_buffers) {
    auto& s = *cb.state();
    if (!s.finished) throw Error(ErrorKind::InvalidState, "Queue", d->label, fmt::format("submit of '{}' before finish()", s.label));
    if (s.submitted) throw Error(ErrorKind::InvalidState, "Queue", d->label, fmt::format("'{}' was already submitted", s.label));
  }
  // Release what finished submissions retained (and run their callbacks) so that a frame loop
  // that never calls Device::poll does not accumulate them.
  d->poll(false);
  std::lock_guard lock(d->mutex);
  for (size_t i = 0; i < command_buffers.size(); ++i) {
    auto& s = *command_buffers[i].state();
    const bool first = i == 0, last = i + 1 == command_buffers.size();
    // Bring every texture from its real layout to the one this command buffer starts with.
    std::vector<VkImageMemoryBarrier2> prelude;
    s.tracker.resolve_at_submit(prelude);
    std::vector<VkCommandBufferSubmitInfo> cbs;
    if (!prelude.empty()) {
      VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, .commandPool = s.pool,
                                        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY, .commandBufferCount = 1};
      detail::check(vkAllocateCommandBuffers(d->device, &alloc, &s.prelude), "vkAllocateCommandBuffers", "Queue", d->label);
      VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                     .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
      vkBeginCommandBuffer(s.prelude, &begin);
      VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = uint32_t(prelude.size()),
                           .pImageMemoryBarriers = prelude.data()};
      vkCmdPipelineBarrier2(s.prelude, &dep);
      vkEndCommandBuffer(s.prelude);
      cbs.push_back({.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = s.prelude});
    }
    cbs.push_back({.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = s.cb});
    const uint64_t value = d->last_submitted + 1;
    // The binary semaphores of a presentation: the first command buffer waits for the image to be
    // acquired, the last one signals that presentation may read it.
    // A fixed array, not a vector: a warm frame's submit allocates nothing for its semaphores.
    const std::array<VkSemaphoreSubmitInfo, 2> signals{
        VkSemaphoreSubmitInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO, .semaphore = d->timeline, .value = value,
                              .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT},
        VkSemaphoreSubmitInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO, .semaphore = sync.signal,
                              .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT}};
    const uint32_t signal_count = last && sync.signal ? 2u : 1u;
    const VkSemaphoreSubmitInfo wait{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO, .semaphore = sync.wait,
                                     .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
    const bool waits = first && sync.wait;
    VkSubmitInfo2 info{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .waitSemaphoreInfoCount = waits ? 1u : 0u,
                       .pWaitSemaphoreInfos = waits ? &wait : nullptr, .commandBufferInfoCount = uint32_t(cbs.size()),
                       .pCommandBufferInfos = cbs.data(), .signalSemaphoreInfoCount = signal_count,
                       .pSignalSemaphoreInfos = signals.data()};
    VkResult result = detail::injected_fault(detail::FaultSite::Submission);
    if (result == VK_SUCCESS) result = vkQueueSubmit2(d->queue, 1, &info, VK_NULL_HANDLE);
    detail::check(result, "vkQueueSubmit2", "Queue", d->label);
    d->last_submitted = value;
    s.submitted = true;
    s.submission = value;
    for (auto& b : s.buffers_used) b->last_use = value;
    for (auto& q : s.query_sets_used) q->last_use = value;
    // The encoder state retains every resource its commands use until the work is done.
    d->in_flight.push_back({value, {command_buffers[i].state()}, {}});
  }
}
}  // namespace detail

void Queue::on_submitted_work_done(std::function<void()> callback) {
  const auto& d = device_.shared();
  std::unique_lock lock(d->mutex);
  if (d->in_flight.empty()) {
    lock.unlock();
    callback();
    return;
  }
  d->in_flight.back().on_done.push_back(std::move(callback));
}

void Queue::write_buffer(const Buffer& buffer, uint64_t offset, std::span<const std::byte> data) {
  const auto& d = device_.shared();
  if (!buffer) throw Error(ErrorKind::InvalidDescriptor, "Queue", d->label, "write_buffer: buffer is not set");
  if (!has(buffer.usage(), BufferUsage::CopyDst))
    throw Error(ErrorKind::MissingUsage, "Queue", d->label, fmt::format("write_buffer: buffer '{}' lacks usage CopyDst", buffer.label()));
  if (offset % 4 || data.size() % 4)
    throw Error(ErrorKind::InvalidDescriptor, "Queue", d->label, "write_buffer: offset and size must be multiples of 4");
  if (offset + data.size() > buffer.size())
    throw Error(ErrorKind::OutOfBounds, "Queue", d->label,
                fmt::format("write_buffer: {} bytes at {} exceed buffer '{}' of {} bytes", data.size(), offset, buffer.label(), buffer.size()));
  if (data.empty()) return;
  const Device& device = device_;
  Buffer staging = device.create_buffer({.label = buffer.label() + " staging", .size = data.size(),
                                         .usage = BufferUsage::MapWrite | BufferUsage::CopySrc});
  std::memcpy(staging.state()->mapped, data.data(), data.size());
  CommandEncoder enc = device.create_command_encoder({.label = "write_buffer"});
  enc.copy_buffer_to_buffer(staging, 0, buffer, offset, data.size());
  submit(enc.finish());
}

void Queue::write_texture(const ImageCopyTexture& dst, std::span<const std::byte> data, const TextureDataLayout& layout,
                          Extent3d size) {
  const auto& d = device_.shared();
  if (!dst.texture) throw Error(ErrorKind::InvalidDescriptor, "Queue", d->label, "write_texture: texture is not set");
  if (!has(dst.texture.descriptor().usage, TextureUsage::CopyDst))
    throw Error(ErrorKind::MissingUsage, "Queue", d->label,
                fmt::format("write_texture: texture '{}' lacks usage CopyDst", dst.texture.label()));
  if (layout.offset > data.size())
    throw Error(ErrorKind::OutOfBounds, "Queue", d->label, "write_texture: layout.offset is past the end of the data");
  const Device& device = device_;
  // The staging copy keeps the caller's row pitch; the encoder's copy validation checks the size.
  Buffer staging = device.create_buffer({.label = dst.texture.label() + " staging", .size = std::max<uint64_t>(4, data.size()),
                                         .usage = BufferUsage::MapWrite | BufferUsage::CopySrc});
  std::memcpy(staging.state()->mapped, data.data(), data.size());
  CommandEncoder enc = device.create_command_encoder({.label = "write_texture"});
  enc.copy_buffer_to_texture({.buffer = staging, .offset = layout.offset, .bytes_per_row = layout.bytes_per_row,
                              .rows_per_image = layout.rows_per_image},
                             dst, size);
  submit(enc.finish());
  texture_bytes_written_total += data.size() - layout.offset;
}

uint64_t texture_bytes_written() { return texture_bytes_written_total; }

std::vector<std::byte> Queue::read_texture(const Texture& texture, uint32_t mip_level, uint32_t base_layer,
                                           uint32_t layer_count) {
  const Device& device = device_;
  const TextureFormat f = texture.format();
  const uint32_t w = std::max(1u, texture.width() >> mip_level), h = std::max(1u, texture.height() >> mip_level);
  const uint64_t row = bytes_per_row(f, w);
  const uint64_t total = row * block_rows(f, h) * layer_count;
  Buffer readback = device.create_buffer({.label = texture.label() + " readback", .size = total,
                                          .usage = BufferUsage::MapRead | BufferUsage::CopyDst});
  CommandEncoder enc = device.create_command_encoder({.label = "read_texture"});
  enc.copy_texture_to_buffer({.texture = texture, .mip_level = mip_level, .origin = {0, 0, base_layer}},
                             {.buffer = readback}, {w, h, layer_count});
  submit(enc.finish());
  auto bytes = readback.map_read();
  return {bytes.begin(), bytes.end()};
}

std::vector<std::byte> Queue::read_buffer(const Buffer& buffer, uint64_t offset, uint64_t size) {
  const Device& device = device_;
  if (size == 0) size = buffer.size() - offset;
  Buffer readback = device.create_buffer({.label = buffer.label() + " readback", .size = size,
                                          .usage = BufferUsage::MapRead | BufferUsage::CopyDst});
  CommandEncoder enc = device.create_command_encoder({.label = "read_buffer"});
  enc.copy_buffer_to_buffer(buffer, offset, readback, 0, size);
  submit(enc.finish());
  auto bytes = readback.map_read();
  return {bytes.begin(), bytes.end()};
}

}  // namespace specula::gpu
