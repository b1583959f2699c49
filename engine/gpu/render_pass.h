#pragma once
// A render pass records state (set_*) and work (draw_*). Commands are validated when called,
// kept as plain values (pass_recording.h) and replayed into Vulkan when the pass ends, after the
// layout transitions that its attachments and bound textures need. Redundant binds are skipped
// and counted (pass_counters.h).
#include <array>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "gpu/bind_group.h"
#include "gpu/command_encoder.h"
#include "gpu/pass_recording.h"
#include "gpu/pipeline.h"

namespace specula::gpu {

// Slots tracked per pass (Vulkan guarantees at least 4 bind groups; wgpu's default limits are 4
// bind groups and 8 vertex buffers).
inline constexpr uint32_t kMaxBindGroups = 4;
inline constexpr uint32_t kMaxVertexBuffers = 8;

namespace detail {
// Dynamic offsets one bind group may take (Vulkan guarantees 8 dynamic uniform and 4 dynamic
// storage buffers per pipeline layout).
inline constexpr uint32_t kMaxDynamicOffsets = 12;

// State shared by render and compute passes: bound groups, counters, the recorded commands.
struct PassState {
  EncoderState* encoder = nullptr;
  std::string label;
  std::unique_ptr<PassRecording> recording;  // from the device's pool until end()
  uint32_t emulated_view_mask = 0;           // non-zero: replay once per view bit
  std::array<std::shared_ptr<BindGroup::State>, kMaxBindGroups> groups{};
  std::array<std::array<uint32_t, kMaxDynamicOffsets>, kMaxBindGroups> group_offsets{};
  std::array<uint32_t, kMaxBindGroups> group_offset_counts{};
  std::array<bool, kMaxBindGroups> dirty{};        // set but not yet bound in Vulkan
  std::shared_ptr<PipelineLayout::State> layout;  // of the current pipeline
  PassCounters counters;
  bool ended = false;

  PassState(EncoderState* encoder, std::string label);
  PassState(PassState&&) noexcept = default;
  ~PassState();

  void set_bind_group(const char* pass_type, uint32_t index, const BindGroup& group,
                      std::span<const uint32_t> dynamic_offsets);
  void set_push_constants(const char* pass_type, ShaderStage stages, uint32_t offset, std::span<const std::byte> data);
  // A new pipeline: rebind groups in Vulkan if its layout differs (counted as nothing new).
  void on_pipeline_layout(const std::shared_ptr<PipelineLayout::State>& new_layout);
  // At draw/dispatch: every group the pipeline needs is set and compatible; then the dirty
  // groups are bound in Vulkan with the current pipeline's layout.
  void flush_bind_groups(const char* pass_type, const char* command, VkPipelineBindPoint bind_point);
  void check_open(const char* pass_type) const;
  // Layout transitions for the attachments and every texture bound in the pass, then the replay
  // between `begin` and `end_fn` (once per view when multiview is emulated); the encoder keeps
  // what the commands used, and the recording goes back to the device's pool.
  void record(std::vector<std::pair<const TextureView::State*, VkImageLayout>> attachments,
              const std::function<void(VkCommandBuffer, uint32_t view)>& begin,
              const std::function<void(VkCommandBuffer)>& end_fn, bool compute);
};
}  // namespace detail

class RenderPass {
 public:
  RenderPass(detail::EncoderState* encoder, const RenderPassDescriptor& desc);
  RenderPass(RenderPass&&) noexcept;
  RenderPass& operator=(RenderPass&&) = delete;
  ~RenderPass();

  void set_pipeline(const RenderPipeline& pipeline);
  void set_bind_group(uint32_t index, const BindGroup& group, std::span<const uint32_t> dynamic_offsets = {});
  void set_vertex_buffer(uint32_t slot, const Buffer& buffer, uint64_t offset = 0);
  void set_index_buffer(const Buffer& buffer, IndexFormat format, uint64_t offset = 0);
  void set_push_constants(ShaderStage stages, uint32_t offset, std::span<const std::byte> data);
  template <typename T>
  void set_push_constants(ShaderStage stages, uint32_t offset, const T& value) {
    set_push_constants(stages, offset, std::as_bytes(std::span(&value, 1)));
  }
  void set_viewport(float x, float y, float width, float height, float min_depth = 0.0f, float max_depth = 1.0f);
  void set_scissor(uint32_t x, uint32_t y, uint32_t width, uint32_t height);

  void draw(uint32_t vertex_count, uint32_t instance_count = 1, uint32_t first_vertex = 0, uint32_t first_instance = 0);
  void draw_indexed(uint32_t index_count, uint32_t instance_count = 1, uint32_t first_index = 0,
                    int32_t base_vertex = 0, uint32_t first_instance = 0);
  // Reads `draw_count` VkDrawIndexedIndirectCommands (5 x u32: index count, instance count, first
  // index, base vertex, first instance), `stride` bytes apart from `offset` in `indirect_buffer`:
  // one call, counted as one draw call. More than one needs Features::multi_draw_indirect; a
  // non-zero first instance needs Features::draw_indirect_first_instance. The layer cannot read
  // the commands, so the caller who wrote them says how many triangles they draw (counted).
  void draw_indexed_indirect(const Buffer& indirect_buffer, uint64_t offset, uint32_t draw_count = 1,
                             uint32_t stride = 20, uint64_t triangles = 0);

  // Ends the pass (also done by the destructor). Records the pass into the encoder.
  void end();
  const PassCounters& counters() const { return pass_.counters; }

 private:
  struct VertexBinding {
    std::shared_ptr<Buffer::State> buffer;
    uint64_t offset = 0;
  };
  void check_draw(const char* command, bool indexed, uint32_t vertex_or_index_end, uint32_t instance_end);
  void count_triangles(uint32_t count, uint32_t instances);

  detail::PassState pass_;
  RenderPassDescriptor desc_;
  uint32_t width_ = 0, height_ = 0;
  uint32_t sample_count_ = 1;  // of the colour and depth attachments
  std::shared_ptr<RenderPipeline::State> pipeline_;
  bool pipeline_emulates_multiview_ = false;  // all multiview pipelines of a device agree
  std::array<VertexBinding, kMaxVertexBuffers> vertex_{};
  std::shared_ptr<Buffer::State> index_buffer_;
  IndexFormat index_format_ = IndexFormat::Uint32;
  uint64_t index_offset_ = 0;
};

class ComputePass {
 public:
  ComputePass(detail::EncoderState* encoder, const ComputePassDescriptor& desc);
  ComputePass(ComputePass&&) noexcept;
  ComputePass& operator=(ComputePass&&) = delete;
  ~ComputePass();

  void set_pipeline(const ComputePipeline& pipeline);
  void set_bind_group(uint32_t index, const BindGroup& group, std::span<const uint32_t> dynamic_offsets = {});
  void set_push_constants(uint32_t offset, std::span<const std::byte> data);
  template <typename T>
  void set_push_constants(uint32_t offset, const T& value) {
    set_push_constants(offset, std::as_bytes(std::span(&value, 1)));
  }
  void dispatch(uint32_t x, uint32_t y = 1, uint32_t z = 1);
  void end();
  const PassCounters& counters() const { return pass_.counters; }

 private:
  detail::PassState pass_;
  std::shared_ptr<ComputePipeline::State> pipeline_;
};

}  // namespace specula::gpu
