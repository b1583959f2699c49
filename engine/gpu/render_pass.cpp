#include "gpu/render_pass.h"

#include <fmt/format.h>

#include <cstdio>

#include "gpu/error.h"
#include "gpu/multiview_emulation.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {
namespace {

constexpr const char* kType = "RenderPass";

}  // namespace

RenderPass::RenderPass(detail::EncoderState* encoder, const RenderPassDescriptor& desc)
    : pass_(encoder, desc.label), desc_(desc) {
  auto fail = [&](ErrorKind k, const std::string& rule) { throw Error(k, kType, desc.label, rule); };
  if (desc.color_attachments.empty() && !desc.depth_stencil_attachment)
    fail(ErrorKind::InvalidDescriptor, "needs at least one attachment");
  std::vector<const TextureView::State*> views;
  for (const auto& a : desc.color_attachments) {
    if (!a.view) fail(ErrorKind::InvalidDescriptor, "a colour attachment has no view");
    views.push_back(a.view.state().get());
    if (format_info(a.view.format()).depth)
      fail(ErrorKind::IncompatibleAttachments, fmt::format("colour attachment '{}' has a depth format", a.view.label()));
  }
  if (desc.depth_stencil_attachment) {
    if (!desc.depth_stencil_attachment->view) fail(ErrorKind::InvalidDescriptor, "the depth attachment has no view");
    views.push_back(desc.depth_stencil_attachment->view.state().get());
    if (!format_info(desc.depth_stencil_attachment->view.format()).depth)
      fail(ErrorKind::IncompatibleAttachments, "the depth attachment's format is not a depth format");
  }
  for (const auto& a : desc.color_attachments) {
    if (!a.resolve_target) continue;
    const TextureView::State& r = *a.resolve_target.state();
    const auto rule = [&](const char* what) {
      fail(ErrorKind::IncompatibleAttachments, fmt::format("resolve target '{}' of '{}': {}", r.label, a.view.label(), what));
    };
    if (a.view.state()->texture->desc.sample_count == 1) rule("the attachment is not multisampled");
    if (r.texture->desc.sample_count != 1) rule("the resolve target is multisampled");
    if (r.format != a.view.format()) rule("the formats differ");
    if (desc.view_mask) rule("a pass with a view mask cannot resolve");
    views.push_back(&r);
  }
  // The colour and depth attachments (views before the resolve targets) share one sample count,
  // which the pipelines must have.
  sample_count_ = views.front()->texture->desc.sample_count;
  const size_t drawn = desc.color_attachments.size() + (desc.depth_stencil_attachment ? 1 : 0);
  for (size_t i = 1; i < drawn; ++i)
    if (views[i]->texture->desc.sample_count != sample_count_)
      fail(ErrorKind::IncompatibleAttachments, fmt::format("attachment '{}' has {} samples, '{}' has {}", views[i]->label,
                                                           views[i]->texture->desc.sample_count, views.front()->label,
                                                           sample_count_));
  const uint32_t needed_layers = desc.view_mask ? uint32_t(32 - __builtin_clz(desc.view_mask)) : 1;
  for (const TextureView::State* v : views) {
    if (!has(v->texture->desc.usage, TextureUsage::RenderAttachment))
      fail(ErrorKind::MissingUsage, fmt::format("attachment texture '{}' lacks usage RenderAttachment", v->texture->desc.label));
    if (v->mip_count != 1) fail(ErrorKind::InvalidDescriptor, fmt::format("attachment view '{}' must have one mip level", v->label));
    if (v->layer_count < needed_layers || (!desc.view_mask && v->layer_count != 1))
      fail(ErrorKind::InvalidDescriptor,
           fmt::format("attachment view '{}' has {} layers; the view mask needs {}", v->label, v->layer_count, needed_layers));
    if (width_ == 0) {
      width_ = v->width();
      height_ = v->height();
    } else if (v->width() != width_ || v->height() != height_) {
      fail(ErrorKind::IncompatibleAttachments, fmt::format("attachment '{}' is {}x{}, others are {}x{}", v->label, v->width(),
                                                           v->height(), width_, height_));
    }
  }
  encoder->pass_open = true;
}

