#include "gpu/command_encoder.h"

#include <fmt/format.h>

#include "gpu/error.h"
#include "gpu/render_pass.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {
namespace detail {

// Timestamps per encoder: two per pass. 128 passes per command buffer is well beyond a frame's
// (probe faces + main + post); passes past it run untimed.
constexpr uint32_t kMaxTimestampsPerEncoder = 256;

EncoderState::~EncoderState() {
  for (VkImageView v : layer_views) vkDestroyImageView(device->device, v, nullptr);
  if (timestamp_pool) vkDestroyQueryPool(device->device, timestamp_pool, nullptr);
  if (pool) vkDestroyCommandPool(device->device, pool, nullptr);
}

void EncoderState::check_recording(std::string_view command) const {
  if (finished) throw Error(ErrorKind::InvalidState, "CommandEncoder", label, fmt::format("{} after finish()", command));
  if (pass_open)
    throw Error(ErrorKind::InvalidState, "CommandEncoder", label, fmt::format("{} while a pass is open; end() it first", command));
}

void EncoderState::barrier(std::vector<VkImageMemoryBarrier2>& image_barriers) {
  // Every copy and pass is preceded by a full memory dependency: simple and always correct;
  // its cost is negligible next to a pass (docs/lavapipe.md: binds were measured, barriers not).
  VkMemoryBarrier2 memory{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                          .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                          .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
                          .dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                          .dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
  VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &memory,
                       .imageMemoryBarrierCount = uint32_t(image_barriers.size()),
                       .pImageMemoryBarriers = image_barriers.data()};
  vkCmdPipelineBarrier2(cb, &dep);
  image_barriers.clear();
}

std::optional<std::pair<uint32_t, uint32_t>> EncoderState::reserve_pass_timestamps() {
  if (!device->timestamps || timestamps_used + 2 > kMaxTimestampsPerEncoder) return std::nullopt;
  if (!timestamp_pool) {
    VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO, .queryType = VK_QUERY_TYPE_TIMESTAMP,
                               .queryCount = kMaxTimestampsPerEncoder};
    check(vkCreateQueryPool(device->device, &info, nullptr, &timestamp_pool), "vkCreateQueryPool", "CommandEncoder", label);
    vkResetQueryPool(device->device, timestamp_pool, 0, kMaxTimestampsPerEncoder);
  }
  const uint32_t first = timestamps_used;
  timestamps_used += 2;
  return std::pair{first, first + 1};
}

}  // namespace detail

