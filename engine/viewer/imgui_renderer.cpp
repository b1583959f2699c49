#include "viewer/imgui_renderer.h"

#include <algorithm>
#include <cstddef>

#include "gpu/bind_group.h"
#include "gpu/command_encoder.h"
#include "gpu/format.h"
#include "gpu/render_pass.h"

namespace specula::viewer {
namespace {

using namespace specula::gpu;

struct Push {
  float scale[2];
  float translate[2];
};

// Rounded up to a multiple of 4 bytes (write_buffer's rule) and grown by half again, so a panel
// that grows a little does not reallocate every frame.
uint64_t capacity_for(uint64_t bytes) { return (std::max<uint64_t>(bytes, 4096) * 3 / 2 + 3) & ~uint64_t(3); }

}  // namespace

ImGuiRenderer::ImGuiRenderer(const Device& device, Queue& queue, TextureFormat target)
    : device_(device), queue_(queue) {
  layout_ = device.create_bind_group_layout(
      {.label = "imgui texture",
       .entries = {{0, ShaderStage::Fragment, TextureBindingLayout{}}, {1, ShaderStage::Fragment, SamplerBindingLayout{}}}});
  const PipelineLayout pipeline_layout = device.create_pipeline_layout(
      {.label = "imgui", .bind_group_layouts = {layout_},
       .push_constant_ranges = {{.stages = ShaderStage::Vertex, .start = 0, .end = sizeof(Push)}}});
  std::vector<std::pair<std::string, std::string>> defines;
  if (format_info(target).srgb) defines.push_back({"LINEAR_OUTPUT", "1"});
  pipeline_ = device.create_render_pipeline(
      {.label = "imgui", .layout = pipeline_layout,
       .vertex = {.module = device.create_shader_module({.source = {.stage = ShaderStage::Vertex, .path = "viewer/imgui.vert"}}),
                  .buffers = {{.array_stride = sizeof(ImDrawVert),
                               .attributes = {{VertexFormat::Float32x2, offsetof(ImDrawVert, pos), 0},
                                              {VertexFormat::Float32x2, offsetof(ImDrawVert, uv), 1},
                                              {VertexFormat::Unorm8x4, offsetof(ImDrawVert, col), 2}}}}},
       .fragment = FragmentState{.module = device.create_shader_module(
                                     {.source = {.stage = ShaderStage::Fragment, .path = "viewer/imgui.frag", .defines = defines}}),
                                 .targets = {{.format = target, .blend = BlendState::ALPHA_BLENDING}}}});
  sampler_ = device.create_sampler({.label = "imgui", .mag_filter = FilterMode::Linear, .min_filter = FilterMode::Linear});

  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  font_ = device.create_texture({.label = "imgui font", .size = {uint32_t(width), uint32_t(height)},
                                 .format = TextureFormat::RGBA8Unorm,
                                 .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
  queue.write_texture({.texture = font_}, std::as_bytes(std::span(pixels, size_t(width) * height * 4)), {},
                      {uint32_t(width), uint32_t(height), 1});
  clear_textures();
}

ImTextureID ImGuiRenderer::add_texture(const TextureView& view) {
  textures_.push_back(device_.create_bind_group(
      {.label = "imgui " + view.label(), .layout = layout_, .entries = {{0, view}, {1, sampler_}}}));
  return reinterpret_cast<ImTextureID>(textures_.size());
}

void ImGuiRenderer::clear_textures() {
  textures_.clear();
  ImGui::GetIO().Fonts->SetTexID(add_texture(font_.create_view()));
}

void ImGuiRenderer::upload(const ImDrawData* data) {
  vertex_data_.clear();
  index_data_.clear();
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    vertex_data_.insert(vertex_data_.end(), list->VtxBuffer.Data, list->VtxBuffer.Data + list->VtxBuffer.Size);
    index_data_.insert(index_data_.end(), list->IdxBuffer.Data, list->IdxBuffer.Data + list->IdxBuffer.Size);
  }
  if (index_data_.size() % 2) index_data_.push_back(0);  // 16-bit indices: keep the size a multiple of 4 bytes
  const uint64_t vertex_bytes = vertex_data_.size() * sizeof(ImDrawVert), index_bytes = index_data_.size() * sizeof(ImDrawIdx);
  if (!vertices_ || vertices_.size() < vertex_bytes)
    vertices_ = device_.create_buffer({.label = "imgui vertices", .size = capacity_for(vertex_bytes),
                                       .usage = BufferUsage::Vertex | BufferUsage::CopyDst});
  if (!indices_ || indices_.size() < index_bytes)
    indices_ = device_.create_buffer({.label = "imgui indices", .size = capacity_for(index_bytes),
                                      .usage = BufferUsage::Index | BufferUsage::CopyDst});
  queue_.write_buffer(vertices_, 0, std::as_bytes(std::span(vertex_data_)));
  queue_.write_buffer(indices_, 0, std::as_bytes(std::span(index_data_)));
}

void ImGuiRenderer::draw(CommandEncoder& encoder, const TextureView& target, const ImDrawData* data) {
  RenderPass pass = encoder.begin_render_pass(
      {.label = "imgui", .color_attachments = {{.view = target, .load_op = LoadOp::Load}}});
  if (!data || data->TotalVtxCount == 0) return;
  upload(data);
  const Texture texture = target.texture();
  const float fb_w = float(texture.width()), fb_h = float(texture.height());
  const Push push{{2.0f / data->DisplaySize.x, 2.0f / data->DisplaySize.y},
                  {-1.0f - data->DisplayPos.x * 2.0f / data->DisplaySize.x, -1.0f - data->DisplayPos.y * 2.0f / data->DisplaySize.y}};
  pass.set_pipeline(pipeline_);
  pass.set_push_constants(ShaderStage::Vertex, 0, push);
  pass.set_vertex_buffer(0, vertices_);
  pass.set_index_buffer(indices_, sizeof(ImDrawIdx) == 2 ? IndexFormat::Uint16 : IndexFormat::Uint32);
  pass.set_viewport(0, 0, fb_w, fb_h);
  uint32_t first_vertex = 0, first_index = 0;
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      // Clip rectangles are in display coordinates; the scissor must stay inside the target.
      const float x0 = std::clamp(cmd.ClipRect.x - data->DisplayPos.x, 0.0f, fb_w);
      const float y0 = std::clamp(cmd.ClipRect.y - data->DisplayPos.y, 0.0f, fb_h);
      const float x1 = std::clamp(cmd.ClipRect.z - data->DisplayPos.x, 0.0f, fb_w);
      const float y1 = std::clamp(cmd.ClipRect.w - data->DisplayPos.y, 0.0f, fb_h);
      if (x1 <= x0 || y1 <= y0 || cmd.ElemCount == 0) continue;
      const size_t id = reinterpret_cast<size_t>(cmd.GetTexID());
      if (id == 0 || id > textures_.size()) continue;
      pass.set_bind_group(0, textures_[id - 1]);
      pass.set_scissor(uint32_t(x0), uint32_t(y0), uint32_t(x1 - x0), uint32_t(y1 - y0));
      pass.draw_indexed(cmd.ElemCount, 1, first_index + cmd.IdxOffset, int32_t(first_vertex + cmd.VtxOffset));
    }
    first_vertex += uint32_t(list->VtxBuffer.Size);
    first_index += uint32_t(list->IdxBuffer.Size);
  }
}

}  // namespace specula::viewer