RenderPass::RenderPass(RenderPass&& o) noexcept
    : pass_(std::move(o.pass_)), desc_(std::move(o.desc_)), width_(o.width_), height_(o.height_), sample_count_(o.sample_count_),
      pipeline_(std::move(o.pipeline_)), vertex_(std::move(o.vertex_)), index_buffer_(std::move(o.index_buffer_)),
      index_format_(o.index_format_), index_offset_(o.index_offset_) {
  o.pass_.ended = true;
}

RenderPass::~RenderPass() {
  if (pass_.ended) return;
  try {
    end();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "RenderPass '%s': end() failed in destructor: %s\n", pass_.label.c_str(), e.what());
  }
}

void RenderPass::set_pipeline(const RenderPipeline& pipeline) {
  pass_.check_open(kType);
  if (!pipeline) throw Error(ErrorKind::InvalidDescriptor, kType, pass_.label, "set_pipeline: pipeline is not set");
  const auto& p = pipeline.state();
  if (pipeline_ == p) {
    ++pass_.counters.redundant_pipeline_binds;
    return;
  }
  // The pipeline's targets must be exactly the pass's attachments (WebGPU's attachment-state rule).
  const RenderPipelineDescriptor& pd = p->desc;
  auto fail = [&](const std::string& rule) {
    throw Error(ErrorKind::IncompatibleAttachments, kType, pass_.label, fmt::format("set_pipeline('{}'): {}", pd.label, rule));
  };
  const size_t targets = pd.fragment ? pd.fragment->targets.size() : 0;
  if (targets != desc_.color_attachments.size())
    fail(fmt::format("pipeline has {} colour targets, pass has {} colour attachments", targets, desc_.color_attachments.size()));
  for (size_t i = 0; i < targets; ++i)
    if (pd.fragment->targets[i].format != desc_.color_attachments[i].view.format())
      fail(fmt::format("colour target {} is {} in the pipeline but {} in the pass", i,
                       format_info(pd.fragment->targets[i].format).name,
                       format_info(desc_.color_attachments[i].view.format()).name));
  const TextureFormat pass_depth =
      desc_.depth_stencil_attachment ? desc_.depth_stencil_attachment->view.format() : TextureFormat::Undefined;
  const TextureFormat pipe_depth = pd.depth_stencil ? pd.depth_stencil->format : TextureFormat::Undefined;
  if (pass_depth != pipe_depth)
    fail(fmt::format("depth format is {} in the pipeline but {} in the pass", format_info(pipe_depth).name,
                     format_info(pass_depth).name));
  if (pd.multiview_mask != desc_.view_mask)
    fail(fmt::format("multiview mask is {:#x} in the pipeline but {:#x} in the pass", pd.multiview_mask, desc_.view_mask));
  if (pd.sample_count != sample_count_)
    fail(fmt::format("sample count is {} in the pipeline but {} in the pass", pd.sample_count, sample_count_));

  pipeline_ = p;
  pipeline_emulates_multiview_ = !p->view_pipelines.empty();
  pass_.on_pipeline_layout(p->layout);
  ++pass_.counters.pipeline_binds;
  pass_.recording->pipelines.push_back(p);
  pass_.recording->commands.emplace_back(detail::cmd::BindPipeline{
      .bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS, .pipeline = p->pipeline,
      .per_view = p->view_pipelines.empty() ? nullptr : &p->view_pipelines});
}

void RenderPass::set_bind_group(uint32_t index, const BindGroup& group, std::span<const uint32_t> dynamic_offsets) {
  pass_.set_bind_group(kType, index, group, dynamic_offsets);
}