namespace {

VkImageSubresourceLayers layers_of(const ImageCopyTexture& t, uint32_t layer_count) {
  const FormatInfo& f = format_info(t.texture.format());
  VkImageAspectFlags aspect = f.depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  if (t.aspect == TextureAspect::StencilOnly) aspect = VK_IMAGE_ASPECT_STENCIL_BIT;
  return {aspect, t.mip_level, t.origin.z, layer_count};
}

// The texture side of every copy, as WebGPU checks it: the mip level exists, the region lies in
// it, and a compressed format's region covers whole blocks.
void check_texture_region(const char* command, const std::string& encoder_label, const ImageCopyTexture& t, Extent3d size) {
  auto fail = [&](ErrorKind k, const std::string& rule) {
    throw Error(k, "CommandEncoder", encoder_label, fmt::format("{}: {}", command, rule));
  };
  const TextureDescriptor& td = t.texture.descriptor();
  const FormatInfo& f = format_info(td.format);
  if (t.mip_level >= td.mip_level_count) fail(ErrorKind::OutOfBounds, fmt::format("mip level {} does not exist", t.mip_level));
  const uint32_t mip_w = std::max(1u, td.size.width >> t.mip_level), mip_h = std::max(1u, td.size.height >> t.mip_level);
  if (t.origin.x + size.width > mip_w || t.origin.y + size.height > mip_h ||
      t.origin.z + size.depth_or_array_layers > t.texture.layer_count())
    fail(ErrorKind::OutOfBounds, fmt::format("region {}x{}x{} at ({},{},{}) exceeds mip {} of '{}' ({}x{}x{})", size.width,
                                             size.height, size.depth_or_array_layers, t.origin.x, t.origin.y, t.origin.z,
                                             t.mip_level, t.texture.label(), mip_w, mip_h, t.texture.layer_count()));
  if (f.compressed()) {
    auto aligned = [&](uint32_t v, uint32_t block, uint32_t edge, uint32_t origin) {
      return v % block == 0 || origin + v == edge;
    };
    if (t.origin.x % f.block_width || t.origin.y % f.block_height ||
        !aligned(size.width, f.block_width, mip_w, t.origin.x) || !aligned(size.height, f.block_height, mip_h, t.origin.y))
      fail(ErrorKind::InvalidDescriptor, fmt::format("{} copies must cover whole {}x{} blocks", f.name, f.block_width, f.block_height));
  }
}

// Checks a buffer <-> texture copy the way WebGPU does and returns the Vulkan region.
VkBufferImageCopy check_image_copy(const char* command, const std::string& encoder_label, const ImageCopyBuffer& b,
                                   const ImageCopyTexture& t, Extent3d size, BufferUsage buffer_usage,
                                   TextureUsage texture_usage) {
  auto fail = [&](ErrorKind k, const std::string& rule) {
    throw Error(k, "CommandEncoder", encoder_label, fmt::format("{}: {}", command, rule));
  };
  if (!b.buffer || !t.texture) fail(ErrorKind::InvalidDescriptor, "buffer and texture must be set");
  if (!has(b.buffer.usage(), buffer_usage))
    fail(ErrorKind::MissingUsage, fmt::format("buffer '{}' lacks usage {}", b.buffer.label(),
                                              buffer_usage == BufferUsage::CopySrc ? "CopySrc" : "CopyDst"));
  if (!has(t.texture.descriptor().usage, texture_usage))
    fail(ErrorKind::MissingUsage, fmt::format("texture '{}' lacks usage {}", t.texture.label(),
                                              texture_usage == TextureUsage::CopySrc ? "CopySrc" : "CopyDst"));
  check_texture_region(command, encoder_label, t, size);
  const TextureDescriptor& td = t.texture.descriptor();
  const FormatInfo& f = format_info(td.format);
  const uint64_t row = bytes_per_row(td.format, size.width);
  const uint64_t stride = b.bytes_per_row ? b.bytes_per_row : row;
  if (stride < row) fail(ErrorKind::InvalidDescriptor, fmt::format("bytes_per_row {} < {} bytes per row", stride, row));
  if (stride % f.block_bytes) fail(ErrorKind::InvalidDescriptor, "bytes_per_row must be a multiple of the block size");
  const uint32_t rows = b.rows_per_image ? b.rows_per_image : size.height;
  if (rows < size.height) fail(ErrorKind::InvalidDescriptor, "rows_per_image is smaller than the copy height");
  const uint64_t layer_bytes = stride * block_rows(td.format, rows);
  const uint64_t needed = b.offset + layer_bytes * (size.depth_or_array_layers - 1) +
                          stride * (block_rows(td.format, size.height) - 1) + row;
  if (needed > b.buffer.size())
    fail(ErrorKind::OutOfBounds, fmt::format("needs {} bytes of buffer '{}' which has {}", needed, b.buffer.label(), b.buffer.size()));
  if (b.offset % f.block_bytes) fail(ErrorKind::InvalidDescriptor, "buffer offset must be a multiple of the block size");
  const uint32_t texels_per_row = uint32_t(stride / f.block_bytes) * f.block_width;
  return VkBufferImageCopy{.bufferOffset = b.offset,
                           .bufferRowLength = texels_per_row,
                           .bufferImageHeight = block_rows(td.format, rows) * f.block_height,
                           .imageSubresource = layers_of(t, size.depth_or_array_layers),
                           .imageOffset = {int32_t(t.origin.x), int32_t(t.origin.y), 0},
                           .imageExtent = {size.width, size.height, 1}};
}

}  // namespace

