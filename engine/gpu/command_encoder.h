#pragma once
// Records copies and passes into a command buffer. Layout transitions and barriers are inserted
// here (before each copy and each pass) and at submit time (from each texture's actual layout to
// what the command buffer expects); see layout_tracker.h.
#include <vulkan/vulkan.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/layout_tracker.h"
#include "gpu/pass_counters.h"
#include "gpu/query_set.h"
#include "gpu/texture.h"
#include "gpu/types.h"

namespace specula::gpu {

class RenderPass;
class ComputePass;

struct CommandEncoderDescriptor {
  std::string label = "command encoder";
};

struct RenderPassColorAttachment {
  TextureView view;
  // A multisampled view's samples are averaged into this one-sample view of the same format and
  // size when the pass ends (empty: none). Not with a view mask.
  TextureView resolve_target;
  LoadOp load_op = LoadOp::Clear;
  StoreOp store_op = StoreOp::Store;
  Color clear_value;
};
struct RenderPassDepthStencilAttachment {
  TextureView view;
  LoadOp depth_load_op = LoadOp::Clear;
  StoreOp depth_store_op = StoreOp::Store;
  float depth_clear_value = 1.0f;
};
struct RenderPassDescriptor {
  std::string label = "render pass";
  std::vector<RenderPassColorAttachment> color_attachments;
  std::optional<RenderPassDepthStencilAttachment> depth_stencil_attachment;
  uint32_t view_mask = 0;  // multiview: bit i renders into layer i of every attachment
};
struct ComputePassDescriptor {
  std::string label = "compute pass";
};

struct ImageCopyBuffer {
  Buffer buffer;
  uint64_t offset = 0;
  uint32_t bytes_per_row = 0;   // 0: tightly packed
  uint32_t rows_per_image = 0;  // in texel rows; 0: tightly packed
};
struct ImageCopyTexture {
  Texture texture;
  uint32_t mip_level = 0;
  Origin3d origin;  // origin.z is the first array layer
  TextureAspect aspect = TextureAspect::All;
};

namespace detail {
struct EncoderState {
  std::shared_ptr<DeviceShared> device;
  std::string label;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  VkCommandBuffer prelude = VK_NULL_HANDLE;
  LayoutTracker tracker;
  std::vector<std::shared_ptr<const void>> retained;  // everything the commands use
  std::vector<std::shared_ptr<Buffer::State>> buffers_used;
  std::vector<std::shared_ptr<QuerySet::State>> query_sets_used;
  std::vector<PassReport> reports;
  std::vector<std::pair<uint32_t, uint32_t>> report_queries;  // begin/end query per report
  std::vector<VkImageView> layer_views;  // made by emulated multiview passes
  VkQueryPool timestamp_pool = VK_NULL_HANDLE;
  uint32_t timestamps_used = 0;
  bool pass_open = false;
  bool finished = false;
  bool submitted = false;
  uint64_t submission = 0;  // timeline value once submitted
  ~EncoderState();

  void check_recording(std::string_view command) const;
  void barrier(std::vector<VkImageMemoryBarrier2>& image_barriers);
  // Two timestamp slots for a pass, or nullopt when the device has no timestamps or the pool is full.
  std::optional<std::pair<uint32_t, uint32_t>> reserve_pass_timestamps();
};
}  // namespace detail

class CommandBuffer {
 public:
  CommandBuffer() = default;
  explicit CommandBuffer(std::shared_ptr<detail::EncoderState> state) : state_(std::move(state)) {}
  // Counters and GPU times of every pass (and texture-to-texture copy), in recording order. Times are read once the work is
  // done (this call waits for it if the buffer was submitted).
  std::vector<PassReport> pass_reports() const;
  const std::shared_ptr<detail::EncoderState>& state() const { return state_; }

 private:
  std::shared_ptr<detail::EncoderState> state_;
};

class CommandEncoder {
 public:
  explicit CommandEncoder(std::shared_ptr<detail::EncoderState> state) : state_(std::move(state)) {}

  RenderPass begin_render_pass(const RenderPassDescriptor& desc);
  ComputePass begin_compute_pass(const ComputePassDescriptor& desc = {});

  void copy_buffer_to_buffer(const Buffer& src, uint64_t src_offset, const Buffer& dst, uint64_t dst_offset,
                             uint64_t size);
  void copy_buffer_to_texture(const ImageCopyBuffer& src, const ImageCopyTexture& dst, Extent3d copy_size);
  void copy_texture_to_buffer(const ImageCopyTexture& src, const ImageCopyBuffer& dst, Extent3d copy_size);
  // WebGPU's copyTextureToTexture: `copy_size` texels (depth_or_array_layers: layers) from one mip
  // level of `src` to one of `dst`. Both of one format and sample count, src with usage CopySrc,
  // dst with CopyDst; the region inside both levels; depth and stencil formats whole levels only;
  // within one texture the two regions' subresources must not overlap. Timed like a pass: a copy of
  // at least one texel has a PassReport (`copy` true, label "copy SRC to DST").
  void copy_texture_to_texture(const ImageCopyTexture& src, const ImageCopyTexture& dst, Extent3d copy_size);
  void write_timestamp(const QuerySet& query_set, uint32_t index);
  // Leaves a swapchain image (gpu/swapchain.h) in the layout presentation needs; the last
  // command for that image before Swapchain::present.
  void prepare_for_present(const Texture& texture);

  // Passes (and texture-to-texture copies) begun so far: the index the next pass will have in CommandBuffer::pass_reports(), so
  // that a caller can tell which reports belong to the work it recorded.
  size_t passes_recorded() const;

  CommandBuffer finish();

 private:
  std::shared_ptr<detail::EncoderState> state_;
};

}  // namespace specula::gpu