void RenderPass::set_vertex_buffer(uint32_t slot, const Buffer& buffer, uint64_t offset) {
  pass_.check_open(kType);
  if (slot >= kMaxVertexBuffers)
    throw Error(ErrorKind::OutOfBounds, kType, pass_.label, fmt::format("set_vertex_buffer: slot {} >= {}", slot, kMaxVertexBuffers));
  if (!buffer) throw Error(ErrorKind::InvalidDescriptor, kType, pass_.label, "set_vertex_buffer: buffer is not set");
  if (!has(buffer.usage(), BufferUsage::Vertex))
    throw Error(ErrorKind::MissingUsage, kType, pass_.label,
                fmt::format("set_vertex_buffer({}): buffer '{}' lacks usage Vertex", slot, buffer.label()));
  if (offset > buffer.size())
    throw Error(ErrorKind::OutOfBounds, kType, pass_.label, fmt::format("set_vertex_buffer({}): offset past the end", slot));
  if (vertex_[slot].buffer == buffer.state() && vertex_[slot].offset == offset) {
    ++pass_.counters.redundant_vertex_buffer_binds;
    return;
  }
  vertex_[slot] = {buffer.state(), offset};
  ++pass_.counters.vertex_buffer_binds;
  pass_.recording->buffers.push_back(buffer.state());
  pass_.recording->commands.emplace_back(
      detail::cmd::BindVertexBuffer{.slot = slot, .buffer = buffer.state()->buffer, .offset = offset});
}

void RenderPass::set_index_buffer(const Buffer& buffer, IndexFormat format, uint64_t offset) {
  pass_.check_open(kType);
  if (!buffer) throw Error(ErrorKind::InvalidDescriptor, kType, pass_.label, "set_index_buffer: buffer is not set");
  if (!has(buffer.usage(), BufferUsage::Index))
    throw Error(ErrorKind::MissingUsage, kType, pass_.label,
                fmt::format("set_index_buffer: buffer '{}' lacks usage Index", buffer.label()));
  const uint64_t index_size = format == IndexFormat::Uint16 ? 2 : 4;
  if (offset % index_size || offset > buffer.size())
    throw Error(ErrorKind::InvalidDescriptor, kType, pass_.label, "set_index_buffer: offset must be aligned to the index size and in the buffer");
  if (index_buffer_ == buffer.state() && index_format_ == format && index_offset_ == offset) {
    ++pass_.counters.redundant_index_buffer_binds;
    return;
  }
  index_buffer_ = buffer.state();
  index_format_ = format;
  index_offset_ = offset;
  ++pass_.counters.index_buffer_binds;
  pass_.recording->buffers.push_back(buffer.state());
  pass_.recording->commands.emplace_back(
      detail::cmd::BindIndexBuffer{.buffer = buffer.state()->buffer, .offset = offset,
                                   .type = format == IndexFormat::Uint16 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32});
}

void RenderPass::set_push_constants(ShaderStage stages, uint32_t offset, std::span<const std::byte> data) {
  pass_.set_push_constants(kType, stages, offset, data);
}

void RenderPass::set_viewport(float x, float y, float width, float height, float min_depth, float max_depth) {
  pass_.check_open(kType);
  if (width <= 0 || height <= 0 || x < 0 || y < 0 || x + width > float(width_) || y + height > float(height_) ||
      min_depth < 0 || max_depth > 1 || min_depth > max_depth)
    throw Error(ErrorKind::OutOfBounds, kType, pass_.label,
                fmt::format("set_viewport({}, {}, {}, {}) is outside the {}x{} attachments or has a bad depth range", x, y,
                            width, height, width_, height_));
  pass_.recording->commands.emplace_back(detail::cmd::SetViewport{{x, y, width, height, min_depth, max_depth}});
}

void RenderPass::set_scissor(uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
  pass_.check_open(kType);
  if (x + width > width_ || y + height > height_)
    throw Error(ErrorKind::OutOfBounds, kType, pass_.label,
                fmt::format("set_scissor({}, {}, {}, {}) is outside the {}x{} attachments", x, y, width, height, width_, height_));
  pass_.recording->commands.emplace_back(detail::cmd::SetScissor{{{int32_t(x), int32_t(y)}, {width, height}}});
}