RenderPass CommandEncoder::begin_render_pass(const RenderPassDescriptor& desc) {
  state_->check_recording("begin_render_pass");
  return RenderPass(state_.get(), desc);
}

ComputePass CommandEncoder::begin_compute_pass(const ComputePassDescriptor& desc) {
  state_->check_recording("begin_compute_pass");
  return ComputePass(state_.get(), desc);
}

void CommandEncoder::copy_buffer_to_buffer(const Buffer& src, uint64_t src_offset, const Buffer& dst, uint64_t dst_offset,
                                           uint64_t size) {
  state_->check_recording("copy_buffer_to_buffer");
  auto fail = [&](ErrorKind k, const std::string& rule) {
    throw Error(k, "CommandEncoder", state_->label, "copy_buffer_to_buffer: " + rule);
  };
  if (!src || !dst) fail(ErrorKind::InvalidDescriptor, "source and destination must be set");
  if (!has(src.usage(), BufferUsage::CopySrc) && !has(src.usage(), BufferUsage::MapWrite))
    fail(ErrorKind::MissingUsage, fmt::format("source '{}' lacks usage CopySrc", src.label()));
  if (!has(dst.usage(), BufferUsage::CopyDst) && !has(dst.usage(), BufferUsage::MapRead))
    fail(ErrorKind::MissingUsage, fmt::format("destination '{}' lacks usage CopyDst", dst.label()));
  if (size % 4 || src_offset % 4 || dst_offset % 4) fail(ErrorKind::InvalidDescriptor, "offsets and size must be multiples of 4");
  if (src_offset + size > src.size() || dst_offset + size > dst.size())
    fail(ErrorKind::OutOfBounds, fmt::format("{} bytes at {} -> {} exceed '{}' ({} bytes) or '{}' ({} bytes)", size, src_offset,
                                             dst_offset, src.label(), src.size(), dst.label(), dst.size()));
  if (src == dst && src_offset < dst_offset + size && dst_offset < src_offset + size)
    fail(ErrorKind::InvalidDescriptor, "source and destination ranges overlap");
  if (size == 0) return;
  std::vector<VkImageMemoryBarrier2> none;
  state_->barrier(none);
  VkBufferCopy region{src_offset, dst_offset, size};
  vkCmdCopyBuffer(state_->cb, src.state()->buffer, dst.state()->buffer, 1, &region);
  state_->buffers_used.push_back(src.state());
  state_->buffers_used.push_back(dst.state());
}

// Both directions of a buffer <-> texture copy: validate, move the texture's subresources to the
// transfer layout, record, and keep both resources alive.
static void record_image_copy(detail::EncoderState& e, const char* command, const ImageCopyBuffer& b, const ImageCopyTexture& t,
                       Extent3d size, bool to_texture) {
  e.check_recording(command);
  const VkBufferImageCopy region =
      check_image_copy(command, e.label, b, t, size, to_texture ? BufferUsage::CopySrc : BufferUsage::CopyDst,
                       to_texture ? TextureUsage::CopyDst : TextureUsage::CopySrc);
  const VkImageLayout layout = to_texture ? VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  std::vector<VkImageMemoryBarrier2> barriers;
  e.tracker.require(t.texture.state(), {t.mip_level, 1, t.origin.z, size.depth_or_array_layers}, layout, barriers);
  e.barrier(barriers);
  if (to_texture)
    vkCmdCopyBufferToImage(e.cb, b.buffer.state()->buffer, t.texture.state()->image, layout, 1, &region);
  else
    vkCmdCopyImageToBuffer(e.cb, t.texture.state()->image, layout, b.buffer.state()->buffer, 1, &region);
  e.buffers_used.push_back(b.buffer.state());
  e.retained.push_back(t.texture.state());
}

void CommandEncoder::copy_buffer_to_texture(const ImageCopyBuffer& src, const ImageCopyTexture& dst, Extent3d size) {
  record_image_copy(*state_, "copy_buffer_to_texture", src, dst, size, /*to_texture=*/true);
}

void CommandEncoder::copy_texture_to_buffer(const ImageCopyTexture& src, const ImageCopyBuffer& dst, Extent3d size) {
  record_image_copy(*state_, "copy_texture_to_buffer", dst, src, size, /*to_texture=*/false);
}

void CommandEncoder::copy_texture_to_texture(const ImageCopyTexture& src, const ImageCopyTexture& dst, Extent3d size) {
  constexpr const char* command = "copy_texture_to_texture";
  state_->check_recording(command);
  auto fail = [&](ErrorKind k, const std::string& rule) {
    throw Error(k, "CommandEncoder", state_->label, fmt::format("{}: {}", command, rule));
  };
  if (!src.texture || !dst.texture) fail(ErrorKind::InvalidDescriptor, "source and destination textures must be set");
  if (!has(src.texture.descriptor().usage, TextureUsage::CopySrc))
    fail(ErrorKind::MissingUsage, fmt::format("texture '{}' lacks usage CopySrc", src.texture.label()));
  if (!has(dst.texture.descriptor().usage, TextureUsage::CopyDst))
    fail(ErrorKind::MissingUsage, fmt::format("texture '{}' lacks usage CopyDst", dst.texture.label()));
  const TextureDescriptor &sd = src.texture.descriptor(), &dd = dst.texture.descriptor();
  if (sd.format != dd.format)
    fail(ErrorKind::InvalidDescriptor, fmt::format("'{}' is {} and '{}' is {}: a copy needs one format", src.texture.label(),
                                                   format_info(sd.format).name, dst.texture.label(), format_info(dd.format).name));
  if (sd.sample_count != dd.sample_count)
    fail(ErrorKind::InvalidDescriptor, fmt::format("'{}' has {} samples and '{}' {}", src.texture.label(), sd.sample_count,
                                                   dst.texture.label(), dd.sample_count));
  check_texture_region(command, state_->label, src, size);
  check_texture_region(command, state_->label, dst, size);
  const FormatInfo& f = format_info(sd.format);
  if (f.depth) {
    auto whole = [&](const ImageCopyTexture& t) {
      const uint32_t w = std::max(1u, t.texture.width() >> t.mip_level), h = std::max(1u, t.texture.height() >> t.mip_level);
      return t.origin.x == 0 && t.origin.y == 0 && size.width == w && size.height == h;
    };
    if (!whole(src) || !whole(dst)) fail(ErrorKind::InvalidDescriptor, fmt::format("{} copies must cover whole mip levels", f.name));
  }
  const uint32_t layers = size.depth_or_array_layers;
  if (src.texture.state() == dst.texture.state() && src.mip_level == dst.mip_level && src.origin.z < dst.origin.z + layers &&
      dst.origin.z < src.origin.z + layers)
    fail(ErrorKind::InvalidDescriptor, fmt::format("source and destination subresources of '{}' overlap", src.texture.label()));
  if (size.width == 0 || size.height == 0 || layers == 0) return;
  std::vector<VkImageMemoryBarrier2> barriers;
  state_->tracker.require(src.texture.state(), {src.mip_level, 1, src.origin.z, layers}, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          barriers);
  state_->tracker.require(dst.texture.state(), {dst.mip_level, 1, dst.origin.z, layers}, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                          barriers);
  state_->barrier(barriers);
  // A depth-stencil level is copied whole: both aspects unless one is named.
  VkImageSubresourceLayers src_layers = layers_of(src, layers), dst_layers = layers_of(dst, layers);
  if (src.aspect == TextureAspect::All) src_layers.aspectMask = detail::aspect_mask(sd.format);
  if (dst.aspect == TextureAspect::All) dst_layers.aspectMask = detail::aspect_mask(dd.format);
  const VkImageCopy region{.srcSubresource = src_layers,
                           .srcOffset = {int32_t(src.origin.x), int32_t(src.origin.y), 0},
                           .dstSubresource = dst_layers,
                           .dstOffset = {int32_t(dst.origin.x), int32_t(dst.origin.y), 0},
                           .extent = {size.width, size.height, 1}};
  // Timed and reported like a pass, so that work measured by its passes (a probe's update) counts
  // its copies too.
  const auto queries = state_->reserve_pass_timestamps();
  if (queries) vkCmdWriteTimestamp2(state_->cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, state_->timestamp_pool, queries->first);
  vkCmdCopyImage(state_->cb, src.texture.state()->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.texture.state()->image,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  if (queries) vkCmdWriteTimestamp2(state_->cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, state_->timestamp_pool, queries->second);
  state_->reports.push_back({.label = fmt::format("copy {} to {}", src.texture.label(), dst.texture.label()), .copy = true});
  state_->report_queries.push_back(queries ? *queries : std::pair<uint32_t, uint32_t>{0, 0});
  state_->retained.push_back(src.texture.state());
  state_->retained.push_back(dst.texture.state());
}

void CommandEncoder::write_timestamp(const QuerySet& query_set, uint32_t index) {
  state_->check_recording("write_timestamp");
  if (!query_set) throw Error(ErrorKind::InvalidDescriptor, "CommandEncoder", state_->label, "write_timestamp: no query set");
  if (index >= query_set.count())
    throw Error(ErrorKind::OutOfBounds, "CommandEncoder", state_->label,
                fmt::format("write_timestamp: index {} >= query set count {}", index, query_set.count()));
  vkCmdWriteTimestamp2(state_->cb, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, query_set.state()->pool, index);
  state_->query_sets_used.push_back(query_set.state());
}

void CommandEncoder::prepare_for_present(const Texture& texture) {
  state_->check_recording("prepare_for_present");
  std::vector<VkImageMemoryBarrier2> barriers;
  state_->tracker.require(texture.state(), {0, 1, 0, 1}, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, barriers);
  state_->barrier(barriers);
  state_->retained.push_back(texture.state());
}

size_t CommandEncoder::passes_recorded() const { return state_->reports.size(); }

CommandBuffer CommandEncoder::finish() {
  state_->check_recording("finish");
  // Make all writes visible to the host, so map_read after completion sees them.
  VkMemoryBarrier2 to_host{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                           .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                           .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
                           .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                           .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
  VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &to_host};
  vkCmdPipelineBarrier2(state_->cb, &dep);
  detail::check(vkEndCommandBuffer(state_->cb), "vkEndCommandBuffer", "CommandEncoder", state_->label);
  state_->finished = true;
  return CommandBuffer(state_);
}

std::vector<PassReport> CommandBuffer::pass_reports() const {
  std::vector<PassReport> reports = state_->reports;
  if (!state_->submitted || !state_->timestamp_pool) return reports;
  state_->device->wait_for(state_->submission);
  std::vector<uint64_t> ticks(state_->timestamps_used, 0);
  if (!ticks.empty())
    vkGetQueryPoolResults(state_->device->device, state_->timestamp_pool, 0, state_->timestamps_used, ticks.size() * 8,
                          ticks.data(), 8, VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
  const double period = state_->device->properties.limits.timestampPeriod;
  for (size_t i = 0; i < reports.size(); ++i) {
    auto [begin, end] = state_->report_queries[i];
    if (begin == end) continue;  // untimed
    reports[i].gpu_time_ms = double(ticks[end] - ticks[begin]) * period * 1e-6;
  }
  return reports;
}

}  // namespace specula::gpu