void RenderPass::check_draw(const char* command, bool indexed, uint32_t vertex_or_index_end, uint32_t instance_end) {
  pass_.check_open(kType);
  if (!pipeline_) throw Error(ErrorKind::MissingPipeline, kType, pass_.label, fmt::format("{} before set_pipeline", command));
  const auto& buffers = pipeline_->desc.vertex.buffers;
  for (uint32_t slot = 0; slot < buffers.size(); ++slot) {
    const VertexBinding& vb = vertex_[slot];
    if (!vb.buffer)
      throw Error(ErrorKind::MissingVertexBuffer, kType, pass_.label,
                  fmt::format("{} needs vertex buffer slot {} (pipeline '{}') and none is set", command, slot,
                              pipeline_->desc.label));
    // Range check for non-indexed draws and per-instance data (WebGPU's vertex OOB rule).
    const bool per_instance = buffers[slot].step_mode == VertexStepMode::Instance;
    if (buffers[slot].array_stride && (per_instance || !indexed)) {
      const uint64_t count = per_instance ? instance_end : vertex_or_index_end;
      if (count && vb.offset + count * buffers[slot].array_stride > vb.buffer->desc.size)
        throw Error(ErrorKind::OutOfBounds, kType, pass_.label,
                    fmt::format("{} reads {} {} of vertex buffer slot {} ('{}') past its end", command, count,
                                per_instance ? "instances" : "vertices", slot, vb.buffer->desc.label));
    }
  }
  if (indexed) {
    if (!index_buffer_)
      throw Error(ErrorKind::MissingIndexBuffer, kType, pass_.label, fmt::format("{} without set_index_buffer", command));
    const uint64_t index_size = index_format_ == IndexFormat::Uint16 ? 2 : 4;
    if (index_offset_ + uint64_t(vertex_or_index_end) * index_size > index_buffer_->desc.size)
      throw Error(ErrorKind::OutOfBounds, kType, pass_.label,
                  fmt::format("{} reads indices past the end of '{}'", command, index_buffer_->desc.label));
  }
  pass_.flush_bind_groups(kType, command, VK_PIPELINE_BIND_POINT_GRAPHICS);
}

void RenderPass::count_triangles(uint32_t count, uint32_t instances) {
  uint64_t per_instance = 0;
  switch (pipeline_->desc.primitive.topology) {
    case PrimitiveTopology::TriangleList: per_instance = count / 3; break;
    case PrimitiveTopology::TriangleStrip: per_instance = count >= 3 ? count - 2 : 0; break;
    default: break;
  }
  ++pass_.counters.draw_calls;
  pass_.counters.triangles += per_instance * instances;
}

void RenderPass::draw(uint32_t vertex_count, uint32_t instance_count, uint32_t first_vertex, uint32_t first_instance) {
  check_draw("draw", false, first_vertex + vertex_count, first_instance + instance_count);
  count_triangles(vertex_count, instance_count);
  pass_.recording->commands.emplace_back(detail::cmd::Draw{vertex_count, instance_count, first_vertex, first_instance});
}

void RenderPass::draw_indexed(uint32_t index_count, uint32_t instance_count, uint32_t first_index, int32_t base_vertex,
                              uint32_t first_instance) {
  check_draw("draw_indexed", true, first_index + index_count, first_instance + instance_count);
  count_triangles(index_count, instance_count);
  pass_.recording->commands.emplace_back(
      detail::cmd::DrawIndexed{index_count, instance_count, first_index, base_vertex, first_instance});
}

void RenderPass::draw_indexed_indirect(const Buffer& indirect_buffer, uint64_t offset, uint32_t draw_count,
                                       uint32_t stride, uint64_t triangles) {
  if (!indirect_buffer || !has(indirect_buffer.usage(), BufferUsage::Indirect))
    throw Error(ErrorKind::MissingUsage, kType, pass_.label, "draw_indexed_indirect: buffer lacks usage Indirect");
  constexpr uint64_t kCommandSize = 5 * sizeof(uint32_t);
  if (draw_count > 1 && !pass_.encoder->device->features.multiDrawIndirect)
    throw Error(ErrorKind::InvalidDescriptor, kType, pass_.label,
                fmt::format("draw_indexed_indirect: {} draws in one call need the multiDrawIndirect feature", draw_count));
  if (draw_count > 1 && (stride % 4 || stride < kCommandSize))
    throw Error(ErrorKind::InvalidDescriptor, kType, pass_.label,
                fmt::format("draw_indexed_indirect: stride {} is not a multiple of 4 of at least 20 bytes", stride));
  const uint64_t end = draw_count == 0 ? offset : offset + uint64_t(draw_count - 1) * stride + kCommandSize;
  if (offset % 4 || end > indirect_buffer.size())
    throw Error(ErrorKind::OutOfBounds, kType, pass_.label,
                fmt::format("draw_indexed_indirect: {} commands at offset {} do not fit '{}'", draw_count, offset,
                            indirect_buffer.label()));
  check_draw("draw_indexed_indirect", true, 0, 0);
  if (draw_count == 0) return;
  ++pass_.counters.draw_calls;
  pass_.counters.triangles += triangles;
  pass_.recording->buffers.push_back(indirect_buffer.state());
  pass_.recording->commands.emplace_back(detail::cmd::DrawIndexedIndirect{
      .buffer = indirect_buffer.state()->buffer, .offset = offset, .draw_count = draw_count,
      .stride = draw_count > 1 ? stride : uint32_t(kCommandSize)});
}

void RenderPass::end() {
  pass_.check_open(kType);
  pass_.ended = true;
  pass_.encoder->pass_open = false;
  std::vector<VkRenderingAttachmentInfo> colors;
  std::vector<std::pair<const TextureView::State*, VkImageLayout>> attachments;
  for (const auto& a : desc_.color_attachments) {
    VkClearValue clear{};
    clear.color = {{float(a.clear_value.r), float(a.clear_value.g), float(a.clear_value.b), float(a.clear_value.a)}};
    colors.push_back({.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                      .imageView = a.view.state()->view,
                      .imageLayout = VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL,
                      .loadOp = a.load_op == LoadOp::Clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD,
                      .storeOp = a.store_op == StoreOp::Store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE,
                      .clearValue = clear});
    attachments.emplace_back(a.view.state().get(), VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL);
    pass_.encoder->retained.push_back(a.view.state());
    if (a.resolve_target) {
      VkRenderingAttachmentInfo& c = colors.back();
      c.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
      c.resolveImageView = a.resolve_target.state()->view;
      c.resolveImageLayout = VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL;
      attachments.emplace_back(a.resolve_target.state().get(), VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL);
      pass_.encoder->retained.push_back(a.resolve_target.state());
    }
  }
  VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  bool has_stencil = false;
  if (desc_.depth_stencil_attachment) {
    const auto& d = *desc_.depth_stencil_attachment;
    depth.imageView = d.view.state()->view;
    depth.imageLayout = VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL;
    depth.loadOp = d.depth_load_op == LoadOp::Clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.storeOp = d.depth_store_op == StoreOp::Store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {d.depth_clear_value, 0};
    has_stencil = format_info(d.view.format()).stencil;
    attachments.emplace_back(d.view.state().get(), VK_IMAGE_LAYOUT_ATTACHMENT_OPTIMAL);
    pass_.encoder->retained.push_back(d.view.state());
  }
  const uint32_t w = width_, h = height_;
  const bool has_depth = desc_.depth_stencil_attachment.has_value();
  const bool emulated = desc_.view_mask && pipeline_emulates_multiview_;
  // Emulated multiview: one single-layer view per attachment and view, rendered without a mask.
  std::vector<std::vector<VkImageView>> layer_views;  // [view][attachment]
  if (emulated) {
    pass_.emulated_view_mask = desc_.view_mask;
    layer_views = detail::create_layer_views(*pass_.encoder, desc_, desc_.view_mask);
  }
  const uint32_t mask = emulated ? 0 : desc_.view_mask;
  pass_.record(
      std::move(attachments),
      [&](VkCommandBuffer cb, uint32_t view) {
        if (emulated) {
          for (size_t i = 0; i < colors.size(); ++i) colors[i].imageView = layer_views[view][i];
          if (has_depth) depth.imageView = layer_views[view].back();
        }
        VkRenderingInfo info{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                             .renderArea = {{0, 0}, {w, h}},
                             .layerCount = 1,
                             .viewMask = mask,
                             .colorAttachmentCount = uint32_t(colors.size()),
                             .pColorAttachments = colors.data(),
                             .pDepthAttachment = has_depth ? &depth : nullptr,
                             .pStencilAttachment = has_stencil ? &depth : nullptr};
        vkCmdBeginRendering(cb, &info);
        // Default viewport and scissor: the whole attachment (Vulkan conventions: y down, depth 0..1).
        VkViewport vp{0, 0, float(w), float(h), 0, 1};
        VkRect2D sc{{0, 0}, {w, h}};
        vkCmdSetViewport(cb, 0, 1, &vp);
        vkCmdSetScissor(cb, 0, 1, &sc);
      },
      [](VkCommandBuffer cb) { vkCmdEndRendering(cb); }, false);
}

// --- ComputePass ---

ComputePass::ComputePass(detail::EncoderState* encoder, const ComputePassDescriptor& desc) : pass_(encoder, desc.label) {
  encoder->pass_open = true;
}

ComputePass::ComputePass(ComputePass&& o) noexcept : pass_(std::move(o.pass_)), pipeline_(std::move(o.pipeline_)) {
  o.pass_.ended = true;
}

ComputePass::~ComputePass() {
  if (pass_.ended) return;
  try {
    end();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ComputePass '%s': end() failed in destructor: %s\n", pass_.label.c_str(), e.what());
  }
}

void ComputePass::set_pipeline(const ComputePipeline& pipeline) {
  pass_.check_open("ComputePass");
  if (!pipeline) throw Error(ErrorKind::InvalidDescriptor, "ComputePass", pass_.label, "set_pipeline: pipeline is not set");
  if (pipeline_ == pipeline.state()) {
    ++pass_.counters.redundant_pipeline_binds;
    return;
  }
  pipeline_ = pipeline.state();
  pass_.on_pipeline_layout(pipeline_->layout);
  ++pass_.counters.pipeline_binds;
  pass_.recording->pipelines.push_back(pipeline_);
  pass_.recording->commands.emplace_back(detail::cmd::BindPipeline{
      .bind_point = VK_PIPELINE_BIND_POINT_COMPUTE, .pipeline = pipeline_->pipeline, .per_view = nullptr});
}

void ComputePass::set_bind_group(uint32_t index, const BindGroup& group, std::span<const uint32_t> dynamic_offsets) {
  pass_.set_bind_group("ComputePass", index, group, dynamic_offsets);
}

void ComputePass::set_push_constants(uint32_t offset, std::span<const std::byte> data) {
  pass_.set_push_constants("ComputePass", ShaderStage::Compute, offset, data);
}

void ComputePass::dispatch(uint32_t x, uint32_t y, uint32_t z) {
  pass_.check_open("ComputePass");
  if (!pipeline_) throw Error(ErrorKind::MissingPipeline, "ComputePass", pass_.label, "dispatch before set_pipeline");
  pass_.flush_bind_groups("ComputePass", "dispatch", VK_PIPELINE_BIND_POINT_COMPUTE);
  ++pass_.counters.draw_calls;
  pass_.recording->commands.emplace_back(detail::cmd::Dispatch{x, y, z});
}

void ComputePass::end() {
  pass_.check_open("ComputePass");
  pass_.ended = true;
  pass_.encoder->pass_open = false;
  pass_.record({}, [](VkCommandBuffer, uint32_t) {}, [](VkCommandBuffer) {}, true);
}

}  // namespace specula::gpu
